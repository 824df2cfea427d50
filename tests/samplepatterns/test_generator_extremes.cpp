// Stiff and extreme generator inputs (DESIGN.md section 10): coincident starting points,
// N = 1 to 65536, 1x1 to 64x64 tiles, 1 to 1024 spp. Each must terminate, validate and
// be deterministic.
#include <cmath>
#include <set>

#include <catch2/catch.hpp>

#include "weave/samplepatterns/analysis.hpp"
#include "weave/samplepatterns/detail/relaxation.hpp"
#include "weave/samplepatterns/generator.hpp"

using namespace weave::sp;
using detail::Point;

namespace {

bool allFiniteInside(const std::vector<Point>& points, double w, double h) {
    for (const Point& p : points)
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || p[0] < 0 || p[0] >= w || p[1] < 0 ||
            p[1] >= h)
            return false;
    return true;
}

double minToroidalDistance(const std::vector<Point>& points, double w, double h) {
    double best = INFINITY;
    for (std::size_t i = 0; i < points.size(); ++i)
        for (std::size_t j = i + 1; j < points.size(); ++j) {
            double dx = std::abs(points[i][0] - points[j][0]),
                   dy = std::abs(points[i][1] - points[j][1]);
            dx = std::min(dx, w - dx);
            dy = std::min(dy, h - dy);
            best = std::min(best, std::hypot(dx, dy));
        }
    return best;
}

void requireSameTables(const InterleavedTable& a, const InterleavedTable& b) {
    CHECK(a.name == b.name);
    CHECK(a.tileWidth == b.tileWidth);
    CHECK(a.tileHeight == b.tileHeight);
    CHECK(a.subPixelBits == b.subPixelBits);
    CHECK(a.dims == b.dims);
    CHECK(a.generator.method == b.generator.method);
    CHECK(a.generator.seed == b.generator.seed);
    CHECK(a.generator.parameters == b.generator.parameters);
    REQUIRE(a.sampleCount() == b.sampleCount());
    std::size_t mismatches = 0;
    for (std::size_t k = 0; k < a.sampleCount(); ++k) {
        const Sample &s = a.samples[k], &t = b.samples[k];
        if (s.pos != t.pos || s.t != t.t || s.lens != t.lens || s.light != t.light ||
            s.slice != t.slice)
            ++mismatches;
    }
    CHECK(mismatches == 0);
}

} // namespace

TEST_CASE("relaxation from one point separates the samples without NaN") {
    // All 256 forces are pair pushes along hashed directions: bounded, never 0/0.
    std::vector<Point> points(256, Point{1.5, 2.25});
    detail::relaxContinuous(points, 4, 4, 128);
    REQUIRE(allFiniteInside(points, 4, 4));
    const double spacing = std::sqrt(2.0 * 16 / (std::sqrt(3.0) * 256));
    // Separated, and well on the way to blue noise (a Poisson-disk set has 0.75).
    CHECK(minToroidalDistance(points, 4, 4) > 0.3 * spacing);
}

TEST_CASE("relaxation of points 1e-12 apart, on a cell edge, and of NaNs stays finite") {
    std::vector<Point> points;
    for (int i = 0; i < 64; ++i) points.push_back({1.0 - 1e-12 * i, 1.0 + 1e-12 * i});
    std::vector<Point> kept = points;
    detail::relaxContinuous(points, 2, 2, 128);
    CHECK(allFiniteInside(points, 2, 2));
    CHECK(minToroidalDistance(points, 2, 2) > 0.01); // far beyond 1e-12: they were pushed
    // Kept in their cells, they stay inside the pixel they started in (the first in pixel
    // (1, 1), the others just left of it in (0, 1)).
    const std::vector<Point> start = kept;
    detail::relaxContinuous(kept, 2, 2, 128, true);
    for (std::size_t i = 0; i < kept.size(); ++i) {
        CHECK(std::floor(kept[i][0]) == std::floor(start[i][0]));
        CHECK(std::floor(kept[i][1]) == std::floor(start[i][1]));
    }
    std::vector<Point> bad{{NAN, 0.5}, {INFINITY, -INFINITY}, {-3.0, 9.5}};
    detail::relaxContinuous(bad, 2, 2, 16);
    CHECK(allFiniteInside(bad, 2, 2)); // non-finite inputs restart at the origin
}

TEST_CASE("snapping coincident points gives distinct lattice points nearest to them") {
    const detail::Lattice lattice{2, 1, 4};
    const std::vector<Point> points(5, Point{0.6, 0.6}); // all in lattice square (2, 2)
    const auto keys = detail::snapToLattice(points, lattice, true);
    std::set<std::uint64_t> distinct(keys.begin(), keys.end());
    CHECK(distinct.size() == 5);
    CHECK(keys[0] == lattice.key(2, 2)); // the first takes its own point
    for (std::uint64_t key : keys) {
        CHECK(lattice.cellOf(key) == 0); // stays in pixel (0, 0)
        CHECK(std::abs(lattice.gx(key) - 2) <= 1);
        CHECK(std::abs(lattice.gy(key) - 2) <= 1);
    }
}

TEST_CASE("extreme tiles and rates terminate, validate and are deterministic") {
    struct Case {
        int tw, th, spp;
        std::optional<int> bits;
        bool stratified;
    };
    // N from 1 to 16384 on both paths (and a single-point lattice); 1024 spp in one
    // pixel; a 64x64 tile of 1 spp; 1-pixel-wide tiles.
    const std::vector<Case> cases{
        {1, 1, 1, {}, false},    {1, 1, 1, 8, false},    {1, 1, 1, 0, false},
        {4, 2, 1, {}, true},     {4, 2, 3, 8, false},    {1, 1, 1024, {}, false},
        {1, 1, 1024, 8, true},   {64, 64, 1, {}, false}, {64, 64, 1, 8, true},
        {32, 32, 16, {}, false}, {1, 7, 2, {}, true},    {64, 1, 5, 3, false}};
    for (const Case& c : cases) {
        for (Method m : {Method::BlueNoise, Method::Halton, Method::Random, Method::Jitter}) {
            GeneratorOptions o;
            o.method = m;
            o.tileWidth = c.tw;
            o.tileHeight = c.th;
            o.spp = c.spp;
            o.subPixelBits = c.bits;
            o.stratified = c.stratified;
            o.dims = DimSet::parse("xy,t,lens");
            const InterleavedTable a = generateTable(o);
            INFO(a.name << " bits " << a.subPixelBits);
            CHECK_NOTHROW(validate(a));
            CHECK(a.sampleCount() == std::size_t(c.tw) * std::size_t(c.th) * std::size_t(c.spp));
            requireSameTables(a, generateTable(o));
        }
    }
}

TEST_CASE("a lattice with exactly one point per sample is filled completely") {
    // subPixelBits 0 and 1 spp: every pixel's only lattice point, whatever the method.
    for (Method m : {Method::BlueNoise, Method::Halton, Method::Random, Method::Regular}) {
        GeneratorOptions o;
        o.method = m;
        o.tileWidth = 5;
        o.tileHeight = 3;
        o.subPixelBits = 0;
        const InterleavedTable t = generateTable(o);
        CHECK(buildCellMasks(t).minCount() == 1);
    }
}

TEST_CASE("65536 bluenoise samples (64x64 tile at 16 spp) on the default lattice") {
    // The largest case the issue names; about 6 s of CPU in RelWithDebInfo (16 lattice points
    // per sample on the default 1/16 lattice; about 5 s with 4 on the 1/8 lattice before).
    GeneratorOptions o;
    o.tileWidth = o.tileHeight = 64;
    o.spp = 16;
    const InterleavedTable t = generateTable(o);
    REQUIRE(t.sampleCount() == 65536);
    const PatternStats s = analysePattern(t);
    INFO("delta " << s.delta << " lfe " << s.lowFrequencyEnergy);
    CHECK(s.delta >= 0.6); // the coarse-lattice spacing bound, as for small N
    CHECK(s.lowFrequencyEnergy < 0.2);
}
