#include "weave/compare/temporal_sweep.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <set>
#include <sstream>

#include "render_cache.hpp"
#include "statistics.hpp"
#include "sweep_common.hpp"
#include "weave/render/gpu_temporal.hpp"
#include "weave/render/session.hpp"
#include "weave/resolve/error.hpp"

namespace weave::compare {

namespace {

using render::BackendKind;
using temporal::TemporalMode;
using temporal::Variation;

constexpr int kMaxFrames = 1024;

// The variations a scheme takes when none are asked for.
std::vector<Variation> defaultVariations(const render::TableRequest& table) {
    if (table.isRandom()) return {Variation::Static, Variation::Reseed};
    if (table.table->cellCount() == 1)
        return {Variation::Static, Variation::Taa8, Variation::Taa16, Variation::Sequence};
    return {Variation::Static, Variation::Offset, Variation::Sequence};
}

int maxFrames(const SweepRequest& request) {
    return request.frames.empty() ? 1
                                  : *std::max_element(request.frames.begin(), request.frames.end());
}

std::string parameterOf(const temporal::TemporalOptions& mode) {
    std::ostringstream s;
    if (mode.mode == TemporalMode::Mean) s << mode.window;
    if (mode.mode == TemporalMode::Ema) s << mode.alpha;
    return s.str();
}

render::RenderRequest frameRequest(const SweepRequest& request, const TemporalSequence& s,
                                   std::uint64_t frame) {
    render::RenderRequest r = sweepRenderRequest(request, s.backend, s.spp, s.filter);
    if (s.table.isRandom()) {
        r.table = s.table;
        r.seed = std::uint32_t(1 + (s.variation == Variation::Reseed ? frame : 0));
    } else {
        r.table =
            render::TableRequest::of(temporal::tableOfFrame(*s.table.table, s.variation, frame));
    }
    return r;
}

} // namespace

std::uint64_t historyBytesPerPixel(TemporalMode mode) {
    switch (mode) {
    case TemporalMode::None:
        return 0;
    case TemporalMode::Mean:
        return 64;
    case TemporalMode::Ema:
        return 32;
    }
    return 0;
}

std::vector<TemporalSequence> temporalSequences(const SweepRequest& request,
                                                const resolve::Filter& filter) {
    std::vector<TemporalSequence> out;
    const auto add = [&](const std::string& scheme, int spp, const render::TableRequest& table) {
        for (BackendKind backend : request.backends) {
            const std::vector<Variation> variations =
                request.variations.empty() ? defaultVariations(table) : request.variations;
            for (Variation v : variations) {
                TemporalSequence s{scheme, backend, spp, filter, table, v, {}};
                if (!takesTable(backend))
                    s.skipReason =
                        "over frames needs a table or random to vary (mask, grids, multipass); " +
                        render::toString(backend) + " samples its own fixed pattern";
                else if (table.isRandom() && backend != BackendKind::Mask)
                    s.skipReason = "random renders through mask only";
                else
                    s.skipReason =
                        temporal::variationProblem(v, table.hasTable() ? &*table.table : nullptr);
                out.push_back(std::move(s));
            }
        }
    };
    for (int spp : request.spp)
        for (Scheme scheme : request.schemes)
            add(toString(scheme), spp,
                render::requestTable(tableForScheme(scheme, spp, SceneKind::Flat)));
    for (const render::TableRequest& table : request.tables)
        add("table", int(std::lround(table.table->samplesPerPixel())), table);
    return out;
}

std::vector<temporal::TemporalOptions> temporalModes(const SweepRequest& request) {
    std::vector<TemporalMode> modes = request.temporal;
    if (modes.empty()) modes = {TemporalMode::Mean, TemporalMode::Ema};
    std::vector<temporal::TemporalOptions> out;
    for (TemporalMode m : modes)
        out.push_back({m, request.temporalWindow > 0 ? request.temporalWindow : maxFrames(request),
                       request.emaAlpha});
    return out;
}

void validateTemporal(const SweepRequest& request, SceneKind kind) {
    if (request.frames.empty()) {
        if (!request.temporal.empty())
            throw CompareError("--temporal: needs --frames (the frame counts to score)");
        if (!request.variations.empty()) throw CompareError("--variations: needs --frames");
        return;
    }
    std::set<int> seen;
    for (int f : request.frames) {
        if (f < 1 || f > kMaxFrames)
            throw CompareError("--frames: " + std::to_string(f) + " must be between 1 and " +
                               std::to_string(kMaxFrames));
        if (!seen.insert(f).second)
            throw CompareError("--frames: " + std::to_string(f) + " is given twice");
    }
    if (kind != SceneKind::Flat)
        throw CompareError("--frames: scene '" + request.scene + "' is " + toString(kind) +
                           "; the sweep over frames takes flat scenes (a still reference)");
    for (const temporal::TemporalOptions& mode : temporalModes(request)) {
        try {
            temporal::validate(mode);
        } catch (const temporal::TemporalError& e) {
            throw CompareError(std::string(mode.mode == TemporalMode::Mean ? "--temporal-window: "
                                                                           : "--ema-alpha: ") +
                               e.what());
        }
    }
}

void runTemporalSequence(const SweepRequest& request, const TemporalSequence& s,
                         const Reference& reference, const vulkan::Context& ctx,
                         const std::filesystem::path& outDir, SweepResult& result,
                         const std::function<void(const std::string&)>& frameDone) {
    const std::vector<temporal::TemporalOptions> modes = temporalModes(request);
    std::vector<std::unique_ptr<render::GpuTemporal>> histories;
    for (const temporal::TemporalOptions& mode : modes)
        histories.push_back(std::make_unique<render::GpuTemporal>(ctx, mode));
    const std::set<int> scored(request.frames.begin(), request.frames.end());
    const std::size_t before = ctx.sharedValidationLog()->count();

    // A static variation renders one session's frames; every other one a session per frame.
    std::unique_ptr<render::RenderSession> session;
    std::vector<double> raster, resolveMs, total, wall;
    std::uint64_t coverage = 0, bytes = 0, tableBits = 0, nanSamples = 0;
    std::vector<std::uint64_t> historyBytes(modes.size(), 0);
    const int frames = maxFrames(request);
    for (int f = 0; f < frames; ++f) {
        const bool newTable = !session || (s.variation != Variation::Static);
        if (newTable) {
            session.reset();
            session = std::make_unique<render::RenderSession>(
                ctx, frameRequest(request, s, std::uint64_t(f)));
            session->setOutput(false, [&](const vk::raii::CommandBuffer& cmd,
                                          const vulkan::Image& image, vk::ImageLayout layout) {
                for (auto& h : histories) h->record(cmd, image, layout);
            });
            if (s.variation == Variation::Sequence || f == 0)
                tableBits += session->plan().hardwareCost.tableBits;
        }
        const auto start = std::chrono::steady_clock::now();
        const render::FrameResult frame = session->renderFrame();
        wall.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count());
        raster.push_back(frame.timings.rasterMs);
        resolveMs.push_back(frame.timings.resolveMs);
        total.push_back(frame.timings.totalMs);
        render::RenderReport report;
        report.frame = frame;
        report.plan = session->plan();
        const render::HardwareCost hw = report.hardwareCost();
        coverage += hw.coverageTests;
        bytes += hw.resolveBytes();
        nanSamples += frame.nanSamples;
        const std::uint64_t pixels = std::uint64_t(request.width) * std::uint64_t(request.height);
        for (std::size_t m = 0; m < modes.size(); ++m)
            historyBytes[m] += historyBytesPerPixel(modes[m].mode) * pixels;
        frameDone("frame " + std::to_string(f + 1) + "/" + std::to_string(frames));
        if (!scored.count(f + 1)) continue;
        for (std::size_t m = 0; m < modes.size(); ++m) {
            SweepRow row = sweepRow(request, s.scheme, s.backend, s.spp, s.filter, s.table);
            row.pattern = s.table.isRandom() ? "random" : s.table.table->name;
            row.rasterMs = median(raster);
            row.resolveMs = median(resolveMs);
            row.totalMs = median(total);
            row.wallMs = median(wall);
            row.rendered = histories[m]->downloadOutput();
            row.metrics = measure(row.rendered, reference.image);
            row.modelledSamplesShaded = frame.cost.samplesShaded;
            row.hardwareCost = hw;
            row.nanSamples = nanSamples;
            row.overFrames = true;
            row.frames = f + 1;
            row.temporal = temporal::toString(modes[m].mode);
            row.temporalParameter = parameterOf(modes[m]);
            row.variation = temporal::toString(s.variation);
            row.accumulatedCoverageTests = coverage;
            row.accumulatedBytes = bytes + historyBytes[m];
            row.accumulatedTableBits = tableBits;
            row.temporalRejectedPixels = histories[m]->rejectedPixels();
            const std::string name = imageName(request.scene,
                                               row.pattern + "." + row.variation + "." +
                                                   modes[m].label() + ".f" + std::to_string(f + 1),
                                               row.backend, row.filter, row.spp);
            row.image = "images/" + name;
            writeExrAtomically(row.rendered, outDir / "images" / name);
            result.rows.push_back(std::move(row));
        }
    }
    session.reset();
    if (result.device.empty()) result.device = ctx.info().name;
    result.validationMessages += ctx.sharedValidationLog()->count() - before;
}

} // namespace weave::compare
