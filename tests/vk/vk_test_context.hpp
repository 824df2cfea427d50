// The Context every Vulkan test uses: validation on (DESIGN.md section 9), device as the
// environment says (WEAVE_DEVICE; lavapipe in CI), and zero validation messages required
// once the test body, every object it made, and the Context itself are gone.
#pragma once

#include <memory>
#include <optional>

#include <catch2/catch.hpp>

#include "weave/vk/context.hpp"

namespace weave::vulkan::testing {

inline ContextOptions validatedOptions() {
    tuneAllocatorForLlvmpipe(); // as weave and weave-demo do in main (once per process)
    ContextOptions options = withEnvironment({});
    options.validation = true;
    return options;
}

// Use with TEST_CASE_METHOD: the test body runs in a derived object, so its resources are
// destroyed before this destructor, which then destroys the Context and checks the log
// (messages from destroying objects, the device and the instance count too).
struct ValidatedContext {
    ValidatedContext() : ctx(holder.emplace(validatedOptions())), log(ctx.sharedValidationLog()) {
        REQUIRE(ctx.validationEnabled());
    }
    ~ValidatedContext() {
        holder.reset();
        INFO(log->summary());
        CHECK(log->count() == 0);
    }
    ValidatedContext(const ValidatedContext&) = delete;
    ValidatedContext& operator=(const ValidatedContext&) = delete;

    std::optional<Context> holder; // the Context, destroyed before the log is checked
    Context& ctx;                  // what the tests use
    std::shared_ptr<const ValidationLog> log;
};

} // namespace weave::vulkan::testing
