// `weave pattern optimize` (DESIGN.md section 6): designs the table itself. It starts from a
// table, moves one sample at a time on its lattice within its pixel (moves.hpp) and keeps the
// moves that lower a measured objective: the structured error of the training scenes'
// renders through `mask` against each scene's cached reference (compare/reference.hpp).
//
// Objective. For training scene i, with the start table's scores as the baseline:
//   f = mean_i ln(lowpass_i / lowpass0_i) + peakWeight mean_i ln(peak_i / peak0_i)
// (lowpass: low-pass RMSE, peak: the error spectrum's peak-to-median ratio, metrics.hpp), so
// every scene weighs the same whatever its error's size, and exp(f) is the geometric mean of
// the low-pass ratios to the start table when peakWeight is 0. A candidate whose geometric
// mean RMSE ratio to the start passes 1 + rmseBound is rejected whatever its f (the noise
// may not grow to buy structure).
//
// Search: simulated annealing over `budget` candidate evaluations. A worse candidate is
// accepted with probability exp(-(f - f_current) / T), T falling linearly from temperature
// to 0 (temperature 0: greedy); the best feasible table seen is the result. Every
// evaluation renders every training scene on one Vulkan context, each through its own mask
// session whose table is swapped in place (RenderSession::setTable): no pipeline, image or
// scene is rebuilt per candidate. Deterministic: the same options give the same table, bit
// for bit (moves.hpp's Rng; the renders are deterministic).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "weave/compare/reference.hpp"
#include "weave/optimize/moves.hpp"
#include "weave/resolve/filter.hpp"
#include "weave/samplepatterns/table.hpp"
#include "weave/vk/context.hpp"

namespace weave::optimize {

struct OptimizeOptions {
    std::vector<std::string> train;   // built-in names, scene JSON or glTF files; at least 1
    std::vector<std::string> holdout; // disjoint from train; judged after, never during
    int width = 256;                  // training renders
    int height = 256;
    int budget = 2000; // candidate evaluations, >= 1
    std::uint64_t seed = 1;
    bool stratified = false;             // keep every sample in its stratum (moves.hpp)
    double temperature = 0.002;          // T at the first evaluation, >= 0
    double rmseBound = 0.01;             // training geomean RMSE ratio <= 1 + rmseBound
    double peakWeight = 0.0;             // >= 0
    compare::ReferenceOptions reference; // spp, passes and the cache folder
    vulkan::ContextOptions context;
};

// The default start table for a tile, spp and precision: the shipped blue-noise table
// (il-WxH-S) where one is shipped at those bits, else bluenoise:WxH:S:bits=B:seed=2001, the
// generator the shipped tables come from.
std::string defaultStartTable(int tileWidth, int tileHeight, int spp, int subPixelBits);

// OptimizeError naming the option: no training scene, a scene named twice or in both sets,
// a budget below 1, a size outside [16, 4096], a negative temperature, bound or weight, a
// NaN, and the reference options (compare::validate).
void validate(const OptimizeOptions& options);

// One training scene's scores for a table.
struct SceneScore {
    std::string scene;
    double rmse = 0;
    double lowpassRmse = 0;
    double peakRatio = 0;
};

struct Evaluation {
    std::vector<SceneScore> scores;
    double objective = 0;    // f above (0 for the start table)
    double rmseRatio = 1;    // geometric mean of rmse / rmse0
    double lowpassRatio = 1; // geometric mean of lowpass / lowpass0
    double peakRatio = 1;    // geometric mean of peak / peak0
    bool feasible = true;    // rmseRatio <= 1 + rmseBound
};

struct Progress {
    int evaluations = 0;
    int budget = 0;
    int accepted = 0;
    double seconds = 0;
    Evaluation current;
    Evaluation best;
    std::vector<double> history; // the best objective's ratio exp(f) at each tenth of the budget
};

struct OptimizeResult {
    sp::InterleavedTable table; // the best, in canonical order, its provenance in generator
    sp::InterleavedTable start;
    Evaluation startScores; // ratios 1
    Evaluation bestScores;
    int evaluations = 0;
    int accepted = 0;
    double seconds = 0;          // the search alone (references and set-up excluded)
    double setupSeconds = 0;     // context, references, sessions
    std::vector<double> history; // as Progress::history, ending with the result's
};

// Makes (or finds in options.reference.cacheDir) the reference of every scene in
// options.train, as a search would, and nothing else: a scale-out job's first phase, so that
// the restarts that follow share them. OptimizeError for a scene that is not flat.
void prepareReferences(const vulkan::Context& ctx, const OptimizeOptions& options,
                       const compare::ReferenceLog& log = {});

using ProgressCallback = std::function<void(const Progress&)>;

// Runs the search on `start` (checkRenderable; xy only; stratified when asked) on a context of
// options.context. `progress` is called after every evaluation; `log` gets the references'
// messages.
OptimizeResult optimizeTable(const sp::InterleavedTable& start, const OptimizeOptions& options,
                             const ProgressCallback& progress = {},
                             const compare::ReferenceLog& log = {});
// The same on `ctx` (options.context is then used for nothing).
OptimizeResult optimizeTable(const vulkan::Context& ctx, const sp::InterleavedTable& start,
                             const OptimizeOptions& options, const ProgressCallback& progress = {},
                             const compare::ReferenceLog& log = {});

} // namespace weave::optimize
