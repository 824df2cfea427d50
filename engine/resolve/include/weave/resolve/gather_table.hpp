// The gather table (DESIGN.md section 3): for a table T and a filter f, the list of samples
// that each tile cell's pixel gathers, as (layer, texel offset, weight). The pattern repeats
// with the tile, so the list depends only on the cell; the table is built once on the CPU per
// (T, f) and uploaded for the compute resolve.
//
// Geometry. Pixel (x, y) lies in cell (cx, cy) = (x mod Tw, y mod Th) of its own tile
// (a0, b0) = (x div Tw, y div Th). Its centre is (x + 0.5, y + 0.5). An entry (k, da, db)
// names the sample pos_k + (a Tw, b Th) with (a, b) = (a0 + da, b0 + db): texel (a, b) of
// layer k of the sample buffer. That sample lies in screen pixel
//     (x + pixelDx, y + pixelDy),  pixelDx = floor(pos_k.x) + da Tw - cx  (same for y),
// and its weight is f.weight(pixelDx, frac(pos_k.x), pixelDy, frac(pos_k.y)).
//
// Which samples a cell lists. Every (k, da, db) whose weight is non-zero, i.e. inside the
// filter's square support (box: exactly the samples of the cell's own pixel, da = db = 0,
// pos_k in the cell: the cell's sample mask). Then, per cell:
//  - fallback: if no listed weight is positive (no sample inside the support: a box filter
//    over a cell with no sample of a non-stratified table), the list is replaced by the
//    sample(s) nearest to the pixel centre (Euclidean, over all k and da, db in {-1, 0, 1};
//    every sample within 1e-9 px of the minimum distance), with equal weights, and the cell
//    is flagged kCellFallback. Like any entry, a fallback sample off screen is skipped by
//    the resolve; a pixel left with none is an empty pixel there;
//  - negative lobes: let S be the sum of the weights and P the sum of the positive ones.
//    If S < P / 4 (negative weights cancel more than three quarters of the positive mass,
//    S near or below 0) the negative entries are dropped and the cell is flagged
//    kCellPositiveOnly; the same rule, with the same constant, is applied by the resolve to
//    the entries a pixel actually finds (see cpu_resolve.hpp);
//  - the weights are divided by their sum, so they sum to 1 (within fp32 rounding) in every
//    cell. The resolve renormalises by the weights actually present, so at image borders
//    (and where samples are non-finite) the stored weights no longer sum to 1 and need not.
// Order within a cell: layer ascending, then db, then da — the order in which the resolve
// accumulates, so CPU and GPU sums agree.
//
// Flat GPU layout (std430, one SSBO each; the same bytes as the C++ vectors below):
//   uint offsets[cellCount + 1];   cell c = cy * Tw + cx owns entries [offsets[c], offsets[c+1])
//   uint cellFlags[cellCount];     kCellFallback | kCellPositiveOnly
//   uvec4 entries[];               16 bytes each, little endian:
//     .x  layer k (the table's sample index = the grid = the layer of the sample buffer)
//     .y  texel offset: bits 0-15 da, bits 16-31 db, two's complement int16
//         (GLSL: bitfieldExtract(int(e.y), 0, 16), bitfieldExtract(int(e.y), 16, 16))
//     .z  pixel offset: bits 0-15 pixelDx, bits 16-31 pixelDy, int16 likewise
//     .w  weight, fp32 (uintBitsToFloat(e.w))
// The pixel offset spares the shader a per-layer lookup of floor(pos_k) for the on-screen
// test: the sample is on screen iff (x + pixelDx, y + pixelDy) lies in [0,W) x [0,H).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "weave/resolve/filter.hpp"
#include "weave/samplepatterns/table.hpp"

namespace weave::resolve {

struct GatherEntry {
    std::uint32_t layer = 0;
    std::int16_t texelDx = 0; // da
    std::int16_t texelDy = 0; // db
    std::int16_t pixelDx = 0; // screen pixel of the sample minus the pixel itself, x
    std::int16_t pixelDy = 0;
    float weight = 0.0f;
};
static_assert(sizeof(GatherEntry) == 16, "GatherEntry is one std430 uvec4");

// Flags per cell, bits of GatherTable::cellFlags.
inline constexpr std::uint32_t kCellFallback = 1u;     // no sample in the support: nearest
inline constexpr std::uint32_t kCellPositiveOnly = 2u; // negative weights dropped (S < P/4)

// The fraction of the positive weight mass below which a weight sum counts as cancelled
// (the S < P/4 rule above); shared by the table and the resolve.
inline constexpr double kMinSignedWeightFraction = 0.25;

// The default cap on the number of entries (64 Mi entries = 1 GiB).
inline constexpr std::size_t kDefaultMaxGatherEntries = std::size_t{64} << 20;

struct GatherTable {
    int tileWidth = 1;
    int tileHeight = 1;
    std::uint32_t layers = 0; // the table's sample count; valid entries have layer < layers
    Filter filter;            // hdrRobust is carried along for the resolve; it does not
                              // change the table
    std::vector<std::uint32_t> offsets;   // cellCount() + 1
    std::vector<std::uint32_t> cellFlags; // cellCount()
    std::vector<GatherEntry> entries;

    int cellCount() const { return tileWidth * tileHeight; }
    std::uint32_t count(int cell) const { return offsets[cell + 1] - offsets[cell]; }
    std::span<const GatherEntry> cellEntries(int cell) const {
        return {entries.data() + offsets[cell], count(cell)};
    }
    std::uint32_t maxCount() const;
    int fallbackCells() const;
    int positiveOnlyCells() const;
    // True when every entry is a sample of the pixel itself (zero texel and pixel offsets)
    // with a positive weight: the box filter on a table with a sample in every cell. Then
    // no entry can be off screen and the signed and positive sums of the resolve coincide.
    bool ownPixelOnly() const;
    std::size_t byteSize() const; // of the three arrays together, as uploaded
};

// The number of entries (k, da, db) with a non-zero weight over all cells, before the
// fallback and negative-lobe rules: what buildGatherTable would allocate, computed in
// O(N * radius) without allocating. Precondition: a valid table.
std::size_t countGatherEntries(const sp::InterleavedTable& table, const Filter& filter);

// Builds the gather table. Validates the table first (sp::TableError on a bad one); throws
// ResolveError, naming the count, the table and the filter, when countGatherEntries exceeds
// maxEntries (tile 64x64 x 1024 spp x lanczos3 is ~150 Mi entries), before allocating.
GatherTable buildGatherTable(const sp::InterleavedTable& table, const Filter& filter,
                             std::size_t maxEntries = kDefaultMaxGatherEntries);

} // namespace weave::resolve
