// The training scenes of an optimisation: per scene its cached reference and a mask session
// whose table is swapped for every candidate (pattern_optimize.hpp).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "weave/compare/reference.hpp"
#include "weave/optimize/pattern_optimize.hpp"
#include "weave/render/session.hpp"

namespace weave::optimize {

class TrainingSet {
public:
    // Loads every scene (OptimizeError naming one that is not a flat scene), makes or loads
    // its box-filtered reference at the options' size on `ctx`, and opens its session with
    // `start` through mask (resolving in the shade pass).
    TrainingSet(const vulkan::Context& ctx, const sp::InterleavedTable& start,
                const OptimizeOptions& options, const compare::ReferenceLog& log);

    // Renders every scene with `table` (the start's layout) and scores it against its
    // reference. OptimizeError when a score is not finite (a render with NaN samples).
    std::vector<SceneScore> score(const sp::InterleavedTable& table);

    const std::vector<compare::Reference>& references() const { return references_; }

private:
    std::vector<std::string> scenes_;
    std::vector<compare::Reference> references_;
    std::vector<std::unique_ptr<render::RenderSession>> sessions_;
};

// The objective and its ratios of `scores` against `baseline` (the start's, same order).
Evaluation evaluate(std::vector<SceneScore> scores, const std::vector<SceneScore>& baseline,
                    const OptimizeOptions& options);

} // namespace weave::optimize
