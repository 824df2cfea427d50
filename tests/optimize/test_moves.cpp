// The moves of pattern optimisation (weave/optimize/moves.hpp), on the CPU.
#include <set>

#include <catch2/catch.hpp>

#include "weave/optimize/moves.hpp"
#include "weave/samplepatterns/generator.hpp"
#include "weave/samplepatterns/table_io.hpp"

namespace optimize = weave::optimize;
namespace sp = weave::sp;

namespace {

sp::InterleavedTable jitter(int tile, int spp, std::uint64_t seed) {
    sp::GeneratorOptions g;
    g.tileWidth = g.tileHeight = tile;
    g.spp = spp;
    g.method = sp::Method::Jitter;
    g.seed = seed;
    return sp::generateTable(g);
}

} // namespace

TEST_CASE("strata: columns the smallest divisor of spp at least its square root") {
    const auto s = [](int spp) {
        const optimize::Strata strata = optimize::strataFor(spp);
        return std::pair(strata.columns, strata.rows);
    };
    CHECK(s(1) == std::pair(1, 1));
    CHECK(s(2) == std::pair(2, 1));
    CHECK(s(3) == std::pair(3, 1));
    CHECK(s(4) == std::pair(2, 2));
    CHECK(s(8) == std::pair(4, 2));
    CHECK(s(16) == std::pair(4, 4));
    CHECK_THROWS_AS(optimize::strataFor(0), optimize::OptimizeError);
}

TEST_CASE("stratification: jitter tables are stratified, the blue-noise il-4x4-4 is not") {
    CHECK(optimize::stratificationProblem(jitter(4, 4, 1), optimize::strataFor(4)).empty());
    CHECK(optimize::stratificationProblem(jitter(2, 16, 3), optimize::strataFor(16)).empty());
    const std::string problem =
        optimize::stratificationProblem(sp::loadTable("il-4x4-4"), optimize::strataFor(4));
    CHECK_THAT(problem, Catch::Contains("pixel (") && Catch::Contains("of 2x2, not 1"));
    CHECK_THROWS_WITH(optimize::MoveGenerator(sp::loadTable("il-4x4-4"), true),
                      Catch::Contains("--stratified: table il-4x4-4 is not stratified") &&
                          Catch::Contains("--init jitter"));
}

TEST_CASE("moves keep every sample in its pixel (or stratum), on the lattice, on a free point") {
    for (const bool stratified : {false, true}) {
        sp::InterleavedTable table = jitter(4, 4, 7);
        const sp::CellMasks before = sp::buildCellMasks(table);
        optimize::MoveGenerator moves(table, stratified);
        optimize::Rng rng(99);
        std::set<std::size_t> movedSamples;
        for (int i = 0; i < 2000; ++i) {
            const optimize::Move m = moves.propose(rng);
            REQUIRE(m.to != m.from);
            REQUIRE(optimize::latticePoints(table)[m.sample] == m.from);
            const int k = table.lattice();
            // The same pixel ...
            REQUIRE(m.to[0] / k == m.from[0] / k);
            REQUIRE(m.to[1] / k == m.from[1] / k);
            // ... and with strata the same stratum (2x2 of 8x8 lattice points).
            if (stratified) {
                REQUIRE(m.to[0] / 8 == m.from[0] / 8);
                REQUIRE(m.to[1] / 8 == m.from[1] / 8);
            }
            moves.apply(table, m);
            movedSamples.insert(m.sample);
            REQUIRE_NOTHROW(sp::validate(table)); // no two samples on one point
        }
        CHECK(movedSamples.size() == table.samples.size()); // every sample gets moved
        const sp::CellMasks after = sp::buildCellMasks(table);
        CHECK(after.offsets == before.offsets); // every pixel keeps its count
        if (stratified)
            CHECK(optimize::stratificationProblem(table, optimize::strataFor(4)).empty());
    }
}

TEST_CASE("moves: the same seed gives the same moves, another seed others") {
    const sp::InterleavedTable table = sp::loadTable("il-4x4-4");
    const auto run = [&](std::uint64_t seed) {
        sp::InterleavedTable t = table;
        optimize::MoveGenerator moves(t, false);
        optimize::Rng rng(seed);
        std::vector<std::array<int, 2>> to;
        for (int i = 0; i < 200; ++i) {
            const optimize::Move m = moves.propose(rng);
            moves.apply(t, m);
            to.push_back(m.to);
        }
        return to;
    };
    CHECK(run(5) == run(5));
    CHECK(run(5) != run(6));
}

TEST_CASE("moves: a table whose every pixel is full cannot move") {
    // 1 bit: 2x2 lattice points per pixel, 4 spp takes them all.
    sp::InterleavedTable full = jitter(1, 4, 1);
    full.subPixelBits = 1;
    full.samples = {{{0.0, 0.0}}, {{0.5, 0.0}}, {{0.0, 0.5}}, {{0.5, 0.5}}};
    CHECK_THROWS_WITH(optimize::MoveGenerator(full, false), Catch::Contains("no sample can move"));
}

TEST_CASE("canonical order: by cell, then y, then x, whatever order the moves left") {
    sp::InterleavedTable table = sp::loadTable("il-2x2-4");
    sp::InterleavedTable shuffled = table;
    std::reverse(shuffled.samples.begin(), shuffled.samples.end());
    const sp::InterleavedTable sorted = optimize::canonicalOrder(shuffled);
    for (std::size_t i = 1; i < sorted.samples.size(); ++i) {
        const auto key = [&](std::size_t j) {
            return std::tuple(sorted.cellOf(j), sorted.samples[j].pos[1], sorted.samples[j].pos[0]);
        };
        CHECK(key(i - 1) < key(i));
    }
    CHECK(sorted.samples.size() == table.samples.size());
}
