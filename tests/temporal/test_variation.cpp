// The per-frame variations of the samples (weave/temporal/variation.hpp): each is a table per
// frame that any backend renders, so the tests check the tables themselves.
#include <set>

#include <catch2/catch.hpp>

#include "weave/samplepatterns/table_io.hpp"
#include "weave/temporal/temporal.hpp"
#include "weave/temporal/variation.hpp"

using namespace weave;
using namespace weave::temporal;

namespace {

// The positions pixel (x, y) samples, in screen pixels, sorted.
std::multiset<std::pair<double, double>> pixelSamples(const sp::InterleavedTable& t, int x, int y) {
    std::multiset<std::pair<double, double>> out;
    const int cx = x % t.tileWidth, cy = y % t.tileHeight;
    for (std::size_t k = 0; k < t.samples.size(); ++k)
        if (t.cellOf(k) == cy * t.tileWidth + cx)
            out.insert({t.samples[k].pos[0] - cx + x, t.samples[k].pos[1] - cy + y});
    return out;
}

} // namespace

TEST_CASE("variation names parse and say when they do not apply", "[temporal]") {
    CHECK(parseVariation("taa16") == Variation::Taa16);
    CHECK_THROWS_WITH(parseVariation("jitter"), Catch::Contains("expected static, offset"));
    const sp::InterleavedTable accum = sp::loadTable("accum-1x1-4");
    const sp::InterleavedTable il = sp::loadTable("il-4x4-4");
    CHECK(variationProblem(Variation::Offset, &accum).find("1x1") != std::string::npos);
    CHECK(variationProblem(Variation::Offset, &il).empty());
    CHECK(variationProblem(Variation::Taa8, &il).find("4x4") != std::string::npos);
    CHECK(variationProblem(Variation::Taa8, &accum).empty());
    CHECK(variationProblem(Variation::Reseed, nullptr).empty());
    CHECK(!variationProblem(Variation::Reseed, &il).empty());
    CHECK(variationProblem(Variation::Sequence, &il).empty());
    CHECK(!variationProblem(Variation::Sequence, nullptr).empty());
    const sp::InterleavedTable standard = sp::loadTable("msaa4-standard");
    CHECK(
        !variationProblem(Variation::Sequence, &standard).empty()); // fixed positions: no generator
}

TEST_CASE("the cell offset runs through every cell of the tile, (0, 0) first", "[temporal]") {
    for (const auto& [tw, th] :
         {std::pair{4, 4}, std::pair{2, 2}, std::pair{8, 8}, std::pair{3, 5}, std::pair{1, 4}}) {
        std::set<std::pair<int, int>> seen;
        for (int f = 0; f < tw * th; ++f) {
            const auto d = cellOffsetOf(std::uint64_t(f), tw, th);
            REQUIRE(d[0] >= 0);
            REQUIRE(d[0] < tw);
            REQUIRE(d[1] >= 0);
            REQUIRE(d[1] < th);
            seen.insert({d[0], d[1]});
        }
        CHECK(int(seen.size()) == tw * th); // a permutation: every pattern once per period
        CHECK(cellOffsetOf(0, tw, th) == std::array<int, 2>{0, 0});
        CHECK(cellOffsetOf(std::uint64_t(tw * th), tw, th) == std::array<int, 2>{0, 0});
    }
    // On a power-of-two tile the second frame moves in both axes (bit reversal: 1 -> half).
    CHECK(cellOffsetOf(1, 4, 4) == std::array<int, 2>{2, 2});
}

TEST_CASE("an offset table gives pixel (x, y) the samples of pixel (x + dx, y + dy)",
          "[temporal]") {
    // The hardware's adder on the cell index, as a table: the same pattern, moved by -d.
    const sp::InterleavedTable il = sp::loadTable("il-4x4-4");
    for (const auto& [dx, dy] :
         {std::pair{0, 0}, std::pair{1, 0}, std::pair{2, 3}, std::pair{-1, 5}}) {
        const sp::InterleavedTable moved = offsetTable(il, dx, dy);
        CHECK(moved.samples.size() == il.samples.size());
        CHECK(moved.subPixelBits == il.subPixelBits);
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x) {
                std::multiset<std::pair<double, double>> expect;
                for (const auto& [px, py] :
                     pixelSamples(il, x + 8 + dx, y + 8 + dy)) // +8: stay >= 0
                    expect.insert({px - 8 - dx, py - 8 - dy});
                REQUIRE(pixelSamples(moved, x, y) == expect);
            }
    }
}

TEST_CASE("taa jitters one pattern along Halton (2, 3) on the table's lattice", "[temporal]") {
    // Halton index 1 + f: (1/2, 1/3), (1/4, 2/3), (3/4, 1/9) ... minus 1/2.
    CHECK(haltonJitter(0, 8)[0] == Approx(0.0));
    CHECK(haltonJitter(0, 8)[1] == Approx(1.0 / 3 - 0.5));
    CHECK(haltonJitter(1, 8)[0] == Approx(-0.25));
    CHECK(haltonJitter(2, 8)[1] == Approx(1.0 / 9 - 0.5));
    CHECK(haltonJitter(8, 8) == haltonJitter(0, 8)); // 8 phases repeat
    CHECK(haltonJitter(8, 16) != haltonJitter(0, 16));
    const sp::InterleavedTable accum = sp::loadTable("accum-1x1-1");
    std::set<std::pair<double, double>> positions;
    for (std::uint64_t f = 0; f < 16; ++f) {
        const sp::InterleavedTable j = jitteredTable(accum, f, 16);
        REQUIRE(j.samples.size() == 1);
        const auto p = j.samples[0].pos;
        CHECK(p[0] * 16 == Approx(std::round(p[0] * 16)).margin(1e-12)); // on the 1/16 lattice
        CHECK(p[0] >= 0.0);
        CHECK(p[0] < 1.0);
        positions.insert({p[0], p[1]});
    }
    CHECK(positions.size() == 16); // 16 distinct phases at 4 bits
    CHECK_THROWS_WITH(jitteredTable(sp::loadTable("il-4x4-4"), 0, 8),
                      Catch::Contains("not a 1x1 table"));
}

TEST_CASE("a table sequence reruns the generator with the next seeds", "[temporal]") {
    const sp::InterleavedTable il = sp::loadTable("il-4x4-4");
    CHECK(sp::serializeTable(sequenceTable(il, 0)) == sp::serializeTable(il));
    const sp::InterleavedTable next = sequenceTable(il, 1);
    CHECK(next.samples.size() == il.samples.size());
    CHECK(next.tileWidth == 4);
    CHECK(next.subPixelBits == il.subPixelBits);
    CHECK(next.generator.seed == il.generator.seed + 1);
    CHECK(sp::serializeTable(next) != sp::serializeTable(il));
    CHECK_THROWS_AS(sequenceTable(sp::loadTable("msaa4-standard"), 1), TemporalError);
}
