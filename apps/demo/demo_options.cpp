#include "demo_options.hpp"

#include <cctype>
#include <charconv>
#include <filesystem>

#include <CLI/CLI.hpp>

#include "weave/resolve/filter.hpp"

namespace weave::demo {

namespace {

bool parseInt(const std::string& text, int& value) {
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    return ec == std::errc() && ptr == end;
}

void parseSize(const std::string& text, DemoOptions& options) {
    int w = 0, h = 0;
    if (!parseWxH(text, w, h))
        throw UsageError("--size: '" + text + "' is not of the form WxH (e.g. 512x512)");
    if (w < 1 || h < 1 || w > kMaxWindowSide || h > kMaxWindowSide)
        throw UsageError("--size: '" + text + "' must have both sides between 1 and " +
                         std::to_string(kMaxWindowSide));
    options.width = w;
    options.height = h;
}

void checkOutput(const std::string& flag, const std::string& path, const std::string& extension) {
    if (!path.ends_with(extension))
        throw UsageError(flag + ": '" + path + "' must end in " + extension);
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    std::error_code ec;
    if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
        throw UsageError(flag + ": the folder '" + parent.string() + "' does not exist");
}

} // namespace

bool parseWxH(const std::string& text, int& width, int& height) {
    const auto x = text.find('x');
    return x != std::string::npos && parseInt(text.substr(0, x), width) &&
           parseInt(text.substr(x + 1), height);
}

std::vector<PaneSpec> defaultPanes() {
    return {{"accum-1x1-4", ""}, {"il-4x4-4", ""}, {"random", ""}};
}

std::vector<PaneSpec> defaultPanesFor(const scene::SceneFeatures& features) {
    if (features.hasMotion) return {{"accum-1x1-16-xyt", ""}, {"il-2x2-16-xyt", ""}};
    if (features.hasVolume) return {{"accum-1x1-1-xys", ""}, {"il-4x4-1-xys", ""}};
    return defaultPanes();
}

PaneSpec parsePaneSpec(const std::string& text) {
    const auto at = text.find('@');
    PaneSpec spec{text.substr(0, at), at == std::string::npos ? "" : text.substr(at + 1)};
    if (spec.table.empty() && spec.backend.empty())
        throw UsageError("--panes: empty pane (expected TABLE, TABLE@BACKEND or @BACKEND)");
    if (!spec.backend.empty()) {
        try {
            (void)render::parseBackend(spec.backend);
        } catch (const std::exception& e) {
            throw UsageError("--panes: '" + text + "': " + e.what());
        }
    }
    // A table name or file that cannot be rendered fails here, before any window opens (the
    // pane's session reads it again through the same place, paneRequest).
    try {
        (void)render::requestTable(spec.table);
    } catch (const sp::TableError& e) {
        throw UsageError(std::string("--panes: ") + e.what());
    }
    return spec;
}

render::RenderRequest paneRequest(const DemoOptions& options, const PaneSpec& spec) {
    render::RenderRequest request;
    request.scene = options.scene;
    request.settings.width = options.width;
    request.settings.height = options.height;
    request.settings.filter = resolve::parseFilter(options.filter);
    request.settings.shading = options.shading;
    request.settings.shadingCost = options.shadingCost;
    request.settings.spp = 4;                         // ssaa / msaa panes; tables bring their own
    request.table = render::requestTable(spec.table); // a shipped name or a file, or random
    request.backendName = spec.backend;
    return request;
}

bool parseDemoOptions(int argc, char** argv, DemoOptions& options) {
    CLI::App app{"weave-demo: the Accumulation Buffer, interleaved and random sampling side by "
                 "side, live, with their cost (press h in the window for the key bindings)"};
    std::string size = "512x512", events, shading = "per-sample", shadingCost = "cheap";
    std::vector<std::string> panes;
    app.add_option("--scene", options.scene,
                   "Built-in scene (zoneplate, checker-horizon, fence, "
                   "triangles) or a .json / .gltf / .glb file")
        ->capture_default_str();
    app.add_option("--panes", panes,
                   "2 to 4 panes, comma-separated: TABLE (a shipped name or a table "
                   "file), TABLE@BACKEND or "
                   "@ssaa / @msaa (default: accum-1x1-4,il-4x4-4[,random])")
        ->delimiter(',');
    app.add_option("--filter", options.filter,
                   "Resolve filter of every pane at start: box | tent "
                   "| gaussian | mitchell | lanczos3[-hdr]")
        ->capture_default_str();
    app.add_option("--size", size, "Window (and pane) size WxH at start")->capture_default_str();
    app.add_option("--shading", shading, "mask: per-sample or per-pixel")->capture_default_str();
    app.add_option("--shading-cost", shadingCost, "cheap | expensive")->capture_default_str();
    app.add_option("--device", options.device, "Vulkan device by name substring (or WEAVE_DEVICE)");
    app.add_flag("--validate", options.validate,
                 "Khronos validation layer on (or WEAVE_VALIDATE=1); "
                 "any message makes the exit status 1");
    app.add_flag("--animate", options.animate,
                 "Start with the camera orbiting (o toggles it, space pauses)");
    app.add_option("--frames", options.frames, "Render N frames, then exit (0: until closed)")
        ->capture_default_str();
    app.add_option("--screenshot", options.screenshot,
                   "With --frames: write the window as PNG "
                   "after the last frame");
    app.add_option("--pane-exr", options.paneExr,
                   "With --frames: write pane i as PREFIX_<i>.exr "
                   "after the last frame");
    app.add_option("--output-dir", options.outputDir,
                   "Folder for the p (screenshot) and e (pane "
                   "EXR) keys")
        ->capture_default_str();
    app.add_option("--keys", options.keys,
                   "Keys to press, one per frame from the first (e.g. "
                   "'2bm': pane 2, next backend, magnifier)");
    const CLI::Option* eventsOption =
        app.add_option("--events", events,
                       "With --frames: window changes at the start of frames (from 0), e.g. "
                       "'3:resize=640x360,6:minimise,9:restore' (late-resize=WxH: after the "
                       "frame's size check); each is waited for up to 2 s, minimised frames "
                       "render nothing");
    app.add_flag("--stats", options.stats, "Print a JSON summary of frame times on stdout at exit");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) {
            (void)app.exit(e); // --help
            return false;
        }
        throw UsageError(e.what());
    }

    parseSize(size, options);
    if (shading == "per-sample")
        options.shading = render::ShadingRate::PerSample;
    else if (shading == "per-pixel")
        options.shading = render::ShadingRate::PerPixel;
    else
        throw UsageError("--shading: '" + shading + "' (expected per-sample or per-pixel)");
    if (shadingCost == "cheap")
        options.shadingCost = render::ShadingCost::Cheap;
    else if (shadingCost == "expensive")
        options.shadingCost = render::ShadingCost::Expensive;
    else
        throw UsageError("--shading-cost: '" + shadingCost + "' (expected cheap or expensive)");
    try {
        (void)resolve::parseFilter(options.filter);
    } catch (const std::exception& e) {
        throw UsageError(std::string("--filter: ") + e.what());
    }
    if (options.frames < 0 || options.frames > 1000000)
        throw UsageError("--frames: " + std::to_string(options.frames) +
                         " must be between 0 and 1000000");
    if (!options.screenshot.empty()) {
        if (options.frames == 0) throw UsageError("--screenshot needs --frames N");
        checkOutput("--screenshot", options.screenshot, ".png");
    }
    if (!options.paneExr.empty()) {
        if (options.frames == 0) throw UsageError("--pane-exr needs --frames N");
        checkOutput("--pane-exr", options.paneExr + "_0.exr", ".exr");
    }
    if (eventsOption->count() > 0) {
        if (options.frames == 0) throw UsageError("--events needs --frames N");
        options.events =
            parseWindowEvents(events, options.frames, kMaxWindowSide, !options.screenshot.empty());
    }
    for (char c : options.keys)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != ' ')
            throw UsageError(std::string("--keys: '") + c + "' is not a letter, digit or space");
    if (panes.empty()) {
        options.panes = defaultPanes();
        options.panesFromDefault = true;
    } else {
        if (panes.size() < 2 || panes.size() > kMaxPanes)
            throw UsageError("--panes: " + std::to_string(panes.size()) +
                             " given, between 2 and 4 expected");
        for (const std::string& pane : panes) options.panes.push_back(parsePaneSpec(pane));
    }
    return true;
}

} // namespace weave::demo
