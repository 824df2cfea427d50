// weave-demo as a user runs it: --help, bad input, and a few validated frames in an Xvfb
// window whose screenshot must show each pane's own image in its strip.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "demo_run.hpp"
#include "weave/io/image.hpp"
#include "weave/io/image_io.hpp"

using namespace weave::demotest;

TEST_CASE("--help lists the flags and exits 0") {
    const Run r = runDemo("--help", Display::AsIs);
    CHECK(r.status == 0);
    for (const char* flag : {"--scene", "--panes", "--frames", "--screenshot", "--validate"})
        CHECK(r.out.find(flag) != std::string::npos);
}

TEST_CASE("bad flags are one line and exit 2, before any window opens") {
    const Run one = runDemo("--panes il-4x4-4", Display::AsIs); // a split screen needs two panes
    CHECK(one.status == 2);
    CHECK(one.err.find("--panes") != std::string::npos);
    CHECK(std::count(one.err.begin(), one.err.end(), '\n') == 1);
    const Run shot = runDemo("--screenshot /tmp/x.png", Display::AsIs); // without --frames
    CHECK(shot.status == 2);
    CHECK(shot.err.find("--frames") != std::string::npos);
}

TEST_CASE("a bad scene fails cleanly with a message naming it") {
    REQUIRE(haveXvfb()); // CI installs xvfb through tools/setup
    const Run r = runDemo("--validate --frames 2 --scene /nonexistent/scene.json", Display::Xvfb);
    CHECK(r.status == 1);
    CHECK(r.err.find("/nonexistent/scene.json") != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
}

TEST_CASE("no display is a one-line error, not a crash") {
    const Run r = runDemo("--frames 1", Display::None);
    CHECK(r.status == 1);
    CHECK(r.err.find("display") != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
}

TEST_CASE("validated frames in a window: the screenshot shows each pane's image in its strip") {
    REQUIRE(haveXvfb()); // CI installs xvfb through tools/setup
    const auto dir = tempDir("shot");
    const std::string shotPath = (dir / "shot.png").string();
    const std::string exrPrefix = (dir / "pane").string();
    constexpr int W = 320, H = 240;
    const Run r =
        runDemo("--validate --frames 3 --size " + std::to_string(W) + "x" + std::to_string(H) +
                    " --scene fence --panes accum-1x1-4,il-4x4-4 --screenshot " + shotPath +
                    " --pane-exr " + exrPrefix,
                Display::Xvfb);
    INFO(r.err);
    REQUIRE(r.status == 0);
    const Rgb8 shot = readPng(shotPath);
    REQUIRE(shot.width == W);
    REQUIRE(shot.height == H);
    const weave::io::Image accum = weave::io::readExr(exrPrefix + "_0.exr");
    const weave::io::Image interleaved = weave::io::readExr(exrPrefix + "_1.exr");
    checkTwoPaneScreenshot(shot, accum, interleaved);
    std::filesystem::remove_all(dir);
}

TEST_CASE("the keys change the selected pane only: s more samples, b next backend") {
    REQUIRE(haveXvfb());
    // --keys presses one key per frame: pane 1, more samples; pane 2, next backend.
    const Run r = runDemo("--validate --frames 5 --size 160x120 --scene triangles "
                          "--panes accum-1x1-4,il-4x4-4 --keys 1s2b --stats",
                          Display::Xvfb);
    INFO(r.err);
    REQUIRE(r.status == 0);
    const auto stats = nlohmann::json::parse(r.out);
    REQUIRE(stats["panes"].size() == 2);
    CHECK(stats["frames"] == 5);
    CHECK(stats["panes"][0]["pattern"] == "accum-1x1-8"); // the next shipped accum-1x1 count
    CHECK(stats["panes"][0]["backend"] == "mask");
    CHECK(stats["panes"][1]["pattern"] == "il-4x4-4");
    CHECK(stats["panes"][1]["backend"] == "grids"); // mask -> grids
}

TEST_CASE(
    "stats split the frame into CPU time, GPU waits and the HUD, with the device page shown") {
    REQUIRE(haveXvfb());
    const Run r = runDemo("--validate --frames 4 --size 160x120 --scene triangles "
                          "--panes accum-1x1-4,il-4x4-4 --keys d --stats",
                          Display::Xvfb);
    INFO(r.err);
    REQUIRE(r.status == 0); // 0 validation messages with the device page drawn
    const auto stats = nlohmann::json::parse(r.out);
    CHECK(stats["device_page"] == true);
    const double frame = stats["frame_ms_median"], cpu = stats["cpu_frame_ms_median"];
    const double wait = stats["gpu_wait_ms_median"], hud = stats["hud_ms_median"];
    // Per frame cpu = frame - waits - present and hud <= cpu, so the medians keep that order.
    CHECK(cpu >= 0.0);
    CHECK(cpu <= frame);
    CHECK(hud <= cpu);
    CHECK(wait > 0.0); // every pane waits for its own frame
    CHECK(wait <= frame);
}

TEST_CASE("the default panes follow the scene: xyt tables for motion, xys tables for a volume") {
    REQUIRE(haveXvfb());
    const Run wheel =
        runDemo("--validate --frames 1 --size 96x96 --scene wheel --stats", Display::Xvfb);
    INFO(wheel.err);
    REQUIRE(wheel.status == 0);
    const auto moving = nlohmann::json::parse(wheel.out);
    REQUIRE(moving["panes"].size() == 2);
    CHECK(moving["panes"][0]["pattern"] == "accum-1x1-16-xyt");
    CHECK(moving["panes"][1]["pattern"] == "il-2x2-16-xyt");
    CHECK(moving["panes"][1]["backend"] == "grids");

    const Run volume =
        runDemo("--validate --frames 1 --size 64x64 --scene marschner-lobb --stats", Display::Xvfb);
    INFO(volume.err);
    REQUIRE(volume.status == 0);
    const auto slices = nlohmann::json::parse(volume.out);
    REQUIRE(slices["panes"].size() == 2);
    CHECK(slices["panes"][0]["pattern"] == "accum-1x1-1-xys");
    CHECK(slices["panes"][1]["pattern"] == "il-4x4-1-xys");
}

TEST_CASE("moving scenes advance over frames and space pauses them") {
    // Under --frames the clock steps 1/30 of a scene time unit per frame (deterministic), so
    // the wheel's pane after 2 and after 4 frames shows different shutters and differs; with
    // space pressed on the first frame the clock stands and the panes are identical.
    REQUIRE(haveXvfb());
    const auto dir = tempDir("clock");
    auto pane = [&](int frames, const std::string& keys) {
        const std::string prefix =
            (dir / ("wheel_" + std::to_string(frames) + "_" + std::to_string(keys.size())))
                .string();
        const Run r = runDemo("--validate --frames " + std::to_string(frames) +
                                  " --size 96x96 --scene wheel --stats --pane-exr " + prefix +
                                  (keys.empty() ? "" : " --keys '" + keys + "'"),
                              Display::Xvfb);
        INFO(r.err);
        REQUIRE(r.status == 0);
        const auto stats = nlohmann::json::parse(r.out);
        CHECK(stats["scene_moves"] == true);
        CHECK(stats["paused"] == !keys.empty());
        return std::make_pair(weave::io::readExr(prefix + "_1.exr"),
                              stats["scene_time"].get<double>());
    };
    const auto [two, twoTime] = pane(2, "");
    const auto [four, fourTime] = pane(4, "");
    CHECK(twoTime == Approx(1.0 / 30.0)); // frame i shows the shutter opening at i / 30
    CHECK(fourTime == Approx(3.0 / 30.0));
    double difference = 0.0;
    for (std::size_t i = 0; i < two.pixelCount(); ++i)
        difference += double(std::abs(two.data()[i].r - four.data()[i].r));
    CHECK(difference > 1.0); // the spokes turned by ~1 degree: many edge pixels change

    const auto [pausedTwo, pausedTwoTime] = pane(2, " ");
    const auto [pausedFour, pausedFourTime] = pane(4, " ");
    CHECK(pausedTwoTime == 0.0);
    CHECK(pausedFourTime == 0.0);
    bool same = pausedTwo.width() == pausedFour.width();
    for (std::size_t i = 0; same && i < pausedTwo.pixelCount(); ++i)
        same = pausedTwo.data()[i].r == pausedFour.data()[i].r &&
               pausedTwo.data()[i].g == pausedFour.data()[i].g;
    CHECK(same);
    std::filesystem::remove_all(dir);
}

TEST_CASE("a moving scene's screenshot shows this frame's panes, not the previous frame's") {
    // The panes reach the window on the GPU (each pane's frame encodes into its texture, the
    // window's frame blits it): the last frame's screenshot must match the panes' last images
    // and not those of the frame before, whose wheel stood 1/30 of a turn unit earlier.
    REQUIRE(haveXvfb());
    const auto dir = tempDir("fresh");
    constexpr int W = 320, H = 320;
    auto run = [&](int frames, bool shot) {
        const std::string prefix = (dir / ("pane" + std::to_string(frames))).string();
        const Run r =
            runDemo("--validate --frames " + std::to_string(frames) + " --size " +
                        std::to_string(W) + "x" + std::to_string(H) + " --scene wheel --pane-exr " +
                        prefix + (shot ? " --screenshot " + (dir / "shot.png").string() : ""),
                    Display::Xvfb);
        INFO(r.err);
        REQUIRE(r.status == 0); // 0 validation messages, synchronization checks included
        return std::make_pair(weave::io::readExr(prefix + "_0.exr"),
                              weave::io::readExr(prefix + "_1.exr"));
    };
    const auto [previousLeft, previousRight] = run(3, false);
    const auto [left, right] = run(4, true);
    const Rgb8 shot = readPng((dir / "shot.png").string());
    REQUIRE(shot.width == W);
    const int y0 = 28, y1 = 140; // below the labels, above the HUD
    CHECK(matchFraction(shot, left, 4, W / 2 - 4, y0, y1) > 0.99);
    CHECK(matchFraction(shot, right, W / 2 + 4, W - 4, y0, y1) > 0.99);
    // The frame before differs along the spokes' edges (on lavapipe 22.3 about a third of
    // these pixels): it must not pass for this frame.
    const double stale = matchFraction(shot, previousLeft, 4, W / 2 - 4, y0, y1);
    INFO("previous frame's left pane matches " << stale);
    CHECK(stale < 0.95);
    std::filesystem::remove_all(dir);
}

TEST_CASE("a pane takes a table file and renders it as the shipped table it copies") {
    REQUIRE(haveXvfb()); // CI installs xvfb through tools/setup
    const auto dir = tempDir("own-table");
    nlohmann::json table;
    {
        std::ifstream in(std::string(WEAVE_SOURCE_DIR) + "/samplepatterns/tables/il-4x4-4.json");
        in >> table;
    }
    table["name"] = "pane-copy";
    const std::string copy = (dir / "copy.json").string();
    std::ofstream(copy) << table.dump(2);
    std::ofstream(dir / "bad.json") << R"({"format": "weave-table", "version": 2})";

    const std::string exrPrefix = (dir / "pane").string();
    const Run r = runDemo("--validate --frames 2 --size 96x64 --scene fence --panes " + copy +
                              ",il-4x4-4 --pane-exr " + exrPrefix,
                          Display::Xvfb);
    INFO(r.err);
    REQUIRE(r.status == 0);
    const weave::io::Image file = weave::io::readExr(exrPrefix + "_0.exr");
    const weave::io::Image shipped = weave::io::readExr(exrPrefix + "_1.exr");
    REQUIRE(file.pixelCount() == shipped.pixelCount());
    CHECK(std::equal(file.data(), file.data() + file.pixelCount(), shipped.data(),
                     [](const weave::io::Rgba& a, const weave::io::Rgba& b) {
                         return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a;
                     }));

    // A file that is not a renderable table: one line naming it, exit 2, no window.
    const std::string bad = (dir / "bad.json").string();
    const Run refused = runDemo("--panes " + bad + ",il-4x4-4", Display::AsIs);
    CHECK(refused.status == 2);
    CHECK(refused.err.find(bad) != std::string::npos);
    CHECK(refused.err.find("unsupported version 2") != std::string::npos);
    CHECK(std::count(refused.err.begin(), refused.err.end(), '\n') == 1);
    std::filesystem::remove_all(dir);
}
