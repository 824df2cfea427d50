// The `random` scheme's per-pixel pattern, shared bit for bit by C++
// (resolve/random_pattern.hpp) and GLSL (mask/shade_body.glsl, resolve/gather_random.comp),
// and what resolve/gather_random.comp shares with weave::render::RandomResolve.
//
// Pattern. Pixel (x, y) has spp = strataX * strataY samples on the K x K lattice of its
// square (K = 2^subPixelBits, positions (x + i/K, y + j/K)). Sample s lies in stratum
// (s mod strataX, s div strataX); stratum column c spans lattice columns
// [c K / strataX, (c + 1) K / strataX) (integer division), rows likewise. Inside its stratum
// the sample takes the lattice point picked by h = randomHash(x, y, s, seed):
//     i = columnStart + (h & 0xffff) mod columns,  j = rowStart + (h >> 16) mod rows.
// randomHash chains randomMix (an xor-shift / multiply bijection of 32 bits) over the seed
// and the three coordinates, so every pixel, sample and seed gets its own independent-looking
// choice; coordinates are taken as 32-bit unsigned (negative pixels wrap), so pixels off
// screen have positions too (the resolve's support rule needs them).
#ifndef WEAVE_SHADERS_RESOLVE_RANDOM_INTEROP_H
#define WEAVE_SHADERS_RESOLVE_RANDOM_INTEROP_H

#include "shared/interop.h"

#ifdef __cplusplus
#define WEAVE_RANDOM_FN inline constexpr
#else
#define WEAVE_RANDOM_FN
#endif

WEAVE_GPU_BEGIN

// resolve/gather_random.comp: set 0.
WEAVE_CONSTANT(uint, kRandomSamplesBinding, 0u)  // rgba32f image2DArray: spp layers of W x H
WEAVE_CONSTANT(uint, kRandomOutputBinding, 1u)   // rgba32f image2D: W x H
WEAVE_CONSTANT(uint, kRandomCountersBinding, 2u) // ResolveCountersGpu (resolve_interop.h)
WEAVE_CONSTANT(uint, kRandomGroupSize, 8u)       // 8 x 8 pixels per workgroup

// gather_random.comp push constants, 48 bytes:
//   size      W, H
//   reach     neighbour pixels visited each way: ceil(filter radius - 1/2)
//   filterKind resolve::FilterKind (0 box, 1 tent, 2 gaussian, 3 mitchell, 4 lanczos3)
//   pattern   (spp, strataX, strataY, K)
//   seed, hdrRobust
struct RandomResolvePush {
    ivec2 size;
    uint reach;
    uint filterKind;
    uvec4 pattern;
    uint seed;
    uint hdrRobust;
    uint pad0;
    uint pad1;
};

// One 32-bit mixing step: xor-shifts and odd multipliers, each invertible, so distinct
// inputs stay distinct.
WEAVE_RANDOM_FN uint randomMix(uint h) {
    h ^= h >> 16u;
    h *= 0x21f0aaadu;
    h ^= h >> 15u;
    h *= 0xd35a2d97u;
    h ^= h >> 15u;
    return h;
}

WEAVE_RANDOM_FN uint randomHash(uint x, uint y, uint index, uint seed) {
    uint h = randomMix(seed ^ 0x5bd1e995u);
    h = randomMix(h ^ x);
    h = randomMix((h + 0x9e3779b9u) ^ y);
    return randomMix(h ^ index);
}

// The lattice coordinate along one axis of a sample in stratum `stratum` of `strata` over
// K = `lattice` points, picked by the 16 bits `bits16`.
WEAVE_RANDOM_FN uint randomLatticeCoord(uint stratum, uint strata, uint lattice, uint bits16) {
    uint start = stratum * lattice / strata;
    uint count = (stratum + 1u) * lattice / strata - start;
    return start + bits16 % count;
}

// Lattice column and row, in [0, K), of sample `index` of pixel (x, y).
WEAVE_RANDOM_FN uint randomLatticeX(uint x, uint y, uint index, uint seed, uint strataX,
                                    uint lattice) {
    return randomLatticeCoord(index % strataX, strataX, lattice,
                              randomHash(x, y, index, seed) & 0xffffu);
}
WEAVE_RANDOM_FN uint randomLatticeY(uint x, uint y, uint index, uint seed, uint strataX,
                                    uint strataY, uint lattice) {
    return randomLatticeCoord(index / strataX, strataY, lattice,
                              randomHash(x, y, index, seed) >> 16u);
}

WEAVE_GPU_END

#ifdef __cplusplus
static_assert(sizeof(weave::gpu::RandomResolvePush) == 48, "push constants: 3 x 16 bytes");
#endif

#endif // WEAVE_SHADERS_RESOLVE_RANDOM_INTEROP_H
