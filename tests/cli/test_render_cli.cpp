// `weave render` and `weave plan` through the real binary: the JSON contract of DESIGN.md
// section 7 and one clear line for every kind of bad input.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "weave/io/image_io.hpp"

using weave::test::freshTempDir;
using weave::test::runWeave;

TEST_CASE("render writes the image and prints the DESIGN.md keys with --json") {
    const std::string dir = freshTempDir("render");
    const auto r = runWeave("render --scene triangles --size 64x48 --pattern il-4x4-4 "
                            "--validate --json -o " +
                            dir + "/t.exr");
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

// The library prints nothing: the loader's warnings travel in the report, and the programs
// write them, once per render and once per bench run whatever its rounds.
TEST_CASE("render and bench write the loader's warnings to stderr, once") {
    const std::string dir = freshTempDir("warnings");
    std::ofstream(dir + "/colors.json") << R"({"camera": {"type": "pixel"}, "objects": [
        {"type": "mesh", "positions": [[0,0,0],[30,0,0],[0,30,0]],
         "colors": [[1,0,0],[0,1,0],[0,0,1]], "material": {"type": "flat", "color": [1,1,1]}}]})";
    const std::string warning = "colors: ignored by the flat material";
    const auto count = [&](const std::string& text) {
        std::size_t n = 0;
        for (auto at = text.find(warning); at != std::string::npos; at = text.find(warning, at + 1))
            ++n;
        return n;
    };
    const auto render =
        runWeave("render --scene " + dir + "/colors.json --size 32x32 -o " + dir + "/c.png");
    INFO(render.err);
    REQUIRE(render.status == 0);
    CHECK(count(render.err) == 1);
    CHECK(render.err.find("weave: warning: ") != std::string::npos);
    const auto bench = runWeave("bench --scenes " + dir +
                                "/colors.json --size 32x32 --spp 4 "
                                "--backends mask --shading-cost cheap --repeat 1 --warmup 0 "
                                "--rounds 2");
    INFO(bench.err);
    REQUIRE(bench.status == 0);
    CHECK(count(bench.err) == 1);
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
    const std::string wheel = R"({"type": "wheel", "center": [8, 8], "radius_out": 6, "spokes": 4,
        "duty": 0.5, "turns_per_shutter": 1, "color": [1, 1, 1]})";
    std::ofstream(dir + "/shutter.json")
        << R"({"camera": {"type": "pixel"}, "shutter": [1, 0], "objects": [)" + wheel + "]}";
    std::ofstream(dir + "/aperture.json")
        << R"({"camera": {"type": "perspective", "eye": [0, 0, 5], "target": [0, 0, 0],
              "aperture": -0.1}, "objects": [)" +
               wheel + "]}";
    std::ofstream(dir + "/badwheel.json")
        << R"({"camera": {"type": "pixel"}, "objects": [{"type": "wheel", "center": [8, 8],
              "radius_out": 6, "spokes": 4, "duty": 2, "turns_per_shutter": 1, "color": [1, 1, 1]}]})";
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
        {"render --scene " + dir + "/shutter.json" + out,
         "shutter: closes (0) before it opens (1)"},
        {"render --scene " + dir + "/aperture.json" + out, "camera.aperture"},
        {"render --scene " + dir + "/badwheel.json" + out, "objects[0].duty"},
        {"render --scene wheel --backend mask" + out, "backend mask cannot render it"},
        {"render --scene wheel --pattern il-4x4-16" + out, "has no t dimension"},
        {"render --scene triangles --mask-resolve later" + out, "--mask-resolve: 'later'"},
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
                            "--shading-cost cheap --repeat 1 --warmup 0 --csv " +
                            dir + "/b.csv");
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

TEST_CASE("render --pattern random: mask by default, the seed in the JSON, bit-identical reruns") {
    const std::string dir = freshTempDir("random");
    const auto run = [&](const std::string& seed, const std::string& file) {
        return runWeave("render --scene triangles --size 40x32 --pattern random --spp 8 --seed " +
                        seed + " --filter tent --validate --json -o " + dir + "/" + file);
    };
    const auto r = run("7", "a.exr");
    INFO(r.err);
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["backend"] == "mask");
    CHECK(j["pattern"] == "random");
    CHECK(j["seed"] == 7);
    CHECK(j["spp"] == 8);
    CHECK(j["validation_messages"] == 0);
    REQUIRE(run("7", "b.exr").status == 0);
    REQUIRE(run("8", "c.exr").status == 0);
    const auto pixels = [&](const std::string& file) {
        const weave::io::Image image = weave::io::readExr(dir + "/" + file);
        std::vector<float> v;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) v.push_back(image.at(x, y).r);
        return v;
    };
    CHECK(pixels("a.exr") == pixels("b.exr")); // same seed: the same image, bit for bit
    CHECK(pixels("a.exr") != pixels("c.exr"));

    const auto plan =
        runWeave("plan --scene triangles --size 40x32 --pattern random --spp 16 --seed 3");
    INFO(plan.err);
    REQUIRE(plan.status == 0);
    const auto p = nlohmann::json::parse(plan.out);
    CHECK(p["pattern"] == "random");
    CHECK(p["seed"] == 3);
    CHECK(p["sample_buffer"]["layers"] == 16);
    CHECK(p["sample_buffer"]["width"] == 40);
    std::filesystem::remove_all(dir);
}

TEST_CASE("render --pattern random with another backend names it and says random needs mask") {
    const std::string dir = freshTempDir("badrandom");
    const std::string out = " -o " + dir + "/x.png";
    for (const std::string backend : {"grids", "ssaa"}) {
        const auto r =
            runWeave("render --scene triangles --pattern random --backend " + backend + out);
        INFO(backend << ": " << r.err);
        CHECK(r.status != 0);
        CHECK_THAT(r.err, Catch::Contains("backend " + backend) &&
                              Catch::Contains("random needs --backend mask"));
        CHECK_FALSE(std::filesystem::exists(dir + "/x.png"));
    }
    const auto seed = runWeave("render --scene triangles --pattern random --seed -1" + out);
    CHECK(seed.status != 0);
    CHECK_THAT(seed.err, Catch::Contains("--seed"));
    const auto spp = runWeave("render --scene triangles --pattern random --spp 2000" + out);
    CHECK(spp.status != 0);
    CHECK_THAT(spp.err, Catch::Contains("--spp"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("render a volume: --planes and --framebuffer in the plan, bad volume input named") {
    const std::string dir = freshTempDir("volume");
    const auto plan =
        runWeave("plan --scene marschner-lobb --size 32x32 --planes 40 --framebuffer rgba8");
    INFO(plan.err);
    REQUIRE(plan.status == 0);
    const auto j = nlohmann::json::parse(plan.out);
    CHECK(j["volume"]["planes"] == 40);
    CHECK(j["volume"]["framebuffer"] == "rgba8");
    CHECK(j["pattern"] == "il-4x4-1-xys"); // the default table of a volume scene

    std::ofstream(dir + "/v.raw", std::ios::binary) << std::string(8, '\x40');
    const auto volumeScene = [&](const std::string& name, const std::string& object) {
        std::ofstream(dir + "/" + name)
            << R"({"camera": {"type": "perspective", "eye": [0, -4, 0], "target": [0, 0, 0], "up": [0, 0, 1]},
                  "objects": [)"
            << object << "]}";
        return dir + "/" + name;
    };
    const std::string tf =
        R"("transfer": {"points": [{"value": 0, "color": [1, 1, 1], "opacity": 0.5}]})";
    const std::string dims = volumeScene(
        "dims.json",
        R"({"type": "volume", "source": {"file": "v.raw", "dims": [2, 2, 3], "type": "uint8"}, )" +
            tf + "}");
    const std::string key =
        volumeScene("key.json", R"({"type": "volume", "source": "marschner-lobb",
                        "transfer": {"points": [{"value": 0, "colour": [1, 1, 1], "opacity": 0.5}]}})");
    const std::string order = volumeScene(
        "order.json", R"({"type": "volume", "source": "marschner-lobb", "transfer": {"points": [
            {"value": 0.5, "color": [1, 1, 1], "opacity": 0.5}, {"value": 0.2, "color": [1, 1, 1], "opacity": 0.5}]}})");
    const std::string out = " --size 16x16 -o " + dir + "/x.png";
    struct Case {
        std::string arguments;
        std::string expected;
    };
    const Case cases[] = {
        {"render --scene marschner-lobb --planes 0" + out, "--planes: 0"},
        {"render --scene marschner-lobb --framebuffer rgba4" + out,
         "--framebuffer: unknown framebuffer format \"rgba4\""},
        {"render --scene " + dims + out, "dims 2x2x3 of uint8 need 12 bytes, the file has 8"},
        {"render --scene " + key + out, "objects[0].transfer.points[0].colour: unknown key"},
        {"render --scene " + order + out, "points[1].value: values must increase strictly"},
        {"render --scene marschner-lobb --pattern il-4x4-4" + out, "slice"},
        {"render --scene marschner-lobb --backend mask" + out, "volume"},
    };
    for (const Case& c : cases) {
        INFO(c.arguments);
        const auto r = runWeave(c.arguments);
        CHECK(r.status != 0);
        CHECK_THAT(r.err, Catch::Contains(c.expected));
        CHECK(r.err.find('\n') == r.err.size() - 1); // one line
        CHECK_FALSE(std::filesystem::exists(dir + "/x.png"));
    }
    std::filesystem::remove_all(dir);
}
