// The study's summary across scenes (summary.hpp) on rows made by hand: CPU only, so every
// expected value follows from the numbers written here.
#include <cmath>
#include <sstream>

#include <catch2/catch.hpp>

#include "weave/compare/summary.hpp"
#include "weave/render/table_request.hpp"
#include "weave/samplepatterns/generator.hpp"
#include "weave/samplepatterns/table_io.hpp"

using namespace weave;
using namespace weave::compare;

namespace {

SweepRow row(const std::string& scene, const std::string& scheme, const std::string& pattern,
             int tile, int bits, double rmse, double lowpass, double peak) {
    SweepRow r;
    r.scene = scene;
    r.scheme = scheme;
    r.pattern = pattern;
    r.backend = "mask";
    r.filter = "box";
    r.spp = 4;
    r.width = r.height = 10;
    r.tileWidth = r.tileHeight = tile;
    r.subPixelBits = bits;
    r.metrics.rmse = rmse;
    r.metrics.lowpassRmse = lowpass;
    r.metrics.spectrumPeakRatio = peak;
    r.hardwareCost.coverageTests = 400;
    r.hardwareCost.tableBits = std::uint64_t(tile * tile * 4 * 2 * bits);
    return r;
}

const SummaryRow& find(const std::vector<SummaryRow>& rows, const std::string& pattern) {
    for (const SummaryRow& r : rows)
        if (r.pattern == pattern) return r;
    FAIL("no summary row " << pattern);
    return rows.front();
}

} // namespace

TEST_CASE("the summary takes geometric means of the ratios to accum, the worst scene and the "
          "mean rank") {
    SweepResult a, b;
    a.rows = {row("a", "accum", "accum-1x1-4", 1, 4, 0.1, 0.2, 10),
              row("a", "table", "il-4x4-4", 4, 4, 0.05, 0.1, 5),
              row("a", "table", "coarse", 4, 2, 0.2, 0.3, 1),     // no 2-bit baseline in a
              row("a", "random", "random", 0, 0, 0.01, 0.01, 1)}; // no table: not summarised
    b.rows = {row("b", "accum", "accum-1x1-4", 1, 4, 0.1, 0.1, 10),
              row("b", "table", "il-4x4-4", 4, 4, 0.4, 0.8, 40),
              row("b", "table", "accum-1x1-4-b2", 1, 2, 0.1, 0.4, 10),
              row("b", "table", "coarse", 4, 2, 0.05, 0.2, 5)};
    const std::vector<SummaryRow> summary = summarize(std::vector<SweepResult>{a, b});
    REQUIRE(summary.size() == 4);

    const SummaryRow& il = find(summary, "il-4x4-4");
    CHECK(il.scenes == 2);
    CHECK(il.rmseRatio == Approx(std::sqrt(0.5 * 4.0)));    // 0.05/0.1 and 0.4/0.1
    CHECK(il.lowpassRatio == Approx(std::sqrt(0.5 * 8.0))); // 0.1/0.2 and 0.8/0.1
    CHECK(il.peakRatio == Approx(std::sqrt(0.5 * 4.0)));
    CHECK(il.worstScene == "b");
    CHECK(il.worstLowpassRatio == Approx(8.0));
    // a: il 0.1 beats accum 0.2 and coarse 0.3: rank 1; b: 0.8 is last of 4: rank 4.
    CHECK(il.meanRank == Approx(2.5));
    CHECK(il.models == "proposal");
    CHECK(il.tableBits == 4 * 4 * 4 * 2 * 4);
    CHECK(il.coverageTestsPerPixel == Approx(4.0));

    // A 2-bit table is judged against the 2-bit baseline, found only in b.
    const SummaryRow& coarse = find(summary, "coarse");
    CHECK(coarse.scenes == 1);
    CHECK(coarse.lowpassRatio == Approx(0.5));
    CHECK(coarse.worstScene == "b");

    const SummaryRow& accum = find(summary, "accum-1x1-4");
    CHECK(accum.lowpassRatio == Approx(1.0));
    CHECK(accum.models == "today-1x1");
    CHECK(find(summary, "accum-1x1-4-b2").models == "proposal"); // 2 bits: not today's 1/16 px

    // Ordered by low-pass ratio within filter, spp and backend: the best first.
    CHECK(summary.front().pattern == "coarse");
    std::ostringstream csv;
    writeSummaryCsv(summary, csv);
    CHECK(csv.str().rfind("pattern,backend,filter,spp,tile,subpixel_bits,models,scenes,"
                          "geomean_rmse_ratio,geomean_lowpass_ratio,",
                          0) == 0);
    CHECK(csv.str().find("\nil-4x4-4,mask,box,4,4x4,4,proposal,2,1.41421,2,1.41421,b,8,2.5,"
                         "512,4\n") != std::string::npos);
}

TEST_CASE("today's hardware by its limits: 1x1 up to 16 spp, 2x2 up to 8, at 1/16 px") {
    CHECK(hardwareModelled("accum-1x1-16", 1, 1, 16, 4) == "today-1x1");
    CHECK(hardwareModelled("il-2x2-8", 2, 2, 8, 4) == "today-2x2");
    CHECK(hardwareModelled("il-2x2-16", 2, 2, 16, 4) == "proposal");
    CHECK(hardwareModelled("il-4x4-4", 4, 4, 4, 4) == "proposal");
    CHECK(hardwareModelled("msaa4-standard", 1, 1, 4, 4) == "standard");
}

TEST_CASE("a study's baselines at other precisions regenerate accum-1x1-S at their bits") {
    const std::vector<render::TableRequest> tables = {
        render::requestTable("il-4x4-4"), render::requestTable("bluenoise:4x4:4:bits=2"),
        render::requestTable("bluenoise:2x2:4:bits=2"),
        render::requestTable("jitter:4x4:16:bits=8")};
    const std::vector<render::TableRequest> baselines = studyBaselines(tables);
    REQUIRE(baselines.size() == 2); // (4 spp, 2 bits), (16 spp, 8 bits); 4 bits is accum's own
    CHECK(baselines[0].table->name == "accum-1x1-4-b2");
    CHECK(baselines[0].table->subPixelBits == 2);
    CHECK(baselines[1].table->name == "accum-1x1-16-b8");
    // Same generator record as the shipped table, only the lattice differs.
    const sp::InterleavedTable shipped = sp::loadTable("accum-1x1-4");
    CHECK(baselines[0].table->generator.seed == shipped.generator.seed);
    CHECK(baselines[0].table->generator.method == shipped.generator.method);
}
