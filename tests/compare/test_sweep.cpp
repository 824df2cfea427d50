// The sweep end to end on the device at hand, under the validation layer: rows, skips with
// reasons, the reference check, and the same results for the same inputs.
#include <filesystem>

#include <catch2/catch.hpp>

#include "compare_test_util.hpp"

using namespace weave;
using namespace weave::compare;
using namespace weave::compare::testing;

TEST_CASE("the same sweep twice gives the same results.csv apart from the timings", "[sweep]") {
    SweepRequest r = smallRequest("triangles", 48);
    r.backends = {render::BackendKind::Mask, render::BackendKind::Msaa};
    r.spp = {4};
    const std::filesystem::path a = freshOutDir("same-a"), b = freshOutDir("same-b");
    const SweepResult first = runSweep(r, a);
    const SweepResult second = runSweep(r, b);
    CHECK(first.validationMessages == 0);
    CHECK(second.validationMessages == 0);
    // accum, interleaved and random through mask, and msaa's own pattern.
    REQUIRE(first.rows.size() == 4);
    CHECK(findRow(first, "accum", "mask", 4)->pattern == "accum-1x1-4");
    CHECK(findRow(first, "interleaved", "mask", 4)->pattern == "il-4x4-4");
    const SweepRow* random = findRow(first, "random", "mask", 4);
    REQUIRE(random);
    CHECK(random->seeds == 2);
    CHECK(random->rmseStd > 0); // two seeds, two different images
    CHECK(findRow(first, "standard", "msaa", 4)->pattern == "msaa4-standard");
    for (const SweepRow& row : first.rows) {
        CHECK(row.metrics.rmse > 0);
        CHECK(row.metrics.rmse < 0.2);
        CHECK(std::filesystem::exists(a / row.image));
    }
    CHECK(std::filesystem::exists(a / "images" / "triangles_reference_box.exr"));
    REQUIRE(first.referenceChecks.size() == 1);
    CHECK(first.referenceChecks[0].estimate > 0);
    CHECK(csvWithoutTimings(first) == csvWithoutTimings(second));
    std::filesystem::remove_all(a);
    std::filesystem::remove_all(b);
}

TEST_CASE("combinations a backend cannot render are skipped with the engine's reason", "[sweep]") {
    SweepRequest r = smallRequest("triangles", 32);
    r.schemes = {Scheme::Random};
    r.backends = {render::BackendKind::Grids, render::BackendKind::Msaa};
    r.spp = {16};
    r.seeds = 1;
    const std::filesystem::path out = freshOutDir("skips");
    const SweepResult result = runSweep(r, out);
    CHECK(result.validationMessages == 0);
    CHECK(result.rows.empty());
    REQUIRE(result.skipped.size() == 2);
    CHECK(result.skipped[0].backend == "grids");
    CHECK_THAT(result.skipped[0].reason, Catch::Contains("mask"));
    CHECK(result.skipped[1].backend == "msaa");
    CHECK_THAT(result.skipped[1].reason, Catch::Contains("not 16"));
    std::filesystem::remove_all(out);
}

TEST_CASE("a sweep request is checked before anything is rendered", "[sweep]") {
    SweepRequest r = smallRequest("triangles", 32);
    r.spp = {3}; // no shipped accum-1x1-3
    CHECK_THROWS_WITH(validate(r), Catch::Contains("accum-1x1-3"));
    r.spp = {4};
    r.scene = "no-such-scene.json";
    CHECK_THROWS_WITH(validate(r), Catch::Contains("no-such-scene.json"));
    r.scene = "triangles";
    r.reference.spp = 100;
    CHECK_THROWS_WITH(validate(r), Catch::Contains("--reference-spp"));
    CHECK_THROWS_WITH(parseScheme("stratified"), Catch::Contains("accum, interleaved, random"));
}

TEST_CASE("the reference cache is used when valid and rebuilt when damaged", "[sweep]") {
    SweepRequest r = smallRequest("triangles", 32);
    r.schemes = {Scheme::Accum};
    r.spp = {4};
    const std::filesystem::path out = freshOutDir("cache");
    r.reference.cacheDir = out / ".cache";
    const SweepResult first = runSweep(r, out);
    REQUIRE(first.references.size() == 1);
    CHECK_FALSE(first.references[0].fromCache);
    const std::filesystem::path file = first.references[0].cacheFile;
    REQUIRE(std::filesystem::exists(file));
    const SweepResult second = runSweep(r, out);
    CHECK(second.references[0].fromCache);
    CHECK(csvWithoutTimings(first) == csvWithoutTimings(second));

    std::filesystem::resize_file(file, std::filesystem::file_size(file) - 4);
    std::vector<std::string> messages;
    const SweepResult third =
        runSweep(r, out, {}, [&](const std::string& message) { messages.push_back(message); });
    CHECK_FALSE(third.references[0].fromCache);
    bool told = false;
    for (const std::string& m : messages) told |= m.find("invalid") != std::string::npos;
    CHECK(told);
    CHECK(csvWithoutTimings(first) == csvWithoutTimings(third));
    CHECK(third.validationMessages == 0);
    std::filesystem::remove_all(out);
}
