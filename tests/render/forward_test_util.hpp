// Helpers of the forward backends' tests (test_forward*, test_grids*, test_ssaa*, test_msaa*,
// test_parity*): a scene rendered by one backend under the validated context.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "render_test_util.hpp"
#include "weave/render/backend.hpp"
#include "weave/render/frame_plan.hpp"
#include "weave/render/gpu_scene.hpp"
#include "weave/scene/render_geometry.hpp"
#include "weave/scene/scene.hpp"
#include "weave/scene/scene_loader.hpp"
#include "weave/vk/context.hpp"

namespace weave::render::testing {

// Everything one backend needs, kept alive together (the backend refers to the rest).
struct ForwardRun {
    scene::Scene scene;
    scene::RenderGeometry geometry;
    RenderSettings settings;
    FramePlan plan;
    std::optional<GpuScene> gpu;
    std::unique_ptr<Backend> backend;

    // adjustPlan, when given, may change the plan before the backend is made from it.
    ForwardRun(const vulkan::Context& ctx, scene::Scene sceneIn, RenderSettings settingsIn,
               const std::function<void(FramePlan&)>& adjustPlan = {})
        : scene(std::move(sceneIn)), settings(std::move(settingsIn)) {
        geometry = scene::buildRenderGeometry(scene, settings.width, settings.height);
        plan = makeFramePlan(scene.features(), settings, PlanLimits::fromDevice(ctx.info()));
        if (adjustPlan) adjustPlan(plan);
        gpu.emplace(uploadScene(ctx, scene, geometry, plan));
        backend = makeBackend(ctx, plan, *gpu, settings);
    }
    FrameResult render() { return backend->renderFrame(); }
};

// A perspective camera from eye to target, fov 40 degrees, depth range [0.5, 20].
inline scene::Camera perspectiveCamera(glm::dvec3 eye, glm::dvec3 target) {
    scene::Camera c;
    c.type = scene::CameraType::perspective;
    c.eye = eye;
    c.target = target;
    c.fovYDegrees = 40.0;
    c.nearPlane = 0.5;
    c.farPlane = 20.0;
    return c;
}

inline RenderSettings forwardSettings(BackendKind backend, int width, int height, int spp,
                                      std::optional<sp::InterleavedTable> table = std::nullopt) {
    RenderSettings s;
    s.width = width;
    s.height = height;
    s.backend = backend;
    s.spp = spp;
    s.table = std::move(table);
    return s;
}

inline FrameResult renderBuiltin(const vulkan::Context& ctx, const std::string& name,
                                 const RenderSettings& settings) {
    ForwardRun run(ctx, scene::loadScene(name, settings.width, settings.height), settings);
    return run.render();
}

} // namespace weave::render::testing
