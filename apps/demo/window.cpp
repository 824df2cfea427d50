#include "window.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

namespace weave::demo {

namespace {

std::string lastGlfwError() {
    const char* text = nullptr;
    return glfwGetError(&text) != GLFW_NO_ERROR && text ? text : "no reason given";
}

} // namespace

Window::Window(int width, int height, const std::string& title) {
    if (!glfwInit())
        throw WindowError("cannot open a window: " + lastGlfwError() +
                          " (no display? set DISPLAY, or run under xvfb-run)");
    if (!glfwVulkanSupported()) {
        glfwTerminate();
        throw WindowError("GLFW finds no Vulkan loader: install libvulkan1 and a driver (Mesa "
                          "lavapipe: mesa-vulkan-drivers)");
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) {
        const std::string reason = lastGlfwError();
        glfwTerminate();
        throw WindowError("cannot create a " + std::to_string(width) + "x" +
                          std::to_string(height) + " window: " + reason);
    }
}

Window::~Window() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

std::vector<std::string> Window::requiredInstanceExtensions() {
    uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    if (!names) throw WindowError("GLFW cannot present with Vulkan here: " + lastGlfwError());
    return std::vector<std::string>(names, names + count);
}

bool Window::presentSupport(vk::Instance instance, vk::PhysicalDevice device, uint32_t family) {
    return glfwGetPhysicalDevicePresentationSupport(static_cast<VkInstance>(instance),
                                                    static_cast<VkPhysicalDevice>(device),
                                                    family) == GLFW_TRUE;
}

vk::raii::SurfaceKHR Window::createSurface(const vk::raii::Instance& instance) const {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    const VkResult result =
        glfwCreateWindowSurface(static_cast<VkInstance>(*instance), window_, nullptr, &surface);
    if (result != VK_SUCCESS)
        throw WindowError("cannot create a Vulkan surface for the window: " +
                          vk::to_string(static_cast<vk::Result>(result)));
    return vk::raii::SurfaceKHR(instance, surface);
}

bool Window::shouldClose() const {
    return glfwWindowShouldClose(window_) == GLFW_TRUE;
}

void Window::requestClose() {
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
}

vk::Extent2D Window::framebufferSize() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {static_cast<uint32_t>(w), static_cast<uint32_t>(h)};
}

bool Window::minimised() const {
    const vk::Extent2D size = framebufferSize();
    return glfwGetWindowAttrib(window_, GLFW_ICONIFIED) == GLFW_TRUE || size.width == 0 ||
           size.height == 0;
}

} // namespace weave::demo
