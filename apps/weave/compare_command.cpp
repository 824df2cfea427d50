// weave compare: one scene under every sampling scheme, backend, spp and filter asked for,
// scored against a cached reference; results.csv, results.json, error_vs_time.png,
// index.html and images/ in --out (engine/compare).
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "commands.hpp"
#include "weave/compare/report.hpp"
#include "weave/compare/sweep.hpp"

namespace weave::cli {

namespace {

struct CompareFlags {
    std::string scene;
    std::vector<std::string> schemes{"accum", "interleaved", "random"};
    std::vector<std::string> backends; // empty: the scene's (compare::defaultBackends)
    std::vector<int> spp;              // empty: the scene's (compare::defaultSpp)
    std::vector<int> planes;           // volumes; empty: 20, 40, 128
    std::vector<std::string> framebuffers; // volumes; empty: rgba8, rgba16f
    std::vector<std::string> filters{"box"};
    std::string size = "256x256";
    int seeds = 4;
    int referenceSpp = 0; // 0: automatic (autoReferenceSpp)
    int repeat = 3;
    int warmup = 1;
    std::string cache;
    std::string out;
    bool quick = false;
    bool noPlot = false;
    bool validate = false;
    std::string device;
};

constexpr int kMaxCompareSide = 4096;

// --quick: a small sweep of the default scene that finishes in a few minutes on two cores;
// flags given explicitly still win. A moving or volume scene keeps its own backends and spp
// (compare::defaultBackends, defaultSpp): the flat scenes' choice has no tables there.
void applyQuick(CompareFlags& f, const CLI::App& cmd) {
    if (!f.quick) return;
    if (cmd.count("--scene") == 0) f.scene = "fence";
    const Size2 size = parseSize("--size", cmd.count("--size") == 0 ? "128x128" : f.size, kMaxCompareSide);
    if (compare::loadSceneKind(f.scene, size.width, size.height) == compare::SceneKind::Flat) {
        if (cmd.count("--backends") == 0) f.backends = {"mask", "grids", "ssaa"};
        if (cmd.count("--spp") == 0) f.spp = {4, 16};
    }
    if (cmd.count("--size") == 0) f.size = "128x128";
    if (cmd.count("--seeds") == 0) f.seeds = 2;
    if (cmd.count("--repeat") == 0) f.repeat = 1;
}

// The reference must be about ten times more accurate than the best image it judges. Its
// error falls at least as 1 / sqrt(spp) (stratified samples converge faster at edges), so
// 128 x the largest spp of the sweep, at least 256 spp, in an even number of passes.
int autoReferenceSpp(const std::vector<int>& spp, int passSpp) {
    const int largest = spp.empty() ? 1 : *std::max_element(spp.begin(), spp.end());
    const long need = std::max(256L, 128L * largest);
    long passes = (need + passSpp - 1) / passSpp;
    passes += passes % 2;
    return static_cast<int>(passes * passSpp);
}

compare::SweepRequest toRequest(const CompareFlags& f) {
    if (f.scene.empty()) throw UsageError("--scene: a built-in scene name or a scene file is required");
    if (f.out.empty()) throw UsageError("--out: an output folder is required");
    compare::SweepRequest r;
    r.scene = f.scene;
    r.schemes.clear();
    for (const std::string& name : f.schemes) {
        try {
            r.schemes.push_back(compare::parseScheme(name));
        } catch (const std::exception& e) {
            throw UsageError(std::string("--schemes: ") + e.what());
        }
    }
    r.backends.clear();
    for (const std::string& name : f.backends) {
        try {
            r.backends.push_back(render::parseBackend(name));
        } catch (const std::exception& e) {
            throw UsageError(std::string("--backends: ") + e.what());
        }
    }
    r.filters.clear();
    for (const std::string& name : f.filters) {
        try {
            r.filters.push_back(resolve::parseFilter(name));
        } catch (const std::exception& e) {
            throw UsageError(std::string("--filters: ") + e.what());
        }
    }
    r.spp = f.spp;
    for (int planes : f.planes) {
        if (planes < 1 || planes > render::kMaxVolumePlanes)
            throw UsageError("--planes: " + std::to_string(planes) + " must be between 1 and " +
                             std::to_string(render::kMaxVolumePlanes));
        r.planes.push_back(planes);
    }
    for (const std::string& name : f.framebuffers) {
        try {
            r.framebuffers.push_back(render::parseFramebufferFormat(name));
        } catch (const std::exception& e) {
            throw UsageError(std::string("--framebuffer: ") + e.what());
        }
    }
    const Size2 size = parseSize("--size", f.size, kMaxCompareSide);
    r.width = size.width;
    r.height = size.height;
    try {
        r = compare::withSceneDefaults(r);
    } catch (const compare::CompareError& e) {
        throw UsageError(e.what());
    }
    r.seeds = f.seeds;
    r.repeat = f.repeat;
    r.warmup = f.warmup;
    if (f.referenceSpp < 0) throw UsageError("--reference-spp: must be 0 (automatic) or positive");
    r.reference.spp = f.referenceSpp > 0 ? f.referenceSpp : autoReferenceSpp(r.spp, r.reference.passSpp);
    r.reference.cacheDir = f.cache.empty() ? std::filesystem::path(f.out) / ".cache"
                                           : std::filesystem::path(f.cache);
    r.context.device = f.device;
    r.context.validation = f.validate;
    r.context = vulkan::withEnvironment(r.context);
    try {
        compare::validate(r);
    } catch (const compare::CompareError& e) {
        throw UsageError(e.what());
    }
    return r;
}

// A progress bar on stderr: redrawn in place on a terminal, one line per step otherwise
// (logs stay readable).
class ProgressBar {
public:
    ProgressBar() : terminal_(isatty(STDERR_FILENO) != 0) {}
    void operator()(int done, int total, const std::string& what) {
        constexpr int kWidth = 30;
        const int filled = total > 0 ? done * kWidth / total : kWidth;
        std::string bar(std::size_t(filled), '#');
        bar.resize(kWidth, '.');
        if (terminal_)
            std::fprintf(stderr, "\r\033[K[%s] %d/%d %s", bar.c_str(), done, total, what.c_str());
        else
            std::fprintf(stderr, "weave compare: [%s] %d/%d %s\n", bar.c_str(), done, total,
                         what.c_str());
        std::fflush(stderr);
    }
    // A line of its own that the next redraw does not overwrite.
    void message(const std::string& text) {
        std::fprintf(stderr, "%sweave compare: %s\n", terminal_ ? "\r\033[K" : "", text.c_str());
    }
    void finish() {
        if (terminal_) std::fprintf(stderr, "\n");
    }

private:
    bool terminal_;
};

void runCompare(const CompareFlags& flags) {
    const compare::SweepRequest request = toRequest(flags);
    if (!flags.noPlot) compare::checkPlotting();
    const std::filesystem::path out(flags.out);
    compare::prepareOutputDir(out);

    ProgressBar bar;
    const compare::SweepResult result =
        compare::runSweep(request, out, [&](int done, int total, const std::string& what) {
            bar(done, total, what);
        },
        [&](const std::string& message) { bar.message(message); });
    bar.finish();
    compare::writeReport(result, request, out, {.plot = !flags.noPlot});

    for (const compare::SkippedCombination& s : result.skipped) {
        const std::string volume = s.planes > 0 ? ", " + std::to_string(s.planes) + " planes " + s.framebuffer : "";
        std::fprintf(stderr, "weave compare: skipped %s / %s, %d spp, %s%s: %s\n", s.scheme.c_str(),
                     s.backend.c_str(), s.spp, s.filter.c_str(), volume.c_str(), s.reason.c_str());
    }
    for (const compare::SweepResult::ReferenceCheck& c : result.referenceChecks)
        if (!c.converged)
            std::fprintf(stderr,
                         "weave compare: WARNING: the %s reference is NOT converged enough to "
                         "judge these images: its error estimate (RMSE %.3g, low-pass %.3g) is "
                         "not below a tenth of the smallest error it judges (RMSE %.3g, "
                         "low-pass %.3g); raise --reference-spp (recorded in results.json)\n",
                         c.filter.c_str(), c.estimate, c.lowpassEstimate, c.smallestRmse,
                         c.smallestLowpassRmse);
    std::fprintf(stderr, "weave compare: wrote %s (%zu rows, %zu skipped), results.json, %sindex.html, images/\n",
                 (out / "results.csv").string().c_str(), result.rows.size(), result.skipped.size(),
                 flags.noPlot ? "" : "error_vs_time.png, ");
}

} // namespace

void addCompareCommand(CLI::App& app, Actions& actions) {
    auto f = std::make_shared<CompareFlags>();
    CLI::App* cmd = app.add_subcommand(
        "compare", "Render a scene with every scheme x backend x spp x filter, score each "
                   "against a cached reference, write a table, a plot and an HTML report");
    cmd->add_option("--scene", f->scene, "Built-in scene (zoneplate, checker-horizon, fence, "
                                          "triangles; wheel: motion blur; marschner-lobb, "
                                          "walnut: volumes) or a scene file (--quick: fence)");
    cmd->add_option("--schemes", f->schemes, "accum, interleaved, random (comma-separated)")
        ->delimiter(',')
        ->capture_default_str();
    cmd->add_option("--backends", f->backends,
                    "mask, grids, multipass, ssaa, msaa (comma-separated; ssaa and msaa are "
                    "rows of their own fixed patterns; default: mask, moving scenes grids and "
                    "multipass, volumes grids)")
        ->delimiter(',');
    cmd->add_option("--spp", f->spp, "Samples per pixel (comma-separated; default 1,4,16, moving "
                                      "scenes 16, volumes 1)")
        ->delimiter(',');
    cmd->add_option("--planes", f->planes, "Volume scenes: slicing plane counts, a sweep axis "
                                            "(comma-separated; default 20,40,128)")
        ->delimiter(',');
    cmd->add_option("--framebuffer", f->framebuffers,
                    "Volume scenes: rgba8, rgba16f, rgba32f, a sweep axis (comma-separated; "
                    "default rgba8,rgba16f)")
        ->delimiter(',');
    cmd->add_option("--filters", f->filters, "box, tent, gaussian, mitchell, lanczos3 "
                                              "(comma-separated, '-hdr' suffix allowed)")
        ->delimiter(',')
        ->capture_default_str();
    cmd->add_option("--size", f->size, "Image size WxH")->capture_default_str();
    cmd->add_option("--seeds", f->seeds, "Seeds per random configuration (mean and spread)")
        ->capture_default_str();
    cmd->add_option("--reference-spp", f->referenceSpp,
                    "Reference samples per pixel, an even number of 64-spp passes (0: 128 x the "
                    "largest --spp, at least 256)")
        ->capture_default_str();
    cmd->add_option("--repeat", f->repeat, "Timed frames per render (median)")->capture_default_str();
    cmd->add_option("--warmup", f->warmup, "Untimed frames first")->capture_default_str();
    cmd->add_option("--cache", f->cache, "Reference cache folder (default: OUT/.cache)");
    cmd->add_option("--out", f->out, "Output folder")->required();
    cmd->add_flag("--quick", f->quick, "A small sweep: fence (unless --scene), mask, grids and "
                                        "ssaa at 4 and 16 spp, 128x128, 2 seeds, 1 timed frame");
    cmd->add_flag("--no-plot", f->noPlot, "Do not draw error_vs_time.png (no matplotlib needed)");
    cmd->add_option("--device", f->device, "Vulkan device by name substring (or WEAVE_DEVICE)");
    cmd->add_flag("--validate", f->validate, "Khronos validation layer on (or WEAVE_VALIDATE=1)");
    actions.emplace_back(cmd, [f, cmd] {
        applyQuick(*f, *cmd);
        runCompare(*f);
    });
}

} // namespace weave::cli
