// What the proposed hardware would spend on a frame (DESIGN.md section 6, "Hardware cost"),
// apart from what the emulator spends on lavapipe (ModelledCost, frame.hpp, which counts the
// emulator's own work: lattice candidates, layers a triangle is replicated to, grid texels).
//
// The model, for a W x H frame:
//   primitives     the frame's triangles, each set up once (a volume scene: its slicing
//                  planes, one polygon each);
//   coverage tests the samples of every pixel's mask, each tested once: with a table,
//                  sum over the tile's cells c of count(c) x (pixels at cell c), where the
//                  pixels at cell (cx, cy) are nx(cx) ny(cy), nx(cx) = floor(W / Tw) + (cx <
//                  W mod Tw), ny likewise (exact for sizes that are not a multiple of the
//                  tile); without a table (random, ssaa, msaa) spp per pixel;
//   samples shaded what the frame shaded: the mask backend's counter (covered enabled
//                  samples with per-sample shading, pixel-primitive pairs with per-pixel);
//                  unknown before the frame and for backends that do not count it;
//   resolve bytes  a resolve that reads each enabled sample once and writes each pixel once:
//                  read = coverage tests x 16 (an RGBA32F sample), written = W H x 16 (an
//                  RGBA32F pixel); filter weights are fixed-function and not counted;
//   table bits     the table's storage: each sample's position inside its own cell, 2 x
//                  subPixelBits (the table is ordered by cell, so the cell is implied: with N
//                  samples per pixel in every cell this is Tw Th N 2 bits), plus, when cells
//                  hold different counts, a count per cell of ceil(log2(max count + 1)) bits,
//                  plus per coordinate of the extra dimensions the frame reads (the plan's
//                  dims: t 1, lens 2, light 2, slice 1; a table's light points are not
//                  stored for a scene without an area light) b bits per sample, b the fewest bits
//                  (<= 24) that hold every value of that coordinate exactly as a multiple of 2^-b,
//                  24 (a float's mantissa) when none does; 0 without a table (random hashes, ssaa's
//                  and msaa's fixed positions).
#pragma once

#include <cstdint>
#include <optional>

#include <nlohmann/json.hpp>

#include "weave/samplepatterns/table.hpp"

namespace weave::render {

inline constexpr std::uint64_t kHardwareSampleBytes = 16; // RGBA32F
inline constexpr std::uint64_t kHardwarePixelBytes = 16;  // RGBA32F
inline constexpr int kMaxExtraDimBits = 24;

struct HardwareCost {
    std::uint64_t primitives = 0;
    std::uint64_t coverageTests = 0;
    std::optional<std::uint64_t> samplesShaded = std::nullopt; // after the frame, where counted
    std::uint64_t resolveBytesRead = 0;
    std::uint64_t resolveBytesWritten = 0;
    std::uint64_t tableBits = 0;

    std::uint64_t resolveBytes() const { return resolveBytesRead + resolveBytesWritten; }
    // primitives, coverage_tests, samples_shaded (only when known), resolve_bytes_read,
    // resolve_bytes_written, resolve_bytes, table_bits.
    nlohmann::json toJson() const;
};

struct HardwareFrame {
    int width = 0;
    int height = 0;
    // The frame's table; null: samplesPerPixel fixed samples in every pixel, no table.
    const sp::InterleavedTable* table = nullptr;
    int samplesPerPixel = 0;
    std::uint64_t primitives = 0;
    std::optional<std::uint64_t> samplesShaded = std::nullopt;
    // The extra dimensions the frame reads (null: all of the table's).
    const sp::DimSet* dims = nullptr;
};

// The model above. Sizes below 1 count no pixels.
HardwareCost modelHardwareCost(const HardwareFrame& frame);

// The table-bits term of the model on its own, counting the extra dimensions in both the
// table and `dims` (null: all of the table's).
std::uint64_t tableStorageBits(const sp::InterleavedTable& table, const sp::DimSet* dims = nullptr);

} // namespace weave::render
