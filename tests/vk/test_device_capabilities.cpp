// queryDeviceCapabilities (weave devices, the demo's device page) on the device at hand, and
// its pure helpers with known encodings.
#include <algorithm>
#include <string>

#include <catch2/catch.hpp>

#include "vk_test_context.hpp"
#include "weave/vk/device_capabilities.hpp"

using namespace weave::vulkan;

TEST_CASE("sampleCountList lists the set bits in ascending order") {
    using S = vk::SampleCountFlagBits;
    CHECK(sampleCountList(S::e1 | S::e4) == std::vector<int>{1, 4});
    CHECK(sampleCountList(S::e64 | S::e2 | S::e8) == std::vector<int>{2, 8, 64});
    CHECK(sampleCountList({}).empty());
}

TEST_CASE("driverVersionString decodes NVIDIA's 10.8.8.6 bits and everyone else's Vulkan version") {
    // 535.104.05 as NVIDIA packs it; Mesa packs VK_MAKE_VERSION(22, 3, 6).
    CHECK(driverVersionString(0x10DE, (535u << 22) | (104u << 14) | (5u << 6)) == "535.104.5.0");
    CHECK(driverVersionString(0x10005, VK_MAKE_VERSION(22, 3, 6)) == "22.3.6");
    CHECK(driverVersionString(0x1002, VK_MAKE_VERSION(2, 0, 279)) == "2.0.279");
}

TEST_CASE("describe states the sample locations per count, or plainly that they are absent") {
    DeviceCapabilities d;
    d.name = "Example GPU";
    d.colorSampleCounts = {1, 2, 4, 8};
    d.depthSampleCounts = {1, 4};
    const std::string absent = describe(d);
    CHECK(absent.find("VK_EXT_sample_locations: absent") != std::string::npos);
    CHECK(absent.find("colour 1, 2, 4, 8; depth 1, 4") != std::string::npos);
    // radv before RDNA (DESIGN.md section 2): 2x2 at 2, 4 and 8 spp, 4 bits, not variable.
    d.sampleLocations = SampleLocationsSupport{.sampleCounts = {2, 4, 8},
                                               .gridSizes = {{2, 2}, {2, 2}, {1, 1}},
                                               .maxGridSize = {2, 2},
                                               .coordinateRange = {0.0f, 0.9375f},
                                               .subPixelBits = 4,
                                               .variableLocations = false};
    const std::string present = describe(d);
    CHECK(present.find("present; grid per sample count: 2 spp 2x2, 4 spp 2x2, 8 spp 1x1") !=
          std::string::npos);
    CHECK(present.find("sub-pixel bits 4; coordinate range [0, 0.9375]; variable locations no") !=
          std::string::npos);
}

TEST_CASE_METHOD(weave::vulkan::testing::ValidatedContext,
                 "the device at hand reports its sample counts and sample locations consistently") {
    const std::vector<DeviceCapabilities> all = queryAllDeviceCapabilities(ctx.instance());
    const auto self = std::ranges::find(all, ctx.info().name, &DeviceCapabilities::name);
    REQUIRE(self != all.end()); // the context's device is one of the instance's
    const DeviceCapabilities& d = *self;
    INFO(describe(d));
    CHECK(d.driverName == ctx.info().driverName);
    // Vulkan requires 1 and 4 samples for colour and depth attachments.
    for (const auto& counts : {d.colorSampleCounts, d.depthSampleCounts}) {
        CHECK(std::ranges::find(counts, 1) != counts.end());
        CHECK(std::ranges::find(counts, 4) != counts.end());
    }
    if (d.driverName == "llvmpipe" &&
        (d.driverInfo.rfind("Mesa 22.", 0) == 0 || d.driverInfo.rfind("Mesa 25.0", 0) == 0)) {
        // lavapipe has no VK_EXT_sample_locations before Mesa 25.3 (DESIGN.md section 2).
        CHECK_FALSE(d.sampleLocations);
        CHECK(describe(d).find("VK_EXT_sample_locations: absent") != std::string::npos);
    }
    if (d.sampleLocations) {
        const SampleLocationsSupport& s = *d.sampleLocations;
        // One grid per count; none beyond the properties' maximum; the spec's minimum range.
        REQUIRE(s.gridSizes.size() == s.sampleCounts.size());
        for (const vk::Extent2D& g : s.gridSizes) {
            CHECK(g.width <= s.maxGridSize.width);
            CHECK(g.height <= s.maxGridSize.height);
        }
        CHECK(s.subPixelBits >= 4);
        CHECK(s.coordinateRange[0] <= 0.0f);
        CHECK(s.coordinateRange[1] >= 0.9375f);
    }
}
