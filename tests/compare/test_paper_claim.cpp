// The seed paper's Figure 1/2/4 claim as numbers (issue 4, "Must hold"): at equal spp, with a
// box filter, interleaving turns the structured aliasing of one pattern in every pixel
// (accum) into noise. Measured at 128x128 so that CI stays fast; the margins are those the
// measurements at 128x128 and 256x256 show robustly (see the numbers in the report).
#include <cstdio>

#include <catch2/catch.hpp>

#include "compare_test_util.hpp"

using namespace weave;
using namespace weave::compare;
using namespace weave::compare::testing;

namespace {

SweepResult paperSweep(const std::string& scene) {
    SweepRequest r = smallRequest(scene, 128);
    r.schemes = {Scheme::Accum, Scheme::Interleaved};
    r.spp = {4, 16};
    r.reference.spp = 512;
    const std::filesystem::path out = freshOutDir("paper-" + scene);
    SweepResult result = runSweep(r, out);
    std::filesystem::remove_all(out);
    for (const SweepRow& row : result.rows)
        std::printf("paper-claim %s %s %d spp: rmse %.5f lowpass %.5f peak %.1f total %.2f ms\n",
                    scene.c_str(), row.scheme.c_str(), row.spp, row.metrics.rmse,
                    row.metrics.lowpassRmse, row.metrics.spectrumPeakRatio, row.totalMs);
    return result;
}

} // namespace

// Measured at 128x128 with a 512-spp reference (low-pass RMSE, interleaved / accum): zoneplate
// 0.73 at 4 spp, 0.97 at 16; checker-horizon 1.04 at 4, 0.82 at 16; fence 1.05 at 4, 0.60 at
// 16. Error-spectrum peak ratio (interleaved / accum): checker-horizon 0.44 at 4 spp, 0.74 at
// 16, but zoneplate 1.5 (the 4x4 tile puts its error at the tile's frequencies). Only the
// clear cases are asserted, with a margin for the reference's own noise.
TEST_CASE("interleaving lowers the low-pass error of accum where the paper's figures show it",
          "[paper]") {
    const auto ratio = [](const SweepResult& result, int spp, double ImageMetrics::*metric) {
        const SweepRow* accum = findRow(result, "accum", "mask", spp);
        const SweepRow* interleaved = findRow(result, "interleaved", "mask", spp);
        REQUIRE(accum);
        REQUIRE(interleaved);
        return interleaved->metrics.*metric / (accum->metrics.*metric);
    };
    const SweepResult zoneplate = paperSweep("zoneplate");
    CHECK(zoneplate.validationMessages == 0);
    CHECK(ratio(zoneplate, 4, &ImageMetrics::lowpassRmse) < 0.85);
    const SweepResult checker = paperSweep("checker-horizon");
    CHECK(checker.validationMessages == 0);
    CHECK(ratio(checker, 16, &ImageMetrics::lowpassRmse) < 0.92);
    CHECK(ratio(checker, 4, &ImageMetrics::spectrumPeakRatio) < 0.7);
    const SweepResult fence = paperSweep("fence");
    CHECK(fence.validationMessages == 0);
    CHECK(ratio(fence, 16, &ImageMetrics::lowpassRmse) < 0.75);
}
