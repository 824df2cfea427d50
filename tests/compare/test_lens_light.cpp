// compare on scenes whose samples carry a lens point (depth of field) or a light point (soft
// shadows): xy-lens and xyl tables through grids and multipass, judged against the mean of
// independent jittered tables (makeTableReference), small enough for CI.
#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "compare_test_util.hpp"
#include "weave/compare/metrics.hpp"
#include "weave/compare/reference.hpp"

using namespace weave;
using namespace weave::compare;
using namespace weave::compare::testing;

namespace {

// 64 spp passes as the CLI takes them; by default 2048 spp (128 x the largest spp of the
// sweep, as `weave compare` chooses it) in 32 passes.
SweepRequest lensLightRequest(const std::string& scene, int width, int height,
                              int referenceSpp = 2048) {
    SweepRequest r = smallRequest(scene, width);
    r.height = height;
    r.reference.spp = referenceSpp;
    return r;
}

// The rows of one sweep by (scheme, backend, spp), every one of them present.
const SweepRow& row(const SweepResult& result, const std::string& scheme,
                    const std::string& backend, int spp) {
    const SweepRow* found = findRow(result, scheme, backend, spp);
    INFO(scheme << " / " << backend << " at " << spp << " spp");
    REQUIRE(found);
    return *found;
}

// What every lens and light sweep must show: the tables with the scene's dimension, random
// skipped with the reason, errors falling with spp, grids and multipass the same image, the
// reference converged and no validation message.
void checkSweep(const SweepResult& result, const std::string& dims, const std::string& skipWord,
                int passes = 32) {
    CHECK(result.validationMessages == 0);
    REQUIRE(result.rows.size() == 8); // accum, interleaved x grids, multipass x 4, 16 spp
    CHECK(row(result, "accum", "grids", 4).pattern == "accum-1x1-4-" + dims);
    CHECK(row(result, "accum", "multipass", 16).pattern == "accum-1x1-16-" + dims);
    CHECK(row(result, "interleaved", "grids", 4).pattern == "il-4x4-4-" + dims);
    CHECK(row(result, "interleaved", "grids", 16).pattern == "il-4x4-16-" + dims);
    int randomSkips = 0;
    for (const SkippedCombination& skip : result.skipped) {
        CHECK(skip.scheme == "random");
        CHECK_THAT(skip.reason, Catch::Contains(skipWord));
        ++randomSkips;
    }
    CHECK(randomSkips == 4); // random x grids, multipass x 4, 16 spp
    for (const std::string scheme : {"accum", "interleaved"})
        for (const std::string backend : {"grids", "multipass"}) {
            INFO(scheme << " / " << backend);
            const SweepRow& at4 = row(result, scheme, backend, 4);
            const SweepRow& at16 = row(result, scheme, backend, 16);
            CHECK(at16.metrics.rmse < 0.8 * at4.metrics.rmse);
            CHECK(at16.metrics.lowpassRmse < 0.8 * at4.metrics.lowpassRmse);
        }
    // One table, two ways of rasterising it: the same samples, so nearly the same image
    // (il-4x4-16 differs by 1.2 % of its error on depth-of-field: the layered pass and the
    // separate passes round a few edge samples differently).
    for (const std::string scheme : {"accum", "interleaved"})
        for (int spp : {4, 16}) {
            const SweepRow& grids = row(result, scheme, "grids", spp);
            const SweepRow& multipass = row(result, scheme, "multipass", spp);
            CHECK(rmse(grids.rendered, multipass.rendered) < 0.05 * grids.metrics.rmse);
        }
    REQUIRE(result.references.size() == 1);
    CHECK(result.references[0].method == "jittered-tables");
    CHECK(result.references[0].passes == passes);
    REQUIRE(result.referenceChecks.size() == 1);
    INFO("reference estimate " << result.referenceChecks[0].estimate << " vs smallest RMSE "
                               << result.referenceChecks[0].smallestRmse << "; low-pass "
                               << result.referenceChecks[0].lowpassEstimate << " vs "
                               << result.referenceChecks[0].smallestLowpassRmse);
    CHECK(result.referenceChecks[0].converged);
}

} // namespace

TEST_CASE("compare on depth-of-field: xy-lens tables through grids and multipass", "[lens]") {
    const std::filesystem::path dir = freshOutDir("dof");
    const SweepResult result = runSweep(lensLightRequest("depth-of-field", 96, 96), dir);
    CHECK(result.kind == SceneKind::Lens);
    checkSweep(result, "xy-lens", "lens point");
    // Interleaving spreads the few lens points of accum (ghost copies of the blurred ground)
    // into fine noise: less structured error and a lower spectral peak (measured at 96^2 with
    // the 1/16 px tables: low-pass 0.0049 vs 0.0106 at 16 spp, peak 54 vs 283; 0.0117 vs
    // 0.0199 at 4 spp, peak 62 vs 91). On the old 1/4 and 1/8 px tables 16 spp gave 0.0059 vs
    // 0.0092, peak 41 vs 100, and at 4 spp the in-focus fence's aliasing dominated both
    // (0.0168 vs 0.0182); at 1/16 px interleaving wins there too.
    const SweepRow& accum = row(result, "accum", "grids", 16);
    const SweepRow& interleaved = row(result, "interleaved", "grids", 16);
    CHECK(interleaved.metrics.lowpassRmse < 0.8 * accum.metrics.lowpassRmse);
    CHECK(interleaved.metrics.spectrumPeakRatio < 0.7 * accum.metrics.spectrumPeakRatio);
    CHECK(row(result, "interleaved", "grids", 4).metrics.lowpassRmse <
          0.8 * row(result, "accum", "grids", 4).metrics.lowpassRmse);
    CHECK(std::filesystem::exists(dir / "images" / "depth-of-field_reference_box.exr"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("compare on soft-shadows: xyl tables through grids and multipass", "[light]") {
    const std::filesystem::path dir = freshOutDir("shadows");
    // 4096 spp in 64 passes: il-4x4-16's low-pass error on the 1/16 px table, 0.00165, is
    // small enough that 2048 spp (estimate 0.000167) is not a tenth of it.
    const SweepResult result = runSweep(lensLightRequest("soft-shadows", 96, 72, 4096), dir);
    CHECK(result.kind == SceneKind::Lit);
    checkSweep(result, "xyl", "light point", 64);
    // One light point per grid: accum's 4 or 16 shadow maps stack into 4 or 16 hard-edged
    // copies of every shadow, interleaving spreads 64 or 256 over each 4x4 tile (measured at
    // 96x72 with the 1/16 px tables: low-pass 0.0045 vs 0.0098 at 4 spp, 0.0016 vs 0.0032 at
    // 16; the old 1/4 and 1/8 px tables gave 0.0057 vs 0.0113 and 0.0020 vs 0.0031).
    for (int spp : {4, 16}) {
        INFO(spp << " spp");
        CHECK(row(result, "interleaved", "grids", spp).metrics.lowpassRmse <
              0.8 * row(result, "accum", "grids", spp).metrics.lowpassRmse);
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("the jittered-table reference converges as its passes grow", "[lens]") {
    const vulkan::ContextOptions context = vulkan::testing::validatedOptions();
    ReferenceOptions options;
    const resolve::Filter box;
    options.spp = 256;
    const Reference coarse = makeTableReference("depth-of-field", 48, 48, box, options, context);
    options.spp = 1024;
    const Reference fine = makeTableReference("depth-of-field", 48, 48, box, options, context);
    CHECK(coarse.validationMessages == 0);
    CHECK(fine.validationMessages == 0);
    CHECK(coarse.passes == 4);
    CHECK(fine.passes == 16);
    CHECK(fine.seeds.front() == coarse.seeds.front()); // the first passes are the same tables
    // Independent passes: the error estimate halves as the passes quadruple (within noise),
    // and the fine reference lies within a few estimates of the coarse one.
    CHECK(fine.rmseEstimate < 0.75 * coarse.rmseEstimate);
    CHECK(fine.rmseEstimate > 0.25 * coarse.rmseEstimate);
    CHECK(rmse(coarse.image, fine.image) < 3 * coarse.rmseEstimate);
}

TEST_CASE("a jittered-table reference needs a lens or a light, and compare one extra dimension",
          "[lens]") {
    const vulkan::ContextOptions context = vulkan::testing::validatedOptions();
    ReferenceOptions options;
    options.spp = 128;
    CHECK_THROWS_WITH(makeTableReference("fence", 16, 16, resolve::Filter{}, options, context),
                      Catch::Contains("fence") && Catch::Contains("it has neither"));

    // A lit scene seen through a lens needs tables with both dimensions: refused up front.
    const std::filesystem::path dir = freshOutDir("lens-and-light");
    const std::filesystem::path file = dir / "both.json";
    std::ofstream(file) << R"({
        "camera": {"type": "perspective", "eye": [0, 3, 6], "target": [0, 0, 0], "aperture": 0.1},
        "objects": [
            {"type": "plane", "center": [0, 0, 0], "size": [4, 4], "material": {"type": "flat", "color": [0.8, 0.8, 0.8]}},
            {"type": "area_light", "corner": [-0.5, 4, -0.5], "edge_u": [1, 0, 0], "edge_v": [0, 0, 1]}
        ]})";
    SweepRequest r = smallRequest(file.string(), 32);
    CHECK_THROWS_WITH(validate(r), Catch::Contains("a lens aperture (lens) and an area light "
                                                   "(light)") &&
                                       Catch::Contains("one dimension beyond xy"));
    std::filesystem::remove_all(dir);
}
