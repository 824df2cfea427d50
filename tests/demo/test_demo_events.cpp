// weave-demo --events: resizes and minimises applied through the windowing system during a
// scripted run, with the validation layer on. Plain Xvfb (CI's display) has no window
// manager: X applies a resize at once but ignores an iconify request, so the minimise runs
// under twm, which iconifies for real (unmaps the window and sets WM_STATE Iconic).
#include <algorithm>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "demo_run.hpp"
#include "weave/io/image.hpp"
#include "weave/io/image_io.hpp"

using namespace weave::demotest;

namespace {

// A validated two-pane fence run with `events`: its stats, after checking it exited 0 with
// no validation message, and that its screenshot (W x H) shows each pane in its strip.
nlohmann::json eventsRun(const std::string& tag, const std::string& events, int frames, int W,
                         int H, Display display) {
    const auto dir = tempDir(tag);
    const std::string shotPath = (dir / "shot.png").string();
    const std::string exrPrefix = (dir / "pane").string();
    const Run r = runDemo("--validate --frames " + std::to_string(frames) +
                              " --size 320x240 --scene fence --panes accum-1x1-4,il-4x4-4"
                              " --stats --events " +
                              events + " --screenshot " + shotPath + " --pane-exr " + exrPrefix,
                          display);
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(r.err.find("validation") == std::string::npos);
    const Rgb8 shot = readPng(shotPath);
    CHECK(shot.width == W);
    CHECK(shot.height == H);
    checkTwoPaneScreenshot(shot, weave::io::readExr(exrPrefix + "_0.exr"),
                           weave::io::readExr(exrPrefix + "_1.exr"));
    std::filesystem::remove_all(dir);
    return nlohmann::json::parse(r.out);
}

} // namespace

TEST_CASE("bad --events are one line naming the culprit, exit 2, before any window opens") {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"--frames 5 --events 3:resize=640", "'3:resize=640': the size '640' is not of the form"},
        {"--frames 5 --events 3:resize=640xabc", "'640xabc' is not of the form WxH"},
        {"--frames 5 --events 1:resize=0x360", "'0x360' must have both sides between 1 and 8192"},
        {"--frames 5 --events 1:resize=9000x100", "'9000x100' must have both sides between"},
        {"--frames 5 --events 1:late-resize=64x0", "'64x0' must have both sides between"},
        {"--frames 5 --events 5:minimise", "'5:minimise': frame 5 is past the last frame"},
        {"--frames 5 --events x:minimise", "the frame 'x' is not a whole number"},
        {"--frames 5 --events -1:minimise", "the frame '-1' is not a whole number"},
        {"--frames 5 --events 2:shrink", "unknown event 'shrink'"},
        {"--frames 5 --events 2", "'2': expected FRAME:resize=WxH"},
        {"--frames 5 --events 1:minimise,,3:restore", "empty event"},
        {"--frames 5 --events 3:minimise,1:restore", "'1:restore': comes after frame 3"},
        {"--frames 5 --events 1:restore", "'1:restore': the window is not minimised"},
        {"--frames 5 --events 1:minimise,2:minimise", "'2:minimise': the window is minimised"},
        {"--frames 5 --events 1:minimise,2:resize=64x64", "minimised (restore it first)"},
        {"--frames 5 --screenshot /tmp/x.png --events 1:minimise", "still minimised at the last"},
        {"--events 1:minimise", "--events needs --frames N"},
    };
    for (const auto& [arguments, message] : cases) {
        const Run r = runDemo(arguments, Display::AsIs);
        INFO(arguments << " -> " << r.err);
        CHECK(r.status == 2);
        CHECK(r.err.find("--events") != std::string::npos);
        CHECK(r.err.find(message) != std::string::npos);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    }
}

TEST_CASE("--help documents --events") {
    const Run r = runDemo("--help", Display::AsIs);
    CHECK(r.status == 0);
    CHECK(r.out.find("--events") != std::string::npos);
    CHECK(r.out.find("resize=") != std::string::npos);
}

TEST_CASE("a resize mid-run: the swapchain and panes follow, the screenshot has the new size") {
    REQUIRE(haveXvfb());
    // Frame 2 of 5 starts with glfwSetWindowSize(400, 200): X applies it at once without a
    // window manager, so frames 2 to 4 render at 400x200 into a recreated swapchain.
    const auto stats = eventsRun("resize", "2:resize=400x200", 5, 400, 200, Display::Xvfb);
    CHECK(stats["width"] == 400);
    CHECK(stats["height"] == 200);
    CHECK(stats["frames"] == 5);
    CHECK(stats["minimised_frames"] == 0);
    CHECK(stats["swapchain"]["recreated"].get<int>() >= 1);
    REQUIRE(stats["events"].size() == 1);
    CHECK(stats["events"][0]["event"] == "2:resize=400x200");
    CHECK(stats["events"][0]["took_effect"] == true);
}

TEST_CASE("a resize mid-frame: the stale swapchain is flagged by the surface and recreated") {
    REQUIRE(haveXvfb());
    // late-resize: after frame 2's size check, so frame 2 acquires and presents 320x240
    // images into a 400x200 window; Mesa's X11 surface answers that suboptimal (or out of
    // date), and frame 3 recreates the swapchain.
    const auto stats = eventsRun("late", "2:late-resize=400x200", 5, 400, 200, Display::Xvfb);
    CHECK(stats["width"] == 400);
    CHECK(stats["swapchain"]["recreated"].get<int>() >= 1);
    // Mesa 22.3.6's X11 surface flags the stale swapchain (suboptimal or out of date); Mesa
    // 25.0.7's flags nothing, and the demo's own size check on the next frame recreates it.
    const std::string driver = stats.value("driver", "");
    INFO("driver " << driver);
    if (driver.find("Mesa 22.3") != std::string::npos)
        CHECK(stats["swapchain"]["suboptimal"].get<int>() +
                  stats["swapchain"]["out_of_date"].get<int>() >=
              1);
    REQUIRE(stats["events"].size() == 1);
    CHECK(stats["events"][0]["event"] == "2:late-resize=400x200");
    CHECK(stats["events"][0]["took_effect"] == true);
}

TEST_CASE("without a window manager a minimise has no effect, and the run says so") {
    REQUIRE(haveXvfb());
    // XIconifyWindow only asks the window manager (a WM_CHANGE_STATE message to the root):
    // with none, the window stays mapped and every frame renders.
    const auto stats = eventsRun("nowm", "1:minimise,2:restore", 4, 320, 240, Display::Xvfb);
    CHECK(stats["frames"] == 4);
    CHECK(stats["minimised_frames"] == 0);
    REQUIRE(stats["events"].size() == 2);
    CHECK(stats["events"][0]["took_effect"] == false);
    CHECK(stats["events"][1]["took_effect"] == true); // not iconified: restored already
}

TEST_CASE("under a window manager: resize, minimise and restore, then a correct screenshot") {
    REQUIRE(haveXvfb());
    REQUIRE(haveTwm()); // tools/setup installs twm and x11-utils (xwininfo)
    // twm answers each request asynchronously; the demo waits for each (bounded) before the
    // frame goes on. Frames 4 and 5 pass minimised (not rendered), 6 to 7 render again.
    const auto stats =
        eventsRun("twm", "2:resize=400x200,4:minimise,6:restore", 8, 400, 200, Display::XvfbTwm);
    REQUIRE(stats["events"].size() == 3);
    for (const auto& e : stats["events"]) {
        INFO(e.dump());
        CHECK(e["took_effect"] == true);
    }
    CHECK(stats["minimised_frames"] == 2);
    CHECK(stats["frames"] == 6);
    CHECK(stats["width"] == 400);
    CHECK(stats["height"] == 200);
    CHECK(stats["swapchain"]["recreated"].get<int>() >= 1);
}
