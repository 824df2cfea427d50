#include "hud.hpp"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include <string>

#include "swapchain.hpp"
#include "weave/vk/commands.hpp"
#include "weave/vk/context.hpp"

namespace weave::demo {

namespace {

void checkImguiResult(VkResult result) {
    if (result != VK_SUCCESS)
        throw vulkan::VulkanError("Dear ImGui's Vulkan backend: " +
                                  vk::to_string(static_cast<vk::Result>(result)));
}

} // namespace

Hud::Hud(const vulkan::Context& ctx, GLFWwindow* window, const Swapchain& swapchain) {
    // ImGui's backend allocates one combined image sampler (the font atlas).
    const vk::DescriptorPoolSize size(vk::DescriptorType::eCombinedImageSampler, 4);
    pool_ = vk::raii::DescriptorPool(
        ctx.device(), vk::DescriptorPoolCreateInfo(
                          vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, 4, size));
    ctx.name(pool_, "imgui descriptor pool");

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr; // no imgui.ini left in the working folder
    io.LogFilename = nullptr;
    ImGui::StyleColorsDark();
    ImGui::GetStyle().Alpha = 0.92f;
    ImGui_ImplGlfw_InitForVulkan(window, true);

    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = static_cast<VkInstance>(*ctx.instance());
    info.PhysicalDevice = static_cast<VkPhysicalDevice>(*ctx.physicalDevice());
    info.Device = static_cast<VkDevice>(*ctx.device());
    info.QueueFamily = ctx.queueFamily();
    info.Queue = static_cast<VkQueue>(*ctx.queue());
    info.DescriptorPool = static_cast<VkDescriptorPool>(*pool_);
    info.MinImageCount = swapchain.minImageCount();
    info.ImageCount = swapchain.imageCount();
    info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    info.CheckVkResultFn = checkImguiResult;
    ImGui_ImplVulkan_Init(&info, static_cast<VkRenderPass>(*swapchain.overlayPass()));

    vulkan::submitAndWait(ctx, "imgui fonts", [](const vk::raii::CommandBuffer& cmd) {
        ImGui_ImplVulkan_CreateFontsTexture(static_cast<VkCommandBuffer>(*cmd));
    });
    ImGui_ImplVulkan_DestroyFontUploadObjects();
}

Hud::~Hud() {
    ImGui_ImplVulkan_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void Hud::beginFrame() {
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
}

void Hud::record(const vk::raii::CommandBuffer& cmd) {
    ImGui::Render();
    ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), static_cast<VkCommandBuffer>(*cmd));
}

void Hud::swapchainRecreated(const Swapchain& swapchain) {
    ImGui_ImplVulkan_SetMinImageCount(swapchain.minImageCount());
}

bool Hud::wantsMouse() {
    return ImGui::GetIO().WantCaptureMouse;
}
bool Hud::wantsKeyboard() {
    return ImGui::GetIO().WantCaptureKeyboard;
}

} // namespace weave::demo
