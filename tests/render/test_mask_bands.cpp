// Bands of the mask backend's coverage buffer (DESIGN.md section 10: buffers beyond the band
// budget are split): the split itself, and that a banded frame is the frame.
#include <algorithm>
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "test_mask_util.hpp"
#include "weave/render/backends/mask_backend.hpp"
#include "weave/samplepatterns/standard_tables.hpp"
#include "weave/scene/scene_loader.hpp"

using namespace weave;
using namespace weave::render;
using namespace weave::render::testing;

TEST_CASE("planMaskBands splits rows first and columns only where a row does not fit",
          "[mask][bands]") {
    // 1024x1024 with 4 slots (32 bytes) per pixel is 32 MiB: one band in 256 MiB.
    CHECK(planMaskBands(1024, 1024, 16384, 256u << 20, 32).size() == 1);
    // 64 slots (512 bytes) per pixel: 512 MiB, so rows of 1024 px, 512 px rows per band.
    const auto rows = planMaskBands(1024, 1024, 16384, 256u << 20, 512);
    CHECK(rows.size() == 2);
    for (const MaskBand& b : rows) CHECK(b.width == 1024);
    // 2100 px wider than a 2048 px limit: two columns of 1050 px.
    const auto columns = planMaskBands(2100, 64, 2048, 256u << 20, 32);
    REQUIRE(columns.size() == 2);
    CHECK(columns[0].width == 1050);
    CHECK(columns[1].x == 1050);
    // A row over the budget splits into columns too.
    CHECK(planMaskBands(100, 1, 16384, 50 * 32, 32).size() == 2);
    // Bands tile the screen exactly: their areas add up.
    long long area = 0;
    for (const MaskBand& b : planMaskBands(97, 61, 16, 32 * 40, 32))
        area += static_cast<long long>(b.width) * b.height;
    CHECK(area == 97 * 61);
    // One pixel must fit: a clear error otherwise.
    CHECK_THROWS_AS(planMaskBands(8, 8, 16384, 16, 32), RenderError);
    CHECK_THROWS_AS(planMaskBands(8, 8, 0, 256u << 20, 32), RenderError);
}

namespace {

// The largest |(rows below k among a run's rows) / (run length) - k / rows| over k, for the
// rows that dispatch rows [first, last) shade in the order j -> (j s) mod rows.
double runUnevenness(std::uint32_t rows, std::uint32_t s, std::uint32_t first, std::uint32_t last) {
    std::vector<std::uint32_t> shaded;
    for (std::uint64_t j = first; j < last; ++j)
        shaded.push_back(static_cast<std::uint32_t>((j * s) % rows));
    std::sort(shaded.begin(), shaded.end());
    double worst = 0;
    for (std::size_t i = 0; i < shaded.size(); ++i) {
        const double n = double(shaded.size());
        worst = std::max({worst, std::abs(double(i) / n - double(shaded[i]) / rows),
                          std::abs(double(i + 1) / n - double(shaded[i] + 1) / rows)});
    }
    return worst;
}

} // namespace

TEST_CASE("shadeRowStride visits every row once and spreads each thread's run over the band",
          "[mask][bands]") {
    // Every band height up to 5600 px, then some up to the 16384 px limit (2048 rows).
    for (std::uint32_t rows = 1; rows <= 2048; rows += rows < 700 ? 1 : 53) {
        const std::uint32_t s = shadeRowStride(rows);
        REQUIRE(s >= 1);
        REQUIRE((rows == 1 || s < rows));
        std::vector<bool> seen(rows, false);
        for (std::uint64_t j = 0; j < rows; ++j) seen[(j * s) % rows] = true;
        INFO("rows " << rows << ", stride " << s);
        REQUIRE(std::count(seen.begin(), seen.end(), true) == static_cast<long>(rows));
        // llvmpipe's threads each take one contiguous run of the dispatch: for 2 and 4 of
        // them, every run's rows are within 12 / rows of uniform over the band (in image
        // order, the first half of the rows is the top half: 0.5 off).
        if (rows < 32) continue;
        for (std::uint32_t threads : {2u, 4u})
            for (std::uint32_t t = 0; t < threads; ++t)
                REQUIRE(runUnevenness(rows, s, t * rows / threads, (t + 1) * rows / threads) <=
                        12.0 / rows);
    }
    CHECK(runUnevenness(128, 1, 0, 64) == Approx(0.5));
}

TEST_CASE_METHOD(ValidatedContext, "mask: a banded frame equals the unbanded one",
                 "[mask][bands]") {
    // Bands only change which pixels share the coverage buffer; every band draws through the
    // same viewport (the screen; the band is the render area), so coverage, shading and the
    // image are identical bit for bit. msaa4-standard: 4 slots of 8 bytes per pixel; 900
    // pixels per band and at most 40 px a side give rows and columns.
    const int w = 100, h = 75;
    const RenderSettings settings = maskSettings(w, h, sp::msaa4StandardTable());
    const scene::Scene s = scene::loadScene("triangles", w, h);
    BackendRun whole(ctx, s, settings);
    BackendRun banded(ctx, s, settings, {.bandBudgetBytes = 4 * 8 * 900, .maxBandDimension = 40});
    CHECK(whole.mask().bands().size() == 1);
    CHECK(banded.mask().bands().size() > 6); // rows and columns
    const FrameResult a = whole.render();
    const FrameResult b = banded.render();
    const ImageDifference d = compareImages(b.image, a.image, 0.0, 0.0, "mask_banded");
    INFO(d.describe());
    CHECK(d.ok());
    CHECK(a.cost.samplesShaded == b.cost.samplesShaded);
}

TEST_CASE_METHOD(ValidatedContext, "mask: a wide frame renders in columns that meet exactly",
                 "[mask][bands]") {
    // 2100x64 split into columns of at most 1024 px: long triangles cross both column edges,
    // and the frame, with msaa4-standard, equals native 4x MSAA (parity, as in
    // test_mask_parity), so no sample is lost or doubled where columns meet.
    const int w = 2100, h = 64;
    const std::vector<FlatTriangle> triangles = {
        {{3.3, 2.1}, {2090.7, 11.9}, {20.2, 58.4}, {}, {1, 0.5f, 0.2f}},
        {{1000.1, 30.5}, {2063.9, 60.2}, {10.6, 63.1}, {}, {0.1f, 0.9f, 0.4f}}};
    const RenderSettings settings = maskSettings(w, h, sp::msaa4StandardTable());
    BackendRun banded(ctx, flatScene(triangles), settings, {.maxBandDimension = 1024});
    REQUIRE(banded.mask().bands().size() == 3);
    for (const MaskBand& band : banded.mask().bands()) CHECK(band.width <= 1024);
    BackendRun native(ctx, flatScene(triangles),
                      backendSettings(BackendKind::Msaa, w, h, std::nullopt));
    const ImageDifference d =
        compareImages(banded.render().image, native.render().image, 1e-3, 0.0, "mask_columns");
    INFO(d.describe());
    CHECK(d.ok());
}
