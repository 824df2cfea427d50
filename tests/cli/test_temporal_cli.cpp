// `weave compare --frames ... --temporal ...` through the real binary: the rows per frame count
// with the temporal columns, the plot, and one clear line with a non-zero exit for bad input.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

using weave::test::freshTempDir;
using weave::test::runWeave;

namespace {

const std::string kTiny = "compare --scene triangles --size 32x32 --spp 4 --seeds 2 "
                          "--reference-spp 128 --repeat 1 --warmup 0 --validate ";

} // namespace

TEST_CASE("compare --frames gives rows per frame count, temporal mode and variation") {
    const std::string dir = freshTempDir("temporal-cli");
    const auto r = runWeave(kTiny +
                            "--schemes accum,interleaved --frames 1,2,4 --temporal none,mean,ema "
                            "--variations static,offset,taa8 --backends mask,ssaa --out " +
                            dir + "/out");
    INFO(r.err);
    REQUIRE(r.status == 0);
    const std::string out = dir + "/out";
    std::ifstream csv(out + "/results.csv");
    std::string header;
    std::getline(csv, header);
    for (const char* column :
         {"scene", "lowpass_rmse", "hw_table_bits", "framebuffer", "frames", "temporal",
          "temporal_parameter", "variation", "hw_accumulated_coverage_tests",
          "hw_accumulated_bytes", "hw_accumulated_table_bits"})
        CHECK_THAT(header, Catch::Contains(column));
    const auto j = nlohmann::json::parse(std::ifstream(out + "/results.json"));
    CHECK(j["validation_messages"] == 0);
    // accum: static, taa8; interleaved: static, offset; x 3 modes x 3 frame counts.
    CHECK(j["rows"].size() == 4 * 3 * 3);
    for (const auto& row : j["rows"]) {
        INFO(row.dump());
        // 32x32 pixels, 4 coverage tests each, every frame.
        CHECK(row["hw_accumulated"]["coverage_tests"] == 32 * 32 * 4 * row["frames"].get<int>());
        if (row["temporal"] == "mean")
            CHECK(row["temporal_parameter"] == "4"); // window: the largest --frames
    }
    // Not every variation fits every scheme, and ssaa has no table: skipped with the reason.
    bool offsetOnAccum = false, ssaa = false;
    for (const auto& s : j["skipped"]) {
        offsetOnAccum =
            offsetOnAccum || (s["scheme"] == "accum/offset" &&
                              s["reason"].get<std::string>().find("1x1") != std::string::npos);
        ssaa = ssaa || s["backend"] == "ssaa";
    }
    CHECK(offsetOnAccum);
    CHECK(ssaa);
    CHECK(std::filesystem::exists(out + "/error_vs_frames.png"));
    CHECK(
        std::filesystem::exists(out + "/images/triangles_il-4x4-4.offset.mean4.f4_mask_box_4.exr"));
    const auto options = j["options"];
    CHECK(options["frames"] == nlohmann::json({1, 2, 4}));
}

TEST_CASE("compare's temporal flags reject bad input with one line naming the flag") {
    const std::string dir = freshTempDir("temporal-cli-bad");
    const struct {
        std::string args, culprit;
    } cases[] = {
        {"--temporal mean", "--temporal: needs --frames"},
        {"--variations offset", "--variations: needs --frames"},
        {"--frames 0", "--frames: 0 must be between 1 and 1024"},
        {"--frames 1,2,2", "--frames: 2 is given twice"},
        {"--frames 1,4 --temporal taa", "--temporal: unknown temporal mode 'taa'"},
        {"--frames 1,4 --variations wobble", "--variations: unknown variation 'wobble'"},
        {"--frames 1,4 --temporal mean --temporal-window 300",
         "--temporal-window: temporal window 300"},
        {"--frames 1,4 --temporal ema --ema-alpha 0", "--ema-alpha: temporal alpha"},
        {"--frames 1,4 --temporal ema --ema-alpha nan", "--ema-alpha"},
        {"--frames 1,4 --scene wheel", "takes flat scenes"},
    };
    for (const auto& c : cases) {
        const std::string scene =
            c.args.find("--scene") == std::string::npos ? "--scene triangles " : "";
        const auto r = runWeave("compare " + scene + "--size 32x32 --no-plot " + c.args +
                                " --out " + dir + "/out");
        INFO(c.args << ": " << r.err);
        CHECK(r.status != 0);
        CHECK_THAT(r.err, Catch::Contains(c.culprit));
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') <= 1);
        CHECK(!std::filesystem::exists(dir + "/out/results.csv"));
    }
}

TEST_CASE("bench --temporal times each temporal pass inside the frame, as a share of it") {
    const std::string dir = freshTempDir("temporal-bench");
    const auto r =
        runWeave("bench --scenes triangles --backends mask,ssaa,msaa --spp 4 --shading-cost cheap "
                 "--size 64x64 --repeat 2 --warmup 0 --temporal none,mean,ema --validate --csv " +
                 dir + "/t.csv");
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, !Catch::Contains("validation message"));
    std::ifstream csv(dir + "/t.csv");
    std::string line;
    std::getline(csv, line);
    CHECK(line.rfind(
              "scene,backend,pattern,spp,shading_cost,width,height,temporal,frame_ms,temporal_ms,"
              "temporal_share",
              0) == 0);
    int rows = 0;
    while (std::getline(csv, line)) {
        ++rows;
        CHECK_THAT(line, Catch::Contains("64,64,")); // every row at the size asked for
    }
    CHECK(rows ==
          3 * 3); // mask, ssaa and msaa (its output in TRANSFER_DST), each with the three modes
    const auto bad =
        runWeave("bench --scenes triangles --size 64x64 --temporal mean --temporal-window 0");
    CHECK(bad.status != 0);
    CHECK_THAT(bad.err, Catch::Contains("--temporal: temporal window 0"));
}
