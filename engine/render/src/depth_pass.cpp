#include "weave/render/depth_pass.hpp"

#include "weave/vk/context.hpp"

namespace weave::render {

DepthPass::DepthPass(const vulkan::Context& ctx, const RenderSession& session)
    : session_(&session), extent_{std::uint32_t(session.plan().width),
                                  std::uint32_t(session.plan().height)} {
    using Usage = vk::ImageUsageFlagBits;
    color_ = vulkan::createImage(ctx,
                                 {.format = vk::Format::eR32G32B32A32Sfloat,
                                  .extent = extent_,
                                  .usage = Usage::eColorAttachment},
                                 "depth pass colour");
    depth_ = vulkan::createImage(
        ctx,
        {.format = kForwardDepthFormat,
         .extent = extent_,
         .usage = Usage::eDepthStencilAttachment | Usage::eSampled | Usage::eTransferSrc},
        "depth pass depth");
    pipeline_.emplace(
        ctx, session.plan(), session.gpuScene(),
        ForwardPipelineDesc{.name = "depth pass", .depth = true, .layers = {layer()}});
}

gpu::ForwardLayerGpu DepthPass::layer() const {
    // Texel (i, j) is the point sample at the pixel centre (i + 0.5, j + 0.5).
    return forwardLayer(session_->gpuScene().matrices, int(extent_.width), int(extent_.height),
                        {0.5, 0.5}, {1.0, 1.0}, {extent_.width, extent_.height});
}

void DepthPass::updateView() {
    ForwardPipelineDesc desc = pipeline_->desc();
    desc.layers = {layer()};
    pipeline_->updateView(std::move(desc));
}

void DepthPass::record(const vk::raii::CommandBuffer& cmd) const {
    pipeline_->recordClearedPass(cmd, color_, &depth_, extent_, true);
}

} // namespace weave::render
