// index.html's parts (report.hpp): the summary across scenes and one section per scene.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "weave/compare/summary.hpp"
#include "weave/compare/sweep.hpp"

namespace weave::compare {

// One scene: the sentence on its reference, the references table, its rows, its skipped
// combinations and its images side by side with error maps and insets (writes their PNGs
// into `images`). `heading` 1 for a single scene's page, 2 inside a study.
std::string sceneSectionHtml(const SweepResult& result, const SweepRequest& request,
                             const std::filesystem::path& images, bool errorVsTimePlot,
                             int heading);

// The summary table, and the plot of error against hardware cost when `costPlot`.
std::string summaryHtml(const std::vector<SummaryRow>& summary, bool costPlot);

} // namespace weave::compare
