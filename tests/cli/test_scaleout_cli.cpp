// `weave compare --emit-jobs / --job / --collect` through the real binary (issue 19): the job
// lists, where a job's LP_NUM_THREADS comes from, and one clear line for each bad input. The
// engines themselves (GNU parallel, Slurm) run the jobs in tests/scaleout.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

using Catch::Contains;
using Catch::StartsWith;
using weave::test::freshTempDir;
using weave::test::runWeave;

namespace {

// One flat scene, one table beside accum: 1 reference job and 2 render jobs.
const std::string kSweep = "compare --scene triangles --tables il-2x2-4 --size 32x32 "
                           "--reference-spp 128 --repeat 1 --warmup 0 --validate --no-plot ";

std::string text(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::size_t lineCount(const std::string& path) {
    const std::string t = text(path);
    return std::size_t(std::count(t.begin(), t.end(), '\n'));
}

std::string lastLine(const std::string& err) {
    std::string t = err;
    while (!t.empty() && t.back() == '\n') t.pop_back();
    return t.substr(t.rfind('\n') == std::string::npos ? 0 : t.rfind('\n') + 1);
}

} // namespace

TEST_CASE("emit-jobs writes the references, then the renders, each line one job of weave itself") {
    const std::string dir = freshTempDir("emit") + "/jobs";
    const auto r = runWeave(kSweep + "--emit-jobs " + dir);
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(lineCount(dir + "/references.txt") == 1);
    CHECK(lineCount(dir + "/renders.txt") == 2); // accum-1x1-4 and il-2x2-4 through mask
    CHECK(text(dir + "/jobs.txt") == text(dir + "/references.txt") + text(dir + "/renders.txt"));
    CHECK(text(dir + "/references.txt") ==
          "'" WEAVE_BINARY "' compare --job '" + dir + "' ref-0001\n");
    CHECK_THAT(text(dir + "/slurm.sbatch"), Contains("--dependency=$dependency") &&
                                                Contains("afterok:$references") &&
                                                Contains("SLURM_ARRAY_TASK_ID"));
    const nlohmann::json manifest = nlohmann::json::parse(text(dir + "/jobs.json"));
    REQUIRE(manifest.at("jobs").size() == 3);
    CHECK(manifest["jobs"][1]["needs"] == "ref-0001"); // a render names its reference's job
    CHECK(manifest["jobs"][2]["what"] == "table/mask 4 spp box on triangles");
    CHECK_FALSE(std::filesystem::exists(dir + "/renders")); // nothing rendered
    std::filesystem::remove_all(std::filesystem::path(dir).parent_path());
}

TEST_CASE(
    "a job takes LP_NUM_THREADS from the engine grant and records it, and skips a present result") {
    const std::string dir = freshTempDir("threads") + "/jobs";
    REQUIRE(runWeave(kSweep + "--emit-jobs " + dir).status == 0);
    // Slurm's grant wins over an LP_NUM_THREADS the caller left in the environment.
    const auto slurm = runWeave("compare --job " + dir + " ref-0001");
    REQUIRE(slurm.status == 0);
    const std::string command = "SLURM_CPUS_PER_TASK=3 LP_NUM_THREADS=7 " WEAVE_BINARY
                                " compare --job " +
                                dir + " render-0001 2>/dev/null";
    REQUIRE(std::system(command.c_str()) == 0);
    const std::string log = text(dir + "/logs/render-0001.log");
    CHECK_THAT(log, Contains("LP_NUM_THREADS=3 (SLURM_CPUS_PER_TASK)") && Contains("rendered"));
    const std::string resultFile =
        log.substr(log.find("result: ") + 8, log.find(".json") + 5 - log.find("result: ") - 8);
    const nlohmann::json result = nlohmann::json::parse(text(resultFile));
    CHECK(result["runner"]["lp_num_threads"] == 3);
    // A caller's LP_NUM_THREADS stands when no engine grants one; the result is there already.
    const std::string again =
        "LP_NUM_THREADS=2 " WEAVE_BINARY " compare --job " + dir + " render-0001 2>/dev/null";
    REQUIRE(std::system(again.c_str()) == 0);
    CHECK_THAT(text(dir + "/logs/render-0001.log"),
               Contains("LP_NUM_THREADS=2 (LP_NUM_THREADS, set by the caller)") &&
                   Contains("present and valid: nothing to do"));
    // One render job is still missing: collect refuses and names it, and that it never ran.
    const auto collect = runWeave("compare --collect " + dir);
    CHECK(collect.status == 1);
    CHECK_THAT(collect.err,
               Contains("job render-0002 (table/mask 4 spp box on triangles): no valid result") &&
                   Contains("no log " + dir + "/logs/render-0002.log: it has not run"));
    CHECK(lastLine(collect.err) == "weave: --collect " + dir +
                                       ": 1 job(s) have no valid result: "
                                       "render-0002 (each with its command and log above)");
    std::filesystem::remove_all(std::filesystem::path(dir).parent_path());
}

TEST_CASE("scale-out's bad input is one line naming the culprit and a non-zero exit") {
    const std::string root = freshTempDir("scaleout-bad");
    const std::string jobs = root + "/jobs";
    REQUIRE(runWeave(kSweep + "--emit-jobs " + jobs).status == 0);
    std::filesystem::create_directories(root + "/empty");
    std::filesystem::create_directories(root + "/broken");
    std::ofstream(root + "/broken/jobs.json") << "{ not json";
    struct Case {
        std::string arguments, expected;
        int status = 1;
    };
    for (const Case& c : {
             Case{"compare --job " + root + "/empty ref-0001",
                  "weave: --job: " + root +
                      "/empty/jobs.json is missing (not a folder of --emit-jobs)"},
             Case{"compare --collect " + root + "/empty",
                  "weave: --collect: " + root +
                      "/empty/jobs.json is missing (not a folder of --emit-jobs)"},
             Case{"compare --collect " + root + "/broken",
                  "weave: --collect: " + root + "/broken/jobs.json is unreadable: "},
             Case{"compare --job " + jobs + " render-0099",
                  "weave: --job: " + jobs + "/jobs.json has no job 'render-0099'"},
             Case{kSweep + "--emit-jobs " + root + "/x --out " + root + "/y",
                  "weave: --emit-jobs: DIR is the output folder; leave out --out"},
             Case{
                 kSweep + "--frames 1,2 --emit-jobs " + root + "/x",
                 "weave: --emit-jobs: a sweep over frames (--frames) does not split into jobs yet"},
             Case{"compare --job " + jobs, "weave: --job: At least 2 required", 2},
             Case{
                 "compare --job " + jobs + " ref-0001 --size 8x8",
                 "weave: --job: takes no other options (the sweep's are in DIR/jobs.json): --size"},
             Case{"compare --collect " + jobs + " --validate",
                  "weave: --collect: takes no other options (the sweep's are in DIR/jobs.json): "
                  "--validate"},
         }) {
        INFO(c.arguments);
        const auto r = runWeave(c.arguments);
        CHECK(r.status == c.status);
        CHECK_THAT(lastLine(r.err), StartsWith(c.expected));
    }
    // jobs.json edited (or weave changed) since the jobs were emitted: the job says so.
    nlohmann::json manifest = nlohmann::json::parse(text(jobs + "/jobs.json"));
    manifest["jobs"][0]["what"] = "reference box on somewhere else";
    std::ofstream(jobs + "/jobs.json") << manifest.dump();
    const auto stale = runWeave("compare --job " + jobs + " ref-0001");
    CHECK(stale.status == 1);
    CHECK_THAT(stale.err, Contains("job ref-0001 failed") && Contains("emit the jobs again"));
    std::filesystem::remove_all(root);
}
