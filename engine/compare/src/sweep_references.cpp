// The references of a sweep (sweep_run.hpp): one per filter (volumes: per filter and xys
// table), each of the scene kind's own sort, and whether each converged against its rows.
#include <algorithm>
#include <limits>

#include "render_cache.hpp"
#include "sweep_run.hpp"
#include "weave/compare/exact_reference.hpp"

namespace weave::compare {

namespace {

// `options`: request.reference, or the same without rendering (SweepScope); `ctx` null then.
Reference referenceFor(const SweepRequest& request, const ReferenceOptions& options, SceneKind kind,
                       const resolve::Filter& filter, const render::TableRequest& pattern,
                       const ReferenceLog& log, const vulkan::Context* ctx) {
    switch (kind) {
    case SceneKind::Moving:
        return makeWheelReference(request.scene, request.width, request.height, filter, options,
                                  log);
    case SceneKind::Volume:
        return makeVolumeReference(request.scene, request.width, request.height, filter,
                                   *pattern.table, options, log);
    case SceneKind::Lens:
    case SceneKind::Lit:
        return makeTableReference(request.scene, request.width, request.height, filter, options,
                                  request.context, log, ctx);
    case SceneKind::Flat:
        break;
    }
    return makeReference(request.scene, request.width, request.height, filter, options,
                         request.context, log, ctx);
}

} // namespace

SweepRun::FilterReferences SweepRun::runReferences(const FilterWork& w) {
    const resolve::Filter& filter = w.filter;
    const std::string on = " on " + sceneLabel(request_.scene);
    FilterReferences out{result_.references.size(), referenceIndex_, {}};
    for (const render::TableRequest& pattern : w.patterns) {
        const std::string name = pattern.hasTable() ? pattern.table->name : "";
        const std::string what = "reference " + filter.name() + (name.empty() ? "" : " " + name);
        const int index = referenceIndex_++;
        if (listing()) {
            addUnit({SweepUnit::Kind::Reference, index, what + on, 0, {}});
            continue;
        }
        if (otherUnit(Part::OneReference, index)) continue;
        announce(what);
        Reference reference;
        try {
            reference = referenceFor(request_, referenceOptions_, result_.kind, filter, pattern,
                                     log_, referenceOptions_.renderMissing ? &device() : nullptr);
        } catch (const ReferenceNotCached& e) {
            if (part_ != Part::Collect)
                throw CompareError(what + on + " (reference " + std::to_string(index) +
                                   ") has no result: " + e.what());
            addUnit({SweepUnit::Kind::Reference, index, what + on, index, e.what()});
            out.missing.push_back(true);
            result_.references.emplace_back().pattern = name;
            continue;
        }
        out.missing.push_back(false);
        if (part_ == Part::OneReference) {
            scope_->found = true;
            scope_->wasPresent = reference.fromCache;
            scope_->result = reference.cacheFile;
        }
        result_.validationMessages += reference.validationMessages;
        if (part_ == Part::Everything || part_ == Part::Collect) // one process writes it
            writeExrAtomically(reference.image,
                               outDir_ / "images" /
                                   referenceImageName(request_.scene, filter.name(), name));
        step(plan_.referenceSteps, what + (reference.fromCache ? " (from the cache)" : ""));
        result_.references.push_back(std::move(reference));
    }
    return out;
}

void SweepRun::checkReferences(const resolve::Filter& filter, std::size_t firstReference) {
    for (std::size_t i = firstReference; i < result_.references.size(); ++i) {
        const Reference& reference = result_.references[i];
        SweepResult::ReferenceCheck check;
        check.filter = filter.name();
        check.pattern = reference.pattern;
        check.estimate = reference.rmseEstimate;
        check.lowpassEstimate = reference.lowpassRmseEstimate;
        check.smallestRmse = check.smallestLowpassRmse = std::numeric_limits<double>::infinity();
        for (const SweepRow& row : result_.rows) {
            if (row.filter != check.filter) continue;
            if (!check.pattern.empty() && row.pattern != check.pattern) continue;
            check.smallestRmse = std::min(check.smallestRmse, row.metrics.rmse);
            check.smallestLowpassRmse =
                std::min(check.smallestLowpassRmse, row.metrics.lowpassRmse);
        }
        check.converged = check.estimate < 0.1 * check.smallestRmse &&
                          check.lowpassEstimate < 0.1 * check.smallestLowpassRmse;
        result_.referenceChecks.push_back(check);
    }
}

} // namespace weave::compare
