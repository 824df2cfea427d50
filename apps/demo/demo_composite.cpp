// DemoApp's window frame on the GPU: the panes' strips and the magnifier's insets blitted
// from the panes' textures into the swapchain image, then the HUD on top (and the readback
// of a screenshot frame).
#include <algorithm>
#include <cstddef>

#include "demo_app.hpp"
#include "demo_app_impl.hpp"
#include "hud.hpp"
#include "pane.hpp"
#include "swapchain.hpp"
#include "weave/vk/barriers.hpp"
#include "weave/vk/context.hpp"
#include "weave/vk/memory.hpp"

namespace weave::demo {

namespace {

constexpr int kMagnifierSource = 24; // pixels of each pane the magnifier shows, per side

// Blit regions of 2D images: the first corner at z = 0, the second at z = 1.
vk::Offset3D corner0(int x, int y) {
    return {x, y, 0};
}
vk::Offset3D corner1(int x, int y) {
    return {x, y, 1};
}

} // namespace

namespace detail {

DemoApp::Magnifier DemoApp::magnifierLayout() const {
    const int w = static_cast<int>(swapchain_->extent().width);
    const int h = static_cast<int>(swapchain_->extent().height);
    const int n = static_cast<int>(panes_.size());
    Magnifier m;
    m.source = std::min({kMagnifierSource, w, h});
    m.sourceX = std::clamp(static_cast<int>(cursorX_) - m.source / 2, 0, w - m.source);
    m.sourceY = std::clamp(static_cast<int>(cursorY_) - m.source / 2, 0, h - m.source);
    constexpr int gap = 8;
    m.inset = std::max(1, std::min({m.source * magnifierZoom_, (w - gap * (n + 1)) / n, h / 2}));
    m.insetY = 28; // below the pane labels
    for (int i = 0; i < n; ++i) m.insetX.push_back(w - (n - i) * (m.inset + gap));
    return m;
}

void DemoApp::recordMagnifier(const vk::raii::CommandBuffer& cmd, vk::Image target) {
    const Magnifier m = magnifierLayout();
    for (std::size_t i = 0; i < panes_.size(); ++i) {
        const vk::ImageSubresourceLayers layer(vk::ImageAspectFlagBits::eColor, 0, 0, 1);
        const vk::ImageBlit blit(
            layer,
            {corner0(m.sourceX, m.sourceY), corner1(m.sourceX + m.source, m.sourceY + m.source)},
            layer,
            {corner0(m.insetX[i], m.insetY), corner1(m.insetX[i] + m.inset, m.insetY + m.inset)});
        // Nearest: the point of the magnifier is to see the pixels as they are.
        cmd.blitImage(*panes_[i]->texture().image, vk::ImageLayout::eTransferSrcOptimal, target,
                      vk::ImageLayout::eTransferDstOptimal, blit, vk::Filter::eNearest);
    }
}

void DemoApp::recordFrame(const vk::raii::CommandBuffer& cmd, uint32_t index, bool screenshot) {
    const vk::Image target = swapchain_->image(index);
    const vk::Extent2D extent = swapchain_->extent();
    const vk::ImageSubresourceRange range(vk::ImageAspectFlagBits::eColor, 0, 1, 0, 1);
    cmd.begin(vk::CommandBufferBeginInfo(vk::CommandBufferUsageFlagBits::eOneTimeSubmit));
    // The panes' textures are ready: each pane's own frame encoded its image into it, and
    // that submission's last barrier made it visible to these blits, later on this queue.

    // The acquire semaphore is waited at ALL_COMMANDS; this barrier chains after it.
    vulkan::imageBarrier(cmd, target, range,
                         {.srcStage = vk::PipelineStageFlagBits2::eAllCommands,
                          .srcAccess = {},
                          .oldLayout = vk::ImageLayout::eUndefined,
                          .dstStage = vk::PipelineStageFlagBits2::eBlit,
                          .dstAccess = vk::AccessFlagBits2::eTransferWrite,
                          .newLayout = vk::ImageLayout::eTransferDstOptimal});
    // Each pane's strip between its dividers; the panes are rendered at the window's size,
    // so the strips are copies, pixel for pixel.
    for (int i = 0; i < static_cast<int>(panes_.size()); ++i) {
        const int x0 = dividerX(i), x1 = dividerX(i + 1);
        if (x1 <= x0) continue;
        const int h = static_cast<int>(extent.height);
        const vk::ImageSubresourceLayers layer(vk::ImageAspectFlagBits::eColor, 0, 0, 1);
        const vk::ImageBlit blit(layer, {corner0(x0, 0), corner1(x1, h)}, layer,
                                 {corner0(x0, 0), corner1(x1, h)});
        cmd.blitImage(*panes_[i]->texture().image, vk::ImageLayout::eTransferSrcOptimal, target,
                      vk::ImageLayout::eTransferDstOptimal, blit, vk::Filter::eNearest);
    }
    if (magnifier_) {
        // The insets overwrite the strips: order the two sets of blit writes.
        vulkan::imageBarrier(cmd, target, range,
                             {.srcStage = vk::PipelineStageFlagBits2::eBlit,
                              .srcAccess = vk::AccessFlagBits2::eTransferWrite,
                              .oldLayout = vk::ImageLayout::eTransferDstOptimal,
                              .dstStage = vk::PipelineStageFlagBits2::eBlit,
                              .dstAccess = vk::AccessFlagBits2::eTransferWrite,
                              .newLayout = vk::ImageLayout::eTransferDstOptimal});
        recordMagnifier(cmd, target);
    }
    vulkan::imageBarrier(cmd, target, range,
                         {.srcStage = vk::PipelineStageFlagBits2::eBlit,
                          .srcAccess = vk::AccessFlagBits2::eTransferWrite,
                          .oldLayout = vk::ImageLayout::eTransferDstOptimal,
                          .dstStage = vk::PipelineStageFlagBits2::eColorAttachmentOutput,
                          .dstAccess = vk::AccessFlagBits2::eColorAttachmentRead |
                                       vk::AccessFlagBits2::eColorAttachmentWrite,
                          .newLayout = vk::ImageLayout::eColorAttachmentOptimal});
    cmd.beginRenderPass(vk::RenderPassBeginInfo(*swapchain_->overlayPass(),
                                                *swapchain_->framebuffer(index),
                                                vk::Rect2D({0, 0}, extent)),
                        vk::SubpassContents::eInline);
    timed(frameHud_, [&] { hud_->record(cmd); });
    cmd.endRenderPass();

    if (screenshot) {
        vulkan::imageBarrier(cmd, target, range,
                             {.srcStage = vk::PipelineStageFlagBits2::eColorAttachmentOutput,
                              .srcAccess = vk::AccessFlagBits2::eColorAttachmentWrite,
                              .oldLayout = vk::ImageLayout::eColorAttachmentOptimal,
                              .dstStage = vk::PipelineStageFlagBits2::eCopy,
                              .dstAccess = vk::AccessFlagBits2::eTransferRead,
                              .newLayout = vk::ImageLayout::eTransferSrcOptimal});
        const vk::BufferImageCopy region(0, 0, 0, {vk::ImageAspectFlagBits::eColor, 0, 0, 1},
                                         {0, 0, 0}, {extent.width, extent.height, 1});
        cmd.copyImageToBuffer(target, vk::ImageLayout::eTransferSrcOptimal, *readback_->buffer,
                              region);
        vulkan::bufferBarrier(cmd, *readback_,
                              {.srcStage = vk::PipelineStageFlagBits2::eCopy,
                               .srcAccess = vk::AccessFlagBits2::eTransferWrite,
                               .dstStage = vk::PipelineStageFlagBits2::eHost,
                               .dstAccess = vk::AccessFlagBits2::eHostRead});
        // Presentation needs no access: the semaphore it waits on carries the dependency.
        vulkan::imageBarrier(cmd, target, range,
                             {.srcStage = vk::PipelineStageFlagBits2::eCopy,
                              .srcAccess = {},
                              .oldLayout = vk::ImageLayout::eTransferSrcOptimal,
                              .dstStage = vk::PipelineStageFlagBits2::eBottomOfPipe,
                              .dstAccess = {},
                              .newLayout = vk::ImageLayout::ePresentSrcKHR});
    } else {
        vulkan::imageBarrier(cmd, target, range,
                             {.srcStage = vk::PipelineStageFlagBits2::eColorAttachmentOutput,
                              .srcAccess = vk::AccessFlagBits2::eColorAttachmentWrite,
                              .oldLayout = vk::ImageLayout::eColorAttachmentOptimal,
                              .dstStage = vk::PipelineStageFlagBits2::eBottomOfPipe,
                              .dstAccess = {},
                              .newLayout = vk::ImageLayout::ePresentSrcKHR});
    }
    cmd.end();
}

} // namespace detail

} // namespace weave::demo
