#include "weave/samplepatterns/standard_tables.hpp"

#include "weave/samplepatterns/generator.hpp"
#include "weave/samplepatterns/table.hpp"

namespace weave::sp {

InterleavedTable msaa4StandardTable() {
    InterleavedTable table;
    table.name = "msaa4-standard";
    table.tileWidth = 1;
    table.tileHeight = 1;
    // The hardware's 1/16 px, like every shipped table (eighths would hold these positions
    // too; mask's cost does not depend on the lattice).
    table.subPixelBits = kHardwareSubPixelBits;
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
