// A backend renders frames of one (scene, plan, settings): it builds everything the plan
// lists when it is made, and each renderFrame() records, submits and waits for one frame.
//
// Every backend's own factory (declared in its header under weave/render/backends/) has the
// parameter list of makeBackend. The references passed in must outlive the backend.
#pragma once

#include <memory>

#include "weave/render/frame.hpp"
#include "weave/render/frame_plan.hpp"
#include "weave/render/gpu_scene.hpp"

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
};

// The backend plan.backend names. Throws RenderError("backend X is not built yet") for a
// backend missing from this build, and whatever the backend's factory throws.
std::unique_ptr<Backend> makeBackend(const vulkan::Context& ctx, const FramePlan& plan,
                                     const GpuScene& scene, const RenderSettings& settings);

} // namespace weave::render
