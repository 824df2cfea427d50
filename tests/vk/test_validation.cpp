#include <memory>

#include <catch2/catch.hpp>

#include "skip.hpp"
#include "vk_test_context.hpp"
#include "weave/vk/commands.hpp"
#include "weave/vk/memory.hpp"

using namespace weave::vulkan;
using Catch::Matchers::Contains;

namespace {

// A buffer with no usage flags: invalid (VUID-VkBufferCreateInfo-usage-requiredbitmask)
// but harmless to the driver. Made through the raw API, since createBuffer would not.
vk::raii::Buffer makeBufferWithoutUsage(const Context& ctx) {
    return vk::raii::Buffer(ctx.device(), vk::BufferCreateInfo({}, 64, vk::BufferUsageFlags()));
}

ContextOptions quietValidation() {
    ContextOptions options = weave::vulkan::testing::validatedOptions();
    options.echoValidationMessages = false; // these messages are expected
    return options;
}

} // namespace

TEST_CASE("The validation policy catches a deliberate API error") {
    // If the messenger were dead, every other test would pass vacuously; this one would not.
    Context ctx(quietValidation());
    REQUIRE(ctx.validationEnabled());
    { auto buffer = makeBufferWithoutUsage(ctx); }
    REQUIRE(ctx.validation().count() > 0);
    const auto messages = ctx.validationMessages();
    CHECK_THAT(messages.front().idName, Contains("VUID-VkBufferCreateInfo-usage"));
    CHECK(messages.front().severity == vk::DebugUtilsMessageSeverityFlagBitsEXT::eError);
    ctx.validation().clear();
    CHECK(ctx.validation().count() == 0);
}

TEST_CASE("A suppression drops exactly its message id") {
    // Learn the id from a first context, then suppress it in a second one.
    int32_t id = 0;
    {
        Context ctx(quietValidation());
        { auto buffer = makeBufferWithoutUsage(ctx); }
        REQUIRE(ctx.validation().count() > 0);
        id = ctx.validationMessages().front().id;
    }
    ContextOptions options = quietValidation();
    options.suppressedMessageIds = {id}; // the deliberate error of this test, nothing else
    Context ctx(options);
    { auto buffer = makeBufferWithoutUsage(ctx); }
    INFO(ctx.validation().summary());
    CHECK(ctx.validation().count() == 0);
    CHECK(ctx.validation().suppressedCount() >= 1);
}

TEST_CASE("Synchronization validation reports a missing barrier") {
    // A copy reading what a fill just wrote, with no barrier between them: a read-after-
    // write hazard that only synchronization validation sees.
    Context ctx(quietValidation());
    if (!ctx.synchronizationValidationEnabled()) {
        WEAVE_SKIP("the validation layer offers no VK_EXT_validation_features here");
    }
    const auto usage =
        vk::BufferUsageFlagBits::eTransferSrc | vk::BufferUsageFlagBits::eTransferDst;
    {
        Buffer a = createBuffer(ctx, 256, usage, MemoryUse::DeviceLocal, "hazard source");
        Buffer b = createBuffer(ctx, 256, usage, MemoryUse::DeviceLocal, "hazard target");
        submitAndWait(ctx, "hazard", [&](const vk::raii::CommandBuffer& cmd) {
            cmd.fillBuffer(*a.buffer, 0, VK_WHOLE_SIZE, 1u);
            cmd.copyBuffer(*a.buffer, *b.buffer, vk::BufferCopy(0, 0, 256));
        });
    }
    REQUIRE(ctx.validation().count() > 0);
    CHECK_THAT(ctx.validationMessages().front().idName, Contains("SYNC-HAZARD"));
}

TEST_CASE_METHOD(weave::vulkan::testing::ValidatedContext,
                 "Objects can be named, raii owners and plain handles alike") {
    // Naming is valid usage for any object of the device: the fixture requires no message.
    CHECK(ctx.debugUtilsEnabled());
    Buffer buffer = createBuffer(ctx, 16, vk::BufferUsageFlagBits::eStorageBuffer,
                                 MemoryUse::Upload, "named buffer");
    ctx.name(buffer.buffer, "renamed buffer");
    ctx.name(*buffer.memory, "renamed memory");
    ctx.name(ctx.queue(), "renamed queue");
}

TEST_CASE("Messages sent while the Context is destroyed are kept too") {
    // A buffer released from its owner is never destroyed; the layer reports it when the
    // device goes (VUID-vkDestroyDevice-device-00378), after the Context is gone.
    std::shared_ptr<const ValidationLog> log;
    {
        Context ctx(quietValidation());
        log = ctx.sharedValidationLog();
        auto buffer = vk::raii::Buffer(
            ctx.device(), vk::BufferCreateInfo({}, 64, vk::BufferUsageFlagBits::eStorageBuffer));
        (void)buffer.release(); // the deliberate leak
        REQUIRE(log->count() == 0);
    }
    REQUIRE(log->count() > 0);
    CHECK_THAT(log->messages().front().idName, Contains("vkDestroyDevice"));
}
