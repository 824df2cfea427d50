#include "training_set.hpp"

#include <cmath>

#include "weave/compare/metrics.hpp"
#include "weave/compare/sweep.hpp"

namespace weave::optimize {

namespace {

// Every training scene loads and is flat, before any reference renders.
void checkScenes(const OptimizeOptions& options) {
    for (const std::string& scene : options.train) {
        const compare::SceneKind kind =
            compare::loadSceneKind(scene, options.width, options.height);
        if (kind != compare::SceneKind::Flat)
            throw OptimizeError("training scene '" + scene + "' is a " + compare::toString(kind) +
                                " scene: tables are optimised on flat scenes (xy samples "
                                "through mask)");
    }
}

compare::Reference referenceOf(const vulkan::Context& ctx, const std::string& scene,
                               const OptimizeOptions& options, const compare::ReferenceLog& log) {
    return compare::makeReference(scene, options.width, options.height, resolve::Filter{},
                                  options.reference, options.context, log, &ctx);
}

} // namespace

void prepareReferences(const vulkan::Context& ctx, const OptimizeOptions& options,
                       const compare::ReferenceLog& log) {
    validate(options);
    checkScenes(options);
    for (const std::string& scene : options.train) referenceOf(ctx, scene, options, log);
}

TrainingSet::TrainingSet(const vulkan::Context& ctx, const sp::InterleavedTable& start,
                         const OptimizeOptions& options, const compare::ReferenceLog& log)
    : scenes_(options.train) {
    checkScenes(options);
    const resolve::Filter box{};
    for (const std::string& scene : scenes_) {
        references_.push_back(referenceOf(ctx, scene, options, log));
        render::RenderRequest request;
        request.scene = scene;
        request.settings.width = options.width;
        request.settings.height = options.height;
        request.settings.filter = box;
        request.backendName = "mask";
        request.table = render::TableRequest::of(start);
        sessions_.push_back(std::make_unique<render::RenderSession>(ctx, request));
    }
}

std::vector<SceneScore> TrainingSet::score(const sp::InterleavedTable& table) {
    std::vector<SceneScore> scores;
    for (std::size_t i = 0; i < sessions_.size(); ++i) {
        sessions_[i]->setTable(table);
        const render::FrameResult frame = sessions_[i]->renderFrame();
        const io::Image& reference = references_[i].image;
        SceneScore s{scenes_[i], compare::rmse(frame.image, reference),
                     compare::lowpassRmse(frame.image, reference),
                     compare::peakToMedian(compare::errorSpectrum(frame.image, reference))};
        if (!std::isfinite(s.rmse) || !std::isfinite(s.lowpassRmse) || !std::isfinite(s.peakRatio))
            throw OptimizeError("training scene '" + scenes_[i] + "': table " + table.name +
                                " scores a non-finite error (" + std::to_string(frame.nanSamples) +
                                " NaN samples)");
        scores.push_back(s);
    }
    return scores;
}

Evaluation evaluate(std::vector<SceneScore> scores, const std::vector<SceneScore>& baseline,
                    const OptimizeOptions& options) {
    Evaluation e;
    double logRmse = 0, logLowpass = 0, logPeak = 0;
    const auto ratio = [](double value, double base) {
        // An error of 0 against 0 is no change; against a positive base it is the best there is.
        if (base == 0) return value == 0 ? 0.0 : std::log(value / 1e-300);
        return std::log(std::max(value, 1e-300) / base);
    };
    for (std::size_t i = 0; i < scores.size(); ++i) {
        logRmse += ratio(scores[i].rmse, baseline[i].rmse);
        logLowpass += ratio(scores[i].lowpassRmse, baseline[i].lowpassRmse);
        logPeak += ratio(scores[i].peakRatio, baseline[i].peakRatio);
    }
    const double n = double(scores.size());
    e.rmseRatio = std::exp(logRmse / n);
    e.lowpassRatio = std::exp(logLowpass / n);
    e.peakRatio = std::exp(logPeak / n);
    e.objective = logLowpass / n + options.peakWeight * logPeak / n;
    e.feasible = e.rmseRatio <= 1 + options.rmseBound;
    e.scores = std::move(scores);
    return e;
}

} // namespace weave::optimize
