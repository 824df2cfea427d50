#include "weave/compare/sweep.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "weave/io/image_io.hpp"
#include "weave/resolve/error.hpp"
#include "weave/resolve/random_pattern.hpp"
#include "weave/samplepatterns/table_io.hpp"
#include "weave/scene/builtin_scenes.hpp"

namespace weave::compare {

namespace {

using render::BackendKind;

bool takesTable(BackendKind kind) {
    return kind == BackendKind::Mask || kind == BackendKind::Grids || kind == BackendKind::Multipass;
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double mean(const std::vector<double>& values) {
    double sum = 0;
    for (double v : values) sum += v;
    return sum / double(values.size());
}

// Sample standard deviation (n - 1): the spread of one seed's result around the mean.
double standardDeviation(const std::vector<double>& values) {
    if (values.size() < 2) return 0;
    const double m = mean(values);
    double sum = 0;
    for (double v : values) sum += (v - m) * (v - m);
    return std::sqrt(sum / double(values.size() - 1));
}

// One configuration of the sweep: a scheme (or the fixed pattern of ssaa / msaa) through
// one backend at one spp and filter.
struct Configuration {
    std::string scheme;
    BackendKind backend;
    int spp;
    resolve::Filter filter;
    std::string tableName; // "", a shipped table, or "random"
    int seeds;             // renders: 1, or SweepRequest::seeds for random
};

std::vector<Configuration> configurations(const SweepRequest& request,
                                          const resolve::Filter& filter) {
    std::vector<Configuration> out;
    for (int spp : request.spp) {
        for (Scheme scheme : request.schemes)
            for (BackendKind backend : request.backends) {
                if (!takesTable(backend)) continue;
                const bool random = scheme == Scheme::Random;
                out.push_back({toString(scheme), backend, spp, filter,
                               random ? "random" : tableForScheme(scheme, spp),
                               random ? request.seeds : 1});
            }
        for (BackendKind backend : request.backends) {
            if (backend == BackendKind::Ssaa) out.push_back({"regular", backend, spp, filter, "", 1});
            if (backend == BackendKind::Msaa) out.push_back({"standard", backend, spp, filter, "", 1});
        }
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
    r.backendName = render::toString(c.backend);
    r.tableName = c.tableName;
    r.repeat = request.repeat;
    r.warmup = request.warmup;
    r.context = request.context;
    return r;
}

std::string describe(const SweepRequest& request, const Configuration& c) {
    return c.scheme + "/" + render::toString(c.backend) + " " + std::to_string(c.spp) + " spp " +
           c.filter.name() + " on " + sceneLabel(request.scene);
}

// Characters outside [A-Za-z0-9._-] become '-', so that any scene file name makes a plain
// file name.
std::string fileSafe(std::string name) {
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-')
            c = '-';
    return name;
}

void writeExrImage(const io::Image& image, const std::filesystem::path& outDir,
                   const std::string& name) {
    std::filesystem::create_directories(outDir / "images");
    io::writeExr(image, (outDir / "images" / name).string());
}

} // namespace

std::string toString(Scheme scheme) {
    switch (scheme) {
    case Scheme::Accum: return "accum";
    case Scheme::Interleaved: return "interleaved";
    case Scheme::Random: return "random";
    }
    return "?";
}

Scheme parseScheme(const std::string& name) {
    if (name == "accum") return Scheme::Accum;
    if (name == "interleaved") return Scheme::Interleaved;
    if (name == "random") return Scheme::Random;
    throw CompareError("unknown scheme '" + name + "' (expected accum, interleaved, random)");
}

std::string tableForScheme(Scheme scheme, int spp) {
    if (scheme == Scheme::Interleaved) {
        try {
            return render::defaultTableFor(spp);
        } catch (const render::RenderError&) {
            throw CompareError("scheme interleaved has no shipped table for " +
                               std::to_string(spp) + " spp (il-4x4-" + std::to_string(spp) +
                               " or il-2x2-" + std::to_string(spp) + ")");
        }
    }
    if (scheme == Scheme::Accum) {
        const std::string name = "accum-1x1-" + std::to_string(spp);
        const std::vector<std::string> shipped = sp::shippedTableNames();
        if (std::find(shipped.begin(), shipped.end(), name) == shipped.end())
            throw CompareError("scheme accum has no shipped table for " + std::to_string(spp) +
                               " spp (" + name + ")");
        return name;
    }
    return "random";
}

std::string sceneLabel(const std::string& scene) {
    if (scene::isBuiltinScene(scene)) return scene;
    return std::filesystem::path(scene).stem().string();
}

std::string imageName(const std::string& scene, const std::string& pattern,
                      const std::string& backend, const std::string& filter, int spp) {
    return fileSafe(sceneLabel(scene) + "_" + pattern + "_" + backend + "_" + filter + "_" +
                    std::to_string(spp)) +
           ".exr";
}

std::string referenceImageName(const std::string& scene, const std::string& filter) {
    return fileSafe(sceneLabel(scene) + "_reference_" + filter) + ".exr";
}

void validate(const SweepRequest& request) {
    if (request.scene.empty()) throw CompareError("--scene: a scene name or file is required");
    if (request.schemes.empty()) throw CompareError("--schemes: at least one scheme is required");
    if (request.backends.empty()) throw CompareError("--backends: at least one backend is required");
    if (request.spp.empty()) throw CompareError("--spp: at least one sample count is required");
    if (request.filters.empty()) throw CompareError("--filters: at least one filter is required");
    if (request.width < 1 || request.height < 1)
        throw CompareError("--size: both sides must be at least 1");
    if (request.seeds < 1 || request.seeds > 64)
        throw CompareError("--seeds: " + std::to_string(request.seeds) + " must be between 1 and 64");
    if (request.repeat < 1 || request.warmup < 0)
        throw CompareError("--repeat must be >= 1 and --warmup >= 0");
    for (int spp : request.spp) {
        if (spp < 1 || spp > resolve::kMaxRandomSpp)
            throw CompareError("--spp: " + std::to_string(spp) + " must be between 1 and " +
                               std::to_string(resolve::kMaxRandomSpp));
        for (Scheme scheme : request.schemes) (void)tableForScheme(scheme, spp);
    }
    try {
        validate(request.reference);
    } catch (const std::invalid_argument& e) {
        throw CompareError(e.what());
    }
    // The reference's own frame plan: a bad scene (missing file, malformed JSON) or a size
    // the mask lattice cannot take fails here, before any device is touched.
    render::RenderRequest probe;
    probe.scene = request.scene;
    probe.settings.width = request.width;
    probe.settings.height = request.height;
    probe.settings.spp = request.reference.passSpp;
    probe.backendName = "mask";
    probe.tableName = "random";
    (void)render::planScene(probe);
}

SweepResult runSweep(const SweepRequest& request, const std::filesystem::path& outDir,
                     const SweepProgress& progress, const ReferenceLog& log) {
    validate(request);
    SweepResult result;

    int total = 0, done = 0;
    const int referencePasses = request.reference.spp / request.reference.passSpp;
    for (const resolve::Filter& filter : request.filters) {
        total += referencePasses;
        for (const Configuration& c : configurations(request, filter)) total += c.seeds;
    }
    const auto step = [&](int renders, const std::string& what) {
        done += renders;
        if (progress) progress(done, total, what);
    };

    for (const resolve::Filter& filter : request.filters) {
        if (progress) progress(done, total, "reference " + filter.name());
        Reference reference = makeReference(request.scene, request.width, request.height, filter,
                                            request.reference, request.context, log);
        result.validationMessages += reference.validationMessages;
        writeExrImage(reference.image, outDir, referenceImageName(request.scene, filter.name()));
        step(referencePasses, "reference " + filter.name() +
                                  (reference.fromCache ? " (from the cache)" : ""));

        for (const Configuration& c : configurations(request, filter)) {
            if (progress) progress(done, total, describe(request, c));
            SweepRow row;
            row.scene = sceneLabel(request.scene);
            row.scheme = c.scheme;
            row.backend = render::toString(c.backend);
            row.filter = c.filter.name();
            row.spp = c.spp;
            row.width = request.width;
            row.height = request.height;
            row.seeds = c.seeds;
            std::vector<double> raster, resolveMs, totalMs, wall, rmses, psnrs, ssims, lowpass,
                peaks;
            try {
                for (int seed = 1; seed <= c.seeds; ++seed) {
                    render::RenderRequest r = renderRequest(request, c);
                    if (c.tableName == "random") r.seed = std::uint32_t(seed);
                    const render::RenderReport report = render::renderScene(r);
                    if (result.device.empty()) result.device = report.device;
                    result.validationMessages += report.validationMessages;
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
                    row.nanSamples += report.frame.nanSamples;
                    if (seed == 1) {
                        const nlohmann::json j = report.toJson();
                        row.pattern = c.tableName == "random" ? "random"
                                                              : j.value("pattern", std::string{});
                        row.rendered = report.frame.image;
                    }
                }
            } catch (const render::RenderError& e) {
                result.skipped.push_back({c.scheme, row.backend, row.filter, c.spp, e.what()});
                step(c.seeds, "skipped " + describe(request, c) + ": " + e.what());
                continue;
            } catch (const resolve::ResolveError& e) {
                result.skipped.push_back({c.scheme, row.backend, row.filter, c.spp, e.what()});
                step(c.seeds, "skipped " + describe(request, c) + ": " + e.what());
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
                                              row.spp);
            writeExrImage(row.rendered, outDir, row.image.substr(std::string("images/").size()));
            result.rows.push_back(std::move(row));
            step(c.seeds, describe(request, c));
        }

        SweepResult::ReferenceCheck check;
        check.filter = filter.name();
        check.estimate = reference.rmseEstimate;
        check.lowpassEstimate = reference.lowpassRmseEstimate;
        check.smallestRmse = check.smallestLowpassRmse = std::numeric_limits<double>::infinity();
        for (const SweepRow& row : result.rows) {
            if (row.filter != check.filter) continue;
            check.smallestRmse = std::min(check.smallestRmse, row.metrics.rmse);
            check.smallestLowpassRmse = std::min(check.smallestLowpassRmse, row.metrics.lowpassRmse);
        }
        check.converged = check.estimate < 0.1 * check.smallestRmse &&
                          check.lowpassEstimate < 0.1 * check.smallestLowpassRmse;
        result.referenceChecks.push_back(check);
        result.references.push_back(std::move(reference));
    }
    return result;
}

} // namespace weave::compare
