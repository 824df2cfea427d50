// weave compare --camera-path through the real binary: a tiny run's moving_camera.csv, and one
// clear line with a non-zero exit, and no file, for every kind of bad input.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "run_command.hpp"

using weave::test::freshTempDir;
using weave::test::runWeave;

namespace {

std::vector<std::vector<std::string>> readCsv(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::vector<std::string>> rows;
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> cells;
        std::stringstream s(line);
        for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
        rows.push_back(cells);
    }
    return rows;
}

} // namespace

TEST_CASE("compare --camera-path writes a row per frame and resolve") {
    const std::string dir = freshTempDir("compare-camera-path");
    const auto r = runWeave("compare --scene fence --size 32x32 --frames 3 --camera-path yaw:1 "
                            "--camera-cut 2 --reference-spp 128 --validate --out " +
                            dir);
    INFO(r.err);
    REQUIRE(r.status == 0);
    const auto rows = readCsv(dir + "/moving_camera.csv");
    REQUIRE(rows.size() == 1u + 3u * 3u);
    CHECK(rows[0][0] == "scene");
    CHECK(rows[0][8] == "rmse");
    CHECK(rows[1][1] == "il-4x4-4"); // the default table
    CHECK(rows[1][3] == "yaw:1");
    CHECK(rows[1][7] == "none");
    CHECK(rows[2][7] == "reproject-clamp");
    CHECK(rows[3][7] == "reproject");
    // Frame 0 and the cut's frame 2 have no history: every resolve is the frame.
    for (const int f : {0, 2}) {
        CHECK(rows[std::size_t(1 + 3 * f)][8] == rows[std::size_t(2 + 3 * f)][8]);
        CHECK(rows[std::size_t(1 + 3 * f)][8] == rows[std::size_t(3 + 3 * f)][8]);
    }
    CHECK(rows[4][8] != rows[6][8]); // frame 1 reprojected differs from the frame alone
    std::filesystem::remove_all(dir);
}

TEST_CASE("compare --camera-path rejects bad input with one line and writes no file") {
    const std::string dir = freshTempDir("compare-camera-path-bad");
    struct Case {
        std::string arguments;
        std::string message;
    };
    for (const Case& c : {
             Case{"--frames 4 --camera-path spin:1", "camera path 'spin:1'"},
             Case{"--frames 4 --camera-path yaw:fast", "the step 'fast'"},
             Case{"--frames 4 --camera-path yaw", "step per frame is missing"},
             Case{"--frames 2,4 --camera-path yaw:1", "--frames takes one frame count"},
             Case{"--camera-path yaw:1", "--frames takes one frame count"},
             Case{"--frames 4 --camera-path yaw:1 --camera-cut 4", "the cut at frame 4"},
             Case{"--frames 4 --camera-cut 2", "--camera-cut needs --camera-path"},
             Case{"--frames 4 --camera-path yaw:1 --temporal mean", "--temporal 'mean'"},
             Case{"--frames 4 --camera-path yaw:1 --spp 4", "--spp is not taken"},
             Case{"--frames 4 --camera-path yaw:1 --variations taa8", "variation taa8"},
             Case{"--frames 4 --camera-path yaw:1 --variations offset,static", "one variation"},
             Case{"--frames 4 --camera-path yaw:1 --reference-spp 100", "reference spp 100"},
             Case{"--frames 4 --camera-path yaw:1 --tables no-such-table", "no-such-table"},
         }) {
        INFO(c.arguments);
        const auto bad = runWeave("compare --scene fence --size 16x16 " + c.arguments + " --out " +
                                  dir + "/out");
        CHECK(bad.status != 0);
        CHECK_THAT(bad.err, Catch::Contains(c.message));
        CHECK(std::count(bad.err.begin(), bad.err.end(), '\n') == 1);
        CHECK_FALSE(std::filesystem::exists(dir + "/out/moving_camera.csv"));
    }
    const auto pixel = runWeave("compare --scene zoneplate --size 16x16 --frames 2 --camera-path "
                                "yaw:1 --out " +
                                dir + "/out");
    CHECK(pixel.status != 0);
    CHECK_THAT(pixel.err, Catch::Contains("pixel camera"));
    std::filesystem::remove_all(dir);
}
