// weave render | plan: one scene through one backend, or the frame plan it would use.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "commands.hpp"
#include "weave/io/image_io.hpp"
#include "weave/render/renderer.hpp"
#include "weave/render/table_request.hpp"

namespace weave::cli {

namespace {

struct RenderFlags {
    std::string scene;
    std::string pattern;
    int spp = 0;        // 0: the table's, or 4
    long long seed = 1; // --pattern random only
    std::string backend;
    std::string filter = "box";
    std::string size = "512x512";
    std::string shading = "per-sample";
    std::string shadingCost = "cheap";
    std::string maskResolve = "auto";
    int planes = 128;                    // volume scenes
    std::string framebuffer = "rgba32f"; // volume scenes
    std::vector<std::string> outputs;
    bool json = false;
    bool validate = false;
    int repeat = 1;
    int warmup = 1;
    std::string device;
};

constexpr int kMaxImageSide = 16384;

render::RenderRequest toRequest(const RenderFlags& f) {
    if (f.scene.empty())
        throw UsageError("--scene: a built-in scene name or a scene file is required");
    render::RenderRequest request;
    request.scene = f.scene;
    render::RenderSettings& s = request.settings;
    const Size2 size = parseSize("--size", f.size, kMaxImageSide);
    s.width = size.width;
    s.height = size.height;
    if (f.spp < 0 || f.spp > 1024)
        throw UsageError("--spp: " + std::to_string(f.spp) + " must be between 1 and 1024");
    try {
        s.filter = resolve::parseFilter(f.filter);
    } catch (const std::exception& e) {
        throw UsageError(std::string("--filter: ") + e.what());
    }
    if (f.shading == "per-sample") {
        s.shading = render::ShadingRate::PerSample;
    } else if (f.shading == "per-pixel") {
        s.shading = render::ShadingRate::PerPixel;
    } else {
        throw UsageError("--shading: '" + f.shading + "' (expected per-sample or per-pixel)");
    }
    if (f.shadingCost == "cheap") {
        s.shadingCost = render::ShadingCost::Cheap;
    } else if (f.shadingCost == "expensive") {
        s.shadingCost = render::ShadingCost::Expensive;
    } else {
        throw UsageError("--shading-cost: '" + f.shadingCost + "' (expected cheap or expensive)");
    }
    if (f.maskResolve == "auto") {
        s.maskResolve = render::MaskResolve::Auto;
    } else if (f.maskResolve == "sample-buffer") {
        s.maskResolve = render::MaskResolve::SampleBuffer;
    } else {
        throw UsageError("--mask-resolve: '" + f.maskResolve +
                         "' (expected auto or sample-buffer)");
    }
    if (f.planes < 1 || f.planes > render::kMaxVolumePlanes)
        throw UsageError("--planes: " + std::to_string(f.planes) + " must be between 1 and " +
                         std::to_string(render::kMaxVolumePlanes));
    s.planes = f.planes;
    try {
        s.framebuffer = render::parseFramebufferFormat(f.framebuffer);
    } catch (const std::exception& e) {
        throw UsageError(std::string("--framebuffer: ") + e.what());
    }
    if (!f.backend.empty()) {
        try {
            s.backend = render::parseBackend(f.backend);
        } catch (const std::exception& e) {
            throw UsageError(std::string("--backend: ") + e.what());
        }
    }
    request.backendName = f.backend;
    if (f.seed < 0 || f.seed > 0xffffffffLL)
        throw UsageError("--seed: " + std::to_string(f.seed) + " must be between 0 and 4294967295");
    request.seed = static_cast<std::uint32_t>(f.seed);
    // The one place a --pattern becomes a table: the loaded table travels in the request.
    request.table = render::requestTable(f.pattern);
    if (request.table.hasTable()) {
        const double tableSpp = request.table.table->samplesPerPixel();
        if (f.spp != 0 && std::abs(tableSpp - f.spp) > 1e-9)
            throw UsageError("--spp " + std::to_string(f.spp) + " disagrees with --pattern " +
                             f.pattern + ", which has " + std::to_string(tableSpp) +
                             " samples per pixel");
        s.spp = static_cast<int>(std::lround(tableSpp));
    } else {
        s.spp = f.spp == 0 ? 4 : f.spp;
    }
    if (f.repeat < 1 || f.repeat > 1000) throw UsageError("--repeat: must be between 1 and 1000");
    if (f.warmup < 0 || f.warmup > 100) throw UsageError("--warmup: must be between 0 and 100");
    request.repeat = f.repeat;
    request.warmup = f.warmup;
    request.context.device = f.device;
    request.context.validation = f.validate;
    request.context = vulkan::withEnvironment(request.context);
    return request;
}

void addSharedFlags(CLI::App* cmd, RenderFlags& f) {
    cmd->add_option("--scene", f.scene,
                    "Built-in scene (zoneplate, checker-horizon, fence, "
                    "triangles, marschner-lobb, walnut, ...) or a .json / "
                    ".gltf / .glb file")
        ->required();
    cmd->add_option("--pattern", f.pattern,
                    "Shipped table name, TABLE.json, or random (an "
                    "independent stratified pattern per pixel, mask "
                    "only; default: the shipped interleaved table for --spp)");
    cmd->add_option("--seed", f.seed, "Seed of --pattern random (same seed, same image)")
        ->capture_default_str();
    cmd->add_option("--spp", f.spp, "Samples per pixel (default: the table's, else 4)");
    cmd->add_option("--backend", f.backend,
                    "mask | grids | multipass | ssaa | msaa (default: mask for xy tables, "
                    "grids for tables with more dimensions)");
    cmd->add_option("--filter", f.filter,
                    "box | tent | gaussian | mitchell | lanczos3, "
                    "'-hdr' suffix for the HDR-robust variant")
        ->capture_default_str();
    cmd->add_option("--size", f.size, "Image size WxH")->capture_default_str();
    cmd->add_option("--shading", f.shading,
                    "mask: per-sample (supersampling) or per-pixel "
                    "(multisampling: once per pixel and primitive)")
        ->capture_default_str();
    cmd->add_option("--shading-cost", f.shadingCost,
                    "cheap | expensive (adds ALU work per "
                    "shading evaluation, for benchmarks)")
        ->capture_default_str();
    cmd->add_option("--mask-resolve", f.maskResolve,
                    "mask: auto (resolve in the shade pass where each pixel's gather list is its "
                    "own mask: box filter) | sample-buffer (write the sample buffer, then the "
                    "gather resolve)")
        ->capture_default_str();
    cmd->add_option("--planes", f.planes, "Volume scenes: view-aligned slicing planes")
        ->capture_default_str();
    cmd->add_option("--framebuffer", f.framebuffer,
                    "Volume scenes: rgba8 | rgba16f | rgba32f, the "
                    "format the slices are blended in")
        ->capture_default_str();
    cmd->add_option("--device", f.device, "Vulkan device by name substring (or WEAVE_DEVICE)");
    cmd->add_flag("--validate", f.validate, "Khronos validation layer on (or WEAVE_VALIDATE=1)");
}

void runRender(const RenderFlags& f) {
    const render::RenderRequest request = toRequest(f);
    if (f.outputs.empty() && !f.json) throw UsageError("-o: an output .exr or .png is required");
    for (const std::string& output : f.outputs) {
        if (!output.ends_with(".exr") && !output.ends_with(".png"))
            throw UsageError("-o: '" + output + "' must end in .exr or .png");
        prepareOutputFile("-o", output);
    }
    const render::RenderReport report = render::renderScene(request);
    for (const std::string& warning : report.warnings)
        std::cerr << "weave: warning: " << warning << "\n";
    if (report.validationMessages > 0)
        std::cerr << "weave: " << report.validationMessages << " validation message(s):\n"
                  << report.validationSummary << "\n";
    for (const std::string& output : f.outputs) io::writeImage(report.frame.image, output);
    if (f.json) {
        nlohmann::json j = report.toJson();
        j["outputs"] = f.outputs;
        std::cout << j.dump(2) << "\n";
    }
    for (const std::string& output : f.outputs)
        std::fprintf(stderr, "weave: wrote %s (%s, %.2f ms on %s)\n", output.c_str(),
                     render::toString(report.plan.backend).c_str(), report.frame.timings.totalMs,
                     report.device.c_str());
}

void runPlan(const RenderFlags& f) {
    const render::RenderRequest request = toRequest(f);
    std::cout << render::toJson(render::planScene(request)).dump(2) << "\n";
}

} // namespace

void addRenderCommands(CLI::App& app, Actions& actions) {
    auto render = std::make_shared<RenderFlags>();
    CLI::App* cmd = app.add_subcommand("render", "Render a scene through one backend and "
                                                 "resolve; the image and its timings");
    addSharedFlags(cmd, *render);
    cmd->add_option("-o,--output", render->outputs,
                    "Output image (.exr RGBA32F or .png sRGB); may be given more than once");
    cmd->add_flag("--json", render->json, "Print one JSON object: options, timings, cost");
    cmd->add_option("--repeat", render->repeat, "Timed runs (median reported)")
        ->capture_default_str();
    cmd->add_option("--warmup", render->warmup, "Untimed runs first")->capture_default_str();
    actions.emplace_back(cmd, [render] { runRender(*render); });

    auto plan = std::make_shared<RenderFlags>();
    CLI::App* planCmd = app.add_subcommand("plan", "Print the frame plan (passes, attachments, "
                                                   "dims, pipelines) as JSON");
    addSharedFlags(planCmd, *plan);
    actions.emplace_back(planCmd, [plan] { runPlan(*plan); });
}

} // namespace weave::cli
