// weave compare's flags for the sweep over frames (compare/temporal_sweep.hpp): --frames,
// --temporal, --variations, --temporal-window, --ema-alpha. Kept apart from the rest of
// compare's flags: they only fill SweepRequest's temporal fields.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "weave/compare/sweep.hpp"

namespace weave::cli {

struct TemporalFlags {
    std::vector<int> frames;
    std::vector<std::string> temporal;
    std::vector<std::string> variations;
    int window = 0;
    float alpha = 0.1f;
    std::string cameraPath; // --camera-path (compare_moving_camera.hpp); empty: a still camera
    int cameraCut = -1;     // --camera-cut
};

void addTemporalFlags(CLI::App& cmd, TemporalFlags& flags);
// Parses the names into `request` (UsageError naming the flag); the ranges are checked by
// compare::validate.
void applyTemporalFlags(const TemporalFlags& flags, compare::SweepRequest& request);
// The largest frame count (1 without --frames): the reference must judge spp x frames.
int largestFrames(const TemporalFlags& flags);

} // namespace weave::cli
