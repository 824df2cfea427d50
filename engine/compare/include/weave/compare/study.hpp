// A study (DESIGN.md section 6): the sweep of sweep.hpp over several scenes, each against its
// own cached reference (one per scene and filter, shared by every table), with the summary
// across scenes of summary.hpp. Resumable: every render's result is a file of its own
// (render_cache), so a killed study rerun with the same command renders only what is missing.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "weave/compare/sweep.hpp"

namespace weave::compare {

// Progress over the whole study: the fraction done in [0, 1], and what is being done now
// ("[fence 2/6] interleaved/mask 4 spp box").
using StudyProgress = std::function<void(double, const std::string&)>;

// `base` with its scene replaced by each of `scenes` in turn (validated first, all of them,
// before anything renders: a scene that fails to load is an error naming it). Returns one
// SweepResult per scene, in order.
std::vector<SweepResult> runStudy(const SweepRequest& base, const std::vector<std::string>& scenes,
                                  const std::filesystem::path& outDir,
                                  const StudyProgress& progress = {}, const ReferenceLog& log = {});

} // namespace weave::compare
