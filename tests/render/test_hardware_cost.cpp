// The hardware cost model (engine/render/include/weave/render/hardware_cost.hpp) against
// values computed by hand: no device needed.
#include <catch2/catch.hpp>

#include "weave/render/frame_plan.hpp"
#include "weave/render/hardware_cost.hpp"

using namespace weave;
using namespace weave::render;

namespace {

sp::InterleavedTable tableOf(int tw, int th, int bits,
                             const std::vector<std::array<double, 2>>& positions) {
    sp::InterleavedTable table;
    table.name = "hand";
    table.tileWidth = tw;
    table.tileHeight = th;
    table.subPixelBits = bits;
    for (const auto& p : positions) table.samples.push_back({.pos = p});
    sp::validate(table);
    return table;
}

// A 4x4 table on the 1/4 lattice whose cells hold (row by row)
//   3 1 0 2 | 1 1 1 1 | 0 2 1 0 | 1 0 0 4   samples: 18 in all, some cells empty.
sp::InterleavedTable unevenTable() {
    return tableOf(4, 4, 2,
                   {{0.0, 0.0},
                    {0.25, 0.5},
                    {0.75, 0.75}, // cell (0,0): 3
                    {1.5, 0.5},   // (1,0): 1
                    {3.0, 0.25},
                    {3.5, 0.75}, // (3,0): 2
                    {0.5, 1.5},
                    {1.25, 1.25},
                    {2.5, 1.0},
                    {3.75, 1.75}, // row 1: 1 each
                    {1.0, 2.0},
                    {1.75, 2.5},  // (1,2): 2
                    {2.25, 2.75}, // (2,2): 1
                    {0.5, 3.5},   // (0,3): 1
                    {3.0, 3.0},
                    {3.25, 3.5},
                    {3.5, 3.25},
                    {3.75, 3.75}}); // (3,3): 4
}

} // namespace

TEST_CASE("hardware cost: a 4x4 table with uneven cells on a 5x7 image", "[hardware-cost]") {
    const sp::InterleavedTable table = unevenTable();
    REQUIRE(table.sampleCount() == 18);
    const HardwareCost cost = modelHardwareCost(
        {.width = 5, .height = 7, .table = &table, .samplesPerPixel = 0, .primitives = 9});
    CHECK(cost.primitives == 9);
    // Columns per cell x: 5 = 4 + 1, so 2 1 1 1; rows per cell y: 7 = 4 + 3, so 2 2 2 1.
    // Row 0: 3*2*2 + 1*1*2 + 0 + 2*1*2 = 18; row 1: 1*2*2 + 2 + 2 + 2 = 10;
    // row 2: 0 + 2*1*2 + 1*1*2 + 0 = 6;  row 3: 1*2*1 + 0 + 0 + 4*1*1 = 6: 40 tests for 35 pixels.
    CHECK(cost.coverageTests == 40);
    CHECK_FALSE(cost.samplesShaded.has_value()); // not known before the frame
    CHECK(cost.resolveBytesRead == 40 * 16);     // each enabled sample once, RGBA32F
    CHECK(cost.resolveBytesWritten == 35 * 16);  // each pixel once, RGBA32F
    CHECK(cost.resolveBytes() == 1200);
    // 18 positions x 2 coordinates x 2 bits = 72, plus 16 cell counts of ceil(log2(4 + 1)) = 3
    // bits (the counts differ) = 48.
    CHECK(cost.tableBits == 120);
    CHECK(tableStorageBits(table) == 120);
}

TEST_CASE("hardware cost: the tile larger than the image counts only the cells on screen",
          "[hardware-cost]") {
    const sp::InterleavedTable table = unevenTable();
    // 2x3 pixels see cells x 0..1, y 0..2: 3 + 1 + 1 + 1 + 0 + 2 = 8 samples.
    const HardwareCost cost = modelHardwareCost({.width = 2, .height = 3, .table = &table});
    CHECK(cost.coverageTests == 8);
    CHECK(cost.resolveBytesWritten == 6 * 16);
}

TEST_CASE("hardware cost: a 1x1 table is the Accumulation Buffer's N tests per pixel",
          "[hardware-cost]") {
    // The Vulkan standard 4x positions on the 1/8 lattice.
    const sp::InterleavedTable table =
        tableOf(1, 1, 3, {{0.375, 0.125}, {0.875, 0.375}, {0.125, 0.625}, {0.625, 0.875}});
    const HardwareCost cost = modelHardwareCost(
        {.width = 5, .height = 7, .table = &table, .primitives = 2, .samplesShaded = 77});
    CHECK(cost.coverageTests == 35 * 4);
    CHECK(cost.samplesShaded == 77); // passed through: the frame's own count
    CHECK(cost.resolveBytesRead == 140 * 16);
    CHECK(cost.resolveBytesWritten == 35 * 16);
    CHECK(cost.tableBits == 1 * 1 * 4 * 2 * 3); // Tw Th N 2 bits; every cell holds 4: no counts
    const nlohmann::json j = cost.toJson();
    CHECK(j["coverage_tests"] == 140);
    CHECK(j["samples_shaded"] == 77);
    CHECK(j["table_bits"] == 24);
    CHECK(j["resolve_bytes"] == 140 * 16 + 35 * 16);
}

TEST_CASE("hardware cost: random is spp tests per pixel and no table", "[hardware-cost]") {
    const HardwareCost cost =
        modelHardwareCost({.width = 5, .height = 7, .table = nullptr, .samplesPerPixel = 4});
    CHECK(cost.coverageTests == 140);
    CHECK(cost.tableBits == 0);
    CHECK(cost.resolveBytesRead == 140 * 16);
    CHECK_FALSE(cost.toJson().contains("samples_shaded"));
}

TEST_CASE("hardware cost: extra dimensions take the bits their values need", "[hardware-cost]") {
    sp::InterleavedTable table = tableOf(1, 1, 2, {{0.0, 0.0}, {0.5, 0.0}, {0.0, 0.5}, {0.5, 0.5}});
    table.dims.t = true;
    const double quarters[] = {0.0, 0.25, 0.5, 0.75};
    for (std::size_t i = 0; i < 4; ++i) table.samples[i].t = quarters[i];
    CHECK(tableStorageBits(table) == 4 * 2 * 2 + 4 * 2); // t on the 1/4 lattice: 2 bits each
    table.samples[1].t = 0.1; // on no 2^-b lattice up to 24 bits: a float's mantissa
    CHECK(tableStorageBits(table) == 4 * 2 * 2 + 4 * 24);
    const sp::DimSet xyOnly; // a static scene reads no time: none is stored
    CHECK(tableStorageBits(table, &xyOnly) == 4 * 2 * 2);
}

TEST_CASE("hardware cost: the plan knows the cost before the frame", "[hardware-cost]") {
    const sp::InterleavedTable table = unevenTable();
    scene::SceneFeatures features;
    features.triangleCount = 12;
    features.usesFlat = true;
    RenderSettings settings;
    settings.width = 5;
    settings.height = 7;
    settings.backend = BackendKind::Grids;
    settings.table = table;
    settings.spp = 1;
    const FramePlan plan = makeFramePlan(features, settings);
    CHECK(plan.hardwareCost.primitives == 12); // set up once, not once per grid (18 layers)
    CHECK(plan.hardwareCost.coverageTests == 40);
    CHECK(plan.hardwareCost.tableBits == 120);
    const nlohmann::json j = toJson(plan)["hardware_cost"];
    CHECK(j["coverage_tests"] == 40);
    CHECK_FALSE(j.contains("samples_shaded"));
    settings.backend = BackendKind::Ssaa; // its own regular 2x2 pattern: no table
    settings.table.reset();
    settings.spp = 4;
    const FramePlan ssaa = makeFramePlan(features, settings);
    CHECK(ssaa.hardwareCost.coverageTests == 35 * 4);
    CHECK(ssaa.hardwareCost.tableBits == 0);
}
