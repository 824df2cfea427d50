// Resumable sweeps (render_cache.hpp): every configuration's result is a file keyed by its
// inputs; a rerun loads the valid ones, renders what is missing or damaged, and gives the
// same results.csv apart from the timing columns.
#include <algorithm>
#include <fstream>
#include <iterator>

#include <catch2/catch.hpp>

#include "compare_test_util.hpp"
#include "weave/compare/study.hpp"
#include "weave/render/table_request.hpp"

using namespace weave;
using namespace weave::compare;
using namespace weave::compare::testing;

namespace {

struct Messages {
    std::vector<std::string> all;
    std::size_t loaded() const {
        return std::size_t(std::count_if(all.begin(), all.end(), [](const std::string& m) {
            return m.find("(done before)") != std::string::npos;
        }));
    }
};

SweepResult sweep(const SweepRequest& r, const std::filesystem::path& out, Messages& messages) {
    return runSweep(r, out,
                    [&](int, int, const std::string& what) { messages.all.push_back(what); });
}

} // namespace

TEST_CASE("a rerun loads every valid result and renders only what is missing or damaged",
          "[sweep]") {
    SweepRequest r = smallRequest("triangles", 32);
    r.schemes = {Scheme::Accum};
    r.spp = {4};
    r.tables = {render::requestTable("il-2x2-4"), render::requestTable("jitter:2x2:4:seed=2")};
    const std::filesystem::path out = freshOutDir("resume");
    Messages first, second, third;
    const SweepResult a = sweep(r, out, first);
    REQUIRE(a.rows.size() == 3);
    CHECK(first.loaded() == 0);
    CHECK(a.validationMessages == 0);
    const SweepResult b = sweep(r, out, second);
    CHECK(second.loaded() == 3);
    CHECK(csvWithoutTimings(a) == csvWithoutTimings(b));
    CHECK(b.rows[1].rendered.width() == 32); // the image is read back for the report

    // A damaged result file (of another row than the one whose image goes) and a missing
    // image: both rendered again, the third row loaded.
    std::vector<std::filesystem::path> others;
    for (const auto& e : std::filesystem::directory_iterator(out / "renders")) {
        std::ifstream in(e.path());
        const std::string text{std::istreambuf_iterator<char>(in), {}};
        if (text.find(a.rows[2].image) == std::string::npos) others.push_back(e.path());
    }
    REQUIRE(others.size() == 2);
    std::filesystem::resize_file(others[0], std::filesystem::file_size(others[0]) / 2);
    std::filesystem::remove(out / a.rows[2].image);
    const SweepResult c = sweep(r, out, third);
    CHECK(third.loaded() == 1);
    CHECK(csvWithoutTimings(a) == csvWithoutTimings(c));

    // Another size is another input: nothing is loaded.
    Messages other;
    r.width = r.height = 24;
    (void)sweep(r, out, other);
    CHECK(other.loaded() == 0);
    std::filesystem::remove_all(out);
}

TEST_CASE("a study gives each scene its own reference and its rows, and names a scene that "
          "fails to load",
          "[sweep]") {
    SweepRequest r = smallRequest("triangles", 32);
    r.schemes = {Scheme::Accum};
    r.spp = {4};
    r.tables = {render::requestTable("il-2x2-4")};
    const std::filesystem::path out = freshOutDir("study");
    r.reference.cacheDir = out / ".cache";
    double last = 0;
    bool monotone = true;
    const std::vector<SweepResult> results =
        runStudy(r, {"triangles", "zoneplate"}, out, [&](double fraction, const std::string&) {
            monotone &= fraction >= last;
            last = fraction;
        });
    CHECK(monotone);
    CHECK(last == Approx(1.0));
    REQUIRE(results.size() == 2);
    CHECK(results[0].rows.front().scene == "triangles");
    CHECK(results[1].rows.front().scene == "zoneplate");
    CHECK(results[0].references.front().key != results[1].references.front().key);
    CHECK_THROWS_WITH(runStudy(r, {"triangles", (out / "nope.json").string()}, out),
                      Catch::Contains("nope.json"));
    CHECK_THROWS_WITH(runStudy(r, {}, out), Catch::Contains("--scenes"));
    std::filesystem::remove_all(out);
}
