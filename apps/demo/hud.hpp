// Dear ImGui over the swapchain (Debian's imgui 1.86: GLFW and Vulkan backends, the old
// Vulkan API: the render pass goes to Init, fonts upload through our own command buffer).
// The Hud owns ImGui's context, its descriptor pool and the backends; what is drawn is the
// caller's, between beginFrame() and record().
#pragma once

#include "weave/vk/vulkan.hpp"

struct GLFWwindow;

namespace weave::vulkan {
class Context;
}

namespace weave::demo {

class Swapchain;

class Hud {
public:
    // Installs ImGui's GLFW callbacks chained after those already set on `window`.
    Hud(const vulkan::Context& ctx, GLFWwindow* window, const Swapchain& swapchain);
    ~Hud();
    Hud(const Hud&) = delete;
    Hud& operator=(const Hud&) = delete;

    void beginFrame();
    // Finishes the ImGui frame and records its draws; call inside the overlay pass.
    void record(const vk::raii::CommandBuffer& cmd);
    void swapchainRecreated(const Swapchain& swapchain);

    // ImGui has the mouse (over a HUD window) or the keyboard: the demo then ignores it.
    static bool wantsMouse();
    static bool wantsKeyboard();

private:
    vk::raii::DescriptorPool pool_ = nullptr;
};

} // namespace weave::demo
