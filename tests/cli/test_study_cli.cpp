// `weave compare` as a study through the real binary (issue 18): --scenes and --tables with
// generator specs, summary.csv, resuming after SIGKILL or SIGINT with the same CSVs, adding a table
// renders only it, and one clear line for each kind of bad input.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "run_command.hpp"

using Catch::Contains;
using weave::test::freshTempDir;
using weave::test::runWeave;

namespace {

// Two flat scenes, a shipped table and a generator spec beside accum, as small as it gets.
const std::string kStudy = "compare --scenes triangles,zoneplate --size 32x32 --reference-spp 128 "
                           "--repeat 1 --warmup 0 --validate --no-plot ";
const std::string kTables = "--tables il-2x2-4,bluenoise:4x4:4:seed=3 ";

std::vector<std::string> lines(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

// The CSV without the columns named in `drop` (the timing columns: all that may differ).
std::string withoutColumns(const std::string& path, const std::vector<std::string>& drop) {
    std::ostringstream out;
    std::vector<bool> keep;
    bool header = true;
    for (const std::string& line : lines(path)) {
        std::vector<std::string> cells;
        std::stringstream s(line);
        for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
        if (header) {
            for (const std::string& c : cells)
                keep.push_back(std::find(drop.begin(), drop.end(), c) == drop.end());
            header = false;
        }
        for (std::size_t i = 0; i < cells.size(); ++i)
            if (i >= keep.size() || keep[i]) out << cells[i] << ",";
        out << "\n";
    }
    return out.str();
}

std::size_t filesIn(const std::filesystem::path& dir) {
    if (!std::filesystem::exists(dir)) return 0;
    std::size_t n = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        n += e.path().extension() == ".json";
    return n;
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

const std::vector<std::string> kTimings{"raster_ms", "resolve_ms", "total_ms", "wall_ms"};

} // namespace

TEST_CASE("a study over two scenes writes the summary across them, and resumes after SIGKILL "
          "or SIGINT with the same CSVs") {
    const std::string dir = freshTempDir("study");
    const std::string clean = dir + "/clean", killed = dir + "/killed";
    const auto r = runWeave(kStudy + kTables + "--out " + clean);
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, Contains("ETA")); // the progress bar estimates the time left
    const std::vector<std::string> results = lines(clean + "/results.csv");
    CHECK(results.size() == 1 + 2 * 3); // 2 scenes x (accum, il-2x2-4, the spec's table)
    const std::vector<std::string> summary = lines(clean + "/summary.csv");
    REQUIRE(summary.size() == 1 + 3);
    CHECK_THAT(summary[0], Contains("geomean_lowpass_ratio") && Contains("worst_scene") &&
                               Contains("mean_rank") && Contains("hw_table_bits"));
    std::string all;
    for (const std::string& line : summary) all += line + "\n";
    // Every table was measured in both scenes against accum at its own spp and precision;
    // accum's ratio to itself is 1.
    CHECK_THAT(all, Contains("\naccum-1x1-4,mask,box,4,1x1,4,today-1x1,2,1,1,1,"));
    CHECK_THAT(all, Contains("\nil-2x2-4,mask,box,4,2x2,4,today-2x2,2,"));
    CHECK_THAT(all, Contains("\nbluenoise-4x4-4-b4-s3,mask,box,4,4x4,4,proposal,2,"));
    CHECK(filesIn(clean + "/renders") == 6);
    std::ifstream html(clean + "/index.html");
    std::stringstream page;
    page << html.rdbuf();
    CHECK_THAT(page.str(),
               Contains("Summary across scenes") && Contains("zoneplate") && Contains("triangles"));

    // Killed after its first result, by SIGKILL and by SIGINT (Ctrl-C): no results.csv, and
    // the rerun finishes the rest and gives the same CSVs apart from the timing columns.
    for (const int signal : {9, 2}) {
        INFO("signal " << signal);
        const std::string stopped = killed + std::to_string(signal);
        // A shell starts a background job with SIGINT ignored; env gives it the default
        // action back, as a terminal's foreground job has it.
        const std::string command =
            "env --default-signal=INT " + std::string(WEAVE_BINARY) + " " + kStudy + kTables +
            "--out " + stopped +
            " >/dev/null 2>&1 & pid=$!; i=0; while [ $i -lt 3000 ] && [ -z \"$(ls " + stopped +
            "/renders 2>/dev/null | grep 'json$')\" ]; do sleep 0.02; i=$((i+1)); done; kill -" +
            std::to_string(signal) + " $pid; wait $pid";
        const int raw = std::system(command.c_str());
        REQUIRE(WIFEXITED(raw));
        CHECK(WEXITSTATUS(raw) == 128 + signal); // it was still running when stopped
        CHECK_FALSE(std::filesystem::exists(stopped + "/results.csv"));
        CHECK_FALSE(std::filesystem::exists(stopped + "/summary.csv"));
        const std::size_t survived = filesIn(stopped + "/renders");
        CHECK(survived >= 1);
        CHECK(survived < 6);
        const auto resumed = runWeave(kStudy + kTables + "--out " + stopped);
        INFO(resumed.err);
        REQUIRE(resumed.status == 0);
        CHECK(count(resumed.err, "(done before)") == survived);
        CHECK(withoutColumns(stopped + "/results.csv", kTimings) ==
              withoutColumns(clean + "/results.csv", kTimings));
        CHECK(lines(stopped + "/summary.csv") == summary);
    }

    // One more table renders that table only, once per scene; the rest is loaded.
    const auto more =
        runWeave(kStudy + "--tables il-2x2-4,bluenoise:4x4:4:seed=3,il-4x4-4 --out " + clean);
    INFO(more.err);
    REQUIRE(more.status == 0);
    CHECK(count(more.err, "(done before)") == 6);
    CHECK(filesIn(clean + "/renders") == 8);
    CHECK(lines(clean + "/summary.csv").size() == 1 + 4);
    std::filesystem::remove_all(dir);
}

TEST_CASE("a study's bad input is one line naming the entry, a non-zero exit, no results") {
    const std::string dir = freshTempDir("study-bad");
    const std::string out = dir + "/out";
    struct Case {
        std::string arguments, expected;
    };
    for (const Case& c :
         std::vector<Case>{{"--tables nosuch-table", "nosuch-table"},
                           {"--tables sobol:4x4:4", "unknown method 'sobol'"},
                           {"--tables bluenoise:4x4:4:size=2", "unknown option 'size'"},
                           {"--tables il-4x4-4,il-4x4-16 --spp 4", "'il-4x4-16' has 16 spp"},
                           {"--tables il-4x4-4,il-4x4-4", "already in the list"},
                           {"--tables random", "'random' is not a table"}}) {
        INFO(c.arguments);
        const auto r = runWeave(kStudy + c.arguments + " --out " + out);
        CHECK(r.status != 0);
        CHECK_THAT(r.err, Contains(c.expected));
        CHECK(count(r.err, "\n") == 1);
        CHECK_FALSE(std::filesystem::exists(out + "/results.csv"));
    }
    const auto missing = runWeave("compare --scenes triangles," + dir +
                                  "/missing.json --tables il-2x2-4 --no-plot --out " + out);
    CHECK(missing.status != 0);
    CHECK_THAT(missing.err, Contains("missing.json"));
    const auto both = runWeave("compare --scene fence --scenes triangles --no-plot --out " + out);
    CHECK(both.status != 0);
    CHECK_THAT(both.err, Contains("--scene and --scenes"));
    std::filesystem::remove_all(dir);
}
