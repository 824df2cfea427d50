// The GLFW side of the demo: the library, one window, its input, and the Vulkan surface made
// from the engine's instance. Only the demo includes GLFW (the engine takes hooks instead).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "weave/vk/vulkan.hpp"

struct GLFWwindow;

namespace weave::demo {

// Set-up that can fail on a user's machine (no display, no Vulkan in GLFW): one line.
class WindowError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Window {
public:
    // glfwInit + a window of width x height (framebuffer pixels on a 1:1 display), resizable,
    // without a GL context. Throws WindowError when there is no display or GLFW has no Vulkan.
    Window(int width, int height, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    GLFWwindow* handle() const { return window_; }
    // The instance extensions a surface needs (glfwGetRequiredInstanceExtensions).
    static std::vector<std::string> requiredInstanceExtensions();
    // glfwGetPhysicalDevicePresentationSupport: the hook of vulkan::ContextOptions.
    static bool presentSupport(vk::Instance instance, vk::PhysicalDevice device, uint32_t family);

    vk::raii::SurfaceKHR createSurface(const vk::raii::Instance& instance) const;

    bool shouldClose() const;
    void requestClose();
    // The framebuffer size now; 0 x 0 while minimised on some platforms, not on X11.
    vk::Extent2D framebufferSize() const;
    // Nothing to draw into: iconified (X11 keeps the size of an iconified window: the window
    // manager unmaps it) or a 0 x 0 framebuffer.
    bool minimised() const;

private:
    GLFWwindow* window_ = nullptr;
};

} // namespace weave::demo
