// The rows of a sweep (sweep_run.hpp): each configuration's row, loaded from its result file
// when a valid one is there (render_cache.hpp), else rendered once per seed and measured
// against its reference; and the sequences over frames (temporal_sweep.hpp).
#include "random_scheme.hpp"
#include "render_cache.hpp"
#include "statistics.hpp"
#include "sweep_common.hpp"
#include "sweep_run.hpp"
#include "weave/resolve/error.hpp"
#include "weave/samplepatterns/table_io.hpp"

namespace weave::compare {

namespace {

render::RenderRequest renderRequest(const SweepRequest& request, const Configuration& c) {
    render::RenderRequest r = sweepRenderRequest(request, c.backend, c.spp, c.filter);
    if (c.planes > 0) r.settings.planes = c.planes;
    if (c.framebuffer) r.settings.framebuffer = *c.framebuffer;
    r.table = c.table;
    r.repeat = request.repeat;
    r.warmup = request.warmup;
    return r;
}

RenderKeyInputs keyInputs(const SweepRequest& request, const Configuration& c,
                          const Reference& reference) {
    RenderKeyInputs in;
    in.scene = request.scene;
    in.width = request.width;
    in.height = request.height;
    in.backend = render::toString(c.backend);
    in.spp = c.spp;
    in.filter = c.filter.name();
    in.table = c.table.hasTable() ? sp::serializeTable(*c.table.table) : c.table.source;
    in.seeds = c.seeds;
    in.planes = c.planes;
    in.framebuffer = c.framebufferName();
    in.repeat = request.repeat;
    in.warmup = request.warmup;
    in.referenceKey = reference.key;
    return in;
}

SkippedCombination skippedOf(const Configuration& c, const std::string& reason) {
    return {c.scheme, render::toString(c.backend), c.filter.name(), c.spp,
            c.planes, c.framebufferName(),         reason};
}

} // namespace

void SweepRun::runSequences(const FilterWork& w, const FilterReferences& references) {
    // Over-frames sequences are not jobs (compare refuses --frames with --emit-jobs): they
    // run in the whole sweep only.
    if (part_ != Part::Everything) return;
    for (const TemporalSequence& s : w.sequences) {
        const std::string label = s.scheme + "/" + toString(s.variation);
        const auto skipped = [&](const std::string& reason) {
            result_.skipped.push_back(
                {label, render::toString(s.backend), s.filter.name(), s.spp, 0, "", reason});
        };
        if (!s.skipReason.empty()) {
            skipped(s.skipReason);
            continue;
        }
        const std::string what = label + "/" + render::toString(s.backend) + " " +
                                 std::to_string(s.spp) + " spp " + s.filter.name() + " on " +
                                 sceneLabel(request_.scene);
        try {
            runTemporalSequence(
                request_, s, result_.references[references.first + w.patternFor("")], device(),
                outDir_, result_, [&](const std::string& frame) { step(1, what + ", " + frame); });
        } catch (const render::RenderError& e) {
            skipped(e.what());
        } catch (const resolve::ResolveError& e) {
            skipped(e.what());
        }
    }
}

void SweepRun::runConfiguration(const FilterWork& w, const Configuration& c,
                                const FilterReferences& references) {
    if (!c.skipReason.empty()) {
        result_.skipped.push_back(skippedOf(c, c.skipReason));
        return;
    }
    const int index = renderIndex_++;
    const std::size_t pattern = w.patternFor(c.tableName());
    const int referenceUnit = references.firstIndex + int(pattern);
    const std::string what = describe(request_, c);
    if (listing()) {
        addUnit({SweepUnit::Kind::Render, index, what, referenceUnit, {}});
        return;
    }
    if (otherUnit(Part::OneRender, index)) return;
    if (part_ == Part::Collect && references.missing[pattern]) {
        addUnit({SweepUnit::Kind::Render, index, what, referenceUnit,
                 "its reference (reference " + std::to_string(referenceUnit) + ") has no result"});
        return;
    }
    if (part_ == Part::OneRender) scope_->found = true;
    const Reference& reference = result_.references[references.first + pattern];
    SweepRow row = sweepRow(request_, c.scheme, c.backend, c.spp, c.filter, c.table);
    row.planes = c.planes;
    row.framebuffer = c.framebufferName();
    row.seeds = c.seeds;
    const std::string key = renderKey(keyInputs(request_, c, reference));
    if (part_ == Part::OneRender) scope_->result = renderResultFile(outDir_, key);
    if (std::optional<StoredRender> stored = readRenderResult(outDir_, key)) {
        if (part_ == Part::OneRender) scope_->wasPresent = true;
        if (result_.device.empty()) result_.device = stored->device;
        if (stored->row) {
            result_.rows.push_back(std::move(*stored->row));
            step(c.seeds, what + " (done before)");
        } else {
            result_.skipped.push_back(skippedOf(c, stored->skipReason));
            step(c.seeds, "skipped " + what + " (before)");
        }
        return;
    }
    if (part_ == Part::Collect) {
        addUnit({SweepUnit::Kind::Render, index, what, referenceUnit,
                 "no valid result " + renderResultFile(outDir_, key).string()});
        return;
    }
    renderRow(c, reference, std::move(row), key);
}

void SweepRun::renderRow(const Configuration& c, const Reference& reference, SweepRow row,
                         const std::string& key) {
    const std::string what = describe(request_, c);
    announce(what);
    std::vector<double> raster, resolveMs, totalMs, wall, rmses, ssims, lowpass, peaks;
    const auto skip = [&](const std::string& reason) {
        result_.skipped.push_back(skippedOf(c, reason));
        writeRenderResult(outDir_, key, {std::nullopt, reason, result_.device});
        step(c.seeds, "skipped " + what + ": " + reason);
    };
    try {
        for (int seed = 1; seed <= c.seeds; ++seed) {
            render::RenderRequest r = renderRequest(request_, c);
            std::string randomTable;
            if (c.table.isRandom() && result_.kind == SceneKind::Moving)
                r.table =
                    render::TableRequest::of(randomMotionTable(c.spp, seed, outDir_, randomTable));
            else if (c.table.isRandom())
                r.seed = std::uint32_t(seed);
            const render::RenderReport report = render::renderScene(r, device());
            if (result_.device.empty()) result_.device = report.device;
            result_.validationMessages += report.validationMessages;
            tell(report);
            raster.push_back(report.frame.timings.rasterMs);
            resolveMs.push_back(report.frame.timings.resolveMs);
            totalMs.push_back(report.frame.timings.totalMs);
            wall.push_back(report.wallMs);
            const ImageMetrics m = measure(report.frame.image, reference.image);
            rmses.push_back(m.rmse);
            ssims.push_back(m.ssim);
            lowpass.push_back(m.lowpassRmse);
            peaks.push_back(m.spectrumPeakRatio);
            row.modelledSamplesShaded = report.frame.cost.samplesShaded;
            row.hardwareCost = report.hardwareCost();
            row.nanSamples += report.frame.nanSamples;
            if (seed == 1) {
                const nlohmann::json j = report.toJson();
                row.pattern = !randomTable.empty() ? randomTable
                              : c.table.isRandom() ? "random"
                                                   : j.value("pattern", std::string{});
                row.rendered = report.frame.image;
            }
        }
    } catch (const render::RenderError& e) {
        skip(e.what());
        return;
    } catch (const resolve::ResolveError& e) {
        skip(e.what());
        return;
    }
    row.rasterMs = median(raster);
    row.resolveMs = median(resolveMs);
    row.totalMs = median(totalMs);
    row.wallMs = median(wall);
    row.metrics.rmse = mean(rmses);
    row.metrics.psnr = psnr(row.metrics.rmse);
    row.metrics.ssim = mean(ssims);
    row.metrics.lowpassRmse = mean(lowpass);
    row.metrics.spectrumPeakRatio = mean(peaks);
    row.rmseStd = standardDeviation(rmses);
    row.lowpassRmseStd = standardDeviation(lowpass);
    row.image = "images/" + imageName(request_.scene, row.pattern, row.backend, row.filter, row.spp,
                                      row.planes, row.framebuffer);
    writeRenderResult(outDir_, key, {row, {}, result_.device});
    result_.rows.push_back(std::move(row));
    step(c.seeds, what);
}

} // namespace weave::compare
