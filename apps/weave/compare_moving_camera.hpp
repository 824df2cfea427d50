// weave compare --camera-path: the temporal resolve under a moving camera
// (compare/moving_camera.hpp) for one flat scene with a perspective camera, each table of
// --tables (default il-4x4-4) under one variation, --frames N frames along the path;
// OUT/moving_camera.csv gets one row per table, frame and resolve (none, reproject-clamp,
// reproject).
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace weave::cli {

struct MovingCameraFlags {
    std::string scene;
    std::vector<std::string> tables;
    std::string size;
    std::vector<int> frames;             // exactly one count
    std::vector<std::string> variations; // at most one
    std::vector<std::string> temporal;   // empty or ema
    float alpha = 0.1f;
    int referenceSpp = 0; // 0: 1024
    std::string cameraPath;
    int cut = -1;
    std::string out;
    std::string device;
    bool validate = false;
};

// UsageError naming the flag for what the moving camera does not take (--scenes, --spp,
// --backends, --schemes, more than one frame count or variation, a mode other than ema);
// CompareError from the run.
void runMovingCameraCompare(const MovingCameraFlags& flags, const CLI::App& cmd);

} // namespace weave::cli
