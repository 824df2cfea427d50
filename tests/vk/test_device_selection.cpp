#include <cstdlib>
#include <optional>
#include <string>

#include <catch2/catch.hpp>

#include "skip.hpp"
#include "vk_test_context.hpp"
#include "weave/vk/device_selection.hpp"

using namespace weave::vulkan;
using Catch::Matchers::Contains;
using Type = vk::PhysicalDeviceType;

namespace {

constexpr uint32_t k13 = VK_API_VERSION_1_3;

// Sets an environment variable for one scope and restores it after.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        setenv(name, value, 1);
    }
    ~ScopedEnv() {
        if (old_)
            setenv(name_, old_->c_str(), 1);
        else
            unsetenv(name_);
    }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

private:
    const char* name_;
    std::optional<std::string> old_;
};

} // namespace

TEST_CASE("selectDevice prefers discrete, then integrated, then CPU") {
    // The policy ranks device types; enumeration order only breaks ties.
    auto selection = selectDevice({{"llvmpipe", Type::eCpu, k13, ""},
                                   {"Intel UHD", Type::eIntegratedGpu, k13, ""},
                                   {"NVIDIA RTX", Type::eDiscreteGpu, k13, ""}},
                                  "");
    CHECK(selection.chosenDevice().name == "NVIDIA RTX");
    CHECK_THAT(selection.describe(), Contains("not chosen: llvmpipe") && Contains("preferred"));

    auto noDiscrete = selectDevice(
        {{"llvmpipe", Type::eCpu, k13, ""}, {"Intel UHD", Type::eIntegratedGpu, k13, ""}}, "");
    CHECK(noDiscrete.chosenDevice().name == "Intel UHD");
}

TEST_CASE("selectDevice skips unsuitable devices and says why") {
    // The discrete GPU is preferred by type but has a problem, so the CPU device wins.
    auto selection =
        selectDevice({{"Old GPU", Type::eDiscreteGpu, VK_API_VERSION_1_2, "Vulkan 1.2.0 < 1.3"},
                      {"llvmpipe", Type::eCpu, k13, ""}},
                     "");
    CHECK(selection.chosenDevice().name == "llvmpipe");
    CHECK(selection.devices[0].reason == "Vulkan 1.2.0 < 1.3");
    CHECK_THAT(selection.describe(), Contains("not chosen: Old GPU") && Contains("1.2.0 < 1.3"));
}

TEST_CASE("selectDevice with a request takes the matching device, ignoring case") {
    // "LLVM" is a substring of "llvmpipe" only, so the GPU is rejected by name.
    auto selection = selectDevice(
        {{"NVIDIA RTX", Type::eDiscreteGpu, k13, ""}, {"llvmpipe (LLVM 15)", Type::eCpu, k13, ""}},
        "LLVM");
    CHECK(selection.chosen == 1);
    CHECK(selection.devices[0].reason == "name does not contain 'LLVM'");
}

TEST_CASE("selectDevice fails with every device listed") {
    // Nothing contains "nonexistent", so the error lists what there is.
    CHECK_THROWS_WITH(selectDevice({{"llvmpipe", Type::eCpu, k13, ""}}, "nonexistent"),
                      Contains("no Vulkan device name contains 'nonexistent'") &&
                          Contains("available: llvmpipe [CPU, Vulkan 1.3.0]"));
    // A match that is unsuitable is reported with its problem.
    CHECK_THROWS_WITH(selectDevice({{"llvmpipe", Type::eCpu, k13, "lacks geometryShader"}}, ""),
                      Contains("no suitable Vulkan device") && Contains("lacks geometryShader"));
}

TEST_CASE_METHOD(weave::vulkan::testing::ValidatedContext,
                 "Context picks a device and reports it") {
    // The chosen device is the selection's choice, and is usable: Vulkan 1.3 with a queue.
    const DeviceInfo& info = ctx.info();
    INFO(ctx.selection().describe() << "\n" << info.describe());
    CHECK(ctx.selection().chosenDevice().name == info.name);
    CHECK(info.apiVersion >= VK_API_VERSION_1_3);
    CHECK_THAT(ctx.selection().describe(), Contains("Vulkan device: " + info.name));
    // Spec minimums (Vulkan 1.3, Table "Required Limits").
    CHECK(info.limits.maxImageDimension2D >= 4096);
    CHECK(info.limits.maxImageArrayLayers >= 256);
    CHECK(info.limits.maxComputeWorkGroupInvocations >= 128);
    CHECK(info.limits.maxPushConstantsSize >= 128);
    CHECK(!info.driverName.empty());
}

TEST_CASE("On lavapipe, asking for llvmpipe selects it with its features") {
    // Runs where lavapipe is installed (CI), whatever WEAVE_DEVICE says.
    std::optional<Context> lavapipe;
    ContextOptions options = weave::vulkan::testing::validatedOptions();
    options.device = "llvmpipe";
    try {
        lavapipe.emplace(options);
    } catch (const VulkanError& e) {
        WEAVE_SKIP("no lavapipe here: " << e.what());
    }
    INFO(lavapipe->info().describe());
    CHECK_THAT(lavapipe->info().name, Contains("llvmpipe"));
    CHECK(lavapipe->info().driverName == "llvmpipe");
    CHECK(lavapipe->info().type == Type::eCpu);
    // lavapipe 22.3 offers all of them (vulkaninfo); the grids and msaa backends rely on it.
    CHECK(lavapipe->has(Feature::GeometryShader));
    CHECK(lavapipe->has(Feature::SampleRateShading));
    CHECK(lavapipe->has(Feature::Timestamps));
    CHECK(lavapipe->has(Feature::HostQueryReset));
    INFO(lavapipe->validation().summary());
    CHECK(lavapipe->validation().count() == 0);
}

TEST_CASE("WEAVE_DEVICE naming no device fails with the devices listed") {
    // The environment fills an empty --device; no device is called "nonexistent".
    ScopedEnv env("WEAVE_DEVICE", "nonexistent-gpu-xyz");
    ContextOptions options = withEnvironment({});
    CHECK(options.device == "nonexistent-gpu-xyz");
    options.validation = true;
    try {
        Context ctx(options);
        FAIL("a Context was made for a device that does not exist");
    } catch (const VulkanError& e) {
        const std::string message = e.what();
        CHECK_THAT(message, Contains("'nonexistent-gpu-xyz'") && Contains("available: "));
        CHECK(message.find('\n') == std::string::npos); // one line
    }
}

TEST_CASE(
    "An explicit device option wins over WEAVE_DEVICE, and WEAVE_VALIDATE=1 enables validation") {
    // withEnvironment only fills what the options leave open.
    ScopedEnv device("WEAVE_DEVICE", "from-env");
    ScopedEnv validate("WEAVE_VALIDATE", "1");
    ContextOptions explicitOptions;
    explicitOptions.device = "from-cli";
    const ContextOptions options = withEnvironment(explicitOptions);
    CHECK(options.device == "from-cli");
    CHECK(options.validation);
}
