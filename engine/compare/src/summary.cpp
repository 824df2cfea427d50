#include "weave/compare/summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <tuple>

#include "report_format.hpp"
#include "weave/samplepatterns/generator.hpp"
#include "weave/samplepatterns/table_io.hpp"

namespace weave::compare {

namespace {

bool isBaseline(const SweepRow& row) {
    return row.tileWidth == 1 && row.tileHeight == 1 &&
           (row.scheme == "accum" || row.pattern.starts_with("accum-1x1-"));
}

// The rows one table is compared with inside a scene.
using GroupKey =
    std::tuple<std::string, std::string, int, int, std::string>; // backend filter spp planes fb
GroupKey groupOf(const SweepRow& r) {
    return {r.backend, r.filter, r.spp, r.planes, r.framebuffer};
}

double ratio(double value, double baseline) {
    return baseline > 0 ? value / baseline : std::numeric_limits<double>::quiet_NaN();
}

} // namespace

std::string hardwareModelled(const std::string& pattern, int tileWidth, int tileHeight, int spp,
                             int subPixelBits) {
    if (pattern == "msaa4-standard") return "standard";
    if (subPixelBits == sp::kHardwareSubPixelBits) {
        if (tileWidth == 1 && tileHeight == 1 && spp <= 16) return "today-1x1";
        if (tileWidth == 2 && tileHeight == 2 && spp <= 8) return "today-2x2";
    }
    return "proposal";
}

std::vector<SummaryRow> summarize(const std::vector<SweepResult>& scenes) {
    std::vector<const SweepResult*> pointers;
    for (const SweepResult& scene : scenes) pointers.push_back(&scene);
    return summarize(pointers);
}

std::vector<SummaryRow> summarize(const std::vector<const SweepResult*>& scenes) {
    struct Accumulated {
        SummaryRow row;
        std::vector<double> rmse, lowpass, peak, ranks;
    };
    std::map<std::tuple<std::string, std::string, std::string, int>, Accumulated> tables;
    for (const SweepResult* scene : scenes) {
        std::map<GroupKey, std::vector<const SweepRow*>> groups;
        for (const SweepRow& row : scene->rows)
            if (row.tileWidth > 0 && !row.overFrames) groups[groupOf(row)].push_back(&row);
        for (auto& [key, all] : groups) {
            // A table asked for twice (as a scheme and in --tables) counts once.
            std::vector<const SweepRow*> rows;
            for (const SweepRow* row : all)
                if (std::none_of(rows.begin(), rows.end(),
                                 [&](const SweepRow* r) { return r->pattern == row->pattern; }))
                    rows.push_back(row);
            for (const SweepRow* row : rows) {
                Accumulated& a = tables[{row->filter, row->backend, row->pattern, row->spp}];
                SummaryRow& s = a.row;
                if (s.pattern.empty()) {
                    s.pattern = row->pattern;
                    s.backend = row->backend;
                    s.filter = row->filter;
                    s.spp = row->spp;
                    s.tileWidth = row->tileWidth;
                    s.tileHeight = row->tileHeight;
                    s.subPixelBits = row->subPixelBits;
                    s.models = hardwareModelled(s.pattern, s.tileWidth, s.tileHeight, s.spp,
                                                s.subPixelBits);
                    s.tableBits = row->hardwareCost.tableBits;
                    s.coverageTestsPerPixel = double(row->hardwareCost.coverageTests) /
                                              (double(row->width) * double(row->height));
                }
                int rank = 1;
                for (const SweepRow* other : rows)
                    if (other->metrics.lowpassRmse < row->metrics.lowpassRmse) ++rank;
                a.ranks.push_back(rank);
                const SweepRow* baseline = nullptr;
                for (const SweepRow* other : rows)
                    if (isBaseline(*other) && other->subPixelBits == row->subPixelBits &&
                        (!baseline || other->scheme == "accum"))
                        baseline = other;
                if (!baseline) continue;
                const double lowpass =
                    ratio(row->metrics.lowpassRmse, baseline->metrics.lowpassRmse);
                a.rmse.push_back(ratio(row->metrics.rmse, baseline->metrics.rmse));
                a.lowpass.push_back(lowpass);
                a.peak.push_back(
                    ratio(row->metrics.spectrumPeakRatio, baseline->metrics.spectrumPeakRatio));
                if (s.worstScene.empty() || lowpass > s.worstLowpassRatio) {
                    s.worstScene = row->scene;
                    s.worstLowpassRatio = lowpass;
                }
            }
        }
    }
    const auto geometricMean = [](const std::vector<double>& values) {
        if (values.empty()) return double(std::numeric_limits<double>::quiet_NaN());
        double sum = 0;
        for (double v : values) sum += std::log(v);
        return std::exp(sum / double(values.size()));
    };
    std::vector<SummaryRow> out;
    for (auto& [key, a] : tables) {
        a.row.scenes = int(a.lowpass.size());
        a.row.rmseRatio = geometricMean(a.rmse);
        a.row.lowpassRatio = geometricMean(a.lowpass);
        a.row.peakRatio = geometricMean(a.peak);
        double rankSum = 0;
        for (double r : a.ranks) rankSum += r;
        a.row.meanRank = a.ranks.empty() ? std::numeric_limits<double>::quiet_NaN()
                                         : rankSum / double(a.ranks.size());
        if (a.row.worstScene.empty())
            a.row.worstLowpassRatio = std::numeric_limits<double>::quiet_NaN();
        out.push_back(a.row);
    }
    std::sort(out.begin(), out.end(), [](const SummaryRow& a, const SummaryRow& b) {
        const auto order = [](const SummaryRow& r) {
            const double lowpass = std::isnan(r.lowpassRatio)
                                       ? std::numeric_limits<double>::infinity()
                                       : r.lowpassRatio;
            return std::tuple(r.filter, r.spp, r.backend, lowpass, r.pattern);
        };
        return order(a) < order(b);
    });
    return out;
}

void writeSummaryCsv(const std::vector<SummaryRow>& rows, std::ostream& out) {
    out << "pattern,backend,filter,spp,tile,subpixel_bits,models,scenes,geomean_rmse_ratio,"
           "geomean_lowpass_ratio,geomean_peak_ratio,worst_scene,worst_lowpass_ratio,mean_rank,"
           "hw_table_bits,hw_coverage_tests_per_pixel\n";
    const auto optional = [](double v) { return std::isnan(v) ? std::string() : number(v); };
    for (const SummaryRow& r : rows)
        out << csvField(r.pattern) << "," << r.backend << "," << r.filter << "," << r.spp << ","
            << r.tileWidth << "x" << r.tileHeight << "," << r.subPixelBits << "," << r.models << ","
            << r.scenes << "," << optional(r.rmseRatio) << "," << optional(r.lowpassRatio) << ","
            << optional(r.peakRatio) << "," << csvField(r.worstScene) << ","
            << optional(r.worstLowpassRatio) << "," << optional(r.meanRank) << "," << r.tableBits
            << "," << number(r.coverageTestsPerPixel) << "\n";
}

std::vector<render::TableRequest> studyBaselines(const std::vector<render::TableRequest>& tables) {
    std::set<std::pair<int, int>> needed; // (spp, bits)
    for (const render::TableRequest& t : tables)
        if (t.hasTable())
            needed.insert({int(std::lround(t.table->samplesPerPixel())), t.table->subPixelBits});
    std::vector<render::TableRequest> out;
    const std::vector<std::string> shipped = sp::shippedTableNames();
    for (const auto& [spp, bits] : needed) {
        const std::string name = "accum-1x1-" + std::to_string(spp);
        if (std::find(shipped.begin(), shipped.end(), name) == shipped.end()) continue;
        const sp::InterleavedTable accum = sp::loadTable(name);
        if (accum.subPixelBits == bits) continue; // the accum scheme's own row is the baseline
        sp::GeneratorOptions options = sp::regenerationOptions(accum);
        options.subPixelBits = bits;
        options.name = name + "-b" + std::to_string(bits);
        out.push_back(render::TableRequest::of(sp::generateTable(options)));
    }
    return out;
}

} // namespace weave::compare
