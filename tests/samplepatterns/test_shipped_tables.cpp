// The shipped tables are the "fixed table of the hardware": valid, named after what they
// hold, reproducible from their own records, and showing the paper's Figure 1 as numbers.
#include <fstream>
#include <regex>
#include <sstream>

#include <catch2/catch.hpp>

#include "weave/samplepatterns/standard_tables.hpp"
#include "weave/samplepatterns/table_io.hpp"
#include "weave/samplepatterns/table_report.hpp"

using namespace weave::sp;

namespace {
std::string fileText(const std::string& name) {
    std::ifstream in(shippedTablesDir() + "/" + name + ".json", std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
} // namespace

TEST_CASE("the tables the issues name are shipped") {
    const auto names = shippedTableNames();
    for (const char* required :
         {"msaa4-standard", "accum-1x1-4", "accum-1x1-16", "il-2x2-4", "il-4x4-4", "il-8x8-4",
          "accum-1x1-8", "il-2x2-2", "il-2x2-8", // today's hardware: 1x1 and 2x2 up to 8 spp
          "il-4x4-1", "il-8x8-1", "il-2x2-16", "il-4x4-16", "il-2x2-16-xyt", "il-4x4-1-xys",
          "accum-1x1-16-xyl", "il-4x4-16-xyl", "accum-1x1-16-xy-lens", "il-4x4-16-xy-lens"}) {
        INFO(required);
        CHECK(std::find(names.begin(), names.end(), required) != names.end());
    }
}

TEST_CASE("every shipped table is valid, at 4 sub-pixel bits (the standard's at 3), named after "
          "its tile, spp and dims, and regenerates to the same bytes") {
    const std::regex pattern(R"((accum|il)-(\d+)x(\d+)-(\d+)(-(xyt|xys|xyl|xy-lens))?)");
    for (const std::string& name : shippedTableNames()) {
        INFO(name);
        const InterleavedTable table = loadTable(name);
        CHECK(table.name == name);
        // The modelled hardware's precision (1/16 px), what every Vulkan driver reports; only
        // the standard's fixed table keeps the 1/8 px that holds its positions.
        CHECK(table.subPixelBits == kHardwareSubPixelBits);
        std::smatch m;
        if (std::regex_match(name, m, pattern)) {
            CHECK(table.tileWidth == std::stoi(m[2]));
            CHECK(table.tileHeight == std::stoi(m[3]));
            CHECK(table.samplesPerPixel() == std::stoi(m[4]));
            CHECK(table.dims.shortName() == (m[6].matched ? m[6].str() : std::string("xy")));
            // Shipped tables are stratified: equal oversampling in every pixel.
            const CellMasks masks = buildCellMasks(table);
            CHECK(masks.minCount() == masks.maxCount());
        } else {
            CHECK(name == "msaa4-standard");
        }
        // The determinism the hardware table depends on: same record, same bytes.
        CHECK(serializeTable(regenerateTable(table)) == fileText(name));
    }
}

TEST_CASE("msaa4-standard holds Vulkan's standard 4x locations in sample order") {
    const InterleavedTable table = loadTable("msaa4-standard");
    REQUIRE(table.samples.size() == 4);
    const std::array<std::array<double, 2>, 4> standard{
        {{0.375, 0.125}, {0.875, 0.375}, {0.125, 0.625}, {0.625, 0.875}}};
    for (int k = 0; k < 4; ++k) CHECK(table.samples[k].pos == standard[k]);
    CHECK(table.subPixelBits == 4); // the hardware's 1/16 px, which holds the eighths
}

TEST_CASE("Figure 1 as a number: interleaving lowers the tiled periodogram's peak") {
    // Both have 4 samples per pixel over the same 64x64-pixel region; the 1x1 pattern
    // repeats every pixel, so its energy piles up on the integer frequencies. Measured on the
    // 1/16 lattice (up to 4 cycles per pixel): 6740 / 14000 = 0.48, il-8x8-4 454; on the old
    // 1/4 lattice, whose view stopped at 2 cycles per pixel, 2960 / 8190 = 0.36, 193.
    const Periodogram accum = screenPeriodogram(loadTable("accum-1x1-4"), {});
    const Periodogram interleaved = screenPeriodogram(loadTable("il-2x2-4"), {});
    REQUIRE(accum.regionPixels == interleaved.regionPixels);
    const double ratio = peakPower(interleaved) / peakPower(accum);
    INFO("peak ratio il-2x2-4 / accum-1x1-4 = " << ratio);
    CHECK(ratio < 0.5);
    const Periodogram wide = screenPeriodogram(loadTable("il-8x8-4"), {});
    CHECK(peakPower(wide) < peakPower(interleaved)); // a larger tile spreads it further
}
