#include "weave/samplepatterns/standard_tables.hpp"

#include "weave/samplepatterns/generator.hpp"

namespace weave::sp {

InterleavedTable msaa4StandardTable() {
    InterleavedTable table;
    table.name = "msaa4-standard";
    table.tileWidth = 1;
    table.tileHeight = 1;
    // Eighths: the coarsest lattice that holds the positions (they lie on the hardware's 1/16
    // too). Not 4 bits while mask rasterises a K x K lattice per pixel: at K = 16 a frame
    // 2100 px wide (33600 lattice texels, 3 columns) missed native MSAA's coverage on a few
    // edge pixels (3 values off by a sample), where K = 8 matches it (test_mask_bands: a
    // lattice wider than 16384).
    table.subPixelBits = 3;
    for (const auto& pos : {std::array{0.375, 0.125}, std::array{0.875, 0.375},
                            std::array{0.125, 0.625}, std::array{0.625, 0.875}})
        table.samples.push_back(Sample{pos});
    table.generator.method = "fixed";
    table.generator.parameters = {{"standard", "Vulkan standardSampleLocations, 4 samples"}};
    return table;
}

InterleavedTable regenerateTable(const InterleavedTable& table) {
    if (table.generator.method == "fixed") {
        if (table.name == "msaa4-standard") return msaa4StandardTable();
        throw TableError(table.name + ": generator.method \"fixed\" but no known definition");
    }
    return generateTable(regenerationOptions(table));
}

} // namespace weave::sp
