#include <cmath>

#include <catch2/catch.hpp>

#include "skip.hpp"
#include "vk_test_context.hpp"
#include "weave/vk/commands.hpp"
#include "weave/vk/memory.hpp"
#include "weave/vk/timestamps.hpp"

using namespace weave::vulkan;
using Stage = vk::PipelineStageFlagBits2;

TEST_CASE_METHOD(weave::vulkan::testing::ValidatedContext,
                 "Timestamps around GPU work read back as finite, ordered milliseconds") {
    // Timestamps of one queue never decrease, so every time after the first is >= 0;
    // a 16 MiB fill takes far less than a minute even on llvmpipe.
    if (!ctx.has(Feature::Timestamps)) {
        WEAVE_SKIP(ctx.info().name << " has no timestamps");
    }
    Buffer buffer = createBuffer(ctx, 16u << 20, vk::BufferUsageFlagBits::eTransferDst,
                                 MemoryUse::DeviceLocal, "timed fill");
    TimestampQueries timer(ctx, 3, "test timer");
    submitAndWait(ctx, "timed work", [&](const vk::raii::CommandBuffer& cmd) {
        timer.reset(cmd);
        CHECK(timer.write(cmd, Stage::eTopOfPipe) == 0);
        cmd.fillBuffer(*buffer.buffer, 0, VK_WHOLE_SIZE, 7u);
        CHECK(timer.write(cmd, Stage::eAllCommands) == 1);
        CHECK(timer.write(cmd, Stage::eAllCommands) == 2);
    });
    const auto ms = timer.readMilliseconds();
    REQUIRE(ms.size() == 3);
    CHECK(ms[0] == 0.0);
    for (size_t i = 1; i < ms.size(); ++i) {
        INFO("timestamp " << i << ": " << ms[i] << " ms");
        CHECK(std::isfinite(ms[i]));
        CHECK(ms[i] >= ms[i - 1]);
        CHECK(ms[i] < 60'000.0);
    }
}

TEST_CASE_METHOD(weave::vulkan::testing::ValidatedContext,
                 "A full timestamp pool says so instead of overwriting") {
    // Capacity 1: the second write has no query left.
    if (!ctx.has(Feature::Timestamps)) return;
    TimestampQueries timer(ctx, 1, "tiny timer");
    submitAndWait(ctx, "overflow", [&](const vk::raii::CommandBuffer& cmd) {
        timer.reset(cmd);
        timer.write(cmd, Stage::eTopOfPipe);
        CHECK_THROWS_AS(timer.write(cmd, Stage::eAllCommands), VulkanError);
    });
    CHECK(timer.readMilliseconds().size() == 1);
}
