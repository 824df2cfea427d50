// Helpers of the mask backend's tests (test_mask*.cpp): a scene rendered by the mask backend
// (or any backend, for comparisons) under the validated context, and small pixel-camera
// scenes of flat or vertex-coloured triangles whose images can be computed exactly.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render_test_util.hpp"
#include "weave/render/backend.hpp"
#include "weave/render/backends/mask_backend.hpp"
#include "weave/render/frame_plan.hpp"
#include "weave/render/gpu_scene.hpp"
#include "weave/resolve/filter.hpp"
#include "weave/samplepatterns/generator.hpp"
#include "weave/scene/render_geometry.hpp"
#include "weave/scene/scene.hpp"
#include "weave/vk/context.hpp"

namespace weave::render::testing {

// Everything one backend needs, kept alive together (the backend refers to the rest). With
// kind Mask the backend is a MaskBackend made with `options` (mask() gives it).
struct BackendRun {
    scene::Scene scene;
    scene::RenderGeometry geometry;
    RenderSettings settings;
    FramePlan plan;
    std::optional<GpuScene> gpu;
    std::unique_ptr<Backend> backend;

    BackendRun(const vulkan::Context& ctx, scene::Scene sceneIn, RenderSettings settingsIn,
               MaskBackend::Options options = {}, std::optional<PlanLimits> limits = std::nullopt)
        : scene(std::move(sceneIn)), settings(std::move(settingsIn)) {
        geometry = scene::buildRenderGeometry(scene, settings.width, settings.height);
        plan = makeFramePlan(scene.features(), settings,
                             limits ? *limits : PlanLimits::fromDevice(ctx.info()));
        gpu.emplace(uploadScene(ctx, scene, geometry, plan));
        if (settings.backend == BackendKind::Mask)
            backend = std::make_unique<MaskBackend>(ctx, plan, *gpu, settings, options);
        else
            backend = makeBackend(ctx, plan, *gpu, settings);
    }
    FrameResult render() { return backend->renderFrame(); }
    MaskBackend& mask() { return dynamic_cast<MaskBackend&>(*backend); }
};

inline RenderSettings backendSettings(BackendKind backend, int width, int height,
                                      std::optional<sp::InterleavedTable> table,
                                      const std::string& filter = "box") {
    RenderSettings s;
    s.width = width;
    s.height = height;
    s.backend = backend;
    s.spp = table ? static_cast<int>(table->samplesPerPixel() + 0.5) : 4;
    s.table = std::move(table);
    s.filter = resolve::parseFilter(filter);
    return s;
}

inline RenderSettings maskSettings(int width, int height, sp::InterleavedTable table,
                                   const std::string& filter = "box") {
    return backendSettings(BackendKind::Mask, width, height, std::move(table), filter);
}

// As maskSettings, keeping the sample buffer (for downloadSampleBuffer) where the box filter
// would let the shade pass resolve in place.
inline RenderSettings maskSampleBufferSettings(int width, int height, sp::InterleavedTable table,
                                               const std::string& filter = "box") {
    RenderSettings s = maskSettings(width, height, std::move(table), filter);
    s.maskResolve = MaskResolve::SampleBuffer;
    return s;
}

// A deterministic generated table (tables are not looked up by name: tests do not depend on
// the shipped files).
inline sp::InterleavedTable testTable(int tile, int spp, sp::Method method = sp::Method::Jitter,
                                      std::uint64_t seed = 7) {
    sp::GeneratorOptions o;
    o.tileWidth = o.tileHeight = tile;
    o.spp = spp;
    o.method = method;
    o.seed = seed;
    o.stratified = true;
    return sp::generateTable(o);
}

struct FlatTriangle {
    glm::dvec2 a, b, c;
    glm::dvec3 z{0.0}; // per corner a, b, c (pixel camera: smaller is nearer)
    glm::vec3 color{1.0f};
};

// A pixel-camera scene: each triangle its own flat-coloured object, drawn in order.
inline scene::Scene flatScene(const std::vector<FlatTriangle>& triangles,
                              glm::vec3 background = glm::vec3(0.0f)) {
    scene::Scene s;
    s.name = "mask test scene";
    s.camera.type = scene::CameraType::pixel;
    s.background = background;
    for (const FlatTriangle& t : triangles) {
        scene::Material m;
        m.kind = scene::MaterialKind::flat;
        m.color = t.color;
        scene::Mesh mesh;
        mesh.positions = {{t.a, t.z.x}, {t.b, t.z.y}, {t.c, t.z.z}};
        mesh.indices = {0, 1, 2};
        mesh.material = scene::addMaterial(s, m);
        scene::addObject(s, std::move(mesh));
    }
    scene::validateScene(s);
    return s;
}

} // namespace weave::render::testing
