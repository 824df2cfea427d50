// weave-demo's temporal mode (the a key): the selected pane resolves over frames through
// render::GpuTemporal, its --stats say the mode and the frames in its history, and the
// history starts again on a camera move and on a resize. Under Xvfb with validation.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "demo_run.hpp"
#include "weave/io/image.hpp"
#include "weave/io/image_io.hpp"

using namespace weave::demotest;

namespace {

struct TemporalRun {
    nlohmann::json stats;
    weave::io::Image right; // pane 2 as shown (the accumulated image under a temporal mode)
};

// A validated two-pane fence run (a perspective camera: the orbit works) pressing `keys`,
// one per frame; a space does nothing on this still scene (it says so and goes on).
TemporalRun temporalRun(const std::string& tag, int frames, const std::string& keys,
                        const std::string& extra = "") {
    const auto dir = tempDir(tag);
    const std::string prefix = (dir / "pane").string();
    const Run r = runDemo("--validate --frames " + std::to_string(frames) +
                              " --size 160x120 --scene fence --panes accum-1x1-4,il-4x4-4"
                              " --stats --pane-exr " +
                              prefix + " --keys '" + keys + "'" + extra,
                          Display::Xvfb);
    INFO(r.err);
    REQUIRE(r.status == 0); // also: no validation message
    TemporalRun run{nlohmann::json::parse(r.out), weave::io::readExr(prefix + "_1.exr")};
    std::filesystem::remove_all(dir);
    return run;
}

double maxDifference(const weave::io::Image& a, const weave::io::Image& b) {
    REQUIRE(a.pixelCount() == b.pixelCount());
    double worst = 0.0;
    for (std::size_t i = 0; i < a.pixelCount(); ++i)
        worst = std::max({worst, double(std::abs(a.data()[i].r - b.data()[i].r)),
                          double(std::abs(a.data()[i].g - b.data()[i].g)),
                          double(std::abs(a.data()[i].b - b.data()[i].b))});
    return worst;
}

} // namespace

TEST_CASE("a cycles the selected pane's temporal mode: none, mean16, ema0.1, none") {
    REQUIRE(haveXvfb());
    // Key i is pressed before frame i renders: '2' selects pane 2 at frame 0, the first 'a'
    // at frame 1, so mean's history holds frames 1 to 5; each later 'a' starts a new one.
    const TemporalRun none = temporalRun("t-none", 6, "2");
    const TemporalRun mean = temporalRun("t-mean", 6, "2a");
    const TemporalRun ema = temporalRun("t-ema", 6, "2aa");
    const TemporalRun back = temporalRun("t-back", 6, "2aaa");
    CHECK(none.stats["panes"][1]["temporal"] == "none");
    CHECK(none.stats["panes"][1]["temporal_frames"] == 0);
    CHECK(mean.stats["panes"][0]["temporal"] == "none"); // the keys change pane 2 only
    CHECK(mean.stats["panes"][1]["temporal"] == "mean16");
    CHECK(mean.stats["panes"][1]["temporal_frames"] == 5);
    CHECK(ema.stats["panes"][1]["temporal"] == "ema0.1");
    CHECK(ema.stats["panes"][1]["temporal_frames"] == 4);
    CHECK(back.stats["panes"][1]["temporal"] == "none");
    // A still scene and table: every frame is the same image, so the mean and the ema of it
    // are that image to fp32 rounding (the compensated sums of value / 16 times 16 / 5),
    // which also says the pane shows the history's output and not something else.
    double level = 0.0;
    for (std::size_t i = 0; i < none.right.pixelCount(); ++i)
        level += double(none.right.data()[i].g);
    CHECK(level > 0.01 * double(none.right.pixelCount())); // not blank
    CHECK(maxDifference(none.right, mean.right) < 1e-5);
    CHECK(maxDifference(none.right, ema.right) < 1e-5);
    CHECK(maxDifference(none.right, back.right) == 0.0);
}

TEST_CASE("the history starts again on a camera move and on a resize") {
    REQUIRE(haveXvfb());
    // 'r' (camera reset) at frame 4 of 8 sets the camera: frames 4 to 7 remain, one reset.
    const TemporalRun reset = temporalRun("t-r", 8, "2a  r");
    CHECK(reset.stats["panes"][1]["temporal"] == "mean16");
    CHECK(reset.stats["panes"][1]["temporal_frames"] == 4);
    CHECK(reset.stats["panes"][1]["temporal_resets"] == 1);
    // 'o' at frame 4 swings the camera every frame: each of frames 4 to 7 starts a history.
    const TemporalRun swing = temporalRun("t-o", 8, "2a  o");
    CHECK(swing.stats["animating"] == true);
    CHECK(swing.stats["panes"][1]["temporal_frames"] == 1);
    CHECK(swing.stats["panes"][1]["temporal_resets"] == 4);
    // A resize at frame 4 rebuilds the panes at the new size with their modes: frames 4 to 7.
    const TemporalRun resized = temporalRun("t-size", 8, "2a", " --events 4:resize=200x100");
    CHECK(resized.stats["width"] == 200);
    CHECK(resized.right.width() == 200);
    CHECK(resized.stats["panes"][1]["temporal"] == "mean16");
    CHECK(resized.stats["panes"][1]["temporal_frames"] == 4);
    CHECK(resized.stats["panes"][0]["temporal"] == "none");
}
