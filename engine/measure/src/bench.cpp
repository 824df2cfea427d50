#include "weave/measure/bench.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <tuple>

namespace weave::measure {

namespace {

const char* costName(render::ShadingCost cost) {
    return cost == render::ShadingCost::Cheap ? "cheap" : "expensive";
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n == 0 ? 0.0 : (n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]));
}

struct Samples {
    std::vector<double> raster, resolve, total, wall;
    double totalMin = 1e300, totalMax = 0;
    BenchRow row;
};

} // namespace

std::vector<BenchRow> runBench(const BenchRequest& request,
                               const std::function<void(const BenchRow&)>& progress) {
    std::vector<render::BackendKind> order = request.backends;
    // ssaa first in every group: its total is the denominator of the others' ratios.
    std::stable_partition(order.begin(), order.end(),
                          [](render::BackendKind k) { return k == render::BackendKind::Ssaa; });
    using Key = std::tuple<std::string, int, int, int>; // scene, spp, cost, backend
    std::map<Key, Samples> samples;
    std::vector<Key> keys;
    for (int round = 0; round < request.rounds; ++round) {
        for (const std::string& scene : request.scenes)
            for (int spp : request.spp)
                for (render::ShadingCost cost : request.shadingCosts)
                    for (render::BackendKind backend : order) {
                        if (backend == render::BackendKind::Msaa && spp != 4) continue;
                        render::RenderRequest r;
                        r.scene = scene;
                        r.settings.width = request.width;
                        r.settings.height = request.height;
                        r.settings.spp = spp;
                        r.settings.shadingCost = cost;
                        r.backendName = render::toString(backend);
                        r.repeat = request.repeat;
                        r.warmup = request.warmup;
                        r.context = request.context;
                        const render::RenderReport report = render::renderScene(r);
                        const Key key{scene, spp, int(cost), int(backend)};
                        auto [it, fresh] = samples.try_emplace(key);
                        Samples& s = it->second;
                        if (fresh) keys.push_back(key);
                        s.raster.push_back(report.frame.timings.rasterMs);
                        s.resolve.push_back(report.frame.timings.resolveMs);
                        s.total.push_back(report.frame.timings.totalMs);
                        s.wall.push_back(report.wallMs);
                        s.totalMin = std::min(s.totalMin, report.minTimings.totalMs);
                        s.totalMax = std::max(s.totalMax, report.maxTimings.totalMs);
                        const nlohmann::json j = report.toJson();
                        s.row = BenchRow{};
                        s.row.scene = scene;
                        s.row.backend = render::toString(backend);
                        const auto pattern = j.find("pattern");
                        s.row.pattern =
                            pattern != j.end() && pattern->is_string() ? pattern->get<std::string>() : "";
                        s.row.spp = spp;
                        s.row.shadingCost = costName(cost);
                        s.row.width = request.width;
                        s.row.height = request.height;
                        s.row.samplesShaded = report.frame.cost.samplesShaded;
                        s.row.device = report.device;
                        if (progress) {
                            BenchRow latest = s.row;
                            latest.totalMs = report.frame.timings.totalMs;
                            progress(latest);
                        }
                    }
    }
    std::vector<BenchRow> rows;
    for (const Key& key : keys) {
        Samples& s = samples.at(key);
        BenchRow row = s.row;
        row.rasterMs = median(s.raster);
        row.resolveMs = median(s.resolve);
        row.totalMs = median(s.total);
        row.wallMs = median(s.wall);
        row.totalMinMs = s.totalMin;
        row.totalMaxMs = s.totalMax;
        const Key ssaa{std::get<0>(key), std::get<1>(key), std::get<2>(key),
                       int(render::BackendKind::Ssaa)};
        if (const auto it = samples.find(ssaa); it != samples.end()) {
            const double base = median(it->second.total);
            row.ratioToSsaa = base > 0 ? row.totalMs / base : 0;
        }
        rows.push_back(row);
    }
    return rows;
}

void writeBenchCsv(const std::vector<BenchRow>& rows, std::ostream& out) {
    out << "scene,backend,pattern,spp,shading_cost,width,height,raster_ms,resolve_ms,total_ms,"
           "total_min_ms,total_max_ms,wall_ms,ratio_to_ssaa,modelled_samples_shaded,device\n";
    for (const BenchRow& r : rows) {
        char numbers[256];
        std::snprintf(numbers, sizeof numbers, "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f",
                      r.rasterMs, r.resolveMs, r.totalMs, r.totalMinMs, r.totalMaxMs, r.wallMs,
                      r.ratioToSsaa);
        out << r.scene << "," << r.backend << "," << r.pattern << "," << r.spp << ","
            << r.shadingCost << "," << r.width << "," << r.height << "," << numbers << ","
            << r.samplesShaded << ",\"" << r.device << "\"\n";
    }
}

void writeBenchTable(const std::vector<BenchRow>& rows, std::ostream& out) {
    char line[256];
    std::snprintf(line, sizeof line, "%-28s %-10s %-14s %4s %-9s %10s %10s %8s\n", "scene",
                  "backend", "pattern", "spp", "shading", "total_ms", "range", "vs_ssaa");
    out << line;
    for (const BenchRow& r : rows) {
        char range[32];
        std::snprintf(range, sizeof range, "%.1f-%.1f", r.totalMinMs, r.totalMaxMs);
        std::snprintf(line, sizeof line, "%-28.28s %-10s %-14.14s %4d %-9s %10.2f %10s %8.2f\n",
                      r.scene.c_str(), r.backend.c_str(), r.pattern.c_str(), r.spp,
                      r.shadingCost.c_str(), r.totalMs, range, r.ratioToSsaa);
        out << line;
    }
}

} // namespace weave::measure
