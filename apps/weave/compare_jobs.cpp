#include "compare_jobs.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_app.hpp"
#include "cli_util.hpp"
#include "job_threads.hpp"
#include "weave/compare/report.hpp"

namespace weave::cli {

namespace {

constexpr const char* kManifestFormat = "weave-compare-jobs";
constexpr int kManifestVersion = 1;
const char* const kScaleOutOptions[] = {"--emit-jobs", "--collect", "--job", "--jobs-part",
                                        "--out"};

std::filesystem::path absolute(const std::string& path) {
    return std::filesystem::absolute(path).lexically_normal();
}

nlohmann::json readManifest(const std::filesystem::path& dir, const std::string& flag) {
    const std::filesystem::path file = dir / "jobs.json";
    std::ifstream in(file);
    if (!in)
        throw UsageError(flag + ": " + file.string() + " is missing (not a folder of --emit-jobs)");
    try {
        nlohmann::json j = nlohmann::json::parse(in);
        if (j.at("format") != kManifestFormat || j.at("version") != kManifestVersion)
            throw UsageError(flag + ": " + file.string() + " is not a version " +
                             std::to_string(kManifestVersion) + " job list");
        (void)j.at("cwd").get<std::string>();
        (void)j.at("arguments").get<std::vector<std::string>>();
        (void)j.at("jobs").at(0);
        return j;
    } catch (const nlohmann::json::exception& e) {
        throw UsageError(flag + ": " + file.string() + " is unreadable: " + e.what());
    }
}

// Runs `weave compare <recorded arguments> --out DIR --jobs-part PART` in the folder
// --emit-jobs ran in; throws its error line.
void runRecorded(const nlohmann::json& manifest, const std::filesystem::path& dir,
                 const std::string& part) {
    const std::string cwd = manifest.at("cwd");
    if (::chdir(cwd.c_str()) != 0)
        throw UsageError("the folder --emit-jobs ran in, " + cwd + ", is not on this host");
    std::vector<std::string> args{"weave", "compare"};
    for (const nlohmann::json& a : manifest.at("arguments")) args.push_back(a.get<std::string>());
    args.insert(args.end(), {"--out", dir.string(), "--jobs-part", part});
    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());
    std::ostringstream errors;
    if (runCommandLine(int(argv.size()), argv.data(), errors) != 0) {
        std::string message = errors.str();
        if (message.rfind("weave: ", 0) == 0) message.erase(0, 7);
        while (!message.empty() && message.back() == '\n') message.pop_back();
        throw UsageError(message);
    }
}

const compare::Job& findJob(const std::vector<compare::Job>& jobs, const std::string& id) {
    for (const compare::Job& job : jobs)
        if (job.id == id) return job;
    throw UsageError("--job: the sweep has no job " + id +
                     " now (weave or the sweep's inputs "
                     "changed since --emit-jobs): emit the jobs again");
}

} // namespace

std::vector<std::string> givenArguments(const CLI::App& cmd) {
    std::vector<std::string> args;
    for (const CLI::Option* option : cmd.get_options()) {
        const std::string name = option->get_name();
        if (option->count() == 0 || name == "--help" ||
            std::find(std::begin(kScaleOutOptions), std::end(kScaleOutOptions), name) !=
                std::end(kScaleOutOptions))
            continue;
        if (option->get_expected_max() == 0) { // a flag
            args.push_back(name);
            continue;
        }
        for (const std::string& value : option->results()) {
            args.push_back(name);
            args.push_back(value);
        }
    }
    return args;
}

void emitJobs(const compare::SweepRequest& request, const std::vector<std::string>& scenes,
              const std::filesystem::path& given, const std::vector<std::string>& arguments) {
    const std::filesystem::path dir = absolute(given.string());
    compare::prepareOutputDir(dir);
    const std::vector<compare::Job> jobs = compare::listJobs(request, scenes);
    const std::string weave = std::filesystem::read_symlink("/proc/self/exe").string();
    const auto command = [&](const compare::Job& job) {
        return compare::shellQuote(weave) + " compare --job " + compare::shellQuote(dir.string()) +
               " " + job.id;
    };
    nlohmann::json list = nlohmann::json::array();
    std::size_t references = 0;
    for (const compare::Job& job : jobs) {
        const bool reference = job.unit.kind == compare::SweepUnit::Kind::Reference;
        references += reference;
        list.push_back({{"id", job.id},
                        {"scene", job.scene},
                        {"what", job.unit.what},
                        {"needs", job.needs},
                        {"command", command(job)}});
    }
    const nlohmann::json manifest = {{"format", kManifestFormat},
                                     {"version", kManifestVersion},
                                     {"cwd", std::filesystem::current_path().string()},
                                     {"arguments", arguments},
                                     {"jobs", list}};
    const std::filesystem::path file = dir / "jobs.json", temporary = dir / ".jobs.json.partial";
    {
        std::ofstream out(temporary, std::ios::trunc);
        out << manifest.dump(1) << "\n";
        if (!out) throw UsageError("--emit-jobs: cannot write " + temporary.string());
    }
    std::filesystem::rename(temporary, file);
    compare::writeJobScripts(dir, jobs, command);
    std::fprintf(
        stderr,
        "weave compare: %zu jobs in %s: %zu references (references.txt) first, then %zu "
        "renders (renders.txt); slurm.sbatch submits both; then weave compare --collect %s\n",
        jobs.size(), (dir / "jobs.txt").c_str(), references, jobs.size() - references, dir.c_str());
}

void runJobOf(const std::string& given, const std::string& id) {
    const std::filesystem::path dir = absolute(given);
    const nlohmann::json manifest = readManifest(dir, "--job");
    nlohmann::json entry;
    for (const nlohmann::json& job : manifest.at("jobs"))
        if (job.at("id") == id) entry = job;
    if (entry.is_null())
        throw UsageError("--job: " + (dir / "jobs.json").string() + " has no job '" + id + "'");
    const ThreadGrant grant = grantedThreads();
    applyThreadGrant(grant);

    // Everything the job prints (the library's messages too) goes to its log; the engine's own
    // output gets one line at the end.
    std::filesystem::create_directories(dir / "logs");
    const std::filesystem::path logFile = dir / "logs" / (id + ".log");
    const int log = ::open(logFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (log < 0) throw UsageError("--job: cannot write " + logFile.string());
    std::fflush(stdout);
    std::fflush(stderr);
    const int engineErr = ::dup(STDERR_FILENO);
    ::dup2(log, STDOUT_FILENO);
    ::dup2(log, STDERR_FILENO);
    ::close(log);
    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    std::fprintf(
        stderr, "job %s: %s\ncommand: %s\nhost %s, LP_NUM_THREADS=%s (%s)\n", id.c_str(),
        entry.at("what").get<std::string>().c_str(), entry.at("command").get<std::string>().c_str(),
        host, grant.threads ? std::to_string(*grant.threads).c_str() : "unset", grant.from.c_str());
    std::fflush(stderr);
    std::string failure;
    try {
        runRecorded(manifest, dir, "job:" + id);
    } catch (const std::exception& e) {
        failure = e.what();
    }
    const std::string verdict = failure.empty() ? "done" : "FAILED: " + failure;
    std::fprintf(stderr, "job %s %s\n", id.c_str(), verdict.c_str());
    std::fflush(stderr);
    ::dup2(engineErr, STDERR_FILENO);
    ::close(engineErr);
    if (!failure.empty())
        throw UsageError("job " + id + " failed (log " + logFile.string() + "): " + failure);
    std::fprintf(stderr, "weave compare: job %s done (log %s)\n", id.c_str(), logFile.c_str());
}

void collectFrom(const std::string& given) {
    const std::filesystem::path dir = absolute(given);
    runRecorded(readManifest(dir, "--collect"), dir, "collect");
}

void runJobPart(const compare::SweepRequest& request, const std::vector<std::string>& scenes,
                const std::filesystem::path& dir, const std::string& id) {
    // Only the job's scene is listed (and loaded): its number is counted from the manifest.
    const nlohmann::json manifest = readManifest(dir, "--job");
    int scene = -1, referencesBefore = 0, rendersBefore = 0;
    std::string what;
    for (const nlohmann::json& entry : manifest.at("jobs"))
        if (entry.at("id") == id) {
            scene = entry.at("scene");
            what = entry.at("what");
        }
    if (scene < 0)
        throw UsageError("--job: " + (dir / "jobs.json").string() + " has no job '" + id + "'");
    for (const nlohmann::json& entry : manifest.at("jobs"))
        if (entry.at("scene").get<int>() < scene)
            ++(entry.at("id").get<std::string>().rfind("ref-", 0) == 0 ? referencesBefore
                                                                       : rendersBefore);
    const std::vector<compare::Job> jobs =
        compare::listSceneJobs(request, scenes, scene, referencesBefore, rendersBefore);
    const compare::Job& job = findJob(jobs, id);
    if (job.unit.what != what)
        throw UsageError("--job: job " + id + " was '" + what +
                         "' when the jobs were emitted and is '" + job.unit.what +
                         "' now (weave or the sweep's inputs changed): emit the jobs again");
    const compare::JobOutcome outcome =
        compare::runJob(request, scenes, job, dir, {},
                        [](const std::string& m) { std::fprintf(stderr, "%s\n", m.c_str()); });
    if (outcome.validationMessages > 0)
        throw UsageError("job " + id + ": " + std::to_string(outcome.validationMessages) +
                         " validation message(s) (above)");
    std::fprintf(stderr, "job %s: %s\nresult: %s\n", id.c_str(),
                 outcome.wasPresent ? "its result was present and valid: nothing to do"
                                    : "rendered",
                 outcome.result.c_str());
}

std::vector<compare::SweepResult> collectPart(const compare::SweepRequest& request,
                                              const std::vector<std::string>& scenes,
                                              const std::filesystem::path& dir) {
    std::vector<compare::MissingJob> missing;
    std::vector<compare::SweepResult> results =
        compare::collectJobs(request, scenes, dir, missing, [](const std::string& m) {
            std::fprintf(stderr, "weave compare: %s\n", m.c_str());
        });
    if (missing.empty()) return results;
    const nlohmann::json manifest = readManifest(dir, "--collect");
    std::string names;
    for (const compare::MissingJob& m : missing) {
        names += (names.empty() ? "" : ", ") + m.job.id;
        std::string command = "(not in jobs.json: emit the jobs again)";
        for (const nlohmann::json& entry : manifest.at("jobs"))
            if (entry.at("id") == m.job.id) command = entry.at("command");
        const std::filesystem::path log = dir / "logs" / (m.job.id + ".log");
        std::fprintf(stderr, "weave compare: job %s (%s): %s\n  command: %s\n", m.job.id.c_str(),
                     m.job.unit.what.c_str(), m.why.c_str(), command.c_str());
        if (std::filesystem::exists(log))
            std::fprintf(stderr, "  log %s ends:\n%s", log.c_str(), lastLines(log, 12).c_str());
        else
            std::fprintf(stderr, "  no log %s: it has not run\n", log.c_str());
    }
    throw UsageError("--collect " + dir.string() + ": " + std::to_string(missing.size()) +
                     " job(s) have no valid result: " + names +
                     " (each with its command and log above)");
}

} // namespace weave::cli
