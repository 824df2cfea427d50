// The window's swapchain, owned by weave (not by ImGui's helpers) so that its images carry
// TRANSFER_DST (the panes are blitted in) and TRANSFER_SRC (screenshots are read back from
// the image that is presented), plus the render pass the HUD draws with (LOAD, so that it
// draws over the panes) and one framebuffer per image.
//
// Images are written as sRGB-encoded bytes into a UNORM format: the panes arrive encoded (their
// own frames blit them into an sRGB format, pane.hpp) and ImGui's colours are sRGB already, so
// nothing is converted twice.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "weave/vk/vulkan.hpp"

namespace weave::vulkan {
class Context;
}

namespace weave::demo {

class Swapchain {
public:
    // Throws WindowError when the surface offers no 8-bit UNORM format with
    // TRANSFER_SRC | TRANSFER_DST | COLOR_ATTACHMENT usage and blit destination support.
    Swapchain(const vulkan::Context& ctx, const vk::raii::SurfaceKHR& surface, vk::Extent2D size);

    // For a new framebuffer size (not 0 x 0); waits for the device to be idle first.
    void recreate(vk::Extent2D size);

    // The next image, signalling `acquired`; nullopt when the swapchain is out of date
    // (call recreate). Suboptimal images are used and flagged (needsRecreate()).
    std::optional<uint32_t> acquire(vk::Semaphore acquired);
    // Presents `index` after `rendered`; flags the swapchain for recreation when the
    // surface says so.
    void present(uint32_t index, vk::Semaphore rendered);
    bool needsRecreate() const { return needsRecreate_; }
    // What happened to this swapchain so far (weave-demo --stats): recreations, and the
    // acquires and presents the surface answered out of date or suboptimal.
    struct Counts {
        int recreated = 0, outOfDate = 0, suboptimal = 0;
    };
    const Counts& counts() const { return counts_; }

    vk::Format format() const { return format_; }
    vk::Extent2D extent() const { return extent_; }
    uint32_t imageCount() const { return static_cast<uint32_t>(images_.size()); }
    uint32_t minImageCount() const { return minImageCount_; }
    vk::Image image(uint32_t index) const { return images_[index]; }
    const vk::raii::RenderPass& overlayPass() const { return overlayPass_; }
    const vk::raii::Framebuffer& framebuffer(uint32_t index) const { return framebuffers_[index]; }

private:
    void create(vk::Extent2D size);

    const vulkan::Context& ctx_;
    const vk::raii::SurfaceKHR& surface_;
    vk::Format format_ = vk::Format::eUndefined;
    vk::ColorSpaceKHR colorSpace_{};
    vk::PresentModeKHR presentMode_ = vk::PresentModeKHR::eFifo;
    vk::Extent2D extent_;
    uint32_t minImageCount_ = 2;
    bool needsRecreate_ = false;
    Counts counts_;
    vk::raii::SwapchainKHR swapchain_ = nullptr;
    std::vector<vk::Image> images_;
    std::vector<vk::raii::ImageView> views_;
    vk::raii::RenderPass overlayPass_ = nullptr;
    std::vector<vk::raii::Framebuffer> framebuffers_;
};

} // namespace weave::demo
