// The `random` scheme (DESIGN.md section 1, "the paper's other limit"): fully uncorrelated
// sampling, an independent stratified pattern in every pixel, taken from a per-pixel hash
// rather than from a table. Only the mask backend can render it (it rasterises a lattice and
// picks each pixel's samples in a compute pass); the pattern is defined here, on the CPU, and
// in shaders/resolve/random_interop.h, bit for bit the same in C++ and GLSL.
//
// Strata. spp in [1, kMaxRandomSpp] is factored as strataX * strataY with strataY the largest
// divisor of spp that is <= sqrt(spp) (so 4 = 2x2, 8 = 4x2, 16 = 4x4, 32 = 8x4, 64 = 8x8, a
// prime p = p x 1). Lattice K = 2^subPixelBits: the hardware's 1/16 px (K = 16, as every
// table and the rasteriser's sample positions), or where that leaves a stratum fewer than 2 x 2
// lattice points (strataX > 8: above 64 spp) the smallest power of two >= 2 strataX. Sample s of
// pixel (x, y) lies in stratum (s mod strataX, s div strataX) at the lattice point that
// random_interop.h's hash of (x, y, s, seed) picks; same seed -> same pattern everywhere,
// neighbouring pixels (and seeds) -> unrelated patterns.
//
// Sample buffer. The frame.hpp contract with a 1x1 tile: spp layers of W x H texels, texel
// (x, y) of layer s holding sample s of pixel (x, y) (SampleBuffer with tile 1x1, layers spp).
//
// Resolve (resolveRandom, and the GPU's resolve/gather_random.comp): the rules of
// resolveWithGatherTable (cpu_resolve.hpp) with the gather list replaced by the samples of the
// neighbour pixels q inside the filter's support, visited row by row (q.y ascending, then q.x,
// then s), fp32 accumulation. Per pixel:
//  - the list-level rules of the gather table, over the full list (off-screen neighbours
//    included, their positions from the hash): no fallback is ever needed, since every pixel
//    has spp >= 1 samples of its own and every filter weighs a pixel's own samples positively
//    (|offset| < 1/2 from the centre); when the full list's S < P/4 its negative weights are
//    dropped (kMinSignedWeightFraction), as kCellPositiveOnly does;
//  - then rules 1-6 of cpu_resolve.hpp on the on-screen samples: non-finite samples dropped
//    and counted by their own pixel, magnitudes clamped to 1e36, HDR weights, S >= P/4 or the
//    positive-only mean, no usable sample -> 0 and counted as empty, output >= 0.
// Weights are Filter::weight(q.x - x, i/K, q.y - y, j/K), as the gather table's entries.
#pragma once

#include <array>
#include <cstdint>

#include "weave/resolve/cpu_resolve.hpp"
#include "weave/resolve/filter.hpp"
#include "weave/resolve/sample_buffer.hpp"

namespace weave::resolve {

inline constexpr int kMaxRandomSpp = 1024;
// The random scheme's finest-needed lattice: 4 bits, sp::kHardwareSubPixelBits (1/16 px).
inline constexpr int kRandomMinSubPixelBits = 4;

struct RandomPattern {
    int spp = 1;
    std::uint32_t seed = 1;
    int strataX = 1;
    int strataY = 1;
    int subPixelBits = 4;

    int lattice() const { return 1 << subPixelBits; } // K
    // Lattice point (i, j) in [0, K)^2 of sample `sample` (in [0, spp)) of pixel (x, y); any
    // integer pixel, off screen too.
    std::array<std::uint32_t, 2> candidate(int x, int y, int sample) const;
    // Its screen position (x + i/K, y + j/K), in pixels.
    std::array<double, 2> position(int x, int y, int sample) const;
    bool operator==(const RandomPattern&) const = default;
};

// The pattern of spp samples per pixel for `seed` (strata and lattice as above); throws
// ResolveError naming spp when it lies outside [1, kMaxRandomSpp].
RandomPattern makeRandomPattern(int spp, std::uint32_t seed);

// Neighbour pixels the resolve visits each way for `filter`: ceil(radius - 1/2) (box 0,
// tent 1, gaussian 1, mitchell 2, lanczos3 3); farther samples have weight 0.
int randomResolveReach(const Filter& filter);

// An all-zero sample buffer for the pattern over width x height (tile 1x1, spp layers);
// ResolveError as SampleBuffer::zeros.
SampleBuffer randomSampleBuffer(const RandomPattern& pattern, int width, int height);

// Fills one by evaluating `shade` at every sample's exact screen position.
SampleBuffer shadeRandomSampleBuffer(const RandomPattern& pattern, int width, int height,
                                     const ShadeFunction& shade);

// The reference resolve (rules above). stats.fallbackPixels stays 0 (never needed);
// positiveOnlyPixels counts rule 5's positive-only branch as the table resolve does. Throws
// ResolveError when the buffer is not a 1x1-tile buffer of spp layers.
ResolveResult resolveRandom(const RandomPattern& pattern, const Filter& filter,
                            const SampleBuffer& samples);

} // namespace weave::resolve
