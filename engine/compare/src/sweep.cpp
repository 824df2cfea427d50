#include "weave/compare/sweep.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "random_scheme.hpp"
#include "render_cache.hpp"
#include "statistics.hpp"
#include "weave/compare/exact_reference.hpp"
#include "weave/compare/temporal_sweep.hpp"
#include "weave/io/image_io.hpp"
#include "weave/resolve/error.hpp"
#include "weave/resolve/random_pattern.hpp"
#include "weave/samplepatterns/generator.hpp"
#include "weave/samplepatterns/table_io.hpp"
#include "weave/scene/builtin_scenes.hpp"
#include "weave/scene/scene_loader.hpp"

namespace weave::compare {

namespace {

using render::BackendKind;

bool takesTable(BackendKind kind) {
    return kind == BackendKind::Mask || kind == BackendKind::Grids || kind == BackendKind::Multipass;
}

// One configuration of the sweep: a scheme (or the fixed pattern of ssaa / msaa) through
// one backend at one spp and filter (and, for volumes, planes and framebuffer).
struct Configuration {
    std::string scheme;
    BackendKind backend;
    int spp;
    resolve::Filter filter;
    // None (ssaa, msaa), a table (resolved once, render::requestTable), or random.
    render::TableRequest table;
    int seeds;             // renders: 1, or SweepRequest::seeds for random
    int planes = 0;        // volumes only
    std::optional<render::FramebufferFormat> framebuffer;
    std::string skipReason; // not rendered at all: why (random on moving and volume scenes)

    // "" for none, "random", else the table's name (Reference::pattern of a volume's).
    std::string tableName() const { return table.hasTable() ? table.table->name : table.source; }
};

std::vector<Configuration> configurations(const SweepRequest& request, SceneKind kind,
                                          const resolve::Filter& filter) {
    std::vector<Configuration> out;
    // The given tables at their own spp, once per volume axis point.
    const auto addTables = [&](int planes, std::optional<render::FramebufferFormat> format) {
        for (const render::TableRequest& table : request.tables)
            for (BackendKind backend : request.backends)
                if (takesTable(backend))
                    out.push_back({"table", backend,
                                   int(std::lround(table.table->samplesPerPixel())), filter,
                                   table, 1, planes, format, {}});
    };
    const auto addFor = [&](int spp, int planes, std::optional<render::FramebufferFormat> format) {
        for (Scheme scheme : request.schemes)
            for (BackendKind backend : request.backends) {
                if (!takesTable(backend)) continue;
                const bool random = scheme == Scheme::Random;
                Configuration c{toString(scheme), backend, spp, filter,
                                render::requestTable(tableForScheme(scheme, spp, kind)),
                                random ? request.seeds : 1, planes, format, {}};
                if (random) c.skipReason = randomSkipReason(kind);
                out.push_back(std::move(c));
            }
        for (BackendKind backend : request.backends) {
            if (backend == BackendKind::Ssaa)
                out.push_back({"regular", backend, spp, filter, {}, 1, planes, format, {}});
            if (backend == BackendKind::Msaa)
                out.push_back({"standard", backend, spp, filter, {}, 1, planes, format, {}});
        }
    };
    if (kind == SceneKind::Volume) {
        for (render::FramebufferFormat format : request.framebuffers)
            for (int planes : request.planes) {
                for (int spp : request.spp) addFor(spp, planes, format);
                addTables(planes, format);
            }
    } else {
        for (int spp : request.spp) addFor(spp, 0, std::nullopt);
        addTables(0, std::nullopt);
    }
    return out;
}

render::RenderRequest renderRequest(const SweepRequest& request, const Configuration& c) {
    render::RenderRequest r;
    r.scene = request.scene;
    r.settings.width = request.width;
    r.settings.height = request.height;
    r.settings.spp = c.spp;
    r.settings.filter = c.filter;
    if (c.planes > 0) r.settings.planes = c.planes;
    if (c.framebuffer) r.settings.framebuffer = *c.framebuffer;
    r.backendName = render::toString(c.backend);
    r.table = c.table;
    r.repeat = request.repeat;
    r.warmup = request.warmup;
    r.context = request.context;
    return r;
}

std::string describe(const SweepRequest& request, const Configuration& c) {
    std::string volume;
    if (c.framebuffer)
        volume = " " + std::to_string(c.planes) + " planes " + render::toString(*c.framebuffer);
    return c.scheme + "/" + render::toString(c.backend) + " " + std::to_string(c.spp) + " spp " +
           c.filter.name() + volume + " on " + sceneLabel(request.scene);
}

// `options`: request.reference, or the same without rendering (SweepScope); `ctx` null then.
Reference referenceFor(const SweepRequest& request, const ReferenceOptions& options,
                       SceneKind kind, const resolve::Filter& filter,
                       const render::TableRequest& pattern, const ReferenceLog& log,
                       const vulkan::Context* ctx) {
    switch (kind) {
    case SceneKind::Moving:
        return makeWheelReference(request.scene, request.width, request.height, filter,
                                  options, log);
    case SceneKind::Volume:
        return makeVolumeReference(request.scene, request.width, request.height, filter,
                                   *pattern.table, options, log);
    case SceneKind::Lens:
    case SceneKind::Lit:
        return makeTableReference(request.scene, request.width, request.height, filter,
                                  options, request.context, log, ctx);
    case SceneKind::Flat: break;
    }
    return makeReference(request.scene, request.width, request.height, filter, options,
                         request.context, log, ctx);
}

void writeExrImage(const io::Image& image, const std::filesystem::path& outDir,
                   const std::string& name) {
    writeExrAtomically(image, outDir / "images" / name);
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
    in.framebuffer = c.framebuffer ? render::toString(*c.framebuffer) : "";
    in.repeat = request.repeat;
    in.warmup = request.warmup;
    in.referenceKey = reference.key;
    return in;
}

} // namespace

namespace {

SweepRequest withDefaultsOf(const SweepRequest& request, SceneKind kind) {
    SweepRequest r = request;
    if (r.backends.empty()) r.backends = defaultBackends(kind);
    if (r.spp.empty()) r.spp = defaultSpp(kind);
    if (kind == SceneKind::Volume) {
        if (r.planes.empty()) r.planes = defaultPlanes();
        if (r.framebuffers.empty()) r.framebuffers = defaultFramebuffers();
    }
    return r;
}

} // namespace

SweepRequest withSceneDefaults(const SweepRequest& request) {
    if (request.scene.empty()) throw CompareError("--scene: a scene name or file is required");
    return withDefaultsOf(request, loadSceneKind(request.scene, request.width, request.height));
}

void validate(const SweepRequest& given) {
    if (given.scene.empty()) throw CompareError("--scene: a scene name or file is required");
    if (given.schemes.empty()) throw CompareError("--schemes: at least one scheme is required");
    if (given.filters.empty()) throw CompareError("--filters: at least one filter is required");
    for (const render::TableRequest& table : given.tables) {
        if (!table.hasTable())
            throw CompareError("tables: '" + table.source + "' is not a table (random and the "
                               "default are schemes)");
        const double spp = table.table->samplesPerPixel();
        if (spp != std::round(spp))
            throw CompareError("--tables: '" + table.source + "' has " + std::to_string(spp) +
                               " samples per pixel on average; a table is compared at a whole "
                               "spp (give every cell the same count: stratified=1)");
        if (!given.spp.empty() && !given.schemes.empty() &&
            std::find(given.spp.begin(), given.spp.end(), int(spp)) == given.spp.end()) {
            std::string list;
            for (int s : given.spp) list += (list.empty() ? "" : ",") + std::to_string(s);
            throw CompareError("--tables: '" + table.source + "' has " +
                               std::to_string(int(spp)) + " spp, but the schemes it is judged "
                               "against are at --spp " + list + ": a table is compared with "
                               "tables of its own spp (add " + std::to_string(int(spp)) +
                               " to --spp or drop the table)");
        }
    }
    if (given.width < 1 || given.height < 1)
        throw CompareError("--size: both sides must be at least 1");
    if (given.seeds < 1 || given.seeds > 64)
        throw CompareError("--seeds: " + std::to_string(given.seeds) + " must be between 1 and 64");
    if (given.repeat < 1 || given.warmup < 0)
        throw CompareError("--repeat must be >= 1 and --warmup >= 0");
    try {
        validate(given.reference);
    } catch (const std::invalid_argument& e) {
        throw CompareError(e.what());
    }
    // The scene first: a missing file or malformed JSON fails here, before any device is
    // touched, and its kind decides the tables and the defaults of empty fields.
    const scene::Scene scene = scene::loadScene(given.scene, given.width, given.height);
    const scene::SceneFeatures features = scene.features();
    if (!features.hasVolume &&
        int(features.hasMotion) + int(features.hasAperture) + int(features.hasAreaLight) > 1) {
        std::string needs;
        if (features.hasMotion) needs += "motion (t)";
        if (features.hasAperture) needs += std::string(needs.empty() ? "" : " and ") + "a lens aperture (lens)";
        if (features.hasAreaLight) needs += std::string(needs.empty() ? "" : " and ") + "an area light (light)";
        throw CompareError("--scene: '" + given.scene + "' has " + needs +
                           "; compare ships tables with one dimension beyond xy (xyt, xy-lens or "
                           "xyl), so it compares one of them at a time");
    }
    const SceneKind kind = sceneKindOf(features);
    if (kind != SceneKind::Volume) {
        if (!given.planes.empty())
            throw CompareError("--planes: scene '" + given.scene + "' has no volume");
        if (!given.framebuffers.empty())
            throw CompareError("--framebuffer: scene '" + given.scene + "' has no volume");
    }
    const SweepRequest request = withDefaultsOf(given, kind);
    validateTemporal(request, kind);
    for (int spp : request.spp) {
        if (spp < 1 || spp > resolve::kMaxRandomSpp)
            throw CompareError("--spp: " + std::to_string(spp) + " must be between 1 and " +
                               std::to_string(resolve::kMaxRandomSpp));
        for (Scheme scheme : request.schemes) (void)tableForScheme(scheme, spp, kind);
    }
    for (int planes : request.planes)
        if (planes < 1 || planes > render::kMaxVolumePlanes)
            throw CompareError("--planes: " + std::to_string(planes) + " must be between 1 and " +
                               std::to_string(render::kMaxVolumePlanes));
    if (kind == SceneKind::Moving)
        if (const std::string problem = exactWheelProblem(scene); !problem.empty())
            throw CompareError("--scene: '" + request.scene + "' moves but has no exact "
                               "motion-blur reference: " + problem);
    // The frame plan of one configuration (for flat scenes the reference's own): a size the
    // mask lattice or the grids cannot take fails here.
    render::RenderRequest probe;
    probe.scene = request.scene;
    probe.settings.width = request.width;
    probe.settings.height = request.height;
    if (kind == SceneKind::Flat) {
        probe.settings.spp = request.reference.passSpp;
        probe.backendName = "mask";
        probe.table = render::TableRequest::random();
    } else {
        probe.settings.spp = request.spp.front();
        probe.backendName = "grids";
        probe.table =
            render::requestTable(tableForScheme(Scheme::Accum, request.spp.front(), kind));
        if (kind == SceneKind::Volume) probe.settings.planes = request.planes.front();
    }
    (void)render::planScene(probe);
}

SweepResult runSweep(const SweepRequest& given, const std::filesystem::path& outDir,
                     const SweepProgress& progress, const ReferenceLog& log,
                     const vulkan::Context* context, SweepScope* scope) {
    SweepResult result;
    using Part = SweepScope::Part;
    const Part part = scope ? scope->part : Part::Everything;
    // One context for the whole sweep, made when something needs rendering (a rerun that
    // loads every result touches no device); its messages at destruction are counted below.
    std::optional<vulkan::Context> own;
    const auto device = [&]() -> const vulkan::Context& {
        if (context) return *context;
        if (!own) own.emplace(vulkan::withEnvironment(given.context));
        return *own;
    };
    result.request = withSceneDefaults(given);
    const SweepRequest& request = result.request;
    validate(request);
    // What a render reports beside its image goes to `log`: the loader's warnings once each,
    // and every validation summary (the library prints nothing itself).
    std::vector<std::string> warned;
    const auto tell = [&](const render::RenderReport& report) {
        if (!log) return;
        for (const std::string& warning : report.warnings)
            if (std::find(warned.begin(), warned.end(), warning) == warned.end()) {
                warned.push_back(warning);
                log("warning: " + warning);
            }
        if (report.validationMessages > 0)
            log(std::to_string(report.validationMessages) + " validation message(s) in " +
                report.plan.pattern + ":\n" + report.validationSummary);
    };
    result.kind = loadSceneKind(request.scene, request.width, request.height);
    const SceneKind kind = result.kind;

    // Per filter: its configurations and the patterns that need a reference of their own.
    struct FilterWork {
        resolve::Filter filter;
        std::vector<Configuration> configurations;
        // One default request (one reference for every row), or the xys tables of a volume
        // scene (a reference each).
        std::vector<render::TableRequest> patterns;
        // Over frames (temporal_sweep.hpp): the sequences instead of the configurations.
        std::vector<TemporalSequence> sequences;
    };
    std::vector<FilterWork> work;
    int total = 0, done = 0;
    const bool passReference = kind == SceneKind::Flat || kind == SceneKind::Lens || kind == SceneKind::Lit;
    const int referenceSteps = passReference ? request.reference.spp / request.reference.passSpp : 1;
    for (const resolve::Filter& filter : request.filters) {
        FilterWork w{filter, configurations(request, kind, filter), {}, {}};
        if (!request.frames.empty()) {
            w.configurations.clear();
            w.sequences = temporalSequences(request, filter);
            for (const TemporalSequence& s : w.sequences)
                if (s.skipReason.empty()) total += *std::max_element(request.frames.begin(), request.frames.end());
        }
        if (kind != SceneKind::Volume) w.patterns = {render::TableRequest{}};
        for (const Configuration& c : w.configurations) {
            if (c.skipReason.empty()) total += c.seeds;
            const auto same = [&](const render::TableRequest& p) {
                return p.table->name == c.tableName();
            };
            if (kind == SceneKind::Volume && c.table.hasTable() && c.skipReason.empty() &&
                std::none_of(w.patterns.begin(), w.patterns.end(), same))
                w.patterns.push_back(c.table);
        }
        total += referenceSteps * int(w.patterns.size());
        work.push_back(std::move(w));
    }
    const auto step = [&](int renders, const std::string& what) {
        done += renders;
        if (progress) progress(done, total, what);
    };
    // Only the in-process sweep and a reference's job render a reference (sweep_scope.hpp).
    ReferenceOptions referenceOptions = request.reference;
    referenceOptions.renderMissing = part == Part::Everything || part == Part::OneReference;
    int referenceIndex = 0, renderIndex = 0; // the units' numbers
    const std::string on = " on " + sceneLabel(request.scene);

    for (const FilterWork& w : work) {
        const resolve::Filter& filter = w.filter;
        const std::size_t firstReference = result.references.size();
        const int firstReferenceIndex = referenceIndex;
        const int renders = int(std::count_if(w.configurations.begin(), w.configurations.end(),
                                              [](const Configuration& c) { return c.skipReason.empty(); }));
        const auto holds = [&](int first, int count) {
            return scope && scope->index >= first && scope->index < first + count;
        };
        // A job of one unit passes over the filters that do not hold it.
        if ((part == Part::OneReference && !holds(referenceIndex, int(w.patterns.size()))) ||
            (part == Part::OneRender && !holds(renderIndex, renders))) {
            referenceIndex += int(w.patterns.size());
            renderIndex += renders;
            continue;
        }
        std::vector<bool> missing; // Collect: per pattern, no valid reference in the cache
        for (const render::TableRequest& pattern : w.patterns) {
            const std::string name = pattern.hasTable() ? pattern.table->name : "";
            const std::string what =
                "reference " + filter.name() + (name.empty() ? "" : " " + name);
            const int index = referenceIndex++;
            if (part == Part::List) scope->units.push_back({SweepUnit::Kind::Reference, index, what + on, 0, {}});
            if (part == Part::List || (part == Part::OneReference && index != scope->index)) continue;
            if (progress) progress(done, total, what);
            Reference reference;
            try {
                reference = referenceFor(request, referenceOptions, kind, filter, pattern, log,
                                         referenceOptions.renderMissing ? &device() : nullptr);
            } catch (const ReferenceNotCached& e) {
                if (part != Part::Collect)
                    throw CompareError(what + on + " (reference " + std::to_string(index) +
                                       ") has no result: " + e.what());
                scope->units.push_back({SweepUnit::Kind::Reference, index, what + on, index, e.what()});
                missing.push_back(true);
                result.references.emplace_back().pattern = name;
                continue;
            }
            missing.push_back(false);
            if (part == Part::OneReference) {
                scope->found = true;
                scope->wasPresent = reference.fromCache;
                scope->result = reference.cacheFile;
            }
            result.validationMessages += reference.validationMessages;
            if (part == Part::Everything || part == Part::Collect) // one process writes it
                writeExrImage(reference.image, outDir,
                              referenceImageName(request.scene, filter.name(), name));
            step(referenceSteps, what + (reference.fromCache ? " (from the cache)" : ""));
            result.references.push_back(std::move(reference));
        }
        if (part == Part::OneReference) continue;
        // The pattern (in w.patterns) whose reference scores a table's rows.
        const auto patternOf = [&](const std::string& tableName) -> std::size_t {
            for (std::size_t i = 0; i < w.patterns.size(); ++i)
                if (!w.patterns[i].hasTable() || w.patterns[i].table->name == tableName) return i;
            return 0;
        };

        // Over-frames sequences are not jobs (compare refuses --frames with --emit-jobs): they
        // run in the whole sweep only.
        for (const TemporalSequence& s : w.sequences) {
            if (part != Part::Everything) break;
            const std::string label = s.scheme + "/" + toString(s.variation);
            if (!s.skipReason.empty()) {
                result.skipped.push_back({label, render::toString(s.backend), s.filter.name(), s.spp, 0, "", s.skipReason});
                continue;
            }
            const std::string what = label + "/" + render::toString(s.backend) + " " + std::to_string(s.spp) +
                                     " spp " + s.filter.name() + " on " + sceneLabel(request.scene);
            try {
                runTemporalSequence(request, s, result.references[firstReference + patternOf("")],
                                    device(), outDir, result,
                                    [&](const std::string& frame) { step(1, what + ", " + frame); });
            } catch (const render::RenderError& e) {
                result.skipped.push_back({label, render::toString(s.backend), s.filter.name(), s.spp, 0, "", e.what()});
            } catch (const resolve::ResolveError& e) {
                result.skipped.push_back({label, render::toString(s.backend), s.filter.name(), s.spp, 0, "", e.what()});
            }
        }
        for (const Configuration& c : w.configurations) {
            const std::string framebufferName = c.framebuffer ? render::toString(*c.framebuffer) : "";
            if (!c.skipReason.empty()) {
                result.skipped.push_back({c.scheme, render::toString(c.backend), c.filter.name(), c.spp,
                                          c.planes, framebufferName, c.skipReason});
                continue;
            }
            const int index = renderIndex++;
            const std::size_t pattern = patternOf(c.tableName());
            const int referenceUnit = firstReferenceIndex + int(pattern);
            if (part == Part::List)
                scope->units.push_back({SweepUnit::Kind::Render, index, describe(request, c), referenceUnit, {}});
            if (part == Part::List || (part == Part::OneRender && index != scope->index)) continue;
            if (part == Part::Collect && missing[pattern]) {
                scope->units.push_back({SweepUnit::Kind::Render, index, describe(request, c), referenceUnit,
                                        "its reference (reference " + std::to_string(referenceUnit) +
                                        ") has no result"});
                continue;
            }
            if (part == Part::OneRender) scope->found = true;
            const Reference& reference = result.references[firstReference + pattern];
            SweepRow row;
            row.scene = sceneLabel(request.scene);
            row.scheme = c.scheme;
            row.backend = render::toString(c.backend);
            row.filter = c.filter.name();
            row.spp = c.spp;
            row.width = request.width;
            row.height = request.height;
            row.planes = c.planes;
            row.framebuffer = framebufferName;
            row.seeds = c.seeds;
            if (c.table.hasTable()) {
                row.tileWidth = c.table.table->tileWidth;
                row.tileHeight = c.table.table->tileHeight;
                row.subPixelBits = c.table.table->subPixelBits;
            }
            const std::string key = renderKey(keyInputs(request, c, reference));
            if (part == Part::OneRender) scope->result = renderResultFile(outDir, key);
            if (std::optional<StoredRender> stored = readRenderResult(outDir, key)) {
                if (part == Part::OneRender) scope->wasPresent = true;
                if (result.device.empty()) result.device = stored->device;
                if (stored->row) {
                    result.rows.push_back(std::move(*stored->row));
                    step(c.seeds, describe(request, c) + " (done before)");
                } else {
                    result.skipped.push_back({c.scheme, row.backend, row.filter, c.spp, c.planes,
                                              framebufferName, stored->skipReason});
                    step(c.seeds, "skipped " + describe(request, c) + " (before)");
                }
                continue;
            }
            if (part == Part::Collect) {
                scope->units.push_back({SweepUnit::Kind::Render, index, describe(request, c), referenceUnit,
                                        "no valid result " + renderResultFile(outDir, key).string()});
                continue;
            }
            if (progress) progress(done, total, describe(request, c));
            std::vector<double> raster, resolveMs, totalMs, wall, rmses, psnrs, ssims, lowpass,
                peaks;
            const auto skip = [&](const std::string& reason) {
                result.skipped.push_back({c.scheme, row.backend, row.filter, c.spp, c.planes,
                                          framebufferName, reason});
                writeRenderResult(outDir, key, {std::nullopt, reason, result.device});
                step(c.seeds, "skipped " + describe(request, c) + ": " + reason);
            };
            try {
                for (int seed = 1; seed <= c.seeds; ++seed) {
                    render::RenderRequest r = renderRequest(request, c);
                    std::string randomTable;
                    if (c.table.isRandom() && kind == SceneKind::Moving)
                        r.table = render::TableRequest::of(
                            randomMotionTable(c.spp, seed, outDir, randomTable));
                    else if (c.table.isRandom())
                        r.seed = std::uint32_t(seed);
                    const render::RenderReport report = render::renderScene(r, device());
                    if (result.device.empty()) result.device = report.device;
                    result.validationMessages += report.validationMessages;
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
                        row.pattern = !randomTable.empty()      ? randomTable
                                      : c.table.isRandom() ? "random"
                                                                : j.value("pattern", std::string{});
                        row.rendered = report.frame.image;
                    }
                }
            } catch (const render::RenderError& e) {
                skip(e.what());
                continue;
            } catch (const resolve::ResolveError& e) {
                skip(e.what());
                continue;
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
            row.image = "images/" + imageName(request.scene, row.pattern, row.backend, row.filter,
                                              row.spp, row.planes, row.framebuffer);
            writeRenderResult(outDir, key, {row, {}, result.device});
            result.rows.push_back(std::move(row));
            step(c.seeds, describe(request, c));
        }

        for (std::size_t i = firstReference; i < result.references.size(); ++i) {
            const Reference& reference = result.references[i];
            SweepResult::ReferenceCheck check;
            check.filter = filter.name();
            check.pattern = reference.pattern;
            check.estimate = reference.rmseEstimate;
            check.lowpassEstimate = reference.lowpassRmseEstimate;
            check.smallestRmse = check.smallestLowpassRmse = std::numeric_limits<double>::infinity();
            for (const SweepRow& row : result.rows) {
                if (row.filter != check.filter) continue;
                if (!check.pattern.empty() && row.pattern != check.pattern) continue;
                check.smallestRmse = std::min(check.smallestRmse, row.metrics.rmse);
                check.smallestLowpassRmse = std::min(check.smallestLowpassRmse, row.metrics.lowpassRmse);
            }
            check.converged = check.estimate < 0.1 * check.smallestRmse &&
                              check.lowpassEstimate < 0.1 * check.smallestLowpassRmse;
            result.referenceChecks.push_back(check);
        }
    }
    if (own) { // every render of this sweep ran on it: its log, destruction included, is the count
        const std::shared_ptr<const vulkan::ValidationLog> messages = own->sharedValidationLog();
        own.reset();
        result.validationMessages = std::max(result.validationMessages, messages->count());
    }
    return result;
}

} // namespace weave::compare
