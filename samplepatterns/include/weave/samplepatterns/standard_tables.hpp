// Tables that are fixed by a standard rather than generated.
#pragma once

#include "weave/samplepatterns/table.hpp"

namespace weave::sp {

// The Vulkan standard 4x sample locations (VkPhysicalDeviceLimits::standardSampleLocations):
// (0.375, 0.125) (0.875, 0.375) (0.125, 0.625) (0.625, 0.875), in sample-index order, on the
// 1/8 lattice (subPixelBits 3, the coarsest that holds them; the one shipped table not on the
// hardware's 1/16 px, see standard_tables.cpp). generator.method is "fixed".
InterleavedTable msaa4StandardTable();

// Rebuilds a shipped table from its own record: "fixed" tables from their definition,
// generated tables by running the generator on regenerationOptions(table).
InterleavedTable regenerateTable(const InterleavedTable& table);

} // namespace weave::sp
