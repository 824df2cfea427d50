// Tables that are fixed by a standard rather than generated.
#pragma once

#include "weave/samplepatterns/table.hpp"

namespace weave::sp {

// The Vulkan standard 4x sample locations (VkPhysicalDeviceLimits::standardSampleLocations):
// (0.375, 0.125) (0.875, 0.375) (0.125, 0.625) (0.625, 0.875), in sample-index order, on the
// hardware's 1/16 lattice (subPixelBits 4, as the drivers that offer these locations report;
// the eighths need K >= 8 and lie on it exactly). generator.method is "fixed".
InterleavedTable msaa4StandardTable();

// Rebuilds a shipped table from its own record: "fixed" tables from their definition,
// generated tables by running the generator on regenerationOptions(table).
InterleavedTable regenerateTable(const InterleavedTable& table);

} // namespace weave::sp
