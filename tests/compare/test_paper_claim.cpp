// The seed paper's Figure 1/2/4 claim as numbers (issue 4, "Must hold"): at equal spp, with a
// box filter, interleaving turns the structured aliasing of one pattern in every pixel
// (accum) into noise. Measured at 128x128 so that CI stays fast; the margins are those the
// measurements at 128x128 and 256x256 show robustly (the numbers below).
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

// Measured at 128x128 with a 512-spp reference, the shipped tables on the hardware's 1/16 px
// (low-pass RMSE, interleaved / accum): zoneplate 1.08 at 4 spp, 1.83 at 16; checker-horizon
// 0.80 at 4, 0.86 at 16; fence 0.56 at 4, 0.53 at 16. Error-spectrum peak ratio:
// checker-horizon 0.57 at 4 spp, 0.49 at 16; zoneplate 0.86 and 0.99. At 256x256: zoneplate
// 1.06 and 1.82, checker-horizon 0.78 and 0.82 (peak 0.60 at 4 spp), fence 0.66 and 0.45.
// (On the old 1/4 and 1/8 px tables, at 128x128: zoneplate 0.73 and 0.97, checker-horizon
// 1.04 and 0.82, fence 1.05 and 0.60, checker peak 0.44 and 0.74.) At 1/16 px interleaving
// wins clearly at 4 spp on checker-horizon and fence, and the zone plate moves the other way,
// as issue 17 found over five generator seeds at 256². Only the clear cases are asserted, with
// a margin for the reference's own noise; the zone plate is swept for its validation messages
// and its numbers, not a verdict.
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
    const SweepResult checker = paperSweep("checker-horizon");
    CHECK(checker.validationMessages == 0);
    CHECK(ratio(checker, 4, &ImageMetrics::lowpassRmse) < 0.92);
    CHECK(ratio(checker, 16, &ImageMetrics::lowpassRmse) < 0.92);
    CHECK(ratio(checker, 4, &ImageMetrics::spectrumPeakRatio) < 0.7);
    const SweepResult fence = paperSweep("fence");
    CHECK(fence.validationMessages == 0);
    CHECK(ratio(fence, 4, &ImageMetrics::lowpassRmse) < 0.75);
    CHECK(ratio(fence, 16, &ImageMetrics::lowpassRmse) < 0.75);
}
