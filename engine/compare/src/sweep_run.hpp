// One runSweep call at work (sweep.hpp): walks the plan's units in sweep order, numbering
// them as sweep_scope.hpp says, and does with each what the scope's part asks (list it, run
// it, load it, or pass over it), writing into the SweepResult. Private to weave_compare.
//   sweep_run.cpp         the walk per filter, the scope, the device, progress and the log
//   sweep_references.cpp  a filter's references and their convergence checks
//   sweep_rows.cpp        a configuration's row (stored or rendered) and the sequences over
//                         frames
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sweep_plan.hpp"
#include "weave/compare/sweep.hpp"
#include "weave/compare/sweep_scope.hpp"

namespace weave::compare {

class SweepRun {
public:
    // `result.request` and `result.kind` are set and the request validated; `context`, when
    // given, is the caller's (else one is made when something renders); `scope` null: all.
    SweepRun(SweepResult& result, const SweepPlan& plan, const std::filesystem::path& outDir,
             const SweepProgress& progress, const ReferenceLog& log, const vulkan::Context* context,
             SweepScope* scope);

    // Every unit of `w`, in sweep order: references, sequences over frames, configurations,
    // then the references' checks.
    void runFilter(const FilterWork& w);
    // After the last filter: destroys the context of this call (when one was made) and makes
    // its log, destruction included, the count of validation messages.
    void finish();

private:
    using Part = SweepScope::Part;

    // The references of one filter as run: where they start in result.references and in the
    // reference units' numbers.
    struct FilterReferences {
        std::size_t first = 0;
        int firstIndex = 0;
        std::vector<bool> missing; // Collect: per pattern, no valid reference in the cache
    };

    // sweep_references.cpp
    FilterReferences runReferences(const FilterWork& w);
    void checkReferences(const resolve::Filter& filter, std::size_t firstReference);

    // sweep_rows.cpp
    void runSequences(const FilterWork& w, const FilterReferences& references);
    void runConfiguration(const FilterWork& w, const Configuration& c,
                          const FilterReferences& references);
    // The seeds of `c` rendered and measured against `reference` into `row` (its identity
    // set), stored under `key`; a skippable failure is a skipped combination.
    void renderRow(const Configuration& c, const Reference& reference, SweepRow row,
                   const std::string& key);
    void skip(const Configuration& c, const std::string& reason);

    // The scope (sweep_scope.hpp).
    bool listing() const { return part_ == Part::List; }
    // A job of one unit of `part` whose unit is not `index`.
    bool otherUnit(Part part, int index) const { return part_ == part && index != scope_->index; }
    // A job of one unit passes over a filter whose units do not hold it.
    bool passesOver(int references, int renders) const;
    void addUnit(SweepUnit unit) { scope_->units.push_back(std::move(unit)); }

    // The context every render runs on, made at the first call when the caller gave none.
    const vulkan::Context& device();
    void announce(const std::string& what) const;    // progress, nothing done yet
    void step(int renders, const std::string& what); // progress, `renders` steps done
    // What a render reports beside its image to the log: each loader warning once, and
    // every validation summary (the library prints nothing itself).
    void tell(const render::RenderReport& report);

    SweepResult& result_;
    const SweepRequest& request_;
    const SweepPlan& plan_;
    const std::filesystem::path& outDir_;
    const SweepProgress& progress_;
    const ReferenceLog& log_;
    const vulkan::Context* context_;
    std::optional<vulkan::Context> own_;
    SweepScope* scope_;
    Part part_;
    ReferenceOptions referenceOptions_;
    std::vector<std::string> warned_;
    int done_ = 0;
    int referenceIndex_ = 0, renderIndex_ = 0; // the next units' numbers
};

} // namespace weave::compare
