// The table's derived structures: cell masks and regular grids (DESIGN.md section 1).
#include <set>

#include <catch2/catch.hpp>

#include "weave/samplepatterns/table.hpp"

using namespace weave::sp;

namespace {

// A 3x2 tile with 1/4-pixel positions; cell (2, 1) is empty on purpose.
InterleavedTable handMadeTable() {
    InterleavedTable t;
    t.name = "hand";
    t.tileWidth = 3;
    t.tileHeight = 2;
    t.subPixelBits = 2;
    for (auto p : {std::array{0.25, 0.5}, std::array{0.75, 0.0}, std::array{1.5, 0.25},
                   std::array{2.0, 0.75}, std::array{0.0, 1.25}, std::array{1.0, 1.0},
                   std::array{1.75, 1.75}})
        t.samples.push_back(Sample{p});
    return t;
}

} // namespace

TEST_CASE("every sample belongs to exactly one cell mask, the cell that holds it") {
    const InterleavedTable t = handMadeTable();
    validate(t);
    const CellMasks masks = buildCellMasks(t);
    REQUIRE(masks.cellCount() == 6);
    std::multiset<std::uint32_t> seen(masks.indices.begin(), masks.indices.end());
    REQUIRE(seen.size() == t.samples.size());
    for (std::uint32_t k = 0; k < t.samples.size(); ++k) REQUIRE(seen.count(k) == 1);
    for (int c = 0; c < masks.cellCount(); ++c) {
        for (std::uint32_t i = masks.offsets[c]; i < masks.offsets[c + 1]; ++i) {
            const auto& p = t.samples[masks.indices[i]].pos;
            // Half-open pixel squares: a sample at x = 1.0 is in column 1, not 0.
            CHECK(int(p[0]) == c % 3);
            CHECK(int(p[1]) == c / 3);
        }
    }
    // Counts by hand: cell 0 holds (0.25,0.5),(0.75,0); cell 5 = (2,1) holds none.
    CHECK(masks.count(0) == 2);
    CHECK(masks.count(1) == 1);
    CHECK(masks.count(2) == 1);
    CHECK(masks.count(3) == 1);
    CHECK(masks.count(4) == 2);
    CHECK(masks.count(5) == 0);
    CHECK(masks.minCount() == 0);
    CHECK(masks.maxCount() == 2);
}

TEST_CASE("grid texels reproduce the tiled pattern, also when W, H are not tile multiples") {
    const InterleavedTable t = handMadeTable();
    const int width = 7, height = 5; // neither a multiple of 3 nor of 2
    std::multiset<std::pair<double, double>> fromGrids;
    for (std::size_t k = 0; k < t.samples.size(); ++k) {
        const RegularGrid g = gridFor(t, k, width, height);
        CHECK(g.texelsX == 3); // ceil(7/3)
        CHECK(g.texelsY == 3); // ceil(5/2)
        for (int b = 0; b < g.texelsY; ++b)
            for (int a = 0; a < g.texelsX; ++a) {
                int px = -1, py = -1;
                if (!g.pixelOf(a, b, width, height, px, py)) continue;
                const auto p = g.screenPosition(a, b);
                CHECK(px == int(p[0]));
                CHECK(py == int(p[1]));
                fromGrids.insert({p[0], p[1]});
            }
    }
    // The same set, built by tiling the pattern directly over the screen.
    std::multiset<std::pair<double, double>> tiled;
    for (int ty = 0; ty * t.tileHeight < height; ++ty)
        for (int tx = 0; tx * t.tileWidth < width; ++tx)
            for (const Sample& s : t.samples) {
                const double x = s.pos[0] + tx * t.tileWidth, y = s.pos[1] + ty * t.tileHeight;
                if (x < width && y < height) tiled.insert({x, y});
            }
    CHECK(fromGrids == tiled);
}

TEST_CASE("a 1x1 image still has one texel per grid") {
    const InterleavedTable t = handMadeTable();
    const RegularGrid g = gridFor(t, 0, 1, 1);
    CHECK(g.texelsX == 1);
    CHECK(g.texelsY == 1);
    int px = 0, py = 0;
    CHECK(g.pixelOf(0, 0, 1, 1, px, py)); // (0.25, 0.5) is inside pixel (0, 0)
    CHECK_FALSE(gridFor(t, 2, 1, 1).pixelOf(0, 0, 1, 1, px, py)); // (1.5, 0.25) is off screen
    CHECK_THROWS_AS(gridFor(t, 99, 4, 4), TableError);
    CHECK_THROWS_AS(gridFor(t, 0, 0, 4), TableError);
}

TEST_CASE("the default lattice is the hardware's 1/16 px, finer only beyond 64 spp") {
    CHECK(kHardwareSubPixelBits == 4);     // sampleLocationSubPixelBits of every Vulkan driver
    CHECK(defaultSubPixelBits(1) == 4);    // K = 16 however few samples
    CHECK(defaultSubPixelBits(4) == 4);    // 256 candidates, 4 chosen
    CHECK(defaultSubPixelBits(16) == 4);   // 256 candidates, 16 chosen
    CHECK(defaultSubPixelBits(64) == 4);   // 2 sqrt 64 = 16: still a quarter of the candidates
    CHECK(defaultSubPixelBits(65) == 5);   // 2 sqrt 65 > 16 -> K = 32
    CHECK(defaultSubPixelBits(256) == 5);  // 2 sqrt 256 = 32
    CHECK(defaultSubPixelBits(1024) == 6); // K = 64
}

TEST_CASE("dimension lists parse, print and reject unknown names") {
    CHECK(DimSet::parse("xy").onlyXY());
    const DimSet t = DimSet::parse("xy,t");
    CHECK(t.t);
    CHECK(t.shortName() == "xyt");
    CHECK(DimSet::parse("xy,slice").shortName() == "xys");
    CHECK(DimSet::parse("xy,lens,t").names() == std::vector<std::string>{"x", "y", "t", "lens"});
    CHECK_THROWS_WITH(DimSet::parse("xy,time"), Catch::Contains("'time'"));
    CHECK_THROWS_WITH(DimSet::parse("t"), Catch::Contains("must start with xy"));
}

TEST_CASE("validation names the field at fault") {
    InterleavedTable t = handMadeTable();
    validate(t);
    SECTION("outside the tile") {
        t.samples[3].pos[0] = 3.0;
        CHECK_THROWS_WITH(validate(t, "f.json"), Catch::Contains("f.json: samples[3].pos[0]") &&
                                                     Catch::Contains("outside the tile"));
    }
    SECTION("not finite") {
        t.samples[1].pos[1] = std::nan("");
        CHECK_THROWS_WITH(validate(t), Catch::Contains("samples[1].pos[1] is not finite"));
    }
    SECTION("off the lattice") {
        t.samples[0].pos[0] = 0.3;
        CHECK_THROWS_WITH(validate(t), Catch::Contains("not on the 1/4 lattice"));
    }
    SECTION("duplicate quantised positions") {
        t.samples[6].pos = t.samples[2].pos;
        CHECK_THROWS_WITH(validate(t),
                          Catch::Contains("samples[6].pos") && Catch::Contains("duplicates"));
    }
    SECTION("empty") {
        t.samples.clear();
        CHECK_THROWS_WITH(validate(t), Catch::Contains("no samples"));
    }
    SECTION("bad tile") {
        t.tileWidth = 0;
        CHECK_THROWS_WITH(validate(t), Catch::Contains("tile 0x2"));
    }
    SECTION("extra dimension outside [0,1)") {
        t.dims.t = true;
        t.samples[4].t = 1.0;
        CHECK_THROWS_WITH(validate(t), Catch::Contains("samples[4].t = 1 is outside [0,1)"));
    }
}
