#include "weave/optimize/pattern_optimize.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "training_set.hpp"
#include "weave/render/table_request.hpp"
#include "weave/samplepatterns/table_io.hpp"

namespace weave::optimize {

std::string defaultStartTable(int tileWidth, int tileHeight, int spp, int subPixelBits) {
    const std::string tile = std::to_string(tileWidth) + "x" + std::to_string(tileHeight);
    const std::string shipped = "il-" + tile + "-" + std::to_string(spp);
    const std::vector<std::string> names = sp::shippedTableNames();
    if (subPixelBits == sp::kHardwareSubPixelBits &&
        std::find(names.begin(), names.end(), shipped) != names.end())
        return shipped;
    return "bluenoise:" + tile + ":" + std::to_string(spp) +
           ":bits=" + std::to_string(subPixelBits) + ":seed=2001";
}

void validate(const OptimizeOptions& o) {
    if (o.train.empty()) throw OptimizeError("--train: at least one training scene is needed");
    for (const auto& [flag, scenes] : {std::pair{"--train", &o.train}, {"--holdout", &o.holdout}})
        for (const std::string& scene : *scenes)
            if (scene.empty()) throw OptimizeError(std::string(flag) + ": an empty scene name");
    std::set<std::string> seen;
    for (const std::string& scene : o.train)
        if (!seen.insert(scene).second)
            throw OptimizeError("--train: scene '" + scene + "' is given twice");
    std::set<std::string> held;
    for (const std::string& scene : o.holdout) {
        if (seen.count(scene))
            throw OptimizeError("--holdout: scene '" + scene +
                                "' is also a training scene: a "
                                "table is judged on scenes it was not tuned to");
        if (!held.insert(scene).second)
            throw OptimizeError("--holdout: scene '" + scene + "' is given twice");
    }
    if (o.budget < 1)
        throw OptimizeError("--budget: " + std::to_string(o.budget) +
                            " must be at least 1 candidate evaluation");
    for (const int side : {o.width, o.height})
        if (side < 16 || side > 4096)
            throw OptimizeError("--size: " + std::to_string(o.width) + "x" +
                                std::to_string(o.height) + " must be between 16 and 4096 a side");
    const auto nonNegative = [](const char* flag, double value) {
        if (!(value >= 0) || !std::isfinite(value))
            throw OptimizeError(std::string(flag) + ": " + std::to_string(value) +
                                " must be a finite number >= 0");
    };
    nonNegative("--temperature", o.temperature);
    nonNegative("--rmse-bound", o.rmseBound);
    nonNegative("--peak-weight", o.peakWeight);
    try {
        compare::validate(o.reference);
    } catch (const std::invalid_argument& e) {
        throw OptimizeError(e.what());
    }
}

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

nlohmann::json scoresJson(const Evaluation& e) {
    nlohmann::json scenes = nlohmann::json::array();
    for (const SceneScore& s : e.scores)
        scenes.push_back({{"scene", s.scene},
                          {"rmse", s.rmse},
                          {"lowpass_rmse", s.lowpassRmse},
                          {"peak_ratio", s.peakRatio}});
    return {{"lowpass_ratio", e.lowpassRatio},
            {"rmse_ratio", e.rmseRatio},
            {"peak_ratio", e.peakRatio},
            {"scenes", scenes}};
}

// What the table records of how it was made: enough to run the search again, and nothing
// that differs between two runs (no times, no host).
sp::GeneratorRecord provenance(const sp::InterleavedTable& start, const OptimizeOptions& o,
                               const OptimizeResult& r) {
    sp::GeneratorRecord record;
    record.method = "optimized";
    record.seed = o.seed;
    record.parameters = {
        {"start", start.name},
        {"start_generator",
         {{"method", start.generator.method},
          {"seed", start.generator.seed},
          {"parameters", start.generator.parameters}}},
        {"train", o.train},
        {"size", std::to_string(o.width) + "x" + std::to_string(o.height)},
        {"filter", "box"},
        {"backend", "mask"},
        {"objective", {{"lowpass_weight", 1.0}, {"peak_weight", o.peakWeight}}},
        {"rmse_bound", o.rmseBound},
        {"budget", o.budget},
        {"temperature", o.temperature},
        {"stratified", o.stratified},
        {"reference_spp", o.reference.spp},
        {"evaluations", r.evaluations},
        {"accepted", r.accepted},
        {"train_result", scoresJson(r.bestScores)},
        {"history", r.history},
    };
    return record;
}

} // namespace

namespace {

// What is checked before a context is made.
void checkStart(const sp::InterleavedTable& start, const OptimizeOptions& options) {
    validate(options);
    render::checkRenderable(start, "--init " + start.name);
    if (!start.dims.onlyXY())
        throw OptimizeError("--init: table " + start.name + " has dims " + start.dims.shortName() +
                            "; optimize takes xy tables");
    MoveGenerator(start, options.stratified);
}

} // namespace

OptimizeResult optimizeTable(const sp::InterleavedTable& start, const OptimizeOptions& options,
                             const ProgressCallback& progress, const compare::ReferenceLog& log) {
    checkStart(start, options);
    const vulkan::Context ctx(options.context);
    return optimizeTable(ctx, start, options, progress, log);
}

OptimizeResult optimizeTable(const vulkan::Context& ctx, const sp::InterleavedTable& start,
                             const OptimizeOptions& options, const ProgressCallback& progress,
                             const compare::ReferenceLog& log) {
    checkStart(start, options);
    MoveGenerator moves(start, options.stratified);
    const Clock::time_point setupStart = Clock::now();
    TrainingSet training(ctx, start, options, log);
    OptimizeResult result;
    result.start = start;
    const std::vector<SceneScore> baseline = training.score(start);
    result.startScores = evaluate(baseline, baseline, options);
    result.setupSeconds = since(setupStart);

    const Clock::time_point searchStart = Clock::now();
    Rng rng(options.seed);
    sp::InterleavedTable current = start;
    sp::InterleavedTable best = start;
    Progress p;
    p.budget = options.budget;
    p.current = p.best = result.startScores;
    p.history.push_back(1.0);
    for (int i = 0; i < options.budget; ++i) {
        const Move move = moves.propose(rng);
        sp::InterleavedTable candidate = current;
        candidate.samples[move.sample].pos = moves.position(move.to);
        Evaluation e = evaluate(training.score(candidate), baseline, options);
        const double temperature = options.temperature * (1.0 - double(i) / double(options.budget));
        const double worse = e.objective - p.current.objective;
        const bool accept =
            e.feasible &&
            (worse <= 0 || (temperature > 0 && rng.uniform() < std::exp(-worse / temperature)));
        if (accept) {
            moves.apply(current, move);
            ++p.accepted;
            if (e.objective < p.best.objective) {
                best = current;
                p.best = e;
            }
            p.current = std::move(e);
        }
        p.evaluations = i + 1;
        // The best's ratio at every tenth of the budget (and at the end).
        if ((i + 1) * 10 / options.budget != i * 10 / options.budget || i + 1 == options.budget)
            p.history.push_back(std::exp(p.best.objective));
        p.seconds = since(searchStart);
        if (progress) progress(p);
    }
    result.seconds = since(searchStart);
    result.evaluations = p.evaluations;
    result.accepted = p.accepted;
    result.bestScores = p.best;
    result.history = p.history;
    result.table = canonicalOrder(best);
    result.table.generator = provenance(start, options, result);
    sp::validate(result.table, "the optimised table");
    return result;
}

} // namespace weave::optimize
