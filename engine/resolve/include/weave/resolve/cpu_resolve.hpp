// The CPU reference resolve: sample buffer + gather table -> RGBA32F image, with exactly the
// rules that the GPU compute resolve must follow (DESIGN.md section 3), plus a brute-force
// resolve that checks the gather table in tests.
//
// Per pixel (x, y), cell c = (y mod Th) Tw + (x mod Tw), own tile (a0, b0) = (x div Tw,
// y div Th), the entries of c are visited in table order, accumulating in fp32:
//  1. On screen. An entry is used iff its sample's pixel (x + pixelDx, y + pixelDy) lies in
//     [0,W) x [0,H). (That implies its texel (a0 + da, b0 + db) lies in [0,texelsX) x
//     [0,texelsY); texels of partial tiles whose position is off screen are never read.)
//  2. Non-finite samples. A sample with any NaN or +-Inf channel contributes nothing; the
//     pixel is normalised over the rest. Each such on-screen sample is counted once, by the
//     pixel it lies in (the entry with pixelDx = pixelDy = 0): stats.nonFiniteSamples.
//  3. Huge samples. Finite channels are clamped to [-kMaxSampleMagnitude, kMaxSampleMagnitude]
//     (1e36, beyond the 1e30 that DESIGN.md asks for) so that every fp32 sum stays finite
//     and the HDR factor stays a normal float. Samples up to 1e30 are used as they are.
//  4. Weight w = entry.weight, times hdrWeightScale(sample) for an HDR-robust filter.
//     S = sum of w, P = sum of the positive w, over the samples used.
//  5. Result. P == 0 (no usable sample: all off screen or non-finite): (0, 0, 0, 0), counted
//     in stats.emptyPixels. S >= P / 4 (kMinSignedWeightFraction): sum(w c) / S. Otherwise
//     the negative lobes cancel too much of the positive mass at this pixel (a border, or
//     dropped samples): sum over positive w of (w c) / P, counted in
//     stats.positiveOnlyPixels. So for non-negative samples the result never exceeds 4x the
//     largest sample used (S >= P/4 and sum(w c) <= P max c), it is a weighted mean
//     whenever all weights are positive, and a constant image stays constant, at borders
//     too.
//  6. Every channel is clamped to >= 0 (radiance and coverage are non-negative; this removes
//     negative-lobe undershoot). The output is never NaN, never infinite.
// Pixels of fallback cells are counted in stats.fallbackPixels.
#pragma once

#include <cstdint>

#include "weave/resolve/filter.hpp"
#include "weave/resolve/gather_table.hpp"
#include "weave/resolve/sample_buffer.hpp"

namespace weave::resolve {

inline constexpr float kMaxSampleMagnitude = 1e36f;

struct ResolveStats {
    std::uint64_t nonFiniteSamples = 0;   // distinct on-screen samples with a NaN/Inf channel
    std::uint64_t emptyPixels = 0;        // pixels with no usable sample, written as 0
    std::uint64_t fallbackPixels = 0;     // pixels whose cell is a fallback cell
    std::uint64_t positiveOnlyPixels = 0; // pixels resolved by rule 5's positive-only branch
    bool operator==(const ResolveStats&) const = default;
};

struct ResolveResult {
    RgbaImage image;
    ResolveStats stats;
};

// The reference resolve with the gather table (rules above), fp32 accumulation in table
// order, as the shader does it. Throws ResolveError when the buffer does not match the table
// (tile, layer count, texel counts or data size).
ResolveResult resolveWithGatherTable(const GatherTable& gather, const SampleBuffer& samples);

// Only for tests of the gather table: for every pixel, every sample (k, a, b) of a window of
// tiles around it is weighted directly from its screen position (double accumulation), with
// the same cell-level rules as the table (fallback to the nearest samples, positive-only when
// the full list's S < P / 4) and the same per-pixel rules 1-6. O(W H N radius^2).
ResolveResult bruteForceResolve(const sp::InterleavedTable& table, const Filter& filter,
                                const SampleBuffer& samples);

} // namespace weave::resolve
