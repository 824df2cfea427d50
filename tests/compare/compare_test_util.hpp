// Helpers of the compare tests: a fresh output folder, a small validated sweep request, and
// results.csv without its timing columns (the part that must repeat exactly).
#pragma once

#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "../vk/vk_test_context.hpp"
#include "weave/compare/report.hpp"
#include "weave/compare/sweep.hpp"

namespace weave::compare::testing {

inline std::filesystem::path freshOutDir(const std::string& tag) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("weave-compare-" + tag + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

// Small enough for CI: one timed frame, no warm-up, a 128-spp reference (2 passes of 64).
inline SweepRequest smallRequest(const std::string& scene, int size) {
    SweepRequest r;
    r.scene = scene;
    r.width = r.height = size;
    r.seeds = 2;
    r.repeat = 1;
    r.warmup = 0;
    r.reference.spp = 128;
    r.context = vulkan::testing::validatedOptions();
    return r;
}

inline std::string csvWithoutTimings(const SweepResult& result) {
    std::ostringstream csv;
    writeResultsCsv(result, csv);
    std::istringstream in(csv.str());
    std::string line, out;
    std::vector<bool> keep;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::string cell;
        std::istringstream fields(line);
        while (std::getline(fields, cell, ',')) cells.push_back(cell);
        if (keep.empty())
            for (const std::string& name : cells) {
                bool timingColumn = false;
                for (const std::string& t : timingColumns()) timingColumn |= name == t;
                keep.push_back(!timingColumn);
            }
        for (std::size_t i = 0; i < cells.size(); ++i)
            if (i < keep.size() && keep[i]) out += cells[i] + ",";
        out += "\n";
    }
    return out;
}

inline const SweepRow* findRow(const SweepResult& result, const std::string& scheme,
                               const std::string& backend, int spp) {
    for (const SweepRow& row : result.rows)
        if (row.scheme == scheme && row.backend == backend && row.spp == spp) return &row;
    return nullptr;
}

} // namespace weave::compare::testing
