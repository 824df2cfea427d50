#include <cmath>
#include <cstddef>
#include <string>
#include <tuple>

#include <catch2/catch.hpp>

#include "resolve_fixtures.hpp"
#include "weave/resolve/gather_table.hpp"

using namespace weave::resolve;
using namespace weave::resolve::test;
namespace sp = weave::sp;

namespace {

std::vector<sp::InterleavedTable> someTables() {
    return {regularTable(1, 1, 2),           regularTable(2, 2, 1),
            randomTable(4, 4, 2, true, 1),   randomTable(3, 5, 3, true, 2),
            randomTable(4, 4, 16, false, 3), regularTable(1, 1, 4)};
}

} // namespace

TEST_CASE("GatherEntry is the documented 16-byte std430 record", "[gather]") {
    // The shader reads each entry as a uvec4: layer, (da | db << 16), (pdx | pdy << 16), weight.
    STATIC_REQUIRE(sizeof(GatherEntry) == 16);
    STATIC_REQUIRE(offsetof(GatherEntry, layer) == 0);
    STATIC_REQUIRE(offsetof(GatherEntry, texelDx) == 4);
    STATIC_REQUIRE(offsetof(GatherEntry, texelDy) == 6);
    STATIC_REQUIRE(offsetof(GatherEntry, pixelDx) == 8);
    STATIC_REQUIRE(offsetof(GatherEntry, pixelDy) == 10);
    STATIC_REQUIRE(offsetof(GatherEntry, weight) == 12);
}

TEST_CASE("weights sum to 1 in every cell, for every filter and table", "[gather]") {
    for (const auto& table : someTables()) {
        for (const auto& filter : allFilters(false)) {
            const GatherTable g = buildGatherTable(table, filter);
            INFO(table.name << " " << table.tileWidth << "x" << table.tileHeight << " "
                            << filter.name());
            REQUIRE(g.offsets.size() == static_cast<std::size_t>(g.cellCount() + 1));
            REQUIRE(g.offsets.back() == g.entries.size());
            for (int c = 0; c < g.cellCount(); ++c) {
                // Normalised by the cell's own sum, in double, then stored as float.
                double sum = 0.0;
                for (const auto& e : g.cellEntries(c)) sum += static_cast<double>(e.weight);
                REQUIRE(g.count(c) > 0);
                CHECK(sum == Approx(1.0).epsilon(1e-6));
            }
        }
    }
}

TEST_CASE("entries agree with the geometry: pixel offset, weight, order", "[gather]") {
    for (const auto& table : someTables()) {
        for (const auto& filter : allFilters(false)) {
            const GatherTable g = buildGatherTable(table, filter);
            for (int c = 0; c < g.cellCount(); ++c) {
                const int cx = c % table.tileWidth;
                const int cy = c / table.tileWidth;
                const auto list = g.cellEntries(c);
                double ratio = 0.0;
                for (std::size_t i = 0; i < list.size(); ++i) {
                    const GatherEntry& e = list[i];
                    const auto& pos = table.samples[e.layer].pos;
                    // The sample's pixel is floor(pos) + (da Tw, db Th) in the pixel's tile frame.
                    CHECK(e.pixelDx == std::floor(pos[0]) + e.texelDx * table.tileWidth - cx);
                    CHECK(e.pixelDy == std::floor(pos[1]) + e.texelDy * table.tileHeight - cy);
                    if (i > 0) { // layer, then db, then da ascending, no duplicates
                        const GatherEntry& p = list[i - 1];
                        CHECK(std::tie(p.layer, p.texelDy, p.texelDx) <
                              std::tie(e.layer, e.texelDy, e.texelDx));
                    }
                    if (g.cellFlags[c] & kCellFallback) continue;
                    // Stored weight = filter weight / one normaliser per cell.
                    const double raw = filter.weight(e.pixelDx, pos[0] - std::floor(pos[0]),
                                                     e.pixelDy, pos[1] - std::floor(pos[1]));
                    REQUIRE(raw != 0.0);
                    if (i == 0) ratio = static_cast<double>(e.weight) / raw;
                    CHECK(static_cast<double>(e.weight) / raw == Approx(ratio).epsilon(1e-6));
                }
            }
        }
    }
}

TEST_CASE("box gathers exactly each cell's sample mask, equally weighted", "[gather]") {
    for (const auto& table : someTables()) {
        const sp::CellMasks masks = sp::buildCellMasks(table);
        const GatherTable g = buildGatherTable(table, parseFilter("box"));
        for (int c = 0; c < g.cellCount(); ++c) {
            if (masks.count(c) == 0) { // the random table's empty cells
                CHECK(g.cellFlags[c] == kCellFallback);
                continue;
            }
            // The paper's box: the samples in the pixel square, none from neighbours.
            REQUIRE(g.count(c) == masks.count(c));
            CHECK(g.cellFlags[c] == 0u);
            const auto list = g.cellEntries(c);
            for (std::uint32_t i = 0; i < masks.count(c); ++i) {
                CHECK(list[i].layer == masks.indices[masks.offsets[c] + i]);
                CHECK(list[i].texelDx == 0);
                CHECK(list[i].texelDy == 0);
                CHECK(list[i].pixelDx == 0);
                CHECK(list[i].pixelDy == 0);
                CHECK(list[i].weight == Approx(1.0 / masks.count(c)));
            }
        }
    }
}

TEST_CASE("ownPixelOnly: box over a table with a sample in every cell, and nothing else",
          "[gather]") {
    // The GPU resolve's lean loop rests on it: no entry can be off screen, no weight <= 0.
    for (const auto& table : someTables()) {
        const sp::CellMasks masks = sp::buildCellMasks(table);
        bool everyCell = true;
        for (int c = 0; c < table.cellCount(); ++c) everyCell = everyCell && masks.count(c) > 0;
        INFO(table.name);
        CHECK(buildGatherTable(table, parseFilter("box")).ownPixelOnly() == everyCell);
        CHECK(buildGatherTable(table, parseFilter("box-hdr")).ownPixelOnly() == everyCell);
    }
    // Wider filters reach the neighbours' samples...
    for (const auto& table :
         {randomTable(4, 4, 2, true, 1), regularTable(1, 1, 4), regularTable(1, 1, 2)})
        for (const std::string name : {"tent", "gaussian", "mitchell", "lanczos3"})
            CHECK_FALSE(buildGatherTable(table, parseFilter(name)).ownPixelOnly());
    // ...except where they cannot: a sample at each pixel centre is 1 px from the next one,
    // where the tent's weight is 0, so the tent gathers the pixel's own sample alone.
    CHECK(buildGatherTable(regularTable(2, 2, 1), parseFilter("tent")).ownPixelOnly());
    // Empty cells fall back to neighbours' samples.
    const GatherTable clustered = buildGatherTable(clusteredTable(7), parseFilter("box"));
    REQUIRE(clustered.fallbackCells() > 0);
    CHECK_FALSE(clustered.ownPixelOnly());
    // One entry that is not its own pixel's, or a weight that is not positive, is enough.
    GatherTable g = buildGatherTable(regularTable(2, 2, 1), parseFilter("box"));
    REQUIRE(g.ownPixelOnly());
    g.entries[1].pixelDy = 1;
    CHECK_FALSE(g.ownPixelOnly());
    g = buildGatherTable(regularTable(2, 2, 1), parseFilter("box"));
    g.entries[2].texelDx = -1;
    CHECK_FALSE(g.ownPixelOnly());
    g = buildGatherTable(regularTable(2, 2, 1), parseFilter("box"));
    g.entries[0].weight = 0.0f;
    CHECK_FALSE(g.ownPixelOnly());
}

TEST_CASE("a sample exactly on a pixel edge belongs to the right/lower pixel", "[gather]") {
    // Tile 2x1, one sample at x = 1.0: [1, 2) holds it, so box puts it in cell 1 only.
    const auto table = handTable("edge", 2, 1, 1, {{1.0, 0.5}});
    const GatherTable g = buildGatherTable(table, parseFilter("box"));
    CHECK(g.cellFlags[1] == 0u);
    REQUIRE(g.count(1) == 1);
    CHECK(g.cellEntries(1)[0].pixelDx == 0);
    CHECK(g.cellFlags[0] == kCellFallback);
}

TEST_CASE("an empty cell falls back to its nearest samples, ties shared", "[gather]") {
    // Tile 2x1, one sample at (0.5, 0.5): cell 1's centre (1.5, 0.5) is 1 px from the sample
    // (da = 0) and from its copy at 2.5 (da = +1), outside box and tent support (|d| >= r).
    const auto table = handTable("lonely", 2, 1, 1, {{0.5, 0.5}});
    for (const std::string name : {"box", "tent"}) {
        const GatherTable g = buildGatherTable(table, parseFilter(name));
        INFO(name);
        CHECK(g.cellFlags[0] == 0u);
        CHECK(g.cellFlags[1] == kCellFallback);
        CHECK(g.fallbackCells() == 1);
        REQUIRE(g.count(1) == 2);
        const auto list = g.cellEntries(1);
        CHECK(list[0].texelDx == 0);
        CHECK(list[0].pixelDx == -1);
        CHECK(list[1].texelDx == 1);
        CHECK(list[1].pixelDx == 1);
        CHECK(list[0].weight == 0.5f);
        CHECK(list[1].weight == 0.5f);
    }
    // Gaussian reaches 1.5 px, so the same cell is covered normally.
    CHECK(buildGatherTable(table, parseFilter("gaussian")).fallbackCells() == 0);
}

TEST_CASE("negative lobes that cancel the positive mass are dropped (S < P/4)", "[gather]") {
    const auto table = lobeTable();
    const GatherTable g = buildGatherTable(table, parseFilter("lanczos3"));
    // Cell 2: +0.024 (sample 0, d = -2.5) against -0.135 (sample 1, d = -1.5).
    CHECK(g.cellFlags[2] == kCellPositiveOnly);
    REQUIRE(g.count(2) == 1);
    CHECK(g.cellEntries(2)[0].layer == 0u);
    CHECK(g.cellEntries(2)[0].weight == 1.0f);
    // Cell 6 is the same configuration one tile on (sample 0 at 8.0, sample 1 at 9.0).
    CHECK(g.cellFlags[6] == kCellPositiveOnly);
    // Cell 4: nothing within 3 px; sample 1 (d = -3.5) and sample 0's copy (d = 3.5) tie.
    CHECK(g.cellFlags[4] == kCellFallback);
    CHECK(g.count(4) == 2);
    // Cell 1: +0.608 against -0.135 keeps its negative lobe: S/P = 0.78.
    CHECK(g.cellFlags[1] == 0u);
    CHECK(g.count(1) == 2);
    CHECK(g.cellEntries(1)[0].weight < 0.0f);
    CHECK(g.positiveOnlyCells() == 2);
}

TEST_CASE("countGatherEntries is exact and the cap throws before allocating", "[gather]") {
    const auto table = randomTable(4, 4, 4, true, 7);
    for (const auto& filter : allFilters(false)) {
        // A stratified table with 4 spp has samples in every support: no rule changes a list.
        const GatherTable g = buildGatherTable(table, filter);
        REQUIRE(g.fallbackCells() == 0);
        if (g.positiveOnlyCells() == 0)
            CHECK(countGatherEntries(table, filter) == g.entries.size());
    }
    const Filter lanczos = parseFilter("lanczos3");
    const std::size_t n = countGatherEntries(table, lanczos);
    CHECK_NOTHROW(buildGatherTable(table, lanczos, n));
    try {
        (void)buildGatherTable(table, lanczos, n - 1);
        FAIL("no cap error");
    } catch (const ResolveError& e) {
        const std::string msg = e.what();
        CHECK(msg.find(std::to_string(n) + " entries") != std::string::npos);
        CHECK(msg.find("cap") != std::string::npos);
        CHECK(msg.find("lanczos3") != std::string::npos);
    }
    // Tile 64x64 at 1024 spp under lanczos3 would be ~4 Mi samples x 36 pixels each.
    CHECK(kDefaultMaxGatherEntries == 64u * 1024u * 1024u);
}

TEST_CASE("a bad table is rejected before anything is built", "[gather]") {
    auto table = regularTable(2, 2, 1);
    table.samples[1].pos[0] = std::nan("");
    CHECK_THROWS_AS(buildGatherTable(table, parseFilter("box")), sp::TableError);
    table.samples.clear();
    CHECK_THROWS_AS(buildGatherTable(table, parseFilter("box")), sp::TableError);
}

TEST_CASE("tile 1x1 gathers from neighbouring pixels through texel offsets", "[gather]") {
    // With one pixel per tile the texel offset equals the pixel offset.
    const auto table = regularTable(1, 1, 1);
    const GatherTable g = buildGatherTable(table, parseFilter("lanczos3"));
    REQUIRE(g.cellCount() == 1);
    // A sample at each pixel centre: d is an integer, lanczos3 is 0 there except d = 0.
    REQUIRE(g.count(0) == 1);
    CHECK(g.entries[0].weight == 1.0f);
    const GatherTable t = buildGatherTable(regularTable(1, 1, 2), parseFilter("tent"));
    // 2x2 samples per pixel at +-0.25: the 3x3 neighbourhood within |d| < 1 holds 4x4 of them.
    CHECK(t.count(0) == 16);
    for (const auto& e : t.entries) {
        CHECK(e.texelDx == e.pixelDx);
        CHECK(e.texelDy == e.pixelDy);
    }
}
