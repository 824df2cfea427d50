// Recording and submitting work: the one-shot path (record, submit, wait) that uploads,
// downloads, tests and headless frames use, and debug labels for captures.
#pragma once

#include <chrono>
#include <functional>
#include <string_view>

#include "weave/vk/vulkan.hpp"

namespace weave::vulkan {

class Context;

using Recorder = std::function<void(const vk::raii::CommandBuffer& cmd)>;

// Allocates a primary command buffer from ctx.commandPool(), lets `record` fill it,
// submits it to ctx.queue() with a fence and waits for the fence. On return the GPU has
// finished the work (device writes are made visible to the host only by a barrier with
// dstStage eHost in the recording). Throws VulkanError when the work takes longer than
// `timeout`, vk::SystemError when the device is lost. `name` labels it for debuggers.
void submitAndWait(const Context& ctx, std::string_view name, const Recorder& record,
                   std::chrono::nanoseconds timeout = std::chrono::minutes(5));

// A debug-utils label around a range of commands (RenderDoc and validation messages show
// it); both are no-ops without VK_EXT_debug_utils. Every begin needs its end.
void beginLabel(const Context& ctx, const vk::raii::CommandBuffer& cmd, std::string_view name);
void endLabel(const Context& ctx, const vk::raii::CommandBuffer& cmd);

} // namespace weave::vulkan
