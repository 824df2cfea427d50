// weave bench: the timing matrix of scenes x sizes x backends x spp x shading cost, every
// row also as a ratio against `ssaa` at the same scene, size, spp and shading cost,
// measured in the same run (machines here are shared and noisy: only side-by-side ratios
// mean much).
//
// Tables. Without BenchRequest::patterns the backends that take a table (mask, grids,
// multipass) render the shipped default for each spp. With patterns (render::requestTable:
// shipped names or files) they render each given table instead, at the table's own spp (the
// spp list then applies to ssaa and msaa only, so a table has its ratio to ssaa where ssaa
// ran at the table's spp); every row names its table in `pattern`.
//
// The resolve's effective bandwidth. For backends whose resolve pass is the gather resolve
// alone (grids, multipass), a row also carries the bytes that pass moves (the modelled
// resolveBytesRead + resolveBytesWritten: every on-screen sample once, the gather table,
// the output) divided by its GPU time, and, measured right after that configuration on
// the same device, a vkCmdCopyBuffer of the same number of bytes timed the same way: the
// copy is the memcpy bandwidth the resolve is judged against. (mask's resolve pass also
// shades, so it has no such column.)
#pragma once

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "weave/render/renderer.hpp"

namespace weave::measure {

struct BenchRequest {
    std::vector<std::string> scenes{"fence"};
    std::vector<render::BackendKind> backends{render::BackendKind::Mask, render::BackendKind::Grids,
                                              render::BackendKind::Ssaa};
    std::vector<int> spp{4, 16};
    // Empty: the default table per spp. Else each a table (TableRequest::hasTable()).
    std::vector<render::TableRequest> patterns;
    std::vector<render::ShadingCost> shadingCosts{render::ShadingCost::Cheap,
                                                  render::ShadingCost::Expensive};
    // The mask backend runs once per entry (render::MaskResolve); the others once.
    std::vector<render::MaskResolve> maskResolves{render::MaskResolve::Auto};
    // Image sizes (width, height); every configuration runs at each.
    std::vector<std::pair<int, int>> sizes{{1024, 1024}};
    int repeat = 5; // timed frames per configuration and round
    int warmup = 1;
    // Rounds over the whole matrix; each round visits every configuration once, so that a
    // burst of load on the machine hits all of them alike. Medians are over all rounds.
    int rounds = 1;
    vulkan::ContextOptions context;
};

struct BenchRow {
    std::string scene;
    std::string backend;
    std::string pattern; // table name; ssaa "regular-SxxSy", msaa "msaa4-standard"
    int spp = 0;
    std::string shadingCost;
    std::string maskResolve; // mask: "in-shade" or "sample-buffer" (the plan's); else ""
    int width = 0;
    int height = 0;
    double rasterMs = 0;
    double resolveMs = 0;
    double totalMs = 0; // GPU time from timestamps, median
    double totalMinMs = 0;
    double totalMaxMs = 0;
    double wallMs = 0;
    double ratioToSsaa = 0; // totalMs / ssaa's totalMs; 0 when ssaa was not in the matrix
    std::uint64_t samplesShaded = 0;
    std::uint64_t primitives = 0; // modelled: triangles x the passes/layers they go to
    double resolveShare = 0;      // resolveMs / totalMs
    // grids and multipass only (0 elsewhere): resolve bytes / resolveMs, and a buffer copy of
    // the same bytes in the same run, both in GB/s (1e9 bytes per second).
    double resolveGBps = 0;
    double copyGBps = 0;
    std::string device;
    // The loader's warnings and the validation layer's summaries over the row's runs, each
    // once; the library prints nothing, `weave bench` writes them to stderr.
    std::vector<std::string> diagnostics;
};

// GB/s of a device-local vkCmdCopyBuffer of `bytes` (at least 1 MiB is copied), the median
// of `repeat` timed copies after one untimed one, on the device `ctx` selects.
double measureCopyBandwidth(const vulkan::Context& ctx, std::uint64_t bytes, int repeat);

// Runs the matrix (ssaa first within each group so every ratio has its baseline), calling
// `progress` after each configuration. Throws what renderScene throws.
std::vector<BenchRow> runBench(const BenchRequest& request,
                               const std::function<void(const BenchRow&)>& progress = {});

void writeBenchCsv(const std::vector<BenchRow>& rows, std::ostream& out);
// A short aligned text table: scene, size, backend, pattern, spp, cost, total ms, range,
// ratio to ssaa, resolve share, resolve / copy bandwidth.
void writeBenchTable(const std::vector<BenchRow>& rows, std::ostream& out);

} // namespace weave::measure
