// Resumable sweeps: every measured configuration leaves a result file, DIR/renders/<key>.json,
// keyed by every input of its numbers (scene bytes or name, size, backend, spp, filter, the
// table's bytes or random and its seeds, planes, framebuffer, repeat and warm-up, the
// reference's key, weave's version, the SPIR-V of every shader). Files are written under a
// temporary name and renamed, the row's EXR before its JSON, so a killed run leaves either a
// whole result or none (the temporary names carry the process id, so that jobs sharing the
// folder never write one file together). The result file holds the FNV-1a checksum of the
// EXR's bytes, and the image must match it. A rerun loads a valid result instead of rendering
// it again: adding a table to a study renders only that table. Each result also records where
// it was made (`runner`: the host and LP_NUM_THREADS, lavapipe's thread count, or null when
// unset), which nothing reads back.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "weave/compare/sweep.hpp"

namespace weave::compare {

struct RenderKeyInputs {
    std::string scene; // built-in name or file (its bytes are hashed)
    int width = 0, height = 0;
    std::string backend;
    int spp = 0;
    std::string filter;
    std::string table; // the table serialised, "random", or "" (ssaa, msaa)
    int seeds = 1;
    int planes = 0;
    std::string framebuffer;
    int repeat = 1, warmup = 0;
    std::string referenceKey;
};
std::string renderKey(const RenderKeyInputs& inputs);

// A stored result: a row (its image read back from outDir/row.image) or a skip reason.
struct StoredRender {
    std::optional<SweepRow> row;
    std::string skipReason;
    std::string device; // the device it was rendered on ("" for a skip)
};

// {"host": gethostname, "lp_num_threads": $LP_NUM_THREADS as a number, or null when unset}.
nlohmann::json runnerInfo();

std::filesystem::path renderResultFile(const std::filesystem::path& outDir, const std::string& key);
// nullopt when missing or invalid (a wrong key, a malformed file, a missing or damaged image).
std::optional<StoredRender> readRenderResult(const std::filesystem::path& outDir,
                                             const std::string& key);
// Writes the row's image (atomically) and then the result file (atomically).
void writeRenderResult(const std::filesystem::path& outDir, const std::string& key,
                       const StoredRender& stored);
// Writes an EXR under a temporary name (with the process id) and renames it to `file`.
void writeExrAtomically(const io::Image& image, const std::filesystem::path& file);

} // namespace weave::compare
