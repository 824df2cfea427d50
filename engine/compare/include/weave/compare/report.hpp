// What `weave compare --out DIR` leaves behind (DESIGN.md section 7), for one scene or a
// study of several (--scenes: every file covers all scenes):
//   DIR/results.csv      one row per measured configuration (columns below)
//   DIR/summary.csv      one row per table x backend x spp x filter over the scenes
//                        (summary.hpp; written just before results.csv)
//   DIR/error_vs_cost.png  the summary's geometric-mean low-pass ratio to the Accumulation
//                        Buffer against table storage bits, one marker per table, grouped by
//                        tile size (tools/plot_summary.py), unless the plot is turned off
//   DIR/renders/         one result file per measured configuration (render_cache.hpp): what
//                        a rerun of the same command loads instead of rendering
//   DIR/results.json     everything: options, device, rows, skipped combinations with their
//                        reasons, the references with their error estimates and checks
//   DIR/error_vs_frames.png  with --frames: each sequence's RMSE and low-pass RMSE against the
//                        frames and the coverage tests per pixel summed over them, log-log
//                        (tools/plot_temporal.py)
//   DIR/error_vs_time.png  error against GPU time, log-log, one line per scheme/backend and
//                        filter (tools/plot_compare.py), unless the plot is turned off
//   DIR/index.html       readable offline: every image side by side (sRGB PNG copies), zoomed
//                        insets of the hardest regions, the tables and the plot
//   DIR/images/          the EXRs of sweep.hpp, their PNG copies, error maps and insets
// Files are written under temporary names and renamed when all are complete, results.csv
// last, so a run that fails leaves no results.csv that looks like a finished one (and the
// files of an earlier run are removed when a new one starts: removeStaleResults; renders/
// and the images stay, so that a rerun resumes).
//
// results.csv columns: scene, scheme, pattern, backend, filter, spp, width, height,
// raster_ms, resolve_ms, total_ms, wall_ms (timings: GPU medians, wall median), rmse, psnr,
// ssim, lowpass_rmse, spectrum_peak_ratio (metrics.hpp; means over seeds for random),
// rmse_std, lowpass_rmse_std (over seeds), seeds, modelled_samples_shaded, nan_samples,
// image, planes, framebuffer (volume scenes; 0 and empty otherwise); after hw_table_bits,
// tile ("WxH") and subpixel_bits of the row's table (empty without one); then frames,
// temporal, temporal_parameter, variation and hw_accumulated_coverage_tests,
// hw_accumulated_bytes, hw_accumulated_table_bits, temporal_rejected_pixels (temporal_sweep.hpp; a
// one-frame row: 1, none, "", static and its own frame's costs). Numbers other than the timings are
// printed with 6 significant digits, so the same inputs give the same file apart from the timing
// columns.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "weave/compare/summary.hpp"
#include "weave/compare/sweep.hpp"

namespace weave::compare {

// The names of results.csv's timing columns: the only ones that differ between runs.
const std::vector<std::string>& timingColumns();

void writeResultsCsv(const SweepResult& result, std::ostream& out);
void writeResultsCsv(const std::vector<const SweepResult*>& results, std::ostream& out);
nlohmann::json resultsJson(const SweepResult& result, const SweepRequest& request);
// One scene: resultsJson plus "summary". Several: the first scene's options with "scenes"
// instead of "scene", every scene's rows, skipped combinations and references (the last two
// with "scene"), the validation messages summed, and "summary".
nlohmann::json studyJson(const std::vector<const SweepResult*>& results,
                         const std::vector<SummaryRow>& summary);
nlohmann::json summaryJson(const std::vector<SummaryRow>& summary);

// The plotting script: $WEAVE_PLOT_COMPARE, else tools/plot_compare.py of the source tree
// weave was built from (the summary's: $WEAVE_PLOT_SUMMARY, else tools/plot_summary.py).
// The interpreter: $WEAVE_PYTHON, else /usr/bin/python3.
std::filesystem::path plotScript();
std::filesystem::path summaryPlotScript();
// The sweep over frames' plot (error_vs_frames.png, tools/plot_temporal.py): $WEAVE_PLOT_TEMPORAL.
std::filesystem::path temporalPlotScript();
std::string plotInterpreter();
// Throws CompareError saying what is missing (the script, the interpreter, matplotlib) and
// that --no-plot skips the plot. Cheap: run it before the sweep.
void checkPlotting();

// Makes DIR (and DIR/images) and proves a file can be written there; removes the
// results.csv, summary.csv, results.json, error_vs_time.png, error_vs_cost.png and index.html
// of an earlier run (not renders/: a rerun resumes from it). Throws
// CompareError naming DIR when it cannot be written.
void prepareOutputDir(const std::filesystem::path& outDir);

struct ReportOptions {
    bool plot = true;
};

// Writes every file above for a finished sweep. Throws CompareError when the plot fails
// (its output is in the message) and io::ImageIoError for image files.
void writeReport(const SweepResult& result, const SweepRequest& request,
                 const std::filesystem::path& outDir, const ReportOptions& options);
// The same for a study: index.html opens with the summary across scenes and its plot, then
// one section per scene (its references, rows, skipped combinations and images).
void writeStudyReport(const std::vector<SweepResult>& results, const std::filesystem::path& outDir,
                      const ReportOptions& options);

} // namespace weave::compare
