// weave pattern optimize: a table designed on training scenes and judged on held-out ones
// (weave/optimize/pattern_optimize.hpp, holdout.hpp); its scale-out is
// pattern_optimize_jobs.cpp.
#include "pattern_optimize_command.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "cli_util.hpp"
#include "commands.hpp"
#include "job_threads.hpp"
#include "progress_bar.hpp"
#include "weave/compare/report.hpp"
#include "weave/optimize/holdout.hpp"
#include "weave/render/table_request.hpp"
#include "weave/samplepatterns/table_io.hpp"
#include "weave/vk/context.hpp"

namespace weave::cli {

optimize::OptimizeOptions toOptions(const OptimizeFlags& f) {
    const Size2 size = parseSize("--size", f.size, 4096);
    if (f.spp < 1) throw UsageError("--spp: " + std::to_string(f.spp) + " must be at least 1");
    if (f.referenceSpp < 0) throw UsageError("--reference-spp: must be 0 (automatic) or positive");
    optimize::OptimizeOptions o;
    o.train = f.train;
    o.holdout = f.holdout;
    o.width = size.width;
    o.height = size.height;
    o.budget = f.budget;
    o.seed = f.seed;
    o.stratified = f.stratified;
    o.temperature = f.temperature;
    o.rmseBound = f.rmseBound;
    o.peakWeight = f.peakWeight;
    // As compare chooses it, so that compare's runs share these references.
    o.reference.spp =
        f.referenceSpp > 0 ? f.referenceSpp : autoReferenceSpp({f.spp}, o.reference.passSpp);
    std::filesystem::path stem(f.output);
    stem.replace_extension();
    o.reference.cacheDir = f.cache.empty() ? std::filesystem::path(stem.string() + ".cache")
                                           : std::filesystem::path(f.cache);
    o.context.device = f.device;
    o.context.validation = f.validate;
    o.context = vulkan::withEnvironment(o.context);
    o.context.pipelineCacheDir = o.reference.cacheDir / "pipelines";
    try {
        optimize::validate(o);
    } catch (const optimize::OptimizeError& e) {
        throw UsageError(e.what());
    }
    return o;
}

sp::InterleavedTable startTable(const OptimizeFlags& f) {
    const Size2 tile = parseSize("--tile", f.tile, sp::InterleavedTable::kMaxTileSize);
    const std::string entry =
        f.init.empty() ? optimize::defaultStartTable(tile.width, tile.height, f.spp, f.subPixelBits)
                       : f.init;
    const render::TableRequest request = render::requestTable(entry);
    if (!request.hasTable()) throw UsageError("--init: '" + entry + "' is not a table");
    const sp::InterleavedTable& t = *request.table;
    if (t.tileWidth != tile.width || t.tileHeight != tile.height ||
        t.samplesPerPixel() != double(f.spp) || t.subPixelBits != f.subPixelBits)
        throw UsageError("--init: table " + t.name + " is " + std::to_string(t.tileWidth) + "x" +
                         std::to_string(t.tileHeight) + ", " + std::to_string(t.samplesPerPixel()) +
                         " spp, " + std::to_string(t.subPixelBits) + " bits; --tile " + f.tile +
                         " --spp " + std::to_string(f.spp) + " --subpixel-bits " +
                         std::to_string(f.subPixelBits) + " asks for another");
    return t;
}

void writeTableAtomically(const sp::InterleavedTable& table, const std::filesystem::path& path) {
    std::filesystem::path temporary = path;
    temporary += ".partial-" + std::to_string(::getpid());
    sp::writeTableFile(table, temporary.string());
    std::filesystem::rename(temporary, path);
}

namespace {

std::string ratios(const optimize::Evaluation& e) {
    char text[160];
    std::snprintf(text, sizeof text, "low-pass %.4f, RMSE %.4f, peak %.4f", e.lowpassRatio,
                  e.rmseRatio, e.peakRatio);
    return text;
}

void reportValidation(const vulkan::Context& ctx) {
    if (const auto validation = ctx.sharedValidationLog(); validation && validation->count() > 0)
        std::fprintf(stderr, "weave pattern optimize: %zu validation message(s):\n%s\n",
                     validation->count(), validation->summary().c_str());
}

void runOptimize(const OptimizeFlags& f) {
    if (!f.emitJobs.empty()) return emitOptimizeJobs(f);
    if (f.asJob) { // before any Vulkan instance exists
        const ThreadGrant grant = grantedThreads();
        applyThreadGrant(grant);
        std::fprintf(stderr, "weave pattern optimize: a job: LP_NUM_THREADS=%s (%s)\n",
                     grant.threads ? std::to_string(*grant.threads).c_str() : "unset",
                     grant.from.c_str());
    }
    const optimize::OptimizeOptions o = toOptions(f);
    if (f.referencesOnly) {
        const vulkan::Context ctx(o.context);
        ProgressBar bar("weave pattern optimize");
        optimize::prepareReferences(ctx, o, [&](const std::string& m) { bar.message(m); });
        reportValidation(ctx);
        std::fprintf(stderr, "weave pattern optimize: the references of %zu scene(s) are in %s\n",
                     o.train.size(), o.reference.cacheDir.string().c_str());
        return;
    }
    if (f.output.empty()) throw UsageError("-o: the output TABLE.json is required");
    const sp::InterleavedTable start = startTable(f);
    prepareOutputFile("-o", f.output);
    if (!o.holdout.empty() && !f.noPlot) compare::checkPlotting();

    ProgressBar bar("weave pattern optimize");
    const auto log = [&](const std::string& message) { bar.message(message); };
    bar.message("start " + start.name + "; references and sessions of " +
                std::to_string(o.train.size()) + " training scene(s) at " + f.size);
    const vulkan::Context ctx(o.context);
    optimize::OptimizeResult result = optimize::optimizeTable(
        ctx, start, o,
        [&](const optimize::Progress& p) {
            std::string history;
            for (const double h : p.history) {
                char value[16];
                std::snprintf(value, sizeof value, " %.3f", h);
                history += value;
            }
            char line[256];
            std::snprintf(line, sizeof line,
                          "%d/%d evaluations (%.1f/s), %d accepted; best %s; history%s",
                          p.evaluations, p.budget, p.evaluations / std::max(p.seconds, 1e-9),
                          p.accepted, ratios(p.best).c_str(), history.c_str());
            bar(double(p.evaluations) / p.budget, line);
        },
        log);
    bar.finish();
    reportValidation(ctx);
    result.table.name = f.name.empty() ? start.name + "-opt-s" + std::to_string(f.seed) : f.name;
    sp::validate(result.table, result.table.name);
    writeTableAtomically(result.table, f.output);
    std::fprintf(stderr,
                 "weave pattern optimize: wrote %s (%s): on the training scenes against %s: %s; "
                 "%d evaluations in %.1f s (%.2f/s), %d accepted; set-up %.1f s\n",
                 f.output.c_str(), result.table.name.c_str(), start.name.c_str(),
                 ratios(result.bestScores).c_str(), result.evaluations, result.seconds,
                 result.evaluations / std::max(result.seconds, 1e-9), result.accepted,
                 result.setupSeconds);
    if (!o.holdout.empty()) judgeAndPrint(f, o, result, f.output);
}

} // namespace

void judgeAndPrint(const OptimizeFlags& f, const optimize::OptimizeOptions& o,
                   const optimize::OptimizeResult& result, const std::filesystem::path& tableFile) {
    optimize::HoldoutOptions h;
    h.tableFile = tableFile;
    h.others = f.compareWith.empty() ? optimize::defaultHoldoutTables(result.start) : f.compareWith;
    std::filesystem::path stem = tableFile;
    stem.replace_extension();
    h.reportDir = f.report.empty() ? std::filesystem::path(stem.string() + "-holdout")
                                   : std::filesystem::path(f.report);
    h.plot = !f.noPlot;
    ProgressBar study("weave pattern optimize");
    const optimize::HoldoutResult judged = optimize::judgeOnHoldout(
        result, o, h, std::ref(study), [&](const std::string& m) { study.message(m); });
    study.finish();
    std::printf("held-out scenes: %s against %s (optimised / start)\n", result.table.name.c_str(),
                result.start.name.c_str());
    for (const optimize::HoldoutScene& s : judged.scenes)
        std::printf("  %-24s low-pass %.4f  RMSE %.4f  peak %.4f\n",
                    compare::sceneLabel(s.scene).c_str(), s.lowpassRatio, s.rmseRatio, s.peakRatio);
    std::printf("  %-24s low-pass %.4f  RMSE %.4f  peak %.4f\n", "geometric mean",
                judged.lowpassRatio, judged.rmseRatio, judged.peakRatio);
    std::printf("against accum at %d spp (the study's summary, %s/summary.csv):\n", f.spp,
                h.reportDir.string().c_str());
    for (const compare::SummaryRow& row : judged.summary)
        std::printf("  %-28s low-pass %.4f  RMSE %.4f  peak %.4f  worst %s %.4f  rank %.2f\n",
                    row.pattern.c_str(), row.lowpassRatio, row.rmseRatio, row.peakRatio,
                    compare::sceneLabel(row.worstScene).c_str(), row.worstLowpassRatio,
                    row.meanRank);
    std::printf("rerun: %s\n", judged.command.c_str());
}

void addPatternOptimizeCommand(CLI::App& pattern, Actions& actions) {
    auto f = std::make_shared<OptimizeFlags>();
    CLI::App* cmd = pattern.add_subcommand(
        "optimize", "Design a table on training scenes (least structured error against their "
                    "references) and judge it on held-out scenes");
    cmd->add_option("--tile", f->tile, "Tile size WxH in pixels")->capture_default_str();
    cmd->add_option("--spp", f->spp, "Samples per pixel")->capture_default_str();
    cmd->add_option("--subpixel-bits", f->subPixelBits, "Lattice 1/2^B pixel")
        ->capture_default_str();
    cmd->add_option("--train", f->train,
                    "Training scenes (built-ins, scene JSON, glTF; comma-separated)")
        ->delimiter(',');
    cmd->add_option(
           "--holdout", f->holdout,
           "Held-out scenes, judged after the search with compare's study (comma-separated)")
        ->delimiter(',');
    cmd->add_option(
           "--compare-with", f->compareWith,
           "Tables judged beside it on the held-out scenes (default: the shipped xy tables "
           "of that spp)")
        ->delimiter(',');
    cmd->add_option("--init", f->init,
                    "Start table: name, file or generator spec (default: the shipped blue-noise "
                    "il-WxH-S, else bluenoise:WxH:S:bits=B:seed=2001)");
    cmd->add_option("--budget", f->budget, "Candidate evaluations")->capture_default_str();
    cmd->add_option("--seed", f->seed, "Seed of the moves")->capture_default_str();
    cmd->add_flag("--stratified", f->stratified, "Keep every sample in its stratum of its pixel");
    cmd->add_option("--size", f->size, "Training (and held-out) image size WxH")
        ->capture_default_str();
    cmd->add_option("--temperature", f->temperature,
                    "Annealing temperature at the start, in objective units (0: greedy)")
        ->capture_default_str();
    cmd->add_option("--rmse-bound", f->rmseBound,
                    "Largest training RMSE growth allowed (geometric mean ratio - 1)")
        ->capture_default_str();
    cmd->add_option("--peak-weight", f->peakWeight,
                    "Weight of the error spectrum's peak ratio in the objective")
        ->capture_default_str();
    cmd->add_option("--reference-spp", f->referenceSpp, "Reference spp (default: as compare)");
    cmd->add_option("--cache", f->cache, "Reference cache folder (default: OUTPUT.cache)");
    cmd->add_option("--report", f->report, "Held-out study folder (default: OUTPUT-holdout)");
    cmd->add_option("--name", f->name, "Table name (default: START-opt-sSEED)");
    cmd->add_option("-o,--output", f->output, "Output TABLE.json");
    cmd->add_flag("--no-plot", f->noPlot, "Held-out report without plots");
    cmd->add_option("--device", f->device, "Vulkan device by name substring");
    cmd->add_flag("--validate", f->validate, "Khronos validation layer on");
    cmd->add_option("--emit-jobs", f->emitJobs,
                    "Render nothing: write DIR/references.txt, renders.txt (one restart per "
                    "seed), jobs.txt and slurm.sbatch for GNU parallel or Slurm");
    cmd->add_option("--restarts", f->restarts,
                    "With --emit-jobs: independent searches, seeds "
                    "SEED, SEED+1, ...")
        ->capture_default_str();
    cmd->add_option("--collect", f->collect,
                    "The best of DIR's restarts (by training objective) to -o, judged on the "
                    "held-out scenes given at --emit-jobs; takes no other option");
    cmd->add_flag("--as-job", f->asJob,
                  "A job's line (--emit-jobs writes it): LP_NUM_THREADS from Slurm or GNU "
                  "parallel's slots, as compare's jobs");
    cmd->add_flag("--references-only", f->referencesOnly,
                  "Make the training scenes' references in --cache and stop (a job's first phase)");
    actions.emplace_back(cmd, [f, cmd] {
        if (!f->collect.empty()) {
            for (const CLI::Option* option : cmd->get_options())
                if (option->count() > 0 && option->get_name() != "--collect")
                    throw UsageError("--collect: takes no other option (the search's are in " +
                                     f->collect + "/optimize.json): " + option->get_name());
            return collectOptimizeJobs(f->collect);
        }
        runOptimize(*f);
    });
}

} // namespace weave::cli
