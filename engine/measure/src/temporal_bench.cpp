#include "weave/measure/temporal_bench.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>

#include "weave/render/gpu_temporal.hpp"
#include "weave/render/session.hpp"
#include "weave/vk/timestamps.hpp"

namespace weave::measure {

namespace {

using Stage = vk::PipelineStageFlagBits2;

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n == 0 ? 0.0 : (n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]));
}

} // namespace

std::vector<TemporalBenchRow>
runTemporalBench(const BenchRequest& request, const std::vector<temporal::TemporalOptions>& modes,
                 const std::function<void(const TemporalBenchRow&)>& progress) {
    std::vector<TemporalBenchRow> rows;
    for (const std::string& scene : request.scenes)
        for (const auto& [width, height] : request.sizes)
            for (int spp : request.spp)
                for (render::ShadingCost cost : request.shadingCosts)
                    for (render::BackendKind backend : request.backends) {
                        if (backend == render::BackendKind::Msaa && spp != 4) continue;
                        render::RenderRequest r;
                        r.scene = scene;
                        r.settings.width = width;
                        r.settings.height = height;
                        r.settings.spp = spp;
                        r.settings.shadingCost = cost;
                        r.backendName = render::toString(backend);
                        r.context = request.context;
                        const vulkan::Context ctx(vulkan::withEnvironment(request.context));
                        std::vector<std::unique_ptr<render::GpuTemporal>> histories;
                        for (const temporal::TemporalOptions& m : modes)
                            histories.push_back(std::make_unique<render::GpuTemporal>(ctx, m));
                        vulkan::TimestampQueries timer(ctx, std::uint32_t(modes.size() + 1),
                                                       "temporal bench timer");
                        render::RenderSession session(ctx, r);
                        session.setOutput(false,
                                          [&](const vk::raii::CommandBuffer& cmd,
                                              const vulkan::Image& image, vk::ImageLayout layout) {
                                              timer.reset(cmd);
                                              timer.write(cmd, Stage::eAllCommands);
                                              for (auto& h : histories) {
                                                  h->record(cmd, image, layout);
                                                  timer.write(cmd, Stage::eAllCommands);
                                              }
                                          });
                        for (int i = 0; i < request.warmup; ++i) (void)session.renderFrame();
                        std::vector<double> frame;
                        std::vector<std::vector<double>> pass(modes.size());
                        for (int i = 0; i < request.repeat; ++i) {
                            frame.push_back(session.renderFrame().timings.totalMs);
                            const std::vector<double> ms = timer.readMilliseconds();
                            for (std::size_t m = 0; m < modes.size(); ++m)
                                pass[m].push_back(ms[m + 1] - ms[m]);
                        }
                        for (std::size_t m = 0; m < modes.size(); ++m) {
                            TemporalBenchRow row;
                            row.scene = scene;
                            row.backend = render::toString(backend);
                            row.pattern = session.plan().pattern;
                            row.spp = spp;
                            row.shadingCost =
                                cost == render::ShadingCost::Cheap ? "cheap" : "expensive";
                            row.width = width;
                            row.height = height;
                            row.temporal = modes[m].label();
                            row.frameMs = median(frame);
                            row.temporalMs = median(pass[m]);
                            row.share = row.frameMs > 0 ? row.temporalMs / row.frameMs : 0;
                            row.device = ctx.info().name;
                            row.validationMessages = ctx.sharedValidationLog()->count();
                            if (row.validationMessages > 0)
                                row.validationSummary = ctx.sharedValidationLog()->summary();
                            if (progress) progress(row);
                            rows.push_back(row);
                        }
                    }
    return rows;
}

void writeTemporalBenchCsv(const std::vector<TemporalBenchRow>& rows, std::ostream& out) {
    out << "scene,backend,pattern,spp,shading_cost,width,height,temporal,frame_ms,temporal_ms,"
           "temporal_share,device\n";
    for (const TemporalBenchRow& r : rows) {
        char numbers[96];
        std::snprintf(numbers, sizeof numbers, "%.4f,%.4f,%.4f", r.frameMs, r.temporalMs, r.share);
        out << r.scene << "," << r.backend << "," << r.pattern << "," << r.spp << ","
            << r.shadingCost << "," << r.width << "," << r.height << "," << r.temporal << ","
            << numbers << ",\"" << r.device << "\"\n";
    }
}

void writeTemporalBenchTable(const std::vector<TemporalBenchRow>& rows, std::ostream& out) {
    char line[256];
    std::snprintf(line, sizeof line, "%-24s %-9s %-10s %-14s %4s %-9s %-8s %10s %12s %8s\n",
                  "scene", "size", "backend", "pattern", "spp", "shading", "temporal", "frame_ms",
                  "temporal_ms", "adds");
    out << line;
    for (const TemporalBenchRow& r : rows) {
        char size[32];
        std::snprintf(size, sizeof size, "%dx%d", r.width, r.height);
        std::snprintf(
            line, sizeof line, "%-24.24s %-9s %-10s %-14.14s %4d %-9s %-8s %10.2f %12.3f %7.2f%%\n",
            r.scene.c_str(), size, r.backend.c_str(), r.pattern.c_str(), r.spp,
            r.shadingCost.c_str(), r.temporal.c_str(), r.frameMs, r.temporalMs, 100.0 * r.share);
        out << line;
    }
}

} // namespace weave::measure
