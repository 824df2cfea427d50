#include "weave/render/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "weave/render/session.hpp"
#include "weave/samplepatterns/table_io.hpp"
#include "weave/scene/scene_loader.hpp"
#include "weave/vk/context.hpp"

namespace weave::render {

namespace {

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

bool takesTable(BackendKind kind) {
    return kind == BackendKind::Mask || kind == BackendKind::Grids ||
           kind == BackendKind::Multipass;
}

nlohmann::json timingsJson(const PassTimings& t) {
    return {{"raster_ms", t.rasterMs}, {"resolve_ms", t.resolveMs}, {"total_ms", t.totalMs}};
}

} // namespace

std::string defaultTableFor(int spp, const sp::DimSet& dims) {
    const std::vector<std::string> shipped = sp::shippedTableNames();
    const std::string suffix =
        std::to_string(spp) + (dims.onlyXY() ? std::string() : "-" + dims.shortName());
    for (const std::string tile : {"4x4", "2x2"}) {
        const std::string name = "il-" + tile + "-" + suffix;
        if (std::find(shipped.begin(), shipped.end(), name) != shipped.end()) return name;
    }
    std::string extra;
    for (const std::string& name : dims.names())
        if (name != "x" && name != "y") extra += (extra.empty() ? " with " : " and ") + name;
    throw RenderError("no shipped interleaved table for spp " + std::to_string(spp) + extra +
                      " (il-4x4-" + suffix + " or il-2x2-" + suffix +
                      "): pass --pattern, or generate one with `weave pattern generate`");
}

sp::DimSet tableDimsFor(const scene::SceneFeatures& features) {
    sp::DimSet dims;
    dims.t = features.hasMotion;
    dims.lens = features.hasAperture;
    dims.light = features.hasAreaLight;
    return dims;
}

RenderSettings resolveSettings(const RenderRequest& request, const scene::SceneFeatures* features) {
    RenderSettings settings = request.settings;
    const TableRequest& asked = request.table;
    std::optional<BackendKind> backend;
    if (!request.backendName.empty()) backend = parseBackend(request.backendName);
    if (asked.isRandom()) {
        // Per-pixel patterns from a hash: only the mask backend picks samples per pixel.
        if (backend && *backend != BackendKind::Mask)
            throw RenderError("backend " + toString(*backend) +
                              " cannot render --pattern random: random needs --backend mask "
                              "(its per-pixel patterns come from a hash, not a table)");
        settings.backend = BackendKind::Mask;
        settings.table.reset();
        try {
            settings.random = resolve::makeRandomPattern(settings.spp, request.seed);
        } catch (const resolve::ResolveError& e) {
            throw RenderError(e.what());
        }
        return settings;
    }
    settings.random.reset();
    if (backend && !takesTable(*backend)) {
        if (!asked.isDefault())
            throw RenderError("backend " + toString(*backend) +
                              " uses its own pattern; --pattern " + asked.source +
                              " applies to mask, grids and multipass only");
        settings.backend = *backend;
        settings.table.reset();
        return settings;
    }
    sp::InterleavedTable table;
    if (asked.hasTable()) {
        table = *asked.table;
    } else {
        // A volume interleaves its slice offsets over 4x4 grids of one sample (paper Figure 3).
        const bool volume = features && features->hasVolume;
        const std::string name =
            volume
                ? std::string(kDefaultVolumeTable)
                : defaultTableFor(settings.spp, features ? tableDimsFor(*features) : sp::DimSet{});
        table = *requestTable(name).table;
    }
    settings.backend =
        backend ? *backend : (table.dims.onlyXY() ? BackendKind::Mask : BackendKind::Grids);
    settings.spp = static_cast<int>(std::lround(table.samplesPerPixel()));
    settings.table = std::move(table);
    return settings;
}

PlannedFrame planFrame(const RenderRequest& request, const scene::Scene& scene,
                       const PlanLimits& limits) {
    const scene::SceneFeatures features = scene.features();
    PlannedFrame planned;
    planned.settings = resolveSettings(request, &features);
    planned.plan = makeFramePlan(features, planned.settings, limits);
    return planned;
}

FramePlan planScene(const RenderRequest& request) {
    const scene::Scene scene =
        scene::loadScene(request.scene, request.settings.width, request.settings.height);
    return planFrame(request, scene, PlanLimits{}).plan;
}

namespace {

// Renders on `ctx`; report.validationMessages is left to the caller (the log's growth).
RenderReport renderOn(const vulkan::Context& ctx, const RenderRequest& request) {
    if (request.repeat < 1 || request.warmup < 0)
        throw RenderError("repeat must be >= 1 and warmup >= 0");
    scene::Scene scene =
        scene::loadScene(request.scene, request.settings.width, request.settings.height);
    RenderReport report;
    report.warnings = scene.warnings; // what the loader approximated or ignored
    report.scene = request.scene;
    report.repeat = request.repeat;
    report.device = ctx.info().name;
    RenderSession session(ctx, request, std::move(scene));
    report.plan = session.plan();

    for (int i = 0; i < request.warmup; ++i) (void)session.renderFrame();
    std::vector<double> raster, resolve, total, wall;
    for (int i = 0; i < request.repeat; ++i) {
        const auto start = std::chrono::steady_clock::now();
        FrameResult frame = session.renderFrame();
        const auto end = std::chrono::steady_clock::now();
        wall.push_back(std::chrono::duration<double, std::milli>(end - start).count());
        raster.push_back(frame.timings.rasterMs);
        resolve.push_back(frame.timings.resolveMs);
        total.push_back(frame.timings.totalMs);
        report.frame = std::move(frame);
    }
    report.frame.timings = {median(raster), median(resolve), median(total)};
    report.minTimings = {*std::min_element(raster.begin(), raster.end()),
                         *std::min_element(resolve.begin(), resolve.end()),
                         *std::min_element(total.begin(), total.end())};
    report.maxTimings = {*std::max_element(raster.begin(), raster.end()),
                         *std::max_element(resolve.begin(), resolve.end()),
                         *std::max_element(total.begin(), total.end())};
    report.wallMs = median(wall);
    return report;
}

void summariseValidation(RenderReport& report, const vulkan::ValidationLog& log) {
    if (report.validationMessages > 0) report.validationSummary = log.summary();
}

} // namespace

RenderReport renderScene(const RenderRequest& request) {
    std::shared_ptr<const vulkan::ValidationLog> log;
    RenderReport report;
    {
        vulkan::Context ctx(vulkan::withEnvironment(request.context));
        log = ctx.sharedValidationLog();
        report = renderOn(ctx, request);
    } // the session, the scene and the context are gone: their messages are in the log
    report.validationMessages = log->count();
    summariseValidation(report, *log);
    return report;
}

RenderReport renderScene(const RenderRequest& request, const vulkan::Context& ctx) {
    const std::size_t before = ctx.sharedValidationLog()->count();
    RenderReport report = renderOn(ctx, request); // the session is gone: its messages counted
    report.validationMessages = ctx.sharedValidationLog()->count() - before;
    summariseValidation(report, *ctx.sharedValidationLog());
    return report;
}

HardwareCost RenderReport::hardwareCost() const {
    HardwareCost cost = plan.hardwareCost;
    // Only the mask backend counts what it shades (a counter in its shade pass); the others
    // estimate it from their texels, which is the emulator's figure, not the hardware's.
    if (plan.backend == BackendKind::Mask) cost.samplesShaded = frame.cost.samplesShaded;
    return cost;
}

nlohmann::json RenderReport::toJson() const {
    nlohmann::json j;
    j["device"] = device;
    j["scene"] = scene;
    j["backend"] = render::toString(plan.backend);
    j["pattern"] = plan.pattern;
    if (plan.random) j["seed"] = plan.random->seed;
    j["spp"] = plan.spp;
    j["filter"] = plan.filter.name();
    j["width"] = plan.width;
    j["height"] = plan.height;
    j["raster_ms"] = frame.timings.rasterMs;
    j["resolve_ms"] = frame.timings.resolveMs;
    j["total_ms"] = frame.timings.totalMs;
    j["wall_ms"] = wallMs;
    j["min"] = timingsJson(minTimings);
    j["max"] = timingsJson(maxTimings);
    j["repeat"] = repeat;
    j["modelled_cost"] = frame.cost.toJson();
    j["hardware_cost"] = hardwareCost().toJson();
    j["nan_samples"] = frame.nanSamples;
    j["empty_pixels"] = frame.emptyPixels;
    j["shading"] = plan.shading == ShadingRate::PerSample ? "per-sample" : "per-pixel";
    j["shading_cost"] = plan.shadingCost == ShadingCost::Cheap ? "cheap" : "expensive";
    if (plan.mask) j["mask_resolve"] = plan.mask->resolveInShade ? "in-shade" : "sample-buffer";
    j["validation_messages"] = validationMessages;
    return j;
}

} // namespace weave::render
