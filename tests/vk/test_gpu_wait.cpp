// Context::gpuWaitTime: the host time blocked on the device, which weave-demo subtracts from
// its frame time (cpu_frame_ms_median).
#include <chrono>

#include <catch2/catch.hpp>

#include "vk_test_context.hpp"
#include "weave/vk/commands.hpp"
#include "weave/vk/memory.hpp"

using namespace weave::vulkan;
using namespace std::chrono_literals;

TEST_CASE_METHOD(weave::vulkan::testing::ValidatedContext,
                 "submitAndWait, waitIdle and addGpuWait count into gpuWaitTime") {
    const auto start = ctx.gpuWaitTime();
    Buffer buffer = createBuffer(ctx, 64u << 20, vk::BufferUsageFlagBits::eTransferDst,
                                 MemoryUse::DeviceLocal, "waited fill");
    const auto beforeFill = ctx.gpuWaitTime();
    CHECK(beforeFill >= start); // creating a buffer may wait for nothing, or for its clear
    // A 64 MiB fill is not done the instant it is submitted: the fence wait is > 0.
    submitAndWait(ctx, "waited fill", [&](const vk::raii::CommandBuffer& cmd) {
        cmd.fillBuffer(*buffer.buffer, 0, VK_WHOLE_SIZE, 7u);
    });
    const auto afterFill = ctx.gpuWaitTime();
    CHECK(afterFill > beforeFill);
    ctx.waitIdle();
    CHECK(ctx.gpuWaitTime() >= afterFill);
    // A caller's own wait (the demo's frame fence) adds exactly what it reports.
    const auto beforeAdd = ctx.gpuWaitTime();
    ctx.addGpuWait(3ms);
    CHECK(ctx.gpuWaitTime() - beforeAdd == std::chrono::nanoseconds(3ms));
}
