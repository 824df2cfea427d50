#include "weave/optimize/holdout.hpp"

#include <algorithm>
#include <cmath>

#include "weave/compare/report.hpp"
#include "weave/render/table_request.hpp"
#include "weave/samplepatterns/table_io.hpp"

namespace weave::optimize {

std::vector<std::string> defaultHoldoutTables(const sp::InterleavedTable& start) {
    std::vector<std::string> tables;
    const double spp = start.samplesPerPixel();
    for (const std::string& name : sp::shippedTableNames()) {
        if (name == start.name || name.rfind("accum-", 0) == 0) continue;
        const sp::InterleavedTable table = sp::loadTable(name);
        if (table.dims.onlyXY() && table.samplesPerPixel() == spp &&
            table.subPixelBits == sp::kHardwareSubPixelBits)
            tables.push_back(name);
    }
    return tables;
}

namespace {

std::string joined(const std::vector<std::string>& items) {
    std::string text;
    for (const std::string& item : items) text += (text.empty() ? "" : ",") + item;
    return text;
}

const compare::SweepRow& rowOf(const compare::SweepResult& result, const std::string& pattern) {
    for (const compare::SweepRow& row : result.rows)
        if (row.pattern == pattern) return row;
    throw OptimizeError("held-out scene '" + result.request.scene + "': no row of table " +
                        pattern +
                        (result.skipped.empty() ? "" : ": " + result.skipped.front().reason));
}

} // namespace

HoldoutResult judgeOnHoldout(const OptimizeResult& result, const OptimizeOptions& options,
                             const HoldoutOptions& holdout, const compare::StudyProgress& progress,
                             const compare::ReferenceLog& log) {
    if (options.holdout.empty()) throw OptimizeError("--holdout: no held-out scene to judge on");
    if (result.table.name == result.start.name)
        throw OptimizeError("the optimised table is named " + result.table.name +
                            " like the table it started from; give it another --name");
    const int spp = int(std::lround(result.table.samplesPerPixel()));
    compare::SweepRequest base;
    base.schemes = {compare::Scheme::Accum};
    base.backends = {render::BackendKind::Mask};
    base.spp = {spp};
    base.filters = {resolve::Filter{}};
    base.tables.push_back(render::TableRequest::of(result.table, holdout.tableFile.string()));
    base.tables.push_back(render::TableRequest::of(result.start));
    std::vector<std::string> entries{holdout.tableFile.string(), result.start.name};
    for (const std::string& other : holdout.others) {
        if (other == result.start.name || other == result.table.name) continue;
        base.tables.push_back(render::requestTable(other));
        entries.push_back(other);
    }
    for (render::TableRequest& baseline : compare::studyBaselines(base.tables))
        base.tables.push_back(std::move(baseline));
    base.width = options.width;
    base.height = options.height;
    base.seeds = 1;
    base.repeat = 1;
    base.warmup = 0;
    base.reference = options.reference;
    base.context = options.context;

    compare::prepareOutputDir(holdout.reportDir);
    const std::vector<compare::SweepResult> results =
        compare::runStudy(base, options.holdout, holdout.reportDir, progress, log);
    compare::writeStudyReport(results, holdout.reportDir, {.plot = holdout.plot});

    HoldoutResult out;
    double logLowpass = 0, logRmse = 0, logPeak = 0;
    for (const compare::SweepResult& scene : results) {
        const compare::ImageMetrics& opt = rowOf(scene, result.table.name).metrics;
        const compare::ImageMetrics& start = rowOf(scene, result.start.name).metrics;
        HoldoutScene s{scene.request.scene, opt.lowpassRmse / start.lowpassRmse,
                       opt.rmse / start.rmse, opt.spectrumPeakRatio / start.spectrumPeakRatio};
        logLowpass += std::log(s.lowpassRatio);
        logRmse += std::log(s.rmseRatio);
        logPeak += std::log(s.peakRatio);
        out.scenes.push_back(s);
    }
    const double n = double(out.scenes.size());
    out.lowpassRatio = std::exp(logLowpass / n);
    out.rmseRatio = std::exp(logRmse / n);
    out.peakRatio = std::exp(logPeak / n);
    out.summary = compare::summarize(results);
    out.command = "weave compare --scenes " + joined(options.holdout) + " --tables " +
                  joined(entries) + " --spp " + std::to_string(spp) + " --backends mask --size " +
                  std::to_string(options.width) + "x" + std::to_string(options.height) +
                  " --seeds 1 --repeat 1 --warmup 0 --reference-spp " +
                  std::to_string(options.reference.spp) + " --out " + holdout.reportDir.string();
    return out;
}

} // namespace weave::optimize
