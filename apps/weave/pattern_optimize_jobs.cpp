// weave pattern optimize at scale: independent restarts (one seed each) as jobs for GNU
// parallel or Slurm, in compare's job-list format (compare/jobs.hpp writeJobScripts): the
// first phase makes the references (one job per scene, --references-only), the second runs
// the restarts, and --collect keeps the best by training objective and judges it on the
// held-out scenes. A restart is exactly the in-process search with its seed: the same bytes.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <optional>

#include "cli_util.hpp"
#include "pattern_optimize_command.hpp"
#include "weave/compare/jobs.hpp"
#include "weave/samplepatterns/table_io.hpp"

namespace weave::cli {

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(OptimizeFlags, tile, spp, subPixelBits, train, holdout,
                                   compareWith, init, budget, seed, stratified, size, temperature,
                                   rmseBound, peakWeight, referenceSpp, cache, report, name, output,
                                   noPlot, validate, device, emitJobs, restarts, collect,
                                   referencesOnly, asJob)

namespace {

constexpr const char* kJobsFormat = "weave-optimize-jobs";

// A scene or table given as a path, made absolute so that a job runs from any folder;
// built-in names and generator specs stay as they are.
std::string absoluteIfFile(const std::string& entry) {
    if (entry.empty() || !std::filesystem::exists(entry)) return entry;
    return std::filesystem::absolute(entry).lexically_normal().string();
}

std::string joined(const std::vector<std::string>& items) {
    std::string text;
    for (const std::string& item : items) text += (text.empty() ? "" : ",") + item;
    return text;
}

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", value);
    return text;
}

// The search's own flags (what makes its table), as a quoted command line tail.
std::string searchArguments(const OptimizeFlags& f, const std::vector<std::string>& train,
                            int referenceSpp) {
    std::vector<std::string> args{"--tile",          f.tile,
                                  "--spp",           std::to_string(f.spp),
                                  "--subpixel-bits", std::to_string(f.subPixelBits),
                                  "--train",         joined(train),
                                  "--budget",        std::to_string(f.budget),
                                  "--size",          f.size,
                                  "--temperature",   number(f.temperature),
                                  "--rmse-bound",    number(f.rmseBound),
                                  "--peak-weight",   number(f.peakWeight),
                                  "--reference-spp", std::to_string(referenceSpp),
                                  "--cache",         f.cache,
                                  "--as-job"};
    if (!f.init.empty()) args.insert(args.end(), {"--init", f.init});
    if (f.stratified) args.push_back("--stratified");
    if (f.validate) args.push_back("--validate");
    if (!f.device.empty()) args.insert(args.end(), {"--device", f.device});
    std::string text;
    for (const std::string& arg : args) text += " " + compare::shellQuote(arg);
    return text;
}

std::filesystem::path restartFile(const std::filesystem::path& dir, std::uint64_t seed) {
    return dir / "restarts" / ("seed-" + std::to_string(seed) + ".json");
}

} // namespace

void emitOptimizeJobs(const OptimizeFlags& given) {
    if (!given.collect.empty() || given.referencesOnly)
        throw UsageError("--emit-jobs: not with --collect or --references-only");
    if (given.restarts < 1 || given.restarts > 100000)
        throw UsageError("--restarts: " + std::to_string(given.restarts) +
                         " must be between 1 and 100000");
    const std::filesystem::path dir = std::filesystem::absolute(given.emitJobs);
    OptimizeFlags f = given;
    for (std::string& scene : f.train) scene = absoluteIfFile(scene);
    for (std::string& scene : f.holdout) scene = absoluteIfFile(scene);
    for (std::string& table : f.compareWith) table = absoluteIfFile(table);
    f.init = absoluteIfFile(f.init);
    f.cache =
        (given.cache.empty() ? dir / "cache" : std::filesystem::absolute(given.cache)).string();
    f.output = (given.output.empty() ? dir / "best.json" : std::filesystem::absolute(given.output))
                   .string();
    if (!given.report.empty()) f.report = std::filesystem::absolute(given.report).string();
    f.emitJobs.clear();
    // Everything a job would refuse is refused now, before anything is written.
    const optimize::OptimizeOptions o = toOptions(f);
    const sp::InterleavedTable start = startTable(f);
    try {
        optimize::MoveGenerator(start, f.stratified);
    } catch (const optimize::OptimizeError& e) {
        throw UsageError(e.what());
    }
    std::filesystem::create_directories(dir / "restarts");
    std::filesystem::create_directories(dir / "logs");

    const std::string weave =
        compare::shellQuote(std::filesystem::read_symlink("/proc/self/exe").string());
    const auto log = [&](const std::string& name) {
        return " > " + compare::shellQuote((dir / "logs" / (name + ".log")).string()) + " 2>&1";
    };
    std::vector<std::string> references, restarts;
    std::vector<std::string> scenes = f.train;
    scenes.insert(scenes.end(), f.holdout.begin(), f.holdout.end());
    for (std::size_t i = 0; i < scenes.size(); ++i)
        references.push_back(weave + " pattern optimize" +
                             searchArguments(f, {scenes[i]}, o.reference.spp) +
                             " --references-only" + log("reference-" + std::to_string(i + 1)));
    nlohmann::json seeds = nlohmann::json::array();
    for (int k = 0; k < f.restarts; ++k) {
        const std::uint64_t seed = f.seed + std::uint64_t(k);
        const std::string out = compare::shellQuote(restartFile(dir, seed).string());
        // A restart whose table is there (written whole, by a rename) is done.
        restarts.push_back("test -e " + out + " || " + weave + " pattern optimize" +
                           searchArguments(f, f.train, o.reference.spp) + " --seed " +
                           std::to_string(seed) + " -o " + out +
                           log("seed-" + std::to_string(seed)));
        seeds.push_back(seed);
    }
    compare::writeJobScripts(dir, references, restarts, "weave pattern optimize",
                             "weave pattern optimize --collect DIR.");
    const nlohmann::json record = {{"format", kJobsFormat},
                                   {"version", 1},
                                   {"flags", f},
                                   {"seeds", seeds},
                                   {"restart_commands", restarts}};
    std::ofstream(dir / "optimize.json") << record.dump(2) << "\n";
    std::fprintf(stderr,
                 "weave pattern optimize: wrote %s: %zu reference job(s) (references.txt), %d "
                 "restart(s) (renders.txt, after them), jobs.txt, slurm.sbatch; then: weave "
                 "pattern optimize --collect %s\n",
                 dir.string().c_str(), references.size(), f.restarts, dir.string().c_str());
}

void collectOptimizeJobs(const std::string& given) {
    const std::filesystem::path dir = std::filesystem::absolute(given);
    nlohmann::json record;
    try {
        std::ifstream in(dir / "optimize.json");
        if (!in)
            throw UsageError("--collect: " + (dir / "optimize.json").string() +
                             " is missing: not a folder that --emit-jobs wrote");
        record = nlohmann::json::parse(in);
        if (record.at("format") != kJobsFormat || record.at("version") != 1)
            throw UsageError("--collect: " + (dir / "optimize.json").string() +
                             " is not a version 1 " + kJobsFormat + " file");
    } catch (const nlohmann::json::exception& e) {
        throw UsageError("--collect: " + (dir / "optimize.json").string() + " is unreadable (" +
                         e.what() + ")");
    }
    const OptimizeFlags f = record.at("flags").get<OptimizeFlags>();
    const auto seeds = record.at("seeds").get<std::vector<std::uint64_t>>();
    const auto commands = record.at("restart_commands").get<std::vector<std::string>>();

    std::string missing;
    std::size_t missingCount = 0;
    std::optional<sp::InterleavedTable> best;
    double bestObjective = std::numeric_limits<double>::infinity();
    std::uint64_t bestSeed = 0;
    for (std::size_t i = 0; i < seeds.size(); ++i) {
        const std::filesystem::path file = restartFile(dir, seeds[i]);
        try {
            sp::InterleavedTable table = sp::readTableFile(file.string());
            const nlohmann::json& p = table.generator.parameters;
            if (table.generator.method != "optimized" || table.generator.seed != seeds[i])
                throw sp::TableError(file.string() + ": not the restart of seed " +
                                     std::to_string(seeds[i]));
            const nlohmann::json& r = p.at("train_result");
            const double objective = std::log(r.at("lowpass_ratio").get<double>()) +
                                     f.peakWeight * std::log(r.at("peak_ratio").get<double>());
            std::fprintf(stderr,
                         "weave pattern optimize: seed %llu: training low-pass %.4f, RMSE %.4f\n",
                         static_cast<unsigned long long>(seeds[i]),
                         r.at("lowpass_ratio").get<double>(), r.at("rmse_ratio").get<double>());
            if (objective < bestObjective) {
                bestObjective = objective;
                bestSeed = seeds[i];
                best = std::move(table);
            }
        } catch (const std::exception& e) {
            ++missingCount;
            const std::filesystem::path log =
                dir / "logs" / ("seed-" + std::to_string(seeds[i]) + ".log");
            missing += "\n  seed " + std::to_string(seeds[i]) + ": " +
                       (std::filesystem::exists(file) ? std::string(e.what()) : "no table yet") +
                       "\n    command: " + commands.at(i) + "\n" +
                       (std::filesystem::exists(log)
                            ? "    log " + log.string() + " ends:\n" + lastLines(log, 8)
                            : "");
        }
    }
    if (missingCount > 0)
        throw UsageError("--collect: " + std::to_string(missingCount) + " of " +
                         std::to_string(seeds.size()) +
                         " restarts have no valid table (run "
                         "their lines of renders.txt again):" +
                         missing);
    optimize::OptimizeResult result;
    result.table = *best;
    if (!f.name.empty()) result.table.name = f.name;
    result.start = startTable(f);
    writeTableAtomically(result.table, f.output);
    std::fprintf(stderr,
                 "weave pattern optimize: the best of %zu restarts is seed %llu (%s): "
                 "wrote %s\n",
                 seeds.size(), static_cast<unsigned long long>(bestSeed), result.table.name.c_str(),
                 f.output.c_str());
    if (!f.holdout.empty()) judgeAndPrint(f, toOptions(f), result, f.output);
}

} // namespace weave::cli
