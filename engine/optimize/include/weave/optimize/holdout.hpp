// The honest half of pattern optimisation: the optimised table judged on scenes it was not
// tuned to, by compare's own study (study.hpp, summary.hpp): the held-out scenes swept with
// the optimised table, the table it started from and other tables, against the Accumulation
// Buffer at equal spp, written as the study's report (results.csv, summary.csv, index.html),
// so that `weave compare --scenes ... --tables ...` reruns exactly this.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "weave/compare/study.hpp"
#include "weave/compare/summary.hpp"
#include "weave/optimize/pattern_optimize.hpp"

namespace weave::optimize {

struct HoldoutOptions {
    std::filesystem::path tableFile; // where the optimised table was written
    std::vector<std::string> others; // more tables to judge beside it (names, files, specs)
    std::filesystem::path reportDir; // the study's output folder
    bool plot = true;                // the report's plots (python3 with matplotlib)
};

// The optimised table against its start on one held-out scene.
struct HoldoutScene {
    std::string scene;
    double lowpassRatio = 0; // optimised / start, low-pass RMSE
    double rmseRatio = 0;
    double peakRatio = 0;
};

struct HoldoutResult {
    std::vector<HoldoutScene> scenes;
    double lowpassRatio = 0; // geometric means over the scenes of the ratios above
    double rmseRatio = 0;
    double peakRatio = 0;
    std::vector<compare::SummaryRow> summary; // the study's, over the held-out scenes
    std::string command;                      // the `weave compare` that reruns the study
};

// The other tables a designer compares an optimised table with by default: every shipped xy
// table of its spp at the hardware's precision but the start and the accumulation buffer
// (which is the baseline anyway).
std::vector<std::string> defaultHoldoutTables(const sp::InterleavedTable& start);

// Runs the study on options.holdout (OptimizeError when it is empty) at the training size,
// through mask, box filter, one seed, reusing the options' reference cache.
HoldoutResult judgeOnHoldout(const OptimizeResult& result, const OptimizeOptions& options,
                             const HoldoutOptions& holdout,
                             const compare::StudyProgress& progress = {},
                             const compare::ReferenceLog& log = {});

} // namespace weave::optimize
