#include "weave/compare/sweep.hpp"

// The sweep's request made whole and checked (withSceneDefaults, validate), and runSweep: the
// plan (sweep_plan.hpp) walked unit by unit (sweep_run.hpp).
#include <algorithm>
#include <cmath>

#include "sweep_plan.hpp"
#include "sweep_run.hpp"
#include "weave/compare/exact_reference.hpp"
#include "weave/compare/temporal_sweep.hpp"
#include "weave/resolve/random_pattern.hpp"
#include "weave/scene/scene_loader.hpp"

namespace weave::compare {

namespace {

SweepRequest withDefaultsOf(const SweepRequest& request, SceneKind kind) {
    SweepRequest r = request;
    if (r.backends.empty()) r.backends = defaultBackends(kind);
    if (r.spp.empty()) r.spp = defaultSpp(kind);
    if (kind == SceneKind::Volume) {
        if (r.planes.empty()) r.planes = defaultPlanes();
        if (r.framebuffers.empty()) r.framebuffers = defaultFramebuffers();
    }
    return r;
}

} // namespace

SweepRequest withSceneDefaults(const SweepRequest& request) {
    if (request.scene.empty()) throw CompareError("--scene: a scene name or file is required");
    return withDefaultsOf(request, loadSceneKind(request.scene, request.width, request.height));
}

void validate(const SweepRequest& given) {
    if (given.scene.empty()) throw CompareError("--scene: a scene name or file is required");
    if (given.schemes.empty()) throw CompareError("--schemes: at least one scheme is required");
    if (given.filters.empty()) throw CompareError("--filters: at least one filter is required");
    for (const render::TableRequest& table : given.tables) {
        if (!table.hasTable())
            throw CompareError("tables: '" + table.source +
                               "' is not a table (random and the "
                               "default are schemes)");
        const double spp = table.table->samplesPerPixel();
        if (spp != std::round(spp))
            throw CompareError("--tables: '" + table.source + "' has " + std::to_string(spp) +
                               " samples per pixel on average; a table is compared at a whole "
                               "spp (give every cell the same count: stratified=1)");
        if (!given.spp.empty() && !given.schemes.empty() &&
            std::find(given.spp.begin(), given.spp.end(), int(spp)) == given.spp.end()) {
            std::string list;
            for (int s : given.spp) list += (list.empty() ? "" : ",") + std::to_string(s);
            throw CompareError("--tables: '" + table.source + "' has " + std::to_string(int(spp)) +
                               " spp, but the schemes it is judged "
                               "against are at --spp " +
                               list +
                               ": a table is compared with "
                               "tables of its own spp (add " +
                               std::to_string(int(spp)) + " to --spp or drop the table)");
        }
    }
    if (given.width < 1 || given.height < 1)
        throw CompareError("--size: both sides must be at least 1");
    if (given.seeds < 1 || given.seeds > 64)
        throw CompareError("--seeds: " + std::to_string(given.seeds) + " must be between 1 and 64");
    if (given.repeat < 1 || given.warmup < 0)
        throw CompareError("--repeat must be >= 1 and --warmup >= 0");
    try {
        validate(given.reference);
    } catch (const std::invalid_argument& e) {
        throw CompareError(e.what());
    }
    // The scene first: a missing file or malformed JSON fails here, before any device is
    // touched, and its kind decides the tables and the defaults of empty fields.
    const scene::Scene scene = scene::loadScene(given.scene, given.width, given.height);
    const scene::SceneFeatures features = scene.features();
    if (!features.hasVolume &&
        int(features.hasMotion) + int(features.hasAperture) + int(features.hasAreaLight) > 1) {
        std::string needs;
        if (features.hasMotion) needs += "motion (t)";
        if (features.hasAperture)
            needs += std::string(needs.empty() ? "" : " and ") + "a lens aperture (lens)";
        if (features.hasAreaLight)
            needs += std::string(needs.empty() ? "" : " and ") + "an area light (light)";
        throw CompareError("--scene: '" + given.scene + "' has " + needs +
                           "; compare ships tables with one dimension beyond xy (xyt, xy-lens or "
                           "xyl), so it compares one of them at a time");
    }
    const SceneKind kind = sceneKindOf(features);
    if (kind != SceneKind::Volume) {
        if (!given.planes.empty())
            throw CompareError("--planes: scene '" + given.scene + "' has no volume");
        if (!given.framebuffers.empty())
            throw CompareError("--framebuffer: scene '" + given.scene + "' has no volume");
    }
    const SweepRequest request = withDefaultsOf(given, kind);
    validateTemporal(request, kind);
    for (int spp : request.spp) {
        if (spp < 1 || spp > resolve::kMaxRandomSpp)
            throw CompareError("--spp: " + std::to_string(spp) + " must be between 1 and " +
                               std::to_string(resolve::kMaxRandomSpp));
        for (Scheme scheme : request.schemes) (void)tableForScheme(scheme, spp, kind);
    }
    for (int planes : request.planes)
        if (planes < 1 || planes > render::kMaxVolumePlanes)
            throw CompareError("--planes: " + std::to_string(planes) + " must be between 1 and " +
                               std::to_string(render::kMaxVolumePlanes));
    if (kind == SceneKind::Moving)
        if (const std::string problem = exactWheelProblem(scene); !problem.empty())
            throw CompareError("--scene: '" + request.scene +
                               "' moves but has no exact "
                               "motion-blur reference: " +
                               problem);
    // The frame plan of one configuration (for flat scenes the reference's own): a size the
    // mask lattice or the grids cannot take fails here.
    render::RenderRequest probe;
    probe.scene = request.scene;
    probe.settings.width = request.width;
    probe.settings.height = request.height;
    if (kind == SceneKind::Flat) {
        probe.settings.spp = request.reference.passSpp;
        probe.backendName = "mask";
        probe.table = render::TableRequest::random();
    } else {
        probe.settings.spp = request.spp.front();
        probe.backendName = "grids";
        probe.table =
            render::requestTable(tableForScheme(Scheme::Accum, request.spp.front(), kind));
        if (kind == SceneKind::Volume) probe.settings.planes = request.planes.front();
    }
    (void)render::planScene(probe);
}

SweepResult runSweep(const SweepRequest& given, const std::filesystem::path& outDir,
                     const SweepProgress& progress, const ReferenceLog& log,
                     const vulkan::Context* context, SweepScope* scope) {
    SweepResult result;
    result.request = withSceneDefaults(given);
    validate(result.request);
    result.kind = loadSceneKind(result.request.scene, result.request.width, result.request.height);
    const SweepPlan plan = planSweep(result.request, result.kind);
    SweepRun run(result, plan, outDir, progress, log, context, scope);
    for (const FilterWork& w : plan.work) run.runFilter(w);
    run.finish();
    return result;
}

} // namespace weave::compare
