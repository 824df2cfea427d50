// `weave pattern optimize` through the real binary (issue 20): a small search that writes a
// valid table and judges it on a held-out scene with compare's study, which the printed
// `weave compare` command reruns to the same summary; one clear line for each bad input.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include "run_command.hpp"
#include "weave/samplepatterns/table_io.hpp"

using Catch::Contains;
using weave::test::freshTempDir;
using weave::test::runWeave;

namespace {

std::string fileText(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

const std::string kSmall =
    "pattern optimize --size 48x48 --reference-spp 256 --validate --no-plot ";

} // namespace

TEST_CASE("pattern optimize: a table, its held-out study, and the command that reruns it") {
    const std::string dir = freshTempDir("optimize-cli");
    const auto r = runWeave(kSmall +
                            "--train fence,triangles --holdout checker-horizon --budget 40 "
                            "--seed 4 -o " +
                            dir + "/opt.json");
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.err, Contains("40/40 evaluations") && Contains("history 1.000") &&
                          Contains("wrote " + dir + "/opt.json (il-4x4-4-opt-s4)"));
    CHECK_THAT(r.err, !Contains("validation message"));
    const weave::sp::InterleavedTable table = weave::sp::readTableFile(dir + "/opt.json");
    CHECK(table.name == "il-4x4-4-opt-s4");
    CHECK(table.generator.method == "optimized");
    CHECK(table.generator.parameters.at("train") == nlohmann::json::array({"fence", "triangles"}));
    CHECK(weave::sp::buildCellMasks(table).offsets ==
          weave::sp::buildCellMasks(weave::sp::loadTable("il-4x4-4")).offsets);

    // The held-out study: the optimised table, its start and the other shipped 4 spp tables
    // against accum, in the study's format.
    const std::string study = dir + "/opt-holdout";
    const std::string summary = fileText(study + "/summary.csv");
    for (const char* pattern :
         {"il-4x4-4-opt-s4", "il-4x4-4", "il-2x2-4", "il-8x8-4", "msaa4-standard", "accum-1x1-4"})
        CHECK_THAT(summary, Contains(std::string("\n") + pattern + ",mask,box,4,"));
    CHECK_THAT(r.out, Contains("held-out scenes: il-4x4-4-opt-s4 against il-4x4-4") &&
                          Contains("checker-horizon") && Contains("geometric mean"));
    CHECK(nlohmann::json::parse(fileText(study + "/results.json"))["validation_messages"] == 0);

    // The printed command reruns the study: the same summary in another folder.
    const std::size_t at = r.out.find("rerun: weave ");
    REQUIRE(at != std::string::npos);
    std::string rerun = r.out.substr(at + 13, r.out.find('\n', at) - at - 13);
    const std::size_t out = rerun.find("--out ");
    REQUIRE(out != std::string::npos);
    rerun = rerun.substr(0, out) + "--no-plot --out " + dir + "/rerun";
    const auto again = runWeave(rerun);
    INFO(again.err);
    REQUIRE(again.status == 0);
    CHECK(fileText(dir + "/rerun/summary.csv") == summary);
    std::filesystem::remove_all(dir);
}

TEST_CASE("pattern optimize: bad input is one line naming the culprit") {
    const std::string dir = freshTempDir("optimize-cli-bad");
    const std::string out = " -o " + dir + "/t.json";
    const auto refused = [&](const std::string& args, const std::string& what) {
        const auto r = runWeave(kSmall + args + out);
        INFO(args << "\n" << r.err);
        CHECK(r.status != 0);
        CHECK_THAT(r.err, Contains(what));
        CHECK_FALSE(std::filesystem::exists(dir + "/t.json"));
    };
    refused("--train no-such-scene", "no-such-scene");
    refused("--train fence --holdout grass,fence",
            "--holdout: scene 'fence' is also a training scene");
    refused("--train fence --budget 0", "--budget: 0 must be at least 1");
    refused("--train ''", "--train");
    refused("--train fence --init il-8x8-4", "--init: table il-8x8-4 is 8x8");
    refused("--train fence --init nonsense-table", "nonsense-table");
    refused("--train fence --init bluenoise:4x4:4:wobble=1", "wobble");
    refused("--train fence --stratified", "is not stratified");
    refused("--train fence --tile 4x4x4", "--tile");
    refused("--train fence --rmse-bound nan", "--rmse-bound");
    refused("--train wheel", "training scene 'wheel' is a moving scene");
    refused("--train fence --restarts 0 --emit-jobs " + dir + "/jobs", "--restarts: 0 must be");
    refused("--train fence --emit-jobs " + dir + "/jobs --stratified", "is not stratified");
    const auto collect = runWeave("pattern optimize --collect " + dir + "/nothing-here");
    CHECK(collect.status != 0);
    CHECK_THAT(collect.err,
               Contains("optimize.json is missing: not a folder that --emit-jobs wrote"));
    const auto mixed = runWeave("pattern optimize --collect " + dir + " --budget 3");
    CHECK(mixed.status != 0);
    CHECK_THAT(mixed.err, Contains("--collect: takes no other option"));
    const auto noOutput = runWeave("pattern optimize --train fence");
    CHECK(noOutput.status != 0);
    CHECK_THAT(noOutput.err, Contains("-o: the output TABLE.json is required"));
    std::filesystem::remove_all(dir);
}
