// weave bench: the timing matrix of scenes x backends x spp x shading cost, every row
// also as a ratio against `ssaa` at the same scene, spp and shading cost, measured in the
// same run (machines here are shared and noisy: only side-by-side ratios mean much).
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "weave/render/renderer.hpp"

namespace weave::measure {

struct BenchRequest {
    std::vector<std::string> scenes{"fence"};
    std::vector<render::BackendKind> backends{render::BackendKind::Mask, render::BackendKind::Grids,
                                              render::BackendKind::Ssaa};
    std::vector<int> spp{4, 16};
    std::vector<render::ShadingCost> shadingCosts{render::ShadingCost::Cheap,
                                                  render::ShadingCost::Expensive};
    int width = 1024;
    int height = 1024;
    int repeat = 5; // timed frames per configuration and round
    int warmup = 1;
    // Rounds over the whole matrix; each round visits every configuration once, so that a
    // burst of load on the machine hits all of them alike. Medians are over all rounds.
    int rounds = 1;
    vulkan::ContextOptions context;
};

struct BenchRow {
    std::string scene;
    std::string backend;
    std::string pattern; // table name; ssaa "regular-SxxSy", msaa "msaa4-standard"
    int spp = 0;
    std::string shadingCost;
    int width = 0;
    int height = 0;
    double rasterMs = 0;
    double resolveMs = 0;
    double totalMs = 0; // GPU time from timestamps, median
    double totalMinMs = 0;
    double totalMaxMs = 0;
    double wallMs = 0;
    double ratioToSsaa = 0; // totalMs / ssaa's totalMs; 0 when ssaa was not in the matrix
    std::uint64_t samplesShaded = 0;
    std::string device;
};

// Runs the matrix (ssaa first within each group so every ratio has its baseline), calling
// `progress` after each configuration. Throws what renderScene throws.
std::vector<BenchRow> runBench(const BenchRequest& request,
                               const std::function<void(const BenchRow&)>& progress = {});

void writeBenchCsv(const std::vector<BenchRow>& rows, std::ostream& out);
// A short aligned text table: scene, backend, spp, cost, total ms, ratio.
void writeBenchTable(const std::vector<BenchRow>& rows, std::ostream& out);

} // namespace weave::measure
