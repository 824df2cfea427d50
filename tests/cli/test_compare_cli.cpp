// `weave compare` through the real binary on tiny sizes: the files of DESIGN.md section 7,
// and one clear line with a non-zero exit, and no results.csv, for every kind of bad input.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "weave/io/image_io.hpp"

using weave::test::freshTempDir;
using weave::test::runWeave;

namespace {

// A real sweep kept as small as it gets: 32x32, 4 spp, a 128-spp reference.
const std::string kTiny = "compare --scene triangles --size 32x32 --spp 4 --seeds 2 "
                          "--reference-spp 128 --repeat 1 --warmup 0 --validate ";

std::string firstLine(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    return line;
}

} // namespace

TEST_CASE("compare writes results.csv, results.json, the plot, index.html and the images") {
    const std::string dir = freshTempDir("compare");
    const auto r = runWeave(kTiny +
                            "--schemes accum,interleaved,random --backends mask,msaa "
                            "--out " +
                            dir + "/out");
    INFO(r.err);
    REQUIRE(r.status == 0);
    const std::string out = dir + "/out";
    const std::string header = firstLine(out + "/results.csv");
    for (const char* column : {"scene",
                               "scheme",
                               "pattern",
                               "backend",
                               "filter",
                               "spp",
                               "width",
                               "height",
                               "raster_ms",
                               "resolve_ms",
                               "total_ms",
                               "rmse",
                               "psnr",
                               "ssim",
                               "lowpass_rmse",
                               "modelled_samples_shaded",
                               "seeds",
                               "rmse_std",
                               "spectrum_peak_ratio",
                               "hw_primitives",
                               "hw_coverage_tests",
                               "hw_samples_shaded",
                               "hw_resolve_bytes",
                               "hw_table_bits"})
        CHECK_THAT(header, Catch::Contains(column));
    const auto j = nlohmann::json::parse(std::ifstream(out + "/results.json"));
    CHECK(j["rows"].size() == 4);       // accum, interleaved, random via mask; msaa's own pattern
    for (const auto& row : j["rows"]) { // 32x32 pixels, 4 samples each, whatever the pattern
        INFO(row["pattern"]);
        CHECK(row["hardware_cost"]["coverage_tests"] == 32 * 32 * 4);
        CHECK(row["hardware_cost"].contains("samples_shaded") == (row["backend"] == "mask"));
    }
    CHECK(j["validation_messages"] == 0);
    REQUIRE(j["references"].size() == 1);
    CHECK(j["references"][0].contains("rmse_estimate"));
    CHECK(j["references"][0].contains("converged"));
    for (const char* image :
         {"triangles_accum-1x1-4_mask_box_4.exr", "triangles_il-4x4-4_mask_box_4.exr",
          "triangles_random_mask_box_4.exr", "triangles_msaa4-standard_msaa_box_4.exr",
          "triangles_reference_box.exr"}) {
        INFO(image);
        CHECK(weave::io::readExr(out + "/images/" + image).width() == 32);
    }
    CHECK(std::filesystem::file_size(out + "/error_vs_time.png") > 1000);
    std::ifstream html(out + "/index.html");
    const std::string page{std::istreambuf_iterator<char>(html), {}};
    CHECK_THAT(page, Catch::Contains("error_vs_time.png"));
    CHECK_THAT(page, Catch::Contains("images/triangles_il-4x4-4_mask_box_4.png"));
    CHECK_THAT(page, Catch::Contains(".inset1.png"));
    CHECK(std::filesystem::exists(out + "/images/triangles_il-4x4-4_mask_box_4.inset1.png"));

    // Again: the reference comes from the cache, and the table is the same but for timings.
    const auto again = runWeave(kTiny +
                                "--schemes accum,interleaved,random --backends mask,msaa "
                                "--no-plot --out " +
                                out);
    INFO(again.err);
    REQUIRE(again.status == 0);
    CHECK_THAT(again.err, Catch::Contains("from the cache"));
    CHECK_FALSE(std::filesystem::exists(out + "/error_vs_time.png")); // not left from the last run
    std::filesystem::remove_all(dir);
}

TEST_CASE("compare rejects bad input with one line and writes no results") {
    const std::string dir = freshTempDir("compare-bad");
    const std::string out = " --out " + dir + "/out";
    struct Case {
        std::string arguments;
        std::string message;
    };
    for (const Case& c : {
             Case{"--schemes accum,stratified", "--schemes: unknown scheme 'stratified'"},
             Case{"--backends mask,fast", "--backends"},
             Case{"--filters box,blur", "--filters"},
             Case{"--spp 3", "accum-1x1-3"},
             Case{"--size 0x4", "--size"},
             Case{"--seeds 0", "--seeds"},
             Case{"--reference-spp 100", "--reference-spp"},
             Case{"--scene missing-scene.json", "missing-scene.json"},
             Case{"--scene marschner-lobb --planes 20,0", "--planes: 0"},
             Case{"--scene marschner-lobb --framebuffer rgba8,rgba9", "--framebuffer"},
             Case{"--scene marschner-lobb --spp 4", "must be 1"},
             Case{"--planes 20", "no volume"},
             Case{"--framebuffer rgba8", "no volume"},
             Case{"--scene wheel --spp 8", "accum-1x1-8-xyt"},
             Case{"--scene depth-of-field --spp 8", "accum-1x1-8-xy-lens is not shipped"},
             Case{"--scene soft-shadows --spp 2", "accum-1x1-2-xyl is not shipped"},
         }) {
        INFO(c.arguments);
        const std::string scene =
            c.arguments.find("--scene") == std::string::npos ? "--scene triangles " : "";
        const auto bad = runWeave("compare " + scene + c.arguments + " --no-plot" + out);
        CHECK(bad.status != 0);
        CHECK_THAT(bad.err, Catch::Contains(c.message));
        CHECK(std::count(bad.err.begin(), bad.err.end(), '\n') == 1);
        CHECK_FALSE(std::filesystem::exists(dir + "/out/results.csv"));
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("compare refuses an output folder it cannot write") {
    const std::string dir = freshTempDir("compare-unwritable");
    std::ofstream(dir + "/file") << "not a folder\n";
    const auto r =
        runWeave("compare --scene triangles --size 16x16 --no-plot --out " + dir + "/file/out");
    CHECK(r.status != 0);
    CHECK_THAT(r.err, Catch::Contains("--out"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("compare says how to go on when it cannot plot, before rendering anything") {
    const std::string dir = freshTempDir("compare-noplot");
    ::setenv("WEAVE_PYTHON", "/nonexistent/python3", 1);
    const auto r = runWeave("compare --scene triangles --size 16x16 --out " + dir + "/out");
    ::unsetenv("WEAVE_PYTHON");
    CHECK(r.status != 0);
    CHECK_THAT(r.err, Catch::Contains("/nonexistent/python3") && Catch::Contains("--no-plot"));
    CHECK_FALSE(std::filesystem::exists(dir + "/out/results.csv"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("compare sweeps a volume over planes and framebuffers, plotted against time") {
    const std::string dir = freshTempDir("compare-volume");
    const std::string out = dir + "/out";
    const auto r = runWeave("compare --scene marschner-lobb --size 24x24 --planes 8,16 "
                            "--framebuffer rgba8 --repeat 1 --warmup 0 --validate --out " +
                            out);
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(firstLine(out + "/results.csv"),
               Catch::Contains(",image,planes,framebuffer,frames,"));
    const auto j = nlohmann::json::parse(std::ifstream(out + "/results.json"));
    CHECK(j["validation_messages"] == 0);
    REQUIRE(j["rows"].size() == 4); // accum and interleaved through grids, at 8 and 16 planes
    for (const auto& row : j["rows"]) {
        CHECK(row["framebuffer"] == "rgba8");
        CHECK((row["planes"] == 8 || row["planes"] == 16));
    }
    CHECK(j["options"]["scene_kind"] == "volume");
    REQUIRE(j["references"].size() == 2); // one per table: the rays it casts
    CHECK(j["references"][0]["method"] == "volume-rays");
    CHECK(j["skipped"].size() == 2); // random, at each plane count
    CHECK(std::filesystem::exists(out +
                                  "/images/marschner-lobb_il-4x4-1-xys_grids_box_1_16p_rgba8.exr"));
    CHECK(std::filesystem::file_size(out + "/error_vs_time.png") > 1000);
    std::filesystem::remove_all(dir);
}
