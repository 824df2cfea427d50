// weave bench --temporal: what the temporal resolve (render::GpuTemporal) adds to a frame.
// Each configuration of the bench matrix (scene x size x backend x spp x shading cost; the
// default table per spp) renders in a session of its own whose every frame also records the
// temporal pass of each requested mode, one after the other, between timestamps of their own
// in the frame's command buffer: the frame's GPU time (its own timestamps, as in the bench)
// and each pass's, medians over the repeat frames, and their ratio, all from one run.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "weave/measure/bench.hpp"
#include "weave/temporal/temporal.hpp"

namespace weave::measure {

struct TemporalBenchRow {
    std::string scene;
    std::string backend;
    std::string pattern;
    int spp = 0;
    std::string shadingCost;
    int width = 0;
    int height = 0;
    std::string temporal;  // the mode's label: none, mean16, ema0.1
    double frameMs = 0;    // the frame without the pass (GPU, median)
    double temporalMs = 0; // the pass (GPU, median)
    double share = 0;      // temporalMs / frameMs: what accumulation adds to the frame
    std::string device;
    // With validation on: the messages its context logged over the configuration (0 expected);
    // their summary in validationSummary.
    std::size_t validationMessages = 0;
    std::string validationSummary;
};

// The matrix of `request` (patterns and mask resolves are not used: the default table per
// spp) with `modes` accumulated. Throws what a render throws, temporal::TemporalError.
std::vector<TemporalBenchRow>
runTemporalBench(const BenchRequest& request, const std::vector<temporal::TemporalOptions>& modes,
                 const std::function<void(const TemporalBenchRow&)>& progress = {});

void writeTemporalBenchCsv(const std::vector<TemporalBenchRow>& rows, std::ostream& out);
void writeTemporalBenchTable(const std::vector<TemporalBenchRow>& rows, std::ostream& out);

} // namespace weave::measure
