// The study's summary across scenes (DESIGN.md section 6, "Study"): which table should the
// hardware wire in. One row per table x backend x spp x filter, over the scenes that measured
// it:
//   - the geometric mean over scenes of its error ratio to the Accumulation-Buffer baseline
//     of the same scene, backend, filter and spp at the same sub-pixel precision (the row of
//     an `accum-1x1-S` table, or of the 1x1 baseline the study derives at other precisions,
//     studyBaselines), for RMSE, low-pass RMSE and the error spectrum's peak ratio (< 1: less
//     error than the Accumulation Buffer);
//   - the worst scene (the highest low-pass ratio) and its ratio;
//   - the mean rank: per scene, the tables of the same backend, filter and spp ranked by
//     low-pass RMSE (1 = least; ties share the better rank), averaged over scenes;
//   - the hardware cost: table storage (hw_table_bits) and coverage tests per pixel.
// Tables without a baseline in some scene have empty ratios there (counted in `scenes`
// only where they have one).
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "weave/compare/sweep.hpp"

namespace weave::compare {

struct SummaryRow {
    std::string pattern;
    std::string backend;
    std::string filter;
    int spp = 0;
    int tileWidth = 0;
    int tileHeight = 0;
    int subPixelBits = 0;
    // What the table models: "today-1x1" (one programmable pattern in every pixel: NVIDIA,
    // Intel, Metal), "today-2x2" (a programmable 2x2 grid up to 8 spp: AMD before RDNA,
    // D3D12 Tier 2), "standard" (msaa4-standard), or "proposal" (larger tiles, more spp,
    // other precisions than the hardware's 4 bits).
    std::string models;
    int scenes = 0;       // scenes with a baseline
    double rmseRatio = 0; // geometric means over those scenes
    double lowpassRatio = 0;
    double peakRatio = 0;
    std::string worstScene; // the highest low-pass ratio
    double worstLowpassRatio = 0;
    double meanRank = 0;
    std::uint64_t tableBits = 0;
    double coverageTestsPerPixel = 0;
};

// Rows in a fixed order: filter, spp, backend, then by low-pass ratio and name.
std::vector<SummaryRow> summarize(const std::vector<const SweepResult*>& scenes);
std::vector<SummaryRow> summarize(const std::vector<SweepResult>& scenes);

// "today-1x1", "today-2x2", "standard" or "proposal" (SummaryRow::models).
std::string hardwareModelled(const std::string& pattern, int tileWidth, int tileHeight, int spp,
                             int subPixelBits);

// summary.csv: pattern, backend, filter, spp, tile, subpixel_bits, models, scenes,
// geomean_rmse_ratio, geomean_lowpass_ratio, geomean_peak_ratio, worst_scene,
// worst_lowpass_ratio, mean_rank, hw_table_bits, hw_coverage_tests_per_pixel; 6 significant
// digits, no timing columns: the same inputs give the same file.
void writeSummaryCsv(const std::vector<SummaryRow>& rows, std::ostream& out);

// The 1x1 Accumulation-Buffer baselines a study needs beside `tables`: for each spp S and
// sub-pixel precision B among them other than the shipped accum-1x1-S's own, accum-1x1-S
// regenerated from its record at B bits, named "accum-1x1-S-bB" (the same generator, seed
// and parameters; only the lattice differs). Empty when no table needs one.
std::vector<render::TableRequest> studyBaselines(const std::vector<render::TableRequest>& tables);

} // namespace weave::compare
