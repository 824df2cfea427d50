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

// The frames of one backend without and with `extra` in front of the base triangles.
struct FramePair {
    FrameResult base, changed;
};

FramePair renderPair(const vulkan::Context& ctx, const RenderSettings& settings,
                     const std::vector<FlatTriangle>& extra) {
    std::vector<FlatTriangle> changed = baseTriangles();
    changed.insert(changed.end(), extra.begin(), extra.end());
    BackendRun base(ctx, flatScene(baseTriangles()), settings);
    BackendRun withExtra(ctx, flatScene(changed), settings);
    return {base.render(), withExtra.render()};
}

// Pixels other than `except` whose colour differs between the frames, and non-finite ones.
struct Differences {
    int differing = 0;
    int nonFinite = 0;
};

Differences compare(const FramePair& frames, glm::ivec2 except = {-1, -1}) {
    Differences d;
    const io::Image& a = frames.changed.image;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const io::Rgba& p = a.at(x, y);
            const io::Rgba& e = frames.base.image.at(x, y);
            d.nonFinite += !finite(p);
            if (glm::ivec2(x, y) != except)
                d.differing += p.r != e.r || p.g != e.g || p.b != e.b || p.a != e.a;
        }
    return d;
}

} // namespace

TEST_CASE_METHOD(ValidatedContext, "zero-area triangles change no pixel on any backend",
                 "[render][extremes]") {
    const int w = 32, h = 32;
    // A repeated corner, three collinear corners (a line through many samples, diagonal and
    // along a pixel row's centres), and a single point at a pixel centre.
    const std::vector<FlatTriangle> degenerate = {
        inFront({3.0, 3.0}, {3.0, 3.0}, {28.0, 20.0}),
        inFront({0.25, 0.25}, {16.25, 16.25}, {31.75, 31.75}),
        inFront({0.0, 8.5}, {12.0, 8.5}, {32.0, 8.5}),
        inFront({20.5, 20.5}, {20.5, 20.5}, {20.5, 20.5})};
    for (const Variant& v : variants(w, h)) {
        INFO(v.name);
        const FramePair frames = renderPair(ctx, v.settings, degenerate);
        CHECK(frames.changed.nanSamples == 0);
        CHECK(frames.changed.emptyPixels == frames.base.emptyPixels);
        const Differences d = compare(frames);
        CHECK(d.differing == 0);
        CHECK(d.nonFinite == 0);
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
    const FlatTriangle tiny = inFront(p + step * glm::dvec2(-3, -2), p + step * glm::dvec2(3, -2),
                                      p + step * glm::dvec2(0, 3));
    for (const Variant& v : variants(w, h)) {
        INFO(v.name);
        const FramePair frames = renderPair(ctx, v.settings, {tiny});
        CHECK(frames.changed.nanSamples == 0);
        const Differences d = compare(frames, {21, 6});
        CHECK(d.differing == 0);
        CHECK(d.nonFinite == 0);
        // One of four samples turns white over (0.2, 0.6, 1): red 0.2 -> 0.4.
        if (v.settings.table) CHECK(frames.changed.image.at(21, 6).r == Approx(0.4f).margin(1e-5));
    }
}
