// weave pattern optimize's flags and the steps its in-process run and its scale-out
// (pattern_optimize_jobs.cpp: --emit-jobs, --references-only jobs, --collect) share.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "weave/optimize/pattern_optimize.hpp"
#include "weave/samplepatterns/table.hpp"

namespace weave::cli {

struct OptimizeFlags {
    std::string tile = "4x4";
    int spp = 4;
    int subPixelBits = sp::kHardwareSubPixelBits;
    std::vector<std::string> train;
    std::vector<std::string> holdout;
    std::vector<std::string> compareWith; // empty: optimize::defaultHoldoutTables
    std::string init;
    int budget = 2000;
    std::uint64_t seed = 1;
    bool stratified = false;
    std::string size = "256x256";
    double temperature = 0.002;
    double rmseBound = 0.01;
    double peakWeight = 0;
    int referenceSpp = 0; // 0: compare's automatic choice
    std::string cache;
    std::string report;
    std::string name;
    std::string output;
    bool noPlot = false;
    bool validate = false;
    std::string device;
    // Scale-out (pattern_optimize_jobs.cpp).
    std::string emitJobs;
    int restarts = 4;
    std::string collect;
    bool referencesOnly = false;
    bool asJob = false; // a job's line: LP_NUM_THREADS from the engine (job_threads.hpp)
};

// The library's options from the flags (UsageError naming the flag), the cache folder and
// the reference spp resolved as the run will use them.
optimize::OptimizeOptions toOptions(const OptimizeFlags& f);
// The start table: --init, or the shipped blue noise of the tile, spp and bits; UsageError
// when its layout is not the one the flags ask for.
sp::InterleavedTable startTable(const OptimizeFlags& f);
// Writes `table` to `path` through a temporary file and a rename: a reader sees all or nothing.
void writeTableAtomically(const sp::InterleavedTable& table, const std::filesystem::path& path);
// The held-out study of `result` (its table written at `tableFile`) with the flags' holdout
// options, and its summary on stdout.
void judgeAndPrint(const OptimizeFlags& f, const optimize::OptimizeOptions& o,
                   const optimize::OptimizeResult& result, const std::filesystem::path& tableFile);

void emitOptimizeJobs(const OptimizeFlags& f);
void collectOptimizeJobs(const std::string& dir);

} // namespace weave::cli
