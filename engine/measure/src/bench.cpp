#include "weave/measure/bench.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "weave/vk/barriers.hpp"
#include "weave/vk/commands.hpp"
#include "weave/vk/memory.hpp"
#include "weave/vk/timestamps.hpp"

namespace weave::measure {

namespace {

using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;

const char* costName(render::ShadingCost cost) {
    return cost == render::ShadingCost::Cheap ? "cheap" : "expensive";
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n == 0 ? 0.0 : (n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]));
}

// The backends whose resolve pass is GpuResolve alone (see bench.hpp).
bool resolveIsGatherOnly(render::BackendKind kind) {
    return kind == render::BackendKind::Grids || kind == render::BackendKind::Multipass;
}

struct Samples {
    std::vector<double> raster, resolve, total, wall, copyGBps;
    double totalMin = 1e300, totalMax = 0;
    std::uint64_t resolveBytes = 0; // modelled: read + written by the resolve pass
    BenchRow row;
    std::vector<std::string> diagnostics; // each once, in the order they came
};

void addOnce(std::vector<std::string>& list, const std::string& item) {
    if (std::find(list.begin(), list.end(), item) == list.end()) list.push_back(item);
}

} // namespace

double measureCopyBandwidth(const vulkan::Context& ctx, std::uint64_t bytes, int repeat) {
    const vk::DeviceSize size = std::max<vk::DeviceSize>(bytes, vk::DeviceSize{1} << 20);
    using Usage = vk::BufferUsageFlagBits;
    const vulkan::Buffer src =
        vulkan::createBuffer(ctx, size, Usage::eTransferSrc | Usage::eTransferDst,
                             vulkan::MemoryUse::DeviceLocal, "bench copy source");
    const vulkan::Buffer dst = vulkan::createBuffer(
        ctx, size, Usage::eTransferDst, vulkan::MemoryUse::DeviceLocal, "bench copy target");
    // Written once so that the copies read real pages (llvmpipe backs memory lazily).
    vulkan::submitAndWait(ctx, "bench copy fill", [&](const vk::raii::CommandBuffer& cmd) {
        cmd.fillBuffer(*src.buffer, 0, VK_WHOLE_SIZE, 0x3f000000u);
        cmd.fillBuffer(*dst.buffer, 0, VK_WHOLE_SIZE, 0u);
    });
    std::vector<double> ms;
    for (int run = 0; run <= repeat; ++run) {
        vulkan::TimestampQueries timer(ctx, 2, "bench copy timer");
        vulkan::submitAndWait(ctx, "bench copy", [&](const vk::raii::CommandBuffer& cmd) {
            timer.reset(cmd);
            vulkan::memoryBarrier(cmd,
                                  {.srcStage = Stage::eAllTransfer,
                                   .srcAccess = Access::eTransferWrite,
                                   .dstStage = Stage::eAllTransfer,
                                   .dstAccess = Access::eTransferRead | Access::eTransferWrite});
            timer.write(cmd, Stage::eTopOfPipe);
            cmd.copyBuffer(*src.buffer, *dst.buffer, vk::BufferCopy(0, 0, size));
            timer.write(cmd, Stage::eAllCommands);
        });
        if (run > 0) ms.push_back(timer.readMilliseconds()[1]); // the first one is a warm-up
    }
    const double t = median(ms);
    return t > 0 ? double(size) / (t * 1e6) : 0.0;
}

std::vector<BenchRow> runBench(const BenchRequest& request,
                               const std::function<void(const BenchRow&)>& progress) {
    std::vector<render::BackendKind> order = request.backends;
    // ssaa first in every group: its total is the denominator of the others' ratios.
    std::stable_partition(order.begin(), order.end(),
                          [](render::BackendKind k) { return k == render::BackendKind::Ssaa; });

    // What one configuration renders beyond scene, size and cost: a backend at an spp with
    // a table (or the default for the spp), and for mask a resolve.
    struct Run {
        render::BackendKind backend;
        int spp;
        render::TableRequest table;
        render::MaskResolve maskResolve;
    };
    std::vector<Run> runs;
    for (render::BackendKind backend : order) {
        const bool takesTable = backend == render::BackendKind::Mask ||
                                backend == render::BackendKind::Grids ||
                                backend == render::BackendKind::Multipass;
        std::vector<std::pair<int, render::TableRequest>> patterns;
        if (takesTable && !request.patterns.empty()) {
            for (const render::TableRequest& table : request.patterns)
                patterns.emplace_back(int(std::lround(table.table->samplesPerPixel())), table);
        } else {
            for (int spp : request.spp) patterns.emplace_back(spp, render::TableRequest{});
        }
        for (const auto& [spp, table] : patterns)
            for (render::MaskResolve maskResolve : request.maskResolves) {
                if (backend == render::BackendKind::Msaa && spp != 4) continue;
                if (backend != render::BackendKind::Mask &&
                    maskResolve != request.maskResolves.front())
                    continue;
                runs.push_back({backend, spp, table, maskResolve});
            }
    }
    // The matrix goes by spp, then cost, then the runs at that spp (ssaa first): the spp
    // list, then the tables' spp where they differ from it.
    std::vector<int> sppOrder = request.spp;
    for (const Run& run : runs)
        if (std::find(sppOrder.begin(), sppOrder.end(), run.spp) == sppOrder.end())
            sppOrder.push_back(run.spp);

    // scene, w, h, spp, cost, backend, mask resolve, table (its source; "" = the default)
    using Key = std::tuple<std::string, int, int, int, int, int, int, std::string>;
    std::map<Key, Samples> samples;
    std::vector<Key> keys;
    // One configuration, once: rendered in a context of its own, its samples kept by key.
    const auto measureRun = [&](const std::string& scene, int width, int height,
                                render::ShadingCost cost, const Run& run) {
        const render::BackendKind backend = run.backend;
        render::RenderRequest r;
        r.scene = scene;
        r.settings.width = width;
        r.settings.height = height;
        r.settings.spp = run.spp;
        r.settings.shadingCost = cost;
        r.settings.maskResolve = run.maskResolve;
        r.backendName = render::toString(backend);
        r.table = run.table;
        r.repeat = request.repeat;
        r.warmup = request.warmup;
        r.context = request.context;
        const render::RenderReport report = render::renderScene(r);
        const Key key{scene,
                      width,
                      height,
                      run.spp,
                      int(cost),
                      int(backend),
                      backend == render::BackendKind::Mask ? int(run.maskResolve) : 0,
                      run.table.source};
        auto [it, fresh] = samples.try_emplace(key);
        Samples& s = it->second;
        if (fresh) keys.push_back(key);
        const render::PassTimings& t = report.frame.timings;
        s.raster.push_back(t.rasterMs);
        s.resolve.push_back(t.resolveMs);
        s.total.push_back(t.totalMs);
        s.wall.push_back(report.wallMs);
        s.totalMin = std::min(s.totalMin, report.minTimings.totalMs);
        s.totalMax = std::max(s.totalMax, report.maxTimings.totalMs);
        const render::ModelledCost& c = report.frame.cost;
        s.resolveBytes = c.resolveBytesRead + c.resolveBytesWritten;
        if (resolveIsGatherOnly(backend)) {
            const vulkan::Context copyContext(vulkan::withEnvironment(request.context));
            s.copyGBps.push_back(measureCopyBandwidth(copyContext, s.resolveBytes, request.repeat));
        }
        s.row = BenchRow{};
        s.row.scene = scene;
        s.row.backend = render::toString(backend);
        s.row.pattern = report.plan.pattern;
        s.row.spp = run.spp;
        s.row.shadingCost = costName(cost);
        if (backend == render::BackendKind::Mask)
            s.row.maskResolve =
                report.plan.mask.value().resolveInShade ? "in-shade" : "sample-buffer";
        s.row.width = width;
        s.row.height = height;
        s.row.samplesShaded = c.samplesShaded;
        s.row.primitives = c.primitives;
        s.row.device = report.device;
        for (const std::string& warning : report.warnings)
            addOnce(s.diagnostics, "warning: " + warning);
        if (report.validationMessages > 0)
            addOnce(s.diagnostics, std::to_string(report.validationMessages) +
                                       " validation message(s):\n" + report.validationSummary);
        if (progress) {
            BenchRow latest = s.row;
            latest.totalMs = t.totalMs;
            progress(latest);
        }
    };
    for (int round = 0; round < request.rounds; ++round)
        for (const std::string& scene : request.scenes)
            for (const auto& [width, height] : request.sizes)
                for (int spp : sppOrder)
                    for (render::ShadingCost cost : request.shadingCosts)
                        for (const Run& run : runs)
                            if (run.spp == spp) measureRun(scene, width, height, cost, run);
    std::vector<BenchRow> rows;
    for (const Key& key : keys) {
        Samples& s = samples.at(key);
        BenchRow row = s.row;
        row.diagnostics = s.diagnostics;
        row.rasterMs = median(s.raster);
        row.resolveMs = median(s.resolve);
        row.totalMs = median(s.total);
        row.wallMs = median(s.wall);
        row.totalMinMs = s.totalMin;
        row.totalMaxMs = s.totalMax;
        row.resolveShare = row.totalMs > 0 ? row.resolveMs / row.totalMs : 0;
        Key ssaa = key;
        std::get<5>(ssaa) = int(render::BackendKind::Ssaa);
        std::get<6>(ssaa) = 0;
        std::get<7>(ssaa).clear();
        if (const auto it = samples.find(ssaa); it != samples.end()) {
            const double base = median(it->second.total);
            row.ratioToSsaa = base > 0 ? row.totalMs / base : 0;
        }
        if (!s.copyGBps.empty() && row.resolveMs > 0) {
            row.resolveGBps = double(s.resolveBytes) / (row.resolveMs * 1e6);
            row.copyGBps = median(s.copyGBps);
        }
        rows.push_back(row);
    }
    return rows;
}

void writeBenchCsv(const std::vector<BenchRow>& rows, std::ostream& out) {
    out << "scene,backend,pattern,spp,shading_cost,width,height,raster_ms,resolve_ms,total_ms,"
           "total_min_ms,total_max_ms,wall_ms,ratio_to_ssaa,resolve_share,resolve_gbps,copy_gbps,"
           "modelled_samples_shaded,modelled_primitives,mask_resolve,device\n";
    for (const BenchRow& r : rows) {
        char numbers[320];
        std::snprintf(numbers, sizeof numbers, "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f",
                      r.rasterMs, r.resolveMs, r.totalMs, r.totalMinMs, r.totalMaxMs, r.wallMs,
                      r.ratioToSsaa, r.resolveShare, r.resolveGBps, r.copyGBps);
        out << r.scene << "," << r.backend << "," << r.pattern << "," << r.spp << ","
            << r.shadingCost << "," << r.width << "," << r.height << "," << numbers << ","
            << r.samplesShaded << "," << r.primitives << "," << r.maskResolve << ",\"" << r.device
            << "\"\n";
    }
}

void writeBenchTable(const std::vector<BenchRow>& rows, std::ostream& out) {
    char line[320];
    std::snprintf(line, sizeof line, "%-24s %-9s %-10s %-14s %4s %-9s %10s %12s %8s %8s %9s %s\n",
                  "scene", "size", "backend", "pattern", "spp", "shading", "total_ms", "range",
                  "vs_ssaa", "resolve", "bw/copy", "resolved");
    out << line;
    for (const BenchRow& r : rows) {
        char size[32], range[32], share[16], bandwidth[16];
        std::snprintf(size, sizeof size, "%dx%d", r.width, r.height);
        std::snprintf(range, sizeof range, "%.1f-%.1f", r.totalMinMs, r.totalMaxMs);
        std::snprintf(share, sizeof share, "%.0f%%", 100.0 * r.resolveShare);
        if (r.copyGBps > 0)
            std::snprintf(bandwidth, sizeof bandwidth, "%.0f%%",
                          100.0 * r.resolveGBps / r.copyGBps);
        else
            std::snprintf(bandwidth, sizeof bandwidth, "-");
        std::snprintf(line, sizeof line,
                      "%-24.24s %-9s %-10s %-14.14s %4d %-9s %10.2f %12s %8.2f %8s %9s %s\n",
                      r.scene.c_str(), size, r.backend.c_str(), r.pattern.c_str(), r.spp,
                      r.shadingCost.c_str(), r.totalMs, range, r.ratioToSsaa, share, bandwidth,
                      r.maskResolve.empty() ? "-" : r.maskResolve.c_str());
        out << line;
    }
}

} // namespace weave::measure
