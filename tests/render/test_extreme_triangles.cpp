// Degenerate and sub-pixel triangles through every backend (DESIGN.md section 10): a
// zero-area triangle covers no sample, so adding it changes no pixel; a triangle much
// smaller than the sample spacing changes at most the pixel it lies in (exactly one sample
// of it, where it is built around one), and nothing turns into NaN.
#include <cmath>
#include <string>

#include <catch2/catch.hpp>

#include "test_mask_util.hpp"

using namespace weave;
using namespace weave::render;
using namespace weave::render::testing;

namespace {

// Two ordinary triangles that the extreme ones are added to (in front: z = -1).
std::vector<FlatTriangle> baseTriangles() {
    return {{{1.3, 2.1}, {30.7, 4.6}, {9.2, 29.4}, glm::dvec3(0.0), {0.2f, 0.6f, 1.0f}},
            {{14.5, 31.2}, {31.0, 12.3}, {28.4, 30.8}, glm::dvec3(0.0), {1.0f, 0.5f, 0.1f}}};
}

FlatTriangle inFront(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    return {a, b, c, glm::dvec3(-1.0), {1.0f, 1.0f, 1.0f}};
}

struct Variant {
    std::string name;
    RenderSettings settings;
};

std::vector<Variant> variants(int w, int h) {
    const sp::InterleavedTable table = testTable(4, 4);
    RenderSettings perPixel = maskSettings(w, h, table);
    perPixel.shading = ShadingRate::PerPixel;
    return {{"mask", maskSettings(w, h, table)},
            {"mask per-pixel", perPixel},
            {"mask sample buffer", maskSampleBufferSettings(w, h, table)},
            {"grids", backendSettings(BackendKind::Grids, w, h, table)},
            {"multipass", backendSettings(BackendKind::Multipass, w, h, table)},
            {"ssaa", backendSettings(BackendKind::Ssaa, w, h, std::nullopt)},
            {"msaa", backendSettings(BackendKind::Msaa, w, h, std::nullopt)}};
}

bool finite(const io::Rgba& p) {
    return std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b) && std::isfinite(p.a);
}

} // namespace

TEST_CASE_METHOD(ValidatedContext, "zero-area triangles change no pixel on any backend",
                 "[render][extremes]") {
    const int w = 32, h = 32;
    std::vector<FlatTriangle> withDegenerate = baseTriangles();
    // A repeated corner, three collinear corners (a line through many samples, diagonal and
    // along a pixel row's centres), and a single point at a pixel centre.
    withDegenerate.push_back(inFront({3.0, 3.0}, {3.0, 3.0}, {28.0, 20.0}));
    withDegenerate.push_back(inFront({0.25, 0.25}, {16.25, 16.25}, {31.75, 31.75}));
    withDegenerate.push_back(inFront({0.0, 8.5}, {12.0, 8.5}, {32.0, 8.5}));
    withDegenerate.push_back(inFront({20.5, 20.5}, {20.5, 20.5}, {20.5, 20.5}));
    for (const Variant& v : variants(w, h)) {
        INFO(v.name);
        BackendRun base(ctx, flatScene(baseTriangles()), v.settings);
        BackendRun degenerate(ctx, flatScene(withDegenerate), v.settings);
        const FrameResult expected = base.render();
        const FrameResult actual = degenerate.render();
        CHECK(actual.nanSamples == 0);
        CHECK(actual.emptyPixels == expected.emptyPixels);
        int differing = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const io::Rgba& a = actual.image.at(x, y);
                const io::Rgba& e = expected.image.at(x, y);
                differing += a.r != e.r || a.g != e.g || a.b != e.b || a.a != e.a;
            }
        CHECK(differing == 0);
    }
}

TEST_CASE_METHOD(ValidatedContext, "a sub-pixel triangle changes at most its own pixel",
                 "[render][extremes]") {
    const int w = 32, h = 32;
    // About 0.02 px across (2e-4 of a pixel's area), around sample k of pixel (21, 6) (cell
    // (1, 2) of the 4x4 tile) and on the 1/256 px grid that vertices snap to: it covers that
    // one sample of the table's backends, so they shade a triangle whose planes are tiny;
    // the box filter keeps its colour in that pixel.
    const sp::InterleavedTable table = testTable(4, 4);
    std::size_t k = 0;
    while (table.cellOf(k) != 2 * 4 + 1) ++k;
    const glm::dvec2 p(20.0 + table.samples[k].pos[0], 4.0 + table.samples[k].pos[1]);
    const double step = 1.0 / 256.0;
    std::vector<FlatTriangle> withTiny = baseTriangles();
    withTiny.push_back(inFront(p + step * glm::dvec2(-3, -2), p + step * glm::dvec2(3, -2),
                               p + step * glm::dvec2(0, 3)));
    for (const Variant& v : variants(w, h)) {
        INFO(v.name);
        BackendRun base(ctx, flatScene(baseTriangles()), v.settings);
        BackendRun tiny(ctx, flatScene(withTiny), v.settings);
        const FrameResult expected = base.render();
        const FrameResult actual = tiny.render();
        CHECK(actual.nanSamples == 0);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const io::Rgba& a = actual.image.at(x, y);
                const io::Rgba& e = expected.image.at(x, y);
                INFO("pixel " << x << ", " << y);
                REQUIRE(finite(a));
                if (x != 21 || y != 6) CHECK((a.r == e.r && a.g == e.g && a.b == e.b));
            }
        // One of four samples turns white over (0.2, 0.6, 1): red 0.2 -> 0.4.
        if (v.settings.table) CHECK(actual.image.at(21, 6).r == Approx(0.4f).margin(1e-5));
    }
}
