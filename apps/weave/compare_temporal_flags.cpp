#include "compare_temporal_flags.hpp"

#include <algorithm>

#include "cli_util.hpp"

namespace weave::cli {

void addTemporalFlags(CLI::App& cmd, TemporalFlags& f) {
    cmd.add_option(
           "--frames", f.frames,
           "Over frames (flat scenes): score each scheme after these frame counts of a still "
           "scene (comma-separated, 1 to 1024, e.g. 1,2,4,8,16)")
        ->delimiter(',');
    cmd.add_option("--temporal", f.temporal,
                   "With --frames: temporal resolves none, mean (over the last N frames), ema "
                   "(exponential history) (comma-separated; default mean,ema)")
        ->delimiter(',');
    cmd.add_option("--variations", f.variations,
                   "With --frames: per-frame variation of the samples: static, offset (the table's "
                   "cell index offset per frame), sequence (a new table per frame), taa8, taa16 "
                   "(a 1x1 pattern jittered along Halton 2,3), reseed (random, a new seed per "
                   "frame) (comma-separated; default: every one a scheme takes)")
        ->delimiter(',');
    cmd.add_option("--temporal-window", f.window,
                   "mean's window N in frames (1 to 256; default the largest --frames)");
    cmd.add_option("--ema-alpha", f.alpha, "ema's weight of the newest frame, (0, 1]")
        ->capture_default_str();
    cmd.add_option("--camera-path", f.cameraPath,
                   "With --frames N: a moving camera, yaw:DEG (turn per frame) or truck:DIST "
                   "(sideways per frame), one flat perspective scene; each frame against its own "
                   "reference, the history reprojected (ema, with and without the clamp); "
                   "writes OUT/moving_camera.csv");
    cmd.add_option("--camera-cut", f.cameraCut,
                   "With --camera-path: a camera cut before this frame (the path jumps 40 "
                   "steps, the history resets)");
}

void applyTemporalFlags(const TemporalFlags& f, compare::SweepRequest& r) {
    r.frames = f.frames;
    r.temporalWindow = f.window;
    r.emaAlpha = f.alpha;
    r.temporal.clear();
    for (const std::string& name : f.temporal) {
        try {
            r.temporal.push_back(temporal::parseTemporalMode(name));
        } catch (const std::exception& e) {
            throw UsageError(std::string("--temporal: ") + e.what());
        }
    }
    r.variations.clear();
    for (const std::string& name : f.variations) {
        try {
            r.variations.push_back(temporal::parseVariation(name));
        } catch (const std::exception& e) {
            throw UsageError(std::string("--variations: ") + e.what());
        }
    }
}

int largestFrames(const TemporalFlags& f) {
    return f.frames.empty() ? 1 : std::max(1, *std::max_element(f.frames.begin(), f.frames.end()));
}

} // namespace weave::cli
