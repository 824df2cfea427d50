#include "sweep_run.hpp"

#include <algorithm>

namespace weave::compare {

SweepRun::SweepRun(SweepResult& result, const SweepPlan& plan, const std::filesystem::path& outDir,
                   const SweepProgress& progress, const ReferenceLog& log,
                   const vulkan::Context* context, SweepScope* scope)
    : result_(result), request_(result.request), plan_(plan), outDir_(outDir), progress_(progress),
      log_(log), context_(context), scope_(scope), part_(scope ? scope->part : Part::Everything),
      referenceOptions_(result.request.reference) {
    // Only the in-process sweep and a reference's job render a reference (sweep_scope.hpp).
    referenceOptions_.renderMissing = part_ == Part::Everything || part_ == Part::OneReference;
}

void SweepRun::runFilter(const FilterWork& w) {
    const int references = int(w.patterns.size());
    const int renders = w.renderCount();
    if (passesOver(references, renders)) {
        referenceIndex_ += references;
        renderIndex_ += renders;
        return;
    }
    const FilterReferences filterReferences = runReferences(w);
    if (part_ == Part::OneReference) return;
    runSequences(w, filterReferences);
    for (const Configuration& c : w.configurations) runConfiguration(w, c, filterReferences);
    checkReferences(w.filter, filterReferences.first);
}

void SweepRun::finish() {
    if (!own_) return;
    // Every render of this sweep ran on it: its log, destruction included, is the count.
    const std::shared_ptr<const vulkan::ValidationLog> messages = own_->sharedValidationLog();
    own_.reset();
    result_.validationMessages = std::max(result_.validationMessages, messages->count());
}

bool SweepRun::passesOver(int references, int renders) const {
    const auto holds = [&](int first, int count) {
        return scope_ && scope_->index >= first && scope_->index < first + count;
    };
    return (part_ == Part::OneReference && !holds(referenceIndex_, references)) ||
           (part_ == Part::OneRender && !holds(renderIndex_, renders));
}

const vulkan::Context& SweepRun::device() {
    // Made when something needs rendering: a rerun that loads every result touches no device.
    if (context_) return *context_;
    if (!own_) own_.emplace(vulkan::withEnvironment(request_.context));
    return *own_;
}

void SweepRun::announce(const std::string& what) const {
    if (progress_) progress_(done_, plan_.total, what);
}

void SweepRun::step(int renders, const std::string& what) {
    done_ += renders;
    announce(what);
}

void SweepRun::tell(const render::RenderReport& report) {
    if (!log_) return;
    for (const std::string& warning : report.warnings)
        if (std::find(warned_.begin(), warned_.end(), warning) == warned_.end()) {
            warned_.push_back(warning);
            log_("warning: " + warning);
        }
    if (report.validationMessages > 0)
        log_(std::to_string(report.validationMessages) + " validation message(s) in " +
             report.plan.pattern + ":\n" + report.validationSummary);
}

} // namespace weave::compare
