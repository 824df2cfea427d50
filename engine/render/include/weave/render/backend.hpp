// A backend renders frames of one (scene, plan, settings): it builds everything the plan
// lists when it is made, and each renderFrame() records, submits and waits for one frame.
// updateView() follows a new camera or shutter without rebuilding: pipelines, tables,
// images and descriptor sets stay, only what the backend derived from the view is rewritten.
//
// Every backend's own factory (declared in its header under weave/render/backends/) has the
// parameter list of makeBackend. The references passed in must outlive the backend.
#pragma once

#include <memory>

#include "weave/render/frame.hpp"
#include "weave/render/frame_plan.hpp"
#include "weave/render/gpu_scene.hpp"
#include "weave/scene/scene.hpp"

namespace weave::vulkan {
class Context;
}

namespace weave::render {

class Backend {
public:
    virtual ~Backend() = default;
    virtual BackendKind kind() const = 0;
    // Records, submits and waits for one frame. Fills the image (RGBA32F W x H, read back),
    // the GPU timestamps (raster, resolve, total; 0 where the queue has no timestamps), the
    // modelled cost, and the resolve's NaN / empty-pixel counters where it has a resolve.
    virtual FrameResult renderFrame() = 0;

    // The scene's camera or shutter changed, and nothing else: `scene` is the scene as it is
    // now, and the GpuScene the backend was made with has already been rewritten for it
    // (updateSceneView, gpu_scene.hpp). Rewrites what the backend derived from the camera and
    // the shutter (layer transforms, push templates, posed vertices, shadow and volume
    // frusta), so that the next frame is bit for bit the one a backend made for `scene` would
    // render. Precondition: no renderFrame() is running. Throws scene::SceneError when a
    // posed vertex does not fit a float (as buildRenderGeometry), RenderError or
    // vulkan::VulkanError; a backend that threw must be brought back with another
    // updateView() before its next frame.
    virtual void updateView(const scene::Scene& scene) = 0;

    // Replaces the table with `table`, which has the current one's layout (tile, lattice,
    // dims and every cell's sample count), and nothing else: pipelines, images and descriptor
    // sets stay, only the sample positions are uploaded again, so the next frame is bit for
    // bit the one a backend made with `table` would render (pattern optimisation evaluates
    // thousands of tables this way). Precondition: no renderFrame() is running. RenderError
    // when the layout differs or the backend cannot (the default: only mask can).
    virtual void setTable(const sp::InterleavedTable& table);
};

// The backend plan.backend names. Throws RenderError("backend X is not built yet") for a
// backend missing from this build, and whatever the backend's factory throws.
std::unique_ptr<Backend> makeBackend(const vulkan::Context& ctx, const FramePlan& plan,
                                     const GpuScene& scene, const RenderSettings& settings);

} // namespace weave::render
