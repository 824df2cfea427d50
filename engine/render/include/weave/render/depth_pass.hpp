// The depth of a frame at pixel centres (what GpuReprojection needs): the session's scene
// drawn once more through the forward pipeline into a W x H D32_SFLOAT image (LESS_OR_EQUAL,
// cleared to 1), one sample at each pixel centre, at the session's current camera. Its colour
// attachment is drawn too and never read: the forward pipeline has no depth-only variant.
// Lifetime: the session must outlive the pass; after the session's setCamera (or setShutter)
// call updateView() before the next record().
#pragma once

#include <optional>

#include "weave/render/backends/forward_pipeline.hpp"
#include "weave/render/session.hpp"
#include "weave/vk/memory.hpp"

namespace weave::render {

class DepthPass {
public:
    // Throws RenderError for a scene the forward pipeline cannot draw (as the ssaa backend).
    DepthPass(const vulkan::Context& ctx, const RenderSession& session);

    // Records the pass; the depth is left in DEPTH_ATTACHMENT_OPTIMAL after its writes (as
    // GpuReprojection::record takes it).
    void record(const vk::raii::CommandBuffer& cmd) const;
    // The layer transform for the session's current camera.
    void updateView();
    const vulkan::Image& depth() const { return depth_; }

private:
    gpu::ForwardLayerGpu layer() const;

    const RenderSession* session_;
    vk::Extent2D extent_;
    vulkan::Image color_;
    vulkan::Image depth_;
    std::optional<ForwardPipeline> pipeline_;
};

} // namespace weave::render
