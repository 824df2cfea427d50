// `weave devices` through the real binary: every device's native multisampling, with the
// device weave uses marked, as text and as JSON, under the validation layer.
#include <algorithm>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

using weave::test::runWeave;

namespace {

// lavapipe has no VK_EXT_sample_locations before Mesa 25.3 (DESIGN.md section 2).
bool lavapipeWithoutSampleLocations(const nlohmann::json& device) {
    const std::string info = device["driver"]["info"];
    return device["driver"]["name"] == "llvmpipe" &&
           (info.rfind("Mesa 22.", 0) == 0 || info.rfind("Mesa 25.0", 0) == 0);
}

} // namespace

TEST_CASE("devices --json lists each device's sample counts and sample locations") {
    const auto r = runWeave("devices --json --validate");
    INFO(r.err);
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    REQUIRE(!j["devices"].empty());
    int selected = 0;
    for (const auto& d : j["devices"]) {
        INFO(d.dump());
        selected += d["selected"].get<bool>() ? 1 : 0;
        CHECK(!d["name"].get<std::string>().empty());
        CHECK(d["driver"].contains("version"));
        // Vulkan requires 1 and 4 samples for colour and depth attachments.
        for (const char* kind : {"color", "depth"}) {
            const auto counts = d["sample_counts"][kind].get<std::vector<int>>();
            CHECK(std::ranges::find(counts, 1) != counts.end());
            CHECK(std::ranges::find(counts, 4) != counts.end());
        }
        const auto& sl = d["sample_locations"];
        if (lavapipeWithoutSampleLocations(d)) CHECK(sl["present"] == false);
        if (sl["present"] == true) {
            CHECK(sl["grid_sizes"].size() == sl["sample_counts"].size());
            CHECK(sl["sub_pixel_bits"].get<int>() >= 4);
        }
    }
    CHECK(selected == 1); // exactly the device weave renders on
}

TEST_CASE("devices says plainly when VK_EXT_sample_locations is absent") {
    const auto json = runWeave("devices --json");
    REQUIRE(json.status == 0);
    const auto j = nlohmann::json::parse(json.out);
    const auto r = runWeave("devices --validate");
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(r.out.find("native MSAA sample counts: colour 1") != std::string::npos);
    for (const auto& d : j["devices"])
        if (d["sample_locations"]["present"] == false)
            CHECK(r.out.find("VK_EXT_sample_locations: absent") != std::string::npos);
}

TEST_CASE("devices rejects an unknown flag and a device that matches none in one line") {
    const auto bad = runWeave("devices --bogus");
    CHECK(bad.status == 2);
    CHECK(bad.err.find("--bogus") != std::string::npos);
    const auto none = runWeave("devices --device no-such-gpu-anywhere");
    CHECK(none.status == 1);
    CHECK(none.err.find("no-such-gpu-anywhere") != std::string::npos);
    CHECK(std::count(none.err.begin(), none.err.end(), '\n') == 1);
}
