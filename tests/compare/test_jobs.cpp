// A sweep cut into jobs (jobs.hpp, sweep_scope.hpp): the jobs are the sweep's own units, one
// job renders exactly its unit, a render refuses to run without its reference's result, and
// collecting the jobs' results gives the in-process sweep's rows, or names what is missing.
#include <cstring>

#include <catch2/catch.hpp>

#include "compare_test_util.hpp"
#include "weave/compare/jobs.hpp"
#include "weave/render/table_request.hpp"

using namespace weave;
using namespace weave::compare;
using namespace weave::compare::testing;

namespace {

std::size_t resultFiles(const std::filesystem::path& dir) {
    if (!std::filesystem::exists(dir / "renders")) return 0;
    std::size_t n = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir / "renders"))
        n += e.path().extension() == ".json";
    return n;
}

} // namespace

TEST_CASE("jobs run one by one and collected give the in-process sweep's rows", "[sweep][jobs]") {
    SweepRequest r = smallRequest("triangles", 32);
    r.schemes = {Scheme::Accum, Scheme::Random};
    r.spp = {4};
    r.filters = {resolve::parseFilter("box"), resolve::parseFilter("tent")};
    const std::filesystem::path inProcess = freshOutDir("jobs-in-process"),
                                jobs = freshOutDir("jobs");
    r.reference.cacheDir = inProcess / ".cache";
    const SweepResult whole = runSweep(r, inProcess);
    REQUIRE(whole.rows.size() == 4); // accum and random, box and tent
    CHECK(whole.validationMessages == 0);

    r.reference.cacheDir = jobs / ".cache";
    const std::vector<Job> list = listJobs(r, {});
    // A reference per filter first, then each filter's renders, each naming its reference.
    REQUIRE(list.size() == 6);
    CHECK(list[0].id == "ref-0001");
    CHECK(list[1].unit.what == "reference tent on triangles");
    CHECK(list[2].id == "render-0001");
    CHECK(list[2].needs == "ref-0001");
    CHECK(list[5].unit.what == "random/mask 4 spp tent on triangles");
    CHECK(list[5].needs == "ref-0002");
    CHECK(resultFiles(jobs) == 0); // listing renders nothing

    // A render before its reference: refused, naming the reference's job.
    CHECK_THROWS_WITH(runJob(r, {}, list[5], jobs), Catch::Contains("job ref-0002 makes it"));
    std::vector<MissingJob> missing;
    (void)collectJobs(r, {}, jobs, missing);
    REQUIRE(missing.size() == 6);
    CHECK(missing[3].why == "it waits on ref-0001, which has no result");

    for (const Job& job : list) {
        const JobOutcome outcome = runJob(r, {}, job, jobs);
        CHECK_FALSE(outcome.wasPresent);
        CHECK(outcome.validationMessages == 0);
        CHECK(std::filesystem::exists(outcome.result));
    }
    CHECK(resultFiles(jobs) == 4);                  // one result file per render job
    CHECK(runJob(r, {}, list[3], jobs).wasPresent); // a second run does nothing

    const std::vector<SweepResult> collected = collectJobs(r, {}, jobs, missing);
    CHECK(missing.empty());
    REQUIRE(collected.size() == 1);
    CHECK(csvWithoutTimings(collected[0]) == csvWithoutTimings(whole));
    for (std::size_t i = 0; i < whole.rows.size(); ++i) {
        INFO(whole.rows[i].image);
        const io::Image& a = collected[0].rows[i].rendered;
        const io::Image& b = whole.rows[i].rendered;
        REQUIRE(a.pixelCount() == b.pixelCount());
        CHECK(std::memcmp(a.data(), b.data(), a.pixelCount() * sizeof(io::Rgba)) ==
              0); // bit for bit
    }
    std::filesystem::remove_all(inProcess);
    std::filesystem::remove_all(jobs);
}
