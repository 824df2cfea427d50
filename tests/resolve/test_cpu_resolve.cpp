#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <catch2/catch.hpp>

#include "resolve_fixtures.hpp"
#include "weave/resolve/cpu_resolve.hpp"

using namespace weave::resolve;
using namespace weave::resolve::test;
namespace sp = weave::sp;

namespace {

struct Size {
    int w, h;
};
constexpr Size kSizes[] = {{1, 1}, {7, 5}, {33, 17}};

std::vector<sp::InterleavedTable> parityTables() {
    return {regularTable(1, 1, 2),
            randomTable(1, 1, 5, true, 11),
            randomTable(2, 2, 2, true, 12),
            randomTable(4, 4, 1, true, 13),
            randomTable(4, 4, 10, false, 14),
            randomTable(3, 5, 3, true, 15),
            randomTable(3, 5, 6, false, 16),
            randomTable(16, 16, 2, false, 17),
            clusteredTable(18),
            lobeTable()};
}

// Smooth gradients, a hard edge and an HDR spot: exercises negative lobes and the HDR weights.
Rgba scene(double x, double y) {
    const float edge = (x + 0.37 * y < 9.3) ? 0.05f : 3.0f;
    const float spot = ((x - 5.2) * (x - 5.2) + (y - 2.7) * (y - 2.7) < 1.0) ? 40.0f : 0.0f;
    return {edge + spot, static_cast<float>(0.5 + 0.5 * std::sin(0.9 * x)),
            static_cast<float>(0.02 * y), 1.0f};
}

const Rgba kPoison{1e6f, -1e6f, 1e6f, 1e6f}; // for texels the resolve must never read

// One assertion per image (the sweep has ~1000 images), naming the worst pixel on failure.
void checkImagesClose(const RgbaImage& a, const RgbaImage& b, double tolerance) {
    REQUIRE(a.width == b.width);
    REQUIRE(a.height == b.height);
    double worst = 0.0;
    std::size_t worstIndex = 0;
    bool finite = true;
    for (std::size_t i = 0; i < a.rgba.size(); ++i) {
        const double u = a.rgba[i];
        const double v = b.rgba[i];
        finite = finite && std::isfinite(u);
        const double error = std::abs(u - v) / std::max(1.0, std::abs(v));
        if (!(error <= worst)) {
            worst = error;
            worstIndex = i;
        }
    }
    INFO("worst: pixel " << (worstIndex / 4) % a.width << "," << (worstIndex / 4) / a.width
                         << " channel " << worstIndex % 4 << ": " << a.rgba[worstIndex] << " vs "
                         << b.rgba[worstIndex]);
    REQUIRE(finite);
    REQUIRE(worst <= tolerance);
}

} // namespace

// Every 11th texel becomes NaN or Inf (on or off screen), so rule 2 is compared too.
void poisonSome(SampleBuffer& buf) {
    const float bad[] = {std::numeric_limits<float>::quiet_NaN(),
                         std::numeric_limits<float>::infinity()};
    for (std::size_t i = 0, n = 0; i < buf.rgba.size(); i += 4 * 11, ++n) buf.rgba[i] = bad[n % 2];
}

TEST_CASE("the gather-table resolve equals the brute-force resolve", "[resolve]") {
    ResolveStats total;
    for (const auto& table : parityTables()) {
        for (const auto& filter : allFilters(true)) {
            const GatherTable g = buildGatherTable(table, filter);
            for (const Size s : kSizes) {
                INFO(table.name << " tile " << table.tileWidth << "x" << table.tileHeight
                                << " filter " << filter.name() << " image " << s.w << "x" << s.h);
                for (const bool poisoned : {false, true}) {
                    SampleBuffer buf = shadeSampleBuffer(table, s.w, s.h, scene, kPoison);
                    if (poisoned) poisonSome(buf);
                    const ResolveResult fast = resolveWithGatherTable(g, buf);
                    const ResolveResult slow = bruteForceResolve(table, filter, buf);
                    // Same samples, same weights up to one per-cell factor, same rules; only
                    // the fp32 (table) vs double (brute force) accumulation differs.
                    checkImagesClose(fast.image, slow.image, 2e-5);
                    CHECK(fast.stats == slow.stats);
                    total.nonFiniteSamples += fast.stats.nonFiniteSamples;
                    total.emptyPixels += fast.stats.emptyPixels;
                    total.fallbackPixels += fast.stats.fallbackPixels;
                    total.positiveOnlyPixels += fast.stats.positiveOnlyPixels;
                }
            }
        }
    }
    // The sweep reaches every rule, so the comparison covers them all.
    CHECK(total.nonFiniteSamples > 0);
    CHECK(total.emptyPixels > 0);
    CHECK(total.fallbackPixels > 0);
    CHECK(total.positiveOnlyPixels > 0);
}

TEST_CASE("a constant image stays constant for every filter, borders included", "[resolve]") {
    const Rgba c{0.25f, 1.5f, 3.0f, 1.0f};
    for (const auto& table : parityTables()) {
        for (const auto& filter : allFilters(true)) {
            const GatherTable g = buildGatherTable(table, filter);
            for (const Size s : kSizes) {
                INFO(table.name << " " << filter.name() << " " << s.w << "x" << s.h);
                const auto buf = shadeSampleBuffer(
                    table, s.w, s.h, [&](double, double) { return c; }, kPoison);
                const ResolveResult r = resolveWithGatherTable(g, buf);
                // Every branch of the rule divides sum(w c) by sum(w) over one set of w.
                for (int y = 0; y < s.h; ++y)
                    for (int x = 0; x < s.w; ++x) {
                        const Rgba out = r.image.at(x, y);
                        if (out[3] == 0.0f) continue; // an empty pixel (checked below)
                        for (int ch = 0; ch < 4; ++ch)
                            CHECK(out[ch] == Approx(c[ch]).epsilon(1e-5));
                    }
                // A stratified table always has own samples, on screen; random/lobe tables
                // may leave only off-screen samples (fallbacks, copies of the next tile).
                if (table.name == "regular" || table.name == "jitter")
                    CHECK(r.stats.emptyPixels == 0);
            }
        }
    }
}

TEST_CASE("NaN and Inf samples are dropped, counted once, and do not spread", "[resolve]") {
    const auto table = randomTable(2, 2, 4, true, 21);
    const int W = 7, H = 5;
    for (const auto& filter : allFilters(true)) {
        auto buf = shadeSampleBuffer(table, W, H, [](double, double) {
            return Rgba{0.5f, 0.5f, 0.5f, 1.0f};
        });
        const float nan = std::numeric_limits<float>::quiet_NaN();
        const float inf = std::numeric_limits<float>::infinity();
        buf.set(0, 0, 0, {nan, 0.5f, 0.5f, 1.0f}); // on screen: texel (0, 0) is in pixel 0-1
        buf.set(3, 1, 1, {0.5f, inf, 0.5f, 1.0f});
        buf.set(5, 2, 0, {0.5f, 0.5f, -inf, 1.0f});
        buf.set(7, 1, 2, {0.5f, 0.5f, 0.5f, nan}); // only alpha: still the whole sample
        // Texel (3, 2) of any layer lies at x >= 6, y >= 4: on screen iff floor(pos) = (0, 0).
        std::vector<int> offLayers;
        for (int k = 0; k < buf.layers; ++k) {
            const auto& p = table.samples[k].pos;
            if (p[0] >= 1.0 || p[1] >= 1.0) offLayers.push_back(k);
        }
        REQUIRE_FALSE(offLayers.empty());
        buf.set(offLayers[0], 3, 2, {nan, nan, nan, nan}); // off screen: never read, not counted
        const ResolveResult r = resolveWithGatherTable(buildGatherTable(table, filter), buf);
        INFO(filter.name());
        CHECK(r.stats.nonFiniteSamples == 4);
        CHECK(r.stats.emptyPixels == 0); // every pixel keeps 3 of its 4 own samples at least
        // The rest is constant, so renormalising over it gives the constant back.
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                CHECK(r.image.at(x, y)[0] == Approx(0.5f).epsilon(1e-5));
                CHECK(r.image.at(x, y)[3] == Approx(1.0f).epsilon(1e-5));
            }
    }
}

TEST_CASE("a pixel with no usable sample is (0,0,0,0) and counted", "[resolve]") {
    const auto table = regularTable(2, 2, 2);
    const int W = 5, H = 3;
    const auto buf = shadeSampleBuffer(table, W, H, [](double, double) {
        return Rgba{std::numeric_limits<float>::quiet_NaN(), 1.0f, 1.0f, 1.0f};
    });
    const ResolveResult r =
        resolveWithGatherTable(buildGatherTable(table, parseFilter("tent")), buf);
    // 4 samples per pixel, all NaN: nothing to normalise over anywhere.
    CHECK(r.stats.emptyPixels == W * H);
    CHECK(r.stats.nonFiniteSamples == 4 * W * H);
    for (float v : r.image.rgba) CHECK(v == 0.0f);
}

TEST_CASE("samples of 1e30 give a finite 1e30 for a constant image", "[resolve]") {
    const auto table = randomTable(3, 5, 3, true, 31);
    for (const auto& filter : allFilters(true)) {
        const auto buf = shadeSampleBuffer(table, 33, 17, [](double, double) {
            return Rgba{1e30f, 1e30f, 1e30f, 1.0f};
        });
        const ResolveResult r = resolveWithGatherTable(buildGatherTable(table, filter), buf);
        INFO(filter.name());
        // sum(w c) stays near 1e30 (|w| sums to a few), far from fp32's 3.4e38.
        for (int i = 0; i < 33 * 17; ++i) {
            REQUIRE(std::isfinite(r.image.rgba[4 * i]));
            CHECK(r.image.rgba[4 * i] == Approx(1e30f).epsilon(1e-5));
            CHECK(r.image.rgba[4 * i + 3] == Approx(1.0f).epsilon(1e-5));
        }
    }
}

TEST_CASE("samples beyond 1e36, up to FLT_MAX, are clamped and stay finite", "[resolve]") {
    const auto table = randomTable(2, 2, 3, true, 32);
    const float huge = std::numeric_limits<float>::max();
    for (const auto& filter : allFilters(true)) {
        auto buf = shadeSampleBuffer(table, 7, 5, [&](double x, double) {
            return Rgba{x < 3.0 ? huge : 0.0f, huge, 1.0f, 1.0f};
        });
        const ResolveResult r = resolveWithGatherTable(buildGatherTable(table, filter), buf);
        INFO(filter.name());
        // Rule 3 clamps to 1e36, so sum(w c) <= a few 1e36 and rule 5 bounds the result.
        for (float v : r.image.rgba) {
            CHECK(std::isfinite(v));
            CHECK(v >= 0.0f);
            CHECK(v <= 4.0f * kMaxSampleMagnitude);
        }
        CHECK(r.image.at(3, 2)[1] == Approx(kMaxSampleMagnitude).epsilon(1e-5)); // constant G
    }
}

TEST_CASE("HDR-robust weights tame a single bright sample", "[resolve]") {
    // Box over 4 own samples: one of 1e4, three of 0.1 (grey, so luma = the value).
    const auto table = regularTable(1, 1, 2);
    auto buf = shadeSampleBuffer(table, 3, 3, [](double, double) {
        return Rgba{0.1f, 0.1f, 0.1f, 1.0f};
    });
    buf.set(0, 1, 1, {1e4f, 1e4f, 1e4f, 1.0f});
    const auto plain = resolveWithGatherTable(buildGatherTable(table, parseFilter("box")), buf);
    const auto robust =
        resolveWithGatherTable(buildGatherTable(table, parseFilter("box-hdr")), buf);
    // Plain: (1e4 + 3 * 0.1) / 4. Robust: (1e4/(1+1e4) + 3 * 0.1/1.1) / (1/(1+1e4) + 3/1.1).
    const double plainExpected = (1e4 + 0.3) / 4.0;
    const double robustExpected = (1e4 / (1.0 + 1e4) + 0.3 / 1.1) / (1.0 / (1.0 + 1e4) + 3.0 / 1.1);
    CHECK(plain.image.at(1, 1)[0] == Approx(plainExpected).epsilon(1e-5));
    CHECK(robust.image.at(1, 1)[0] == Approx(robustExpected).epsilon(1e-5));
    CHECK(robust.image.at(1, 1)[0] < 0.5f);
    // Alpha takes the same weights and stays 1; untouched pixels are unchanged.
    CHECK(robust.image.at(1, 1)[3] == Approx(1.0f));
    CHECK(robust.image.at(0, 0)[0] == Approx(0.1f));
    // With a wide filter the bright sample also spreads far less into its neighbours.
    const auto wide = resolveWithGatherTable(buildGatherTable(table, parseFilter("gaussian")), buf);
    const auto wideRobust =
        resolveWithGatherTable(buildGatherTable(table, parseFilter("gaussian-hdr")), buf);
    CHECK(wideRobust.image.at(0, 1)[0] < 0.01f * wide.image.at(0, 1)[0]);
}

TEST_CASE("the empty-cell fallback resolves to the nearest on-screen sample", "[resolve]") {
    // Tile 2x1, one sample at x = 0.5: odd pixels have no own sample (box) and take the two
    // samples 1 px away, of which only those on screen count.
    const auto table = handTable("lonely", 2, 1, 1, {{0.5, 0.5}});
    const auto buf = shadeSampleBuffer(table, 4, 1, [](double x, double) {
        return Rgba{static_cast<float>(x), 0.0f, 0.0f, 1.0f};
    });
    const auto r = resolveWithGatherTable(buildGatherTable(table, parseFilter("box")), buf);
    CHECK(r.stats.fallbackPixels == 2);
    CHECK(r.image.at(0, 0)[0] == 0.5f); // own sample
    CHECK(r.image.at(1, 0)[0] == 1.5f); // (0.5 + 2.5) / 2
    CHECK(r.image.at(2, 0)[0] == 2.5f); // own sample
    CHECK(r.image.at(3, 0)[0] == 2.5f); // the copy at 4.5 is off screen
    CHECK(r.stats.emptyPixels == 0);
}

TEST_CASE("negative lobes stay finite, non-negative and bounded, off-screen-only pixels empty",
          "[resolve]") {
    const auto table = lobeTable();
    const auto buf = shadeSampleBuffer(table, 8, 1, [](double x, double) {
        return Rgba{x < 1.0 ? 10.0f : 0.0f, 1.0f, 1.0f, 1.0f};
    });
    const auto r = resolveWithGatherTable(buildGatherTable(table, parseFilter("lanczos3")), buf);
    // Pixels 5-7 only see copies of the next tile, at x = 8 and 9, off an 8 px image.
    CHECK(r.stats.emptyPixels == 3);
    CHECK(r.stats.fallbackPixels == 1); // pixel 4
    // Pixel 1: 10 * (-0.135) + 0 * 0.608 is negative, clamped to 0; alpha stays exactly 1.
    CHECK(r.image.at(1, 0)[0] == 0.0f);
    CHECK(r.image.at(1, 0)[3] == Approx(1.0f));
    for (float v : r.image.rgba) {
        CHECK(std::isfinite(v));
        CHECK(v >= 0.0f);
        CHECK(v <= 4.0f * 10.0f); // rule 5's bound: 4x the largest sample
    }
}

TEST_CASE("the sample buffer helper shades every texel at its screen position", "[resolve]") {
    const auto table = randomTable(3, 5, 2, true, 41);
    const int W = 7, H = 6; // texels 3 x 2, partial tiles on both axes
    const auto buf = shadeSampleBuffer(
        table, W, H,
        [](double x, double y) {
            return Rgba{static_cast<float>(x), static_cast<float>(y), 0, 1};
        },
        Rgba{-1, -1, -1, -1});
    CHECK(buf.texelsX == 3);
    CHECK(buf.texelsY == 2);
    CHECK(buf.rgba.size() == table.samples.size() * 3 * 2 * 4);
    for (int k = 0; k < buf.layers; ++k)
        for (int b = 0; b < 2; ++b)
            for (int a = 0; a < 3; ++a) {
                // Texel (a, b) of layer k is the sample at pos_k + (3a, 5b).
                const double x = table.samples[k].pos[0] + 3 * a;
                const double y = table.samples[k].pos[1] + 5 * b;
                const bool on = x < W && y < H;
                CHECK(buf.at(k, a, b)[0] == (on ? static_cast<float>(x) : -1.0f));
                CHECK(buf.at(k, a, b)[1] == (on ? static_cast<float>(y) : -1.0f));
            }
}

TEST_CASE("a sample buffer that does not match the table is rejected", "[resolve]") {
    const auto table = regularTable(2, 2, 1);
    const GatherTable g = buildGatherTable(table, parseFilter("box"));
    auto buf = SampleBuffer::zeros(table, 5, 5);
    CHECK_NOTHROW(resolveWithGatherTable(g, buf));
    auto wrongLayers = buf;
    wrongLayers.layers = 3;
    CHECK_THROWS_AS(resolveWithGatherTable(g, wrongLayers), ResolveError);
    auto wrongSize = buf;
    wrongSize.rgba.pop_back();
    CHECK_THROWS_AS(resolveWithGatherTable(g, wrongSize), ResolveError);
    const auto other = SampleBuffer::zeros(regularTable(1, 1, 2), 5, 5);
    CHECK_THROWS_AS(resolveWithGatherTable(g, other), ResolveError);
    CHECK_THROWS_AS(SampleBuffer::zeros(table, 0, 5), ResolveError);
}
