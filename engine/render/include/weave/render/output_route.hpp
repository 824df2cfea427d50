// Where a backend's output image goes at the end of each frame: to the host (FrameResult::
// image, the default, what weave render and compare use), and/or to GPU work of the
// session's owner recorded into the frame's own command buffer (weave-demo's panes encode it
// to sRGB and composite it on the GPU, with no copy to the host).
//
// Every backend ends its frame in its OutputReadback (gpu_scene.hpp). A RenderSession binds
// the OutputReadback its backend makes to the session's route: while an OutputRouteScope
// lives, the OutputReadbacks constructed on its thread take its route. That way no backend
// has to pass its output on, and a backend made without a scope (tests, benches) keeps its
// own default route: to the host only.
#pragma once

#include <functional>
#include <memory>

#include "weave/vk/memory.hpp"

namespace weave::render {

// Records GPU work reading `output` (RGBA32F W x H, level 0, layer 0), after the frame's last
// write of it, into the frame's command buffer. The image is in `layout` (GENERAL, or
// TRANSFER_DST_OPTIMAL after a vkCmdResolveImage) and must be left in it; the recorder makes
// its own barriers, from ALL_COMMANDS / MEMORY_WRITE, as recordImageDownload does.
using OutputRecorder = std::function<void(const vk::raii::CommandBuffer& cmd,
                                          const vulkan::Image& output, vk::ImageLayout layout)>;

struct OutputRoute {
    bool toHost = true;      // copy to the host; false: FrameResult::image is empty
    OutputRecorder recorder; // when set, recorded after the copy (or instead of it)
    // Filled by the OutputReadback bound to the route: its image, and the layout the image
    // is in after each frame (Undefined until a frame was recorded).
    const vulkan::Image* image = nullptr;
    vk::ImageLayout layout = vk::ImageLayout::eUndefined;
};

// Binds the OutputReadbacks constructed on this thread during its lifetime to `route`.
// Scopes do not nest (RenderError).
class OutputRouteScope {
public:
    explicit OutputRouteScope(std::shared_ptr<OutputRoute> route);
    ~OutputRouteScope();
    OutputRouteScope(const OutputRouteScope&) = delete;
    OutputRouteScope& operator=(const OutputRouteScope&) = delete;

    int bound() const { return bound_; } // OutputReadbacks that took the route so far

    // For OutputReadback: the route of the scope open on this thread, counted as bound, or a
    // fresh default route when none is open.
    static std::shared_ptr<OutputRoute> bindCurrent();

private:
    std::shared_ptr<OutputRoute> route_;
    int bound_ = 0;
};

} // namespace weave::render
