// The Vulkan CTS sample-location checks ported to the emulator (DESIGN.md section 9), for the
// mask backend: primitive id at every sample of every pixel for tiles of 1x1, 2x2 and 4x4,
// interpolation at each sample against the analytic value, same table => same image, and
// depth tested at the emulated positions.
#include <cmath>

#include <catch2/catch.hpp>

#include "test_mask_util.hpp"
#include "weave/samplepatterns/standard_tables.hpp"

using namespace weave;
using namespace weave::render;
using namespace weave::render::testing;

namespace {

// Every on-screen texel (a, b) of every layer k, with its screen position.
template <class F>
void forEachOnScreenSample(const sp::InterleavedTable& table, int w, int h, F&& f) {
    for (std::size_t k = 0; k < table.sampleCount(); ++k) {
        const sp::RegularGrid grid = sp::gridFor(table, k, w, h);
        for (int b = 0; b < grid.texelsY; ++b)
            for (int a = 0; a < grid.texelsX; ++a) {
                int px = 0, py = 0;
                if (grid.pixelOf(a, b, w, h, px, py)) f(int(k), a, b, grid.screenPosition(a, b));
            }
    }
}

void checkPrimitiveIds(const vulkan::Context& ctx, const sp::InterleavedTable& table) {
    // A tiny triangle (0.3 lattice steps across) around every on-screen sample, coloured
    // (k + 1, a, b): it covers that lattice candidate and no other, so each sample texel must
    // hold exactly its own triangle's colour (a missed sample shows the black background).
    const int w = 2 * table.tileWidth + 1, h = 2 * table.tileHeight + 3;
    const double r = 0.3 / table.lattice();
    std::vector<FlatTriangle> triangles;
    forEachOnScreenSample(table, w, h, [&](int k, int a, int b, std::array<double, 2> p) {
        triangles.push_back({{p[0] - r, p[1] - r},
                             {p[0] + r, p[1] - r},
                             {p[0], p[1] + r},
                             {},
                             {float(k + 1), float(a), float(b)}});
    });
    BackendRun run(ctx, flatScene(triangles), maskSampleBufferSettings(w, h, table));
    const FrameResult frame = run.render();
    const resolve::SampleBuffer samples = run.mask().downloadSampleBuffer();
    std::size_t wrong = 0;
    forEachOnScreenSample(table, w, h, [&](int k, int a, int b, std::array<double, 2>) {
        const resolve::Rgba c = samples.at(k, a, b);
        const bool ok = std::abs(c[0] - float(k + 1)) < 1e-3f &&
                        std::abs(c[1] - float(a)) < 1e-3f && std::abs(c[2] - float(b)) < 1e-3f;
        if (!ok && wrong++ < 5)
            UNSCOPED_INFO(table.name << " sample " << k << " texel " << a << "," << b << ": "
                                     << c[0] << " " << c[1] << " " << c[2]);
    });
    CHECK(wrong == 0);
    CHECK(frame.cost.samplesShaded == triangles.size()); // exactly the lit samples were shaded
}

} // namespace

TEST_CASE_METHOD(ValidatedContext, "mask: a tiny triangle at a sample lights exactly that sample",
                 "[mask][cts]") {
    checkPrimitiveIds(ctx, sp::msaa4StandardTable());
    checkPrimitiveIds(ctx, testTable(1, 4));
    checkPrimitiveIds(ctx, testTable(2, 4));
    checkPrimitiveIds(ctx, testTable(4, 4, sp::Method::BlueNoise));
    checkPrimitiveIds(ctx, testTable(4, 2, sp::Method::Random));
}

TEST_CASE_METHOD(ValidatedContext, "mask: varyings are interpolated at the exact sample position",
                 "[mask][cts]") {
    // A screen-filling quad whose vertex colour is (x / W, y / H): with the pixel camera the
    // interpolation is affine, so every sample must hold its own position / size (the stored
    // barycentrics are exact to fp32 rounding, far below 2e-3).
    for (const sp::InterleavedTable& table :
         {sp::msaa4StandardTable(), testTable(2, 4), testTable(4, 4, sp::Method::BlueNoise)}) {
        const int w = 4 * table.tileWidth + 3, h = 3 * table.tileHeight + 2;
        scene::Scene s;
        s.name = "interpolation";
        s.camera.type = scene::CameraType::pixel;
        scene::Material m;
        m.kind = scene::MaterialKind::vertexColor;
        m.color = glm::vec3(1.0f);
        scene::Mesh quad;
        quad.positions = {{0, 0, 0}, {w, 0, 0}, {w, h, 0}, {0, h, 0}};
        quad.colors = {{0, 0, 0, 1}, {1, 0, 0, 1}, {1, 1, 0, 1}, {0, 1, 0, 1}};
        quad.indices = {0, 1, 2, 0, 2, 3};
        quad.material = scene::addMaterial(s, m);
        scene::addObject(s, std::move(quad));
        scene::validateScene(s);
        BackendRun run(ctx, std::move(s), maskSampleBufferSettings(w, h, table));
        run.render();
        const resolve::SampleBuffer samples = run.mask().downloadSampleBuffer();
        double worst = 0;
        forEachOnScreenSample(table, w, h, [&](int k, int a, int b, std::array<double, 2> p) {
            const resolve::Rgba c = samples.at(k, a, b);
            worst = std::max(
                {worst, std::abs(double(c[0]) - p[0] / w), std::abs(double(c[1]) - p[1] / h)});
        });
        INFO(table.name << ": worst interpolation error " << worst);
        CHECK(worst < 2e-3);
    }
}

TEST_CASE_METHOD(ValidatedContext, "mask: same table gives the same image, another table another",
                 "[mask][cts]") {
    // Rendering is deterministic (no atomics touch colours); a table with other positions
    // samples the triangles' edges elsewhere, so some box-filtered pixels must change.
    const std::vector<FlatTriangle> triangles = {
        {{3.3, 2.1}, {60.7, 11.9}, {20.2, 58.4}, {}, {1, 0.5f, 0.2f}},
        {{40.1, 30.5}, {63.9, 60.2}, {10.6, 63.1}, {}, {0.1f, 0.9f, 0.4f}}};
    const auto render = [&](const sp::InterleavedTable& table) {
        return BackendRun(ctx, flatScene(triangles), maskSettings(64, 64, table)).render().image;
    };
    const io::Image a = render(testTable(4, 4, sp::Method::BlueNoise, 1));
    const io::Image b = render(testTable(4, 4, sp::Method::BlueNoise, 1));
    const io::Image c = render(testTable(4, 4, sp::Method::BlueNoise, 2));
    CHECK(compareImages(a, b, 0.0, 0.0, "mask_determinism").ok());
    CHECK_FALSE(compareImages(a, c, 1e-3, 0.0, "mask_other_table_expected_to_differ").ok());
}

TEST_CASE_METHOD(ValidatedContext, "mask: depth is tested at the emulated sample positions",
                 "[mask][cts]") {
    // Red: z = x - 5.3 (a slope in depth); green, drawn first: z = 0. They cross at x = 5.3,
    // inside pixel 5, off every lattice position; red is nearer exactly where x < 5.3 and,
    // drawn second, must lose to green elsewhere (depth test, not draw order).
    const int w = 12, h = 6;
    const scene::Scene s =
        flatScene({{{0, -1}, {24, -1}, {0, 24}, {}, {0, 1, 0}},
                   {{0, -1}, {24, -1}, {0, 24}, {0 - 5.3, 24 - 5.3, 0 - 5.3}, {1, 0, 0}}});
    for (const sp::InterleavedTable& table : {sp::msaa4StandardTable(), testTable(2, 4)}) {
        BackendRun run(ctx, s, maskSampleBufferSettings(w, h, table));
        REQUIRE(run.plan.needsDepth);
        run.render();
        const resolve::SampleBuffer samples = run.mask().downloadSampleBuffer();
        std::size_t wrong = 0;
        forEachOnScreenSample(table, w, h, [&](int k, int a, int b, std::array<double, 2> p) {
            const bool redNearer = p[0] < 5.3;
            const resolve::Rgba c = samples.at(k, a, b);
            if ((c[0] > 0.5f) != redNearer && wrong++ < 5)
                UNSCOPED_INFO(table.name << " sample at " << p[0] << "," << p[1] << ": " << c[0]);
        });
        CHECK(wrong == 0);
    }
}
