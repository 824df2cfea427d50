#include "weave/render/hardware_cost.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace weave::render {

namespace {

// How many of the `size` screen columns (or rows) fall at tile column `cell` of a tile `tile`
// wide: floor(size / tile) full periods, plus one where the last partial period reaches it.
std::uint64_t pixelsAt(int cell, int tile, int size) {
    if (size < 1) return 0;
    return std::uint64_t(size / tile) + (cell < size % tile ? 1u : 0u);
}

// The fewest bits b <= kMaxExtraDimBits with every value a multiple of 2^-b.
int coordinateBits(const std::vector<double>& values) {
    for (int bits = 0; bits < kMaxExtraDimBits; ++bits) {
        const double scale = std::ldexp(1.0, bits);
        if (std::all_of(values.begin(), values.end(), [&](double v) {
                const double scaled = v * scale;
                return scaled == std::floor(scaled);
            }))
            return bits;
    }
    return kMaxExtraDimBits;
}

std::uint64_t extraDimBits(const sp::InterleavedTable& table, const sp::DimSet& read) {
    std::vector<std::vector<double>> coordinates;
    const auto add = [&](auto value) {
        std::vector<double> v;
        for (const sp::Sample& s : table.samples) v.push_back(value(s));
        coordinates.push_back(std::move(v));
    };
    if (table.dims.t && read.t) add([](const sp::Sample& s) { return s.t; });
    if (table.dims.lens && read.lens) {
        add([](const sp::Sample& s) { return s.lens[0]; });
        add([](const sp::Sample& s) { return s.lens[1]; });
    }
    if (table.dims.light && read.light) {
        add([](const sp::Sample& s) { return s.light[0]; });
        add([](const sp::Sample& s) { return s.light[1]; });
    }
    if (table.dims.slice && read.slice) add([](const sp::Sample& s) { return s.slice; });
    std::uint64_t bits = 0;
    for (const std::vector<double>& values : coordinates)
        bits += std::uint64_t(coordinateBits(values)) * table.sampleCount();
    return bits;
}

} // namespace

nlohmann::json HardwareCost::toJson() const {
    nlohmann::json j = {{"primitives", primitives},
                        {"coverage_tests", coverageTests},
                        {"resolve_bytes_read", resolveBytesRead},
                        {"resolve_bytes_written", resolveBytesWritten},
                        {"resolve_bytes", resolveBytes()},
                        {"table_bits", tableBits}};
    if (samplesShaded) j["samples_shaded"] = *samplesShaded;
    return j;
}

std::uint64_t tableStorageBits(const sp::InterleavedTable& table, const sp::DimSet* dims) {
    std::uint64_t bits = std::uint64_t(table.sampleCount()) * 2 * std::uint64_t(table.subPixelBits);
    const sp::CellMasks masks = sp::buildCellMasks(table);
    if (masks.minCount() != masks.maxCount()) {
        int countBits = 0;
        while ((std::uint64_t{1} << countBits) <= masks.maxCount()) ++countBits;
        bits += std::uint64_t(masks.cellCount()) * std::uint64_t(countBits);
    }
    return bits + extraDimBits(table, dims ? *dims : table.dims);
}

HardwareCost modelHardwareCost(const HardwareFrame& frame) {
    HardwareCost cost;
    cost.primitives = frame.primitives;
    cost.samplesShaded = frame.samplesShaded;
    const std::uint64_t pixels = frame.width > 0 && frame.height > 0
                                     ? std::uint64_t(frame.width) * std::uint64_t(frame.height)
                                     : 0;
    if (frame.table != nullptr) {
        const sp::InterleavedTable& table = *frame.table;
        const sp::CellMasks masks = sp::buildCellMasks(table);
        for (int cy = 0; cy < table.tileHeight; ++cy)
            for (int cx = 0; cx < table.tileWidth; ++cx)
                cost.coverageTests += std::uint64_t(masks.count(cy * table.tileWidth + cx)) *
                                      pixelsAt(cx, table.tileWidth, frame.width) *
                                      pixelsAt(cy, table.tileHeight, frame.height);
        cost.tableBits = tableStorageBits(table, frame.dims);
    } else {
        cost.coverageTests = pixels * std::uint64_t(std::max(frame.samplesPerPixel, 0));
    }
    cost.resolveBytesRead = cost.coverageTests * kHardwareSampleBytes;
    cost.resolveBytesWritten = pixels * kHardwarePixelBytes;
    return cost;
}

} // namespace weave::render
