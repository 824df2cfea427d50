#include "weave/vk/commands.hpp"

#include <string>

#include "weave/vk/context.hpp"

namespace weave::vulkan {

void submitAndWait(const Context& ctx, std::string_view name, const Recorder& record,
                   std::chrono::nanoseconds timeout) {
    vk::raii::CommandBuffers buffers(
        ctx.device(),
        vk::CommandBufferAllocateInfo(*ctx.commandPool(), vk::CommandBufferLevel::ePrimary, 1));
    vk::raii::CommandBuffer& cmd = buffers.front();
    ctx.name(cmd, name);
    cmd.begin(vk::CommandBufferBeginInfo(vk::CommandBufferUsageFlagBits::eOneTimeSubmit));
    beginLabel(ctx, cmd, name);
    record(cmd);
    endLabel(ctx, cmd);
    cmd.end();

    vk::raii::Fence fence(ctx.device(), vk::FenceCreateInfo());
    ctx.name(fence, std::string(name) + " fence");
    const vk::CommandBufferSubmitInfo commandInfo(*cmd);
    ctx.queue().submit2(vk::SubmitInfo2().setCommandBufferInfos(commandInfo), *fence);
    const auto waitStart = std::chrono::steady_clock::now();
    const auto result =
        ctx.device().waitForFences(*fence, VK_TRUE, static_cast<uint64_t>(timeout.count()));
    ctx.addGpuWait(std::chrono::steady_clock::now() - waitStart);
    if (result == vk::Result::eTimeout) {
        // The GPU may still use them: leak rather than destroy what is in flight.
        cmd.release();
        fence.release();
        throw VulkanError("GPU work '" + std::string(name) + "' did not finish within " +
                          std::to_string(std::chrono::duration<double>(timeout).count()) + " s");
    }
}

void beginLabel(const Context& ctx, const vk::raii::CommandBuffer& cmd, std::string_view name) {
    if (!ctx.debugUtilsEnabled()) return;
    const std::string text(name);
    cmd.beginDebugUtilsLabelEXT(vk::DebugUtilsLabelEXT(text.c_str()));
}

void endLabel(const Context& ctx, const vk::raii::CommandBuffer& cmd) {
    if (ctx.debugUtilsEnabled()) cmd.endDebugUtilsLabelEXT();
}

} // namespace weave::vulkan
