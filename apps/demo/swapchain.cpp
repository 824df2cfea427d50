#include "swapchain.hpp"

#include <algorithm>
#include <limits>

#include "weave/vk/context.hpp"
#include "window.hpp"

namespace weave::demo {

namespace {

constexpr vk::ImageUsageFlags kUsage = vk::ImageUsageFlagBits::eColorAttachment |
                                       vk::ImageUsageFlagBits::eTransferDst |
                                       vk::ImageUsageFlagBits::eTransferSrc;

} // namespace

Swapchain::Swapchain(const vulkan::Context& ctx, const vk::raii::SurfaceKHR& surface,
                     vk::Extent2D size)
    : ctx_(ctx), surface_(surface) {
    const vk::raii::PhysicalDevice& gpu = ctx_.physicalDevice();
    if (!gpu.getSurfaceSupportKHR(ctx_.queueFamily(), *surface_))
        throw WindowError("the device's queue cannot present to this window");
    const vk::SurfaceCapabilitiesKHR caps = gpu.getSurfaceCapabilitiesKHR(*surface_);
    if ((caps.supportedUsageFlags & kUsage) != kUsage)
        throw WindowError("the window's surface does not allow transfer and colour usage together "
                          "(needed for the panes and screenshots)");
    for (const vk::SurfaceFormatKHR& f : gpu.getSurfaceFormatsKHR(*surface_)) {
        const bool unorm8 =
            f.format == vk::Format::eB8G8R8A8Unorm || f.format == vk::Format::eR8G8B8A8Unorm;
        const bool blits =
            static_cast<bool>(gpu.getFormatProperties(f.format).optimalTilingFeatures &
                              vk::FormatFeatureFlagBits::eBlitDst);
        if (unorm8 && blits && f.colorSpace == vk::ColorSpaceKHR::eSrgbNonlinear) {
            format_ = f.format;
            colorSpace_ = f.colorSpace;
            break;
        }
    }
    if (format_ == vk::Format::eUndefined)
        throw WindowError(
            "the window's surface offers no 8-bit UNORM sRGB-space format to blit into");
    // Mailbox: never waits for a vertical blank, so frame times are the renderer's; FIFO is
    // always there.
    const auto modes = gpu.getSurfacePresentModesKHR(*surface_);
    if (std::find(modes.begin(), modes.end(), vk::PresentModeKHR::eMailbox) != modes.end())
        presentMode_ = vk::PresentModeKHR::eMailbox;

    const vk::AttachmentDescription color{{},
                                          format_,
                                          vk::SampleCountFlagBits::e1,
                                          vk::AttachmentLoadOp::eLoad,
                                          vk::AttachmentStoreOp::eStore,
                                          vk::AttachmentLoadOp::eDontCare,
                                          vk::AttachmentStoreOp::eDontCare,
                                          vk::ImageLayout::eColorAttachmentOptimal,
                                          vk::ImageLayout::eColorAttachmentOptimal};
    const vk::AttachmentReference ref{0, vk::ImageLayout::eColorAttachmentOptimal};
    const vk::SubpassDescription subpass{{}, vk::PipelineBindPoint::eGraphics, {}, ref};
    // Layout changes and the hazards around the pass are explicit barriers in the frame
    // recording; the pass itself only draws.
    overlayPass_ =
        vk::raii::RenderPass(ctx_.device(), vk::RenderPassCreateInfo({}, color, subpass));
    ctx_.name(overlayPass_, "demo overlay pass");
    create(size);
}

void Swapchain::recreate(vk::Extent2D size) {
    ctx_.waitIdle();
    framebuffers_.clear();
    views_.clear();
    create(size);
    ++counts_.recreated;
}

void Swapchain::create(vk::Extent2D size) {
    const vk::SurfaceCapabilitiesKHR caps =
        ctx_.physicalDevice().getSurfaceCapabilitiesKHR(*surface_);
    if (caps.currentExtent.width != std::numeric_limits<uint32_t>::max()) {
        extent_ = caps.currentExtent;
    } else {
        extent_ = vk::Extent2D{
            std::clamp(size.width, caps.minImageExtent.width, caps.maxImageExtent.width),
            std::clamp(size.height, caps.minImageExtent.height, caps.maxImageExtent.height)};
    }
    minImageCount_ = std::max(caps.minImageCount + 1, 2u);
    if (caps.maxImageCount > 0) minImageCount_ = std::min(minImageCount_, caps.maxImageCount);

    vk::SwapchainCreateInfoKHR info({}, *surface_, minImageCount_, format_, colorSpace_, extent_, 1,
                                    kUsage, vk::SharingMode::eExclusive, {}, caps.currentTransform,
                                    vk::CompositeAlphaFlagBitsKHR::eOpaque, presentMode_, VK_TRUE,
                                    *swapchain_);
    vk::raii::SwapchainKHR next(ctx_.device(), info);
    swapchain_ = std::move(next);
    ctx_.name(swapchain_, "demo swapchain");
    images_ = swapchain_.getImages();
    for (std::size_t i = 0; i < images_.size(); ++i) {
        ctx_.name(images_[i], "swapchain image " + std::to_string(i));
        views_.emplace_back(ctx_.device(), vk::ImageViewCreateInfo(
                                               {}, images_[i], vk::ImageViewType::e2D, format_, {},
                                               {vk::ImageAspectFlagBits::eColor, 0, 1, 0, 1}));
        const vk::ImageView view = *views_.back();
        framebuffers_.emplace_back(
            ctx_.device(),
            vk::FramebufferCreateInfo({}, *overlayPass_, view, extent_.width, extent_.height, 1));
    }
    needsRecreate_ = false;
}

std::optional<uint32_t> Swapchain::acquire(vk::Semaphore acquired) {
    try {
        const auto [result, index] =
            swapchain_.acquireNextImage(std::numeric_limits<uint64_t>::max(), acquired, nullptr);
        if (result == vk::Result::eSuboptimalKHR) {
            needsRecreate_ = true;
            ++counts_.suboptimal;
        }
        return index;
    } catch (const vk::OutOfDateKHRError&) {
        needsRecreate_ = true;
        ++counts_.outOfDate;
        return std::nullopt;
    }
}

void Swapchain::present(uint32_t index, vk::Semaphore rendered) {
    const vk::SwapchainKHR handle = *swapchain_;
    try {
        const vk::Result result =
            ctx_.queue().presentKHR(vk::PresentInfoKHR(rendered, handle, index));
        if (result == vk::Result::eSuboptimalKHR) {
            needsRecreate_ = true;
            ++counts_.suboptimal;
        }
    } catch (const vk::OutOfDateKHRError&) {
        needsRecreate_ = true;
        ++counts_.outOfDate;
    }
}

} // namespace weave::demo
