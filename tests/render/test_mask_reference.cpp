// The mask backend against exact analytic coverage (DESIGN.md section 6): flat white triangles
// on black under the pixel camera, box filter: a pixel's exact value is the area of the
// triangles inside its square, computed here by polygon clipping.
#include <cmath>

#include <catch2/catch.hpp>

#include "test_mask_coverage.hpp"
#include "test_mask_util.hpp"

using namespace weave;
using namespace weave::render;
using namespace weave::render::testing;

TEST_CASE_METHOD(ValidatedContext, "mask box resolve converges to the exact pixel coverage",
                 "[mask][reference]") {
    // Disjoint triangles with edges at many angles (long, thin, nearly axis-aligned); the box
    // filter averages the pixel's own samples, an estimate of the covered area whose error
    // falls as the stratified sample count grows: RMSE < 0.01 at 64 spp, and 4 > 16 > 64.
    const int w = 128, h = 128;
    const std::vector<FlatTriangle> triangles = {{{4.4, 6.2}, {61.4, 11.8}, {18.8, 56.6}},
                                                 {{68.2, 5.0}, {124.6, 60.4}, {73.2, 62.2}},
                                                 {{7.0, 80.4}, {121.6, 67.4}, {40.2, 83.8}},
                                                 {{10.6, 95.4}, {117.8, 122.8}, {24.4, 125.6}}};
    std::vector<double> errors;
    for (const int spp : {4, 16, 64}) {
        const sp::InterleavedTable table = testTable(4, spp);
        BackendRun run(ctx, flatScene(triangles), maskSettings(w, h, table));
        const FrameResult frame = run.render();
        io::Image expected(w, h);
        double sum = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const double e = coveredArea(triangles, x, y);
                const auto v = static_cast<float>(e);
                expected.at(x, y) = {v, v, v, 1.0f};
                const double d = double(frame.image.at(x, y).r) - e;
                sum += d * d;
            }
        errors.push_back(std::sqrt(sum / (w * h)));
        UNSCOPED_INFO(spp << " spp (" << table.name << "): RMSE " << errors.back());
        if (spp == 64) {
            CHECK(errors.back() < 0.01);
            if (errors.back() >= 0.01)
                compareImages(frame.image, expected, 0.0, 0.0, "mask_reference_64"); // images
        }
    }
    CHECK(errors[0] > errors[1]);
    CHECK(errors[1] > errors[2]);
}
