// `weave render` and `weave plan` through the real binary: the JSON contract of DESIGN.md
// section 7 and one clear line for every kind of bad input.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "run_command.hpp"
#include <nlohmann/json.hpp>

#include "weave/io/image_io.hpp"

using weave::test::freshTempDir;
using weave::test::runWeave;

TEST_CASE("render writes the image and prints the DESIGN.md keys with --json") {
    const std::string dir = freshTempDir("render");
    const auto r = runWeave("render --scene triangles --size 64x48 --pattern il-4x4-4 "
                            "--validate --json -o " + dir + "/t.exr");
    INFO(r.err);
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    for (const char* key : {"device", "backend", "pattern", "spp", "filter", "width", "height",
                            "raster_ms", "resolve_ms", "total_ms", "modelled_cost", "nan_samples"})
        CHECK(j.contains(key));
    CHECK(j["backend"] == "mask"); // the default for an xy table
    CHECK(j["pattern"] == "il-4x4-4");
    CHECK(j["width"] == 64);
    CHECK(j["validation_messages"] == 0);
    const weave::io::Image image = weave::io::readExr(dir + "/t.exr");
    CHECK(image.width() == 64);
    CHECK(image.height() == 48);
    std::filesystem::remove_all(dir);
}

TEST_CASE("plan prints passes, attachments, dims and pipelines without rendering") {
    const auto r = runWeave("plan --scene triangles --size 64x48 --spp 4");
    INFO(r.err);
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    for (const char* key : {"passes", "attachments", "dims", "pipelines"}) CHECK(j.contains(key));
    CHECK(j["dims"] == nlohmann::json::array({"x", "y"}));
    for (const auto& attachment : j["attachments"]) {
        CHECK(attachment.contains("name"));
        CHECK(attachment.contains("format"));
    }
}

TEST_CASE("bad render input gives one clear line naming the culprit and a non-zero exit") {
    const std::string dir = freshTempDir("badrender");
    std::ofstream(dir + "/broken.json") << "{\"camera\": {\"type\": \"pixel\"}, \"objects\": [";
    std::ofstream(dir + "/nogltf.json")
        << R"({"camera": {"type": "pixel"}, "objects": [{"type": "gltf", "file": "missing.glb"}]})";
    const std::string out = " -o " + dir + "/x.png";
    struct Case {
        std::string arguments;
        std::string expected;
    };
    const Case cases[] = {
        {"render --scene no-such-scene" + out, "no-such-scene"},
        {"render --scene " + dir + "/broken.json" + out, "broken.json"},
        {"render --scene " + dir + "/nogltf.json" + out, "missing.glb"},
        {"render --scene triangles --size 0x0" + out, "--size: '0x0'"},
        {"render --scene triangles --pattern no-such-table" + out, "unknown table 'no-such-table'"},
        {"render --scene triangles --backend raytrace" + out, "raytrace"},
        {"render --scene triangles --filter sinc" + out, "sinc"},
        {"render --scene triangles --pattern il-4x4-4 --spp 16" + out, "--spp 16 disagrees"},
        {"render --scene triangles -o " + dir + "/x.tiff", "must end in .exr or .png"},
        {"render --scene triangles --backend mask --pattern il-2x2-16-xyt" + out, "xy"},
        {"render --scene triangles --backend msaa --spp 16" + out, "msaa"},
    };
    for (const Case& c : cases) {
        INFO(c.arguments);
        const auto r = runWeave(c.arguments);
        CHECK(r.status != 0);
        CHECK_THAT(r.err, Catch::Contains(c.expected));
        CHECK_FALSE(std::filesystem::exists(dir + "/x.png")); // nothing half-written
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("bench times each backend in one run and gives ratios against ssaa") {
    const std::string dir = freshTempDir("bench");
    const auto r = runWeave("bench --scenes triangles --backends mask,ssaa --spp 4 --size 32x32 "
                            "--shading-cost cheap --repeat 1 --warmup 0 --csv " + dir + "/b.csv");
    INFO(r.err);
    REQUIRE(r.status == 0);
    std::ifstream csv(dir + "/b.csv");
    std::string header, first, second, extra;
    std::getline(csv, header);
    std::getline(csv, first);
    std::getline(csv, second);
    CHECK_THAT(header, Catch::StartsWith("scene,backend,pattern,spp,shading_cost"));
    CHECK_THAT(first, Catch::StartsWith("triangles,ssaa,regular-2x2,4,cheap")); // baseline first
    CHECK_THAT(second, Catch::StartsWith("triangles,mask,il-4x4-4,4,cheap"));
    CHECK_FALSE(std::getline(csv, extra)); // one row per configuration
    // ssaa's own ratio is exactly 1.
    CHECK_THAT(first, Catch::Contains(",1.0000,"));
    const auto bad = runWeave("bench --backends mask,teleport");
    CHECK(bad.status != 0);
    CHECK_THAT(bad.err, Catch::Contains("teleport"));
    std::filesystem::remove_all(dir);
}
