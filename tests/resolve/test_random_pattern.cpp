// The random scheme's pattern (resolve/random_pattern.hpp) and its CPU reference resolve.
#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include <catch2/catch.hpp>

#include "weave/resolve/random_pattern.hpp"

using namespace weave::resolve;

TEST_CASE("random pattern factors spp into strata and picks a lattice with room in each") {
    struct Expect {
        int spp, strataX, strataY, lattice;
    };
    // strataY = the largest divisor <= sqrt(spp); K = 16 (the hardware's 1/16 px), or the
    // smallest power of two >= 2 strataX where that is finer.
    for (const Expect e : {Expect{1, 1, 1, 16},
                           {2, 2, 1, 16},
                           {4, 2, 2, 16},
                           {8, 4, 2, 16},
                           {16, 4, 4, 16},
                           {32, 8, 4, 16},
                           {64, 8, 8, 16},
                           {256, 16, 16, 32},
                           {1024, 32, 32, 64},
                           {7, 7, 1, 16},
                           {12, 4, 3, 16}}) {
        const RandomPattern p = makeRandomPattern(e.spp, 3);
        INFO("spp " << e.spp);
        CHECK(p.strataX == e.strataX);
        CHECK(p.strataY == e.strataY);
        CHECK(p.lattice() == e.lattice);
        CHECK(p.seed == 3u);
    }
    CHECK_THROWS_WITH(makeRandomPattern(0, 1), Catch::Contains("spp 0"));
    CHECK_THROWS_WITH(makeRandomPattern(1025, 1), Catch::Contains("spp 1025"));
}

TEST_CASE("random samples lie in their pixel, one in each stratum, on the lattice") {
    for (const int spp : {1, 2, 4, 8, 16, 64, 12}) {
        const RandomPattern p = makeRandomPattern(spp, 11);
        const int k = p.lattice();
        for (int y = -3; y < 20; ++y) {
            for (int x = -3; x < 20; ++x) {
                for (int s = 0; s < spp; ++s) {
                    const auto [i, j] = p.candidate(x, y, s);
                    const int cx = s % p.strataX, cy = s / p.strataX;
                    // stratum column cx spans [cx K / strataX, (cx + 1) K / strataX)
                    REQUIRE(int(i) >= cx * k / p.strataX);
                    REQUIRE(int(i) < (cx + 1) * k / p.strataX);
                    REQUIRE(int(j) >= cy * k / p.strataY);
                    REQUIRE(int(j) < (cy + 1) * k / p.strataY);
                    const auto [px, py] = p.position(x, y, s);
                    REQUIRE(std::floor(px) == x);
                    REQUIRE(std::floor(py) == y);
                }
            }
        }
    }
}

TEST_CASE("random patterns differ between neighbouring pixels and between seeds") {
    // At 4 spp each sample has 8 x 8 points of the 1/16 px lattice in its stratum: two
    // independent pixels share the whole pattern with probability 64^-4, so among 63 x 64
    // neighbour pairs hardly ever; a pattern that repeated (or depended on x + y alone) would
    // share far more.
    const RandomPattern a = makeRandomPattern(4, 1), b = makeRandomPattern(4, 2);
    const auto pattern = [](const RandomPattern& p, int x, int y) {
        std::vector<std::uint32_t> v;
        for (int s = 0; s < p.spp; ++s) {
            const auto [i, j] = p.candidate(x, y, s);
            v.push_back(i * 1000 + j);
        }
        return v;
    };
    int sameRight = 0, sameBelow = 0, sameSeed = 0, sameDiagonal = 0;
    std::set<std::vector<std::uint32_t>> distinct;
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 64; ++x) {
            const auto here = pattern(a, x, y);
            distinct.insert(here);
            if (x + 1 < 64) sameRight += here == pattern(a, x + 1, y);
            if (y + 1 < 64) sameBelow += here == pattern(a, x, y + 1);
            if (x + 1 < 64 && y > 0) sameDiagonal += here == pattern(a, x + 1, y - 1);
            sameSeed += here == pattern(b, x, y);
        }
    }
    CHECK(sameRight < 5);
    CHECK(sameBelow < 5);
    CHECK(sameDiagonal < 5);
    CHECK(sameSeed < 5);
    // 4096 pixels drawing from 64^4 patterns: about half a coincidence is expected.
    CHECK(distinct.size() >= 4090);
}

TEST_CASE("random lattice choices are uniform inside each stratum") {
    // 16 spp, K = 8: every stratum holds 2 x 2 points; over 64 x 64 pixels each point of each
    // stratum is chosen about 1024 times (binomial sd ~28): within 15 %.
    const RandomPattern p = makeRandomPattern(16, 5);
    std::vector<int> counts(16 * 4, 0);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            for (int s = 0; s < 16; ++s) {
                const auto [i, j] = p.candidate(x, y, s);
                ++counts[s * 4 + (j % 2) * 2 + i % 2];
            }
    for (const int c : counts) CHECK(std::abs(c - 1024) < 154);
}

namespace {

SampleBuffer varied(const RandomPattern& p, int w, int h) {
    return shadeRandomSampleBuffer(p, w, h, [](double x, double y) {
        return Rgba{float(0.5 + 0.5 * std::sin(x * 1.7 + y * 0.3)), float(x / 16.0),
                    float(y * y / 100.0), 1.0f};
    });
}

} // namespace

TEST_CASE("random resolve: box is the mean of the pixel's own samples") {
    const RandomPattern p = makeRandomPattern(8, 9);
    const SampleBuffer b = varied(p, 12, 10);
    const ResolveResult r = resolveRandom(p, Filter{FilterKind::Box, false}, b);
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 12; ++x)
            for (int ch = 0; ch < 4; ++ch) {
                float sum = 0;
                for (int s = 0; s < 8; ++s) sum += b.at(s, x, y)[ch];
                REQUIRE(r.image.at(x, y)[ch] == Approx(sum / 8).epsilon(1e-6));
            }
    CHECK(r.stats == ResolveStats{});
}

TEST_CASE("random resolve keeps a constant image constant for every filter, borders too") {
    const RandomPattern p = makeRandomPattern(4, 2);
    const SampleBuffer b = shadeRandomSampleBuffer(p, 9, 7, [](double, double) {
        return Rgba{0.25f, 2.0f, 0.0f, 1.0f};
    });
    for (const std::string& name : filterNames()) {
        for (const bool hdr : {false, true}) {
            Filter f = parseFilter(name);
            f.hdrRobust = hdr;
            INFO(f.name());
            const ResolveResult r = resolveRandom(p, f, b);
            for (int y = 0; y < 7; ++y)
                for (int x = 0; x < 9; ++x) {
                    REQUIRE(r.image.at(x, y)[0] == Approx(0.25f).epsilon(1e-5));
                    REQUIRE(r.image.at(x, y)[1] == Approx(2.0f).epsilon(1e-5));
                }
            CHECK(r.stats.emptyPixels == 0);
        }
    }
}

TEST_CASE("random resolve drops and counts non-finite samples by their own pixel") {
    const RandomPattern p = makeRandomPattern(4, 4);
    SampleBuffer b = shadeRandomSampleBuffer(p, 6, 5, [](double, double) {
        return Rgba{1, 1, 1, 1};
    });
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    b.set(0, 2, 2, {nan, 0, 0, 1});
    b.set(3, 2, 2, {0, inf, 0, 1});
    for (int s = 0; s < 4; ++s) b.set(s, 5, 4, {nan, nan, nan, nan}); // a pixel with none left
    for (const char* name : {"box", "lanczos3"}) {
        const ResolveResult r = resolveRandom(p, parseFilter(name), b);
        INFO(name);
        CHECK(r.stats.nonFiniteSamples == 6);
        CHECK(r.image.at(2, 2)[0] == Approx(1.0f));
        if (std::string(name) == "box") {
            CHECK(r.stats.emptyPixels == 1); // box sees only the pixel's own, all NaN
            CHECK(r.image.at(5, 4)[0] == 0.0f);
        } else {
            CHECK(r.stats.emptyPixels == 0); // the neighbours' samples fill it in
            CHECK(r.image.at(5, 4)[0] == Approx(1.0f));
        }
    }
}

TEST_CASE("random resolve rejects a buffer of the wrong shape") {
    const RandomPattern p = makeRandomPattern(4, 1);
    SampleBuffer b = randomSampleBuffer(p, 5, 5);
    CHECK_NOTHROW(resolveRandom(p, Filter{}, b));
    CHECK_THROWS_AS(resolveRandom(makeRandomPattern(8, 1), Filter{}, b), ResolveError);
    b.rgba.pop_back();
    CHECK_THROWS_AS(resolveRandom(p, Filter{}, b), ResolveError);
    CHECK_THROWS_AS(randomSampleBuffer(p, 0, 5), ResolveError);
}
