// weave compare: one scene (or a study of several, --scenes) under every sampling scheme,
// table, backend, spp and filter asked for, scored against a cached reference; results.csv,
// summary.csv, results.json, error_vs_time.png, error_vs_cost.png, index.html, images/ and
// renders/ in --out (engine/compare).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "commands.hpp"
#include "compare_jobs.hpp"
#include "compare_moving_camera.hpp"
#include "compare_temporal_flags.hpp"
#include "progress_bar.hpp"
#include "weave/compare/report.hpp"
#include "weave/compare/study.hpp"
#include "weave/compare/summary.hpp"
#include "weave/compare/sweep.hpp"
#include "weave/render/table_request.hpp"

namespace weave::cli {

namespace {

struct CompareFlags {
    std::string scene;
    std::vector<std::string> scenes; // a study: every scene, each against its own reference
    std::vector<std::string> tables; // shipped names, files, generator specs
    std::vector<std::string> schemes{"accum", "interleaved", "random"}; // with --tables: accum
    std::vector<std::string> backends;     // empty: the scene's (compare::defaultBackends)
    std::vector<int> spp;                  // empty: the scene's (compare::defaultSpp)
    std::vector<int> planes;               // volumes; empty: 20, 40, 128
    std::vector<std::string> framebuffers; // volumes; empty: rgba8, rgba16f
    std::vector<std::string> filters{"box"};
    std::string size = "256x256";
    int seeds = 4;
    int referenceSpp = 0; // 0: automatic (autoReferenceSpp)
    int repeat = 3;
    int warmup = 1;
    std::string cache;
    std::string pipelineCache; // empty: CACHE/pipelines
    std::string out;
    bool quick = false;
    bool noPlot = false;
    bool validate = false;
    std::string device;
    // Scale-out (compare_jobs.hpp): --emit-jobs DIR, --job DIR ID, --collect DIR, and the
    // hidden --jobs-part that --job and --collect run the recorded arguments with.
    std::string emitJobs;
    std::vector<std::string> job;
    std::string collect;
    std::string jobsPart;
    TemporalFlags temporal; // --frames, --temporal, ... (compare_temporal_flags.hpp)
};

constexpr int kMaxCompareSide = 4096;

// --quick: a small sweep of the default scene that finishes in a few minutes on two cores;
// flags given explicitly still win. A moving or volume scene keeps its own backends and spp
// (compare::defaultBackends, defaultSpp): the flat scenes' choice has no tables there.
void applyQuick(CompareFlags& f, const CLI::App& cmd) {
    if (!f.quick) return;
    if (cmd.count("--scene") == 0 && f.scenes.empty()) f.scene = "fence";
    if (f.scene.empty()) f.scene = f.scenes.front();
    const Size2 size =
        parseSize("--size", cmd.count("--size") == 0 ? "128x128" : f.size, kMaxCompareSide);
    if (compare::loadSceneKind(f.scene, size.width, size.height) == compare::SceneKind::Flat) {
        if (cmd.count("--backends") == 0) f.backends = {"mask", "grids", "ssaa"};
        if (cmd.count("--spp") == 0) f.spp = {4, 16};
    }
    if (cmd.count("--size") == 0) f.size = "128x128";
    if (cmd.count("--seeds") == 0) f.seeds = 2;
    if (cmd.count("--repeat") == 0) f.repeat = 1;
}

// --tables: each entry resolved once (render::requestTable: a shipped name, a file or a
// generator spec); two entries of the same table name are an error (their rows and images
// would collide).
std::vector<render::TableRequest> requestTables(const std::vector<std::string>& entries) {
    std::vector<render::TableRequest> tables;
    std::set<std::string> names;
    for (const std::string& entry : entries) {
        render::TableRequest table;
        try {
            table = render::requestTable(entry);
        } catch (const std::exception& e) {
            throw UsageError(std::string("--tables: ") + e.what());
        }
        if (!table.hasTable())
            throw UsageError("--tables: '" + entry +
                             "' is not a table (random is a scheme: "
                             "--schemes random)");
        if (!names.insert(table.table->name).second)
            throw UsageError("--tables: '" + entry + "' is the table " + table.table->name +
                             ", which is already in the list");
        tables.push_back(std::move(table));
    }
    return tables;
}

compare::SweepRequest toRequest(const CompareFlags& f, const CLI::App& cmd) {
    if (f.scene.empty() && f.scenes.empty())
        throw UsageError("--scene or --scenes: a built-in scene name or a scene file is required");
    if (!f.scene.empty() && !f.scenes.empty())
        throw UsageError(
            "--scene and --scenes: give one scene with --scene or a list with --scenes");
    if (f.out.empty()) throw UsageError("--out: an output folder is required");
    compare::SweepRequest r;
    r.scene = f.scene.empty() ? f.scenes.front() : f.scene;
    r.tables = requestTables(f.tables);
    // A study of tables compares them with the Accumulation Buffer unless --schemes says
    // otherwise, at the tables' own spp unless --spp says otherwise.
    std::vector<std::string> schemes = f.schemes;
    if (!r.tables.empty() && cmd.count("--schemes") == 0) schemes = {"accum"};
    r.schemes.clear();
    for (const std::string& name : schemes) {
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
    if (r.spp.empty() && !r.tables.empty()) {
        std::set<int> spp;
        for (const render::TableRequest& t : r.tables)
            spp.insert(int(std::lround(t.table->samplesPerPixel())));
        r.spp.assign(spp.begin(), spp.end());
    }
    // Tables at other sub-pixel precisions than accum-1x1-S's need a 1x1 baseline at theirs.
    if (std::find(r.schemes.begin(), r.schemes.end(), compare::Scheme::Accum) != r.schemes.end())
        for (render::TableRequest& baseline : compare::studyBaselines(r.tables))
            r.tables.push_back(std::move(baseline));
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
    applyTemporalFlags(f.temporal, r);
    // Over frames the best image has spp x frames samples per pixel.
    std::vector<int> judged = r.spp;
    for (int& spp : judged) spp *= largestFrames(f.temporal);
    r.reference.spp =
        f.referenceSpp > 0 ? f.referenceSpp : autoReferenceSpp(judged, r.reference.passSpp);
    r.reference.cacheDir =
        f.cache.empty() ? std::filesystem::path(f.out) / ".cache" : std::filesystem::path(f.cache);
    // Pipelines compiled once per device, driver and shader build, beside the references.
    r.context.pipelineCacheDir = f.pipelineCache.empty() ? r.reference.cacheDir / "pipelines"
                                                         : std::filesystem::path(f.pipelineCache);
    r.context.device = f.device;
    r.context.validation = f.validate;
    r.context = vulkan::withEnvironment(r.context);
    if (f.scenes.empty()) {
        try {
            compare::validate(r);
        } catch (const compare::CompareError& e) {
            throw UsageError(e.what());
        }
    } // a study validates every scene before it renders (compare::runStudy)
    return r;
}

void runCompare(const CompareFlags& given, const CLI::App& cmd) {
    if (!given.job.empty() || !given.collect.empty()) {
        const std::vector<std::string> others = givenArguments(cmd);
        const std::string flag = given.job.empty() ? "--collect" : "--job";
        if (!others.empty())
            throw UsageError(
                flag +
                ": takes no other options (the sweep's are in DIR/jobs.json): " + others.front());
        if (!given.job.empty()) return runJobOf(given.job.at(0), given.job.at(1));
        return collectFrom(given.collect);
    }
    if (given.temporal.cameraCut != -1 && given.temporal.cameraPath.empty())
        throw UsageError("--camera-cut needs --camera-path");
    if (!given.temporal.cameraPath.empty())
        return runMovingCameraCompare({.scene = given.scene,
                                       .tables = given.tables,
                                       .size = given.size,
                                       .frames = given.temporal.frames,
                                       .variations = given.temporal.variations,
                                       .temporal = given.temporal.temporal,
                                       .alpha = given.temporal.alpha,
                                       .referenceSpp = given.referenceSpp,
                                       .cameraPath = given.temporal.cameraPath,
                                       .cut = given.temporal.cameraCut,
                                       .out = given.out,
                                       .device = given.device,
                                       .validate = given.validate},
                                      cmd);
    if (!given.jobsPart.empty() && given.jobsPart != "collect" &&
        given.jobsPart.rfind("job:", 0) != 0)
        throw UsageError("--jobs-part: '" + given.jobsPart + "' is not job:ID or collect");
    CompareFlags flags = given;
    if (!flags.emitJobs.empty()) {
        if (!flags.out.empty())
            throw UsageError("--emit-jobs: DIR is the output folder; leave out --out");
        if (!flags.temporal.frames.empty())
            throw UsageError("--emit-jobs: a sweep over frames (--frames) does not split into jobs "
                             "yet; run it in one process with --out");
        flags.out = flags.emitJobs;
    }
    const compare::SweepRequest request = toRequest(flags, cmd);
    if (!flags.noPlot) compare::checkPlotting();
    const std::filesystem::path out(flags.out);
    if (!flags.emitJobs.empty()) return emitJobs(request, flags.scenes, out, givenArguments(cmd));
    if (flags.jobsPart.rfind("job:", 0) == 0)
        return runJobPart(request, flags.scenes, out, flags.jobsPart.substr(4));
    compare::prepareOutputDir(out);

    ProgressBar bar("weave compare");
    const auto log = [&](const std::string& message) { bar.message(message); };
    std::vector<compare::SweepResult> results;
    if (flags.jobsPart == "collect") {
        results = collectPart(request, flags.scenes, out);
    } else if (flags.scenes.empty()) {
        results.push_back(compare::runSweep(
            request, out,
            [&](int done, int total, const std::string& what) {
                bar(total > 0 ? double(done) / total : 1.0, what);
            },
            log));
    } else {
        try {
            results = compare::runStudy(request, flags.scenes, out, std::ref(bar), log);
        } catch (const compare::CompareError& e) {
            throw UsageError(e.what());
        }
    }
    bar.finish();
    const compare::ReportOptions options{.plot = !flags.noPlot};
    if (flags.scenes.empty())
        compare::writeReport(results.front(), request, out, options);
    else
        compare::writeStudyReport(results, out, options);

    std::size_t rows = 0, skipped = 0;
    for (const compare::SweepResult& result : results) {
        rows += result.rows.size();
        skipped += result.skipped.size();
        const std::string scene = compare::sceneLabel(result.request.scene);
        for (const compare::SkippedCombination& s : result.skipped) {
            const std::string volume =
                s.planes > 0 ? ", " + std::to_string(s.planes) + " planes " + s.framebuffer : "";
            std::fprintf(stderr, "weave compare: skipped %s %s / %s, %d spp, %s%s: %s\n",
                         scene.c_str(), s.scheme.c_str(), s.backend.c_str(), s.spp,
                         s.filter.c_str(), volume.c_str(), s.reason.c_str());
        }
        for (const compare::SweepResult::ReferenceCheck& c : result.referenceChecks)
            if (!c.converged)
                std::fprintf(stderr,
                             "weave compare: WARNING: the %s %s reference is NOT converged enough "
                             "to judge these images: its error estimate (RMSE %.3g, low-pass "
                             "%.3g) is not below a tenth of the smallest error it judges (RMSE "
                             "%.3g, low-pass %.3g); raise --reference-spp (recorded in "
                             "results.json)\n",
                             scene.c_str(), c.filter.c_str(), c.estimate, c.lowpassEstimate,
                             c.smallestRmse, c.smallestLowpassRmse);
    }
    std::fprintf(stderr,
                 "weave compare: wrote %s (%zu rows, %zu skipped), summary.csv, "
                 "results.json, %sindex.html, images/, renders/\n",
                 (out / "results.csv").string().c_str(), rows, skipped,
                 flags.noPlot ? "" : "error_vs_time.png, error_vs_cost.png, ");
}

} // namespace

void addCompareCommand(CLI::App& app, Actions& actions) {
    auto f = std::make_shared<CompareFlags>();
    CLI::App* cmd = app.add_subcommand(
        "compare", "Render a scene with every scheme x backend x spp x filter, score each "
                   "against a cached reference, write a table, a plot and an HTML report");
    cmd->add_option("--scene", f->scene,
                    "Built-in scene (zoneplate, checker-horizon, fence, "
                    "triangles; wheel: motion blur; marschner-lobb, "
                    "walnut: volumes) or a scene file (--quick: fence)");
    cmd->add_option("--scenes", f->scenes,
                    "A study: several scenes (built-in names, scene JSON or glTF files, "
                    "comma-separated), each against its own cached reference, with a summary "
                    "across them (summary.csv); instead of --scene")
        ->delimiter(',');
    cmd->add_option("--tables", f->tables,
                    "Tables compared beside the schemes, each at its own spp (comma-separated): "
                    "shipped names, table files, or generator specs METHOD:WxH:SPP[:bits=B]"
                    "[:seed=N][:stratified=0|1][:dims=xy+t] (e.g. bluenoise:4x4:4:bits=4:seed=1); "
                    "with --tables the schemes default to accum and --spp to the tables' spp")
        ->delimiter(',');
    cmd->add_option("--schemes", f->schemes, "accum, interleaved, random (comma-separated)")
        ->delimiter(',')
        ->capture_default_str();
    cmd->add_option("--backends", f->backends,
                    "mask, grids, multipass, ssaa, msaa (comma-separated; ssaa and msaa are "
                    "rows of their own fixed patterns; default: mask, moving scenes grids and "
                    "multipass, volumes grids)")
        ->delimiter(',');
    cmd->add_option("--spp", f->spp,
                    "Samples per pixel (comma-separated; default 1,4,16, moving "
                    "scenes 16, volumes 1)")
        ->delimiter(',');
    cmd->add_option("--planes", f->planes,
                    "Volume scenes: slicing plane counts, a sweep axis "
                    "(comma-separated; default 20,40,128)")
        ->delimiter(',');
    cmd->add_option("--framebuffer", f->framebuffers,
                    "Volume scenes: rgba8, rgba16f, rgba32f, a sweep axis (comma-separated; "
                    "default rgba8,rgba16f)")
        ->delimiter(',');
    cmd->add_option("--filters", f->filters,
                    "box, tent, gaussian, mitchell, lanczos3 "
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
    addTemporalFlags(*cmd, f->temporal);
    cmd->add_option("--repeat", f->repeat, "Timed frames per render (median)")
        ->capture_default_str();
    cmd->add_option("--warmup", f->warmup, "Untimed frames first")->capture_default_str();
    cmd->add_option("--cache", f->cache, "Reference cache folder (default: OUT/.cache)");
    cmd->add_option("--pipeline-cache", f->pipelineCache,
                    "On-disk Vulkan pipeline cache folder (default: the --cache folder's "
                    "pipelines/)");
    cmd->add_option("--out", f->out,
                    "Output folder (a rerun of the same command resumes from "
                    "its renders/); required unless --emit-jobs, --job or "
                    "--collect");
    cmd->add_option("--emit-jobs", f->emitJobs,
                    "Write the sweep as jobs for GNU parallel or Slurm into DIR, the output "
                    "folder (jobs.txt, references.txt, renders.txt, slurm.sbatch, jobs.json); "
                    "instead of --out, and renders nothing");
    cmd->add_option("--job", f->job,
                    "DIR ID: run job ID of DIR/jobs.txt (what its lines run); skips a result "
                    "present and valid; LP_NUM_THREADS from SLURM_CPUS_PER_TASK or parallel's "
                    "slots; log DIR/logs/ID.log")
        ->expected(2)
        ->excludes("--emit-jobs");
    cmd->add_option("--collect", f->collect,
                    "DIR: the report (results.csv, summary.csv, results.json, index.html) of the "
                    "jobs of --emit-jobs DIR; refuses missing or failed jobs, naming them")
        ->excludes("--emit-jobs")
        ->excludes("--job");
    cmd->add_option("--jobs-part", f->jobsPart, "internal: what --job and --collect run")
        ->group("");
    cmd->add_flag("--quick", f->quick,
                  "A small sweep: fence (unless --scene), mask, grids and "
                  "ssaa at 4 and 16 spp, 128x128, 2 seeds, 1 timed frame");
    cmd->add_flag("--no-plot", f->noPlot, "Do not draw error_vs_time.png (no matplotlib needed)");
    cmd->add_option("--device", f->device, "Vulkan device by name substring (or WEAVE_DEVICE)");
    cmd->add_flag("--validate", f->validate, "Khronos validation layer on (or WEAVE_VALIDATE=1)");
    actions.emplace_back(cmd, [f, cmd] {
        applyQuick(*f, *cmd);
        runCompare(*f, *cmd);
    });
}

} // namespace weave::cli
