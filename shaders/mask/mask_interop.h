// What the mask backend's C++ and its shaders (mask/setup.comp, mask/coverage.*,
// mask/shade.comp) share.
// The scene set's bindings 0-4 come from common/scene_interop.h; the mask passes add theirs
// to the same set 0, from binding 16 on.
#ifndef WEAVE_SHADERS_MASK_MASK_INTEROP_H
#define WEAVE_SHADERS_MASK_MASK_INTEROP_H

#include "shared/interop.h"

WEAVE_GPU_BEGIN

// The coverage pass (mask/coverage.*) and shade.comp, set 0 (after the scene's bindings):
// uint64_t coverage[]: one slot per enabled sample of the band, (band pixel index) * slots +
// (the sample's place in its pixel's mask), slots = the most samples any pixel's mask has.
// The coverage pass keeps the nearest covering triangle per slot by atomic min of
// (depth bits << 32) | ~triangle (mask/coverage_body.glsl); the clear value, all ones,
// is no triangle. The shade pass reads the same buffer as a uniform texel buffer (R32G32_UINT).
WEAVE_CONSTANT(uint, kMaskCoverageBinding, 16u)
WEAVE_CONSTANT(uint, kMaskSampleBufferBinding, 17u) // image2DArray rgba32f: the sample buffer
WEAVE_CONSTANT(uint, kMaskCellsBinding, 18u)   // texel buffer R32_UINT: cellOffsets[cells + 1]
WEAVE_CONSTANT(uint, kMaskSamplesBinding, 19u) // texel buffer R32G32B32A32_UINT: samples[N]
// uint counters[6]: [0] samples shaded; resolving in the shade pass also [1] non-finite
// samples dropped and [2] empty pixels (the gather resolve's counters); [4, 5] the coverage
// pass's sample tests as one uint64_t (every fragment tests its pixel's whole mask).
WEAVE_CONSTANT(uint, kMaskCountersBinding, 20u)
WEAVE_CONSTANT(uint, kMaskCounterWords, 6u)
WEAVE_CONSTANT(uint, kMaskSetupStoreBinding, 21u)   // image2D rgba32f: setup.comp writes
WEAVE_CONSTANT(uint, kMaskSetupBinding, 22u)        // sampler2D: the same image, shade reads
// setup.comp writes each triangle's coverage set-up (below) as a storage buffer of uvec4;
// the coverage pass reads it as a uniform texel buffer (R32G32B32A32_UINT).
WEAVE_CONSTANT(uint, kMaskCoverageSetupBinding, 24u)
// Resolving in the shade pass (shade_resolve*.comp, WEAVE_MASK_RESOLVE), instead of the
// sample buffer at binding 17: the output image.
WEAVE_CONSTANT(uint, kMaskOutputBinding, 23u) // image2D rgba32f: W x H

// The triangle setup table (setup.comp, once per frame before the bands): what shading any
// sample of a triangle needs, as planes over the NDC point q = (qx, qy, 1). With the clip
// corners c0..c2 and r_i the adjugate rows (r0 = c1.xyw x c2.xyw and cyclic), the
// perspective-correct attribute a at q is (P(a) . q) / (P(1) . q), P(a) = a0 r0 + a1 r1 +
// a2 r2. Twelve planes in three groups of four: group 0 = (1, u, v, material), group 1 =
// (r, g, b, a), group 2 = (nx, ny, nz, 0), where the material slot holds the material index
// as a float (exact below 2^24) in its q.x coefficient and 0 in the others. Texel (x, y) of
// triangle t, coefficient k (0: q.x, 1: q.y, 2: constant) of group g: x = t % width,
// y = (t / width) * 9 + 3 k + g.
// A triangle seen edge-on, whose planes degenerate (P(1) = 0, yet it may cover samples once
// snapped), gets the screen-space barycentrics of its snapped corners as its r_i instead,
// whose P(1) is 1.
// The shade pass fetches groups 1 and 2 (and their corners) only where a material of the
// scene reads the vertex colour or the normal (kMaskColourSpecId, kMaskNormalSpecId):
// llvmpipe executes both sides of every branch, so every fetch in the shader costs on every
// sample, and the fence needs 6 of the 9.
WEAVE_CONSTANT(uint, kMaskSetupTexels, 9u)
WEAVE_CONSTANT(uint, kMaskSetupGroupSize, 64u) // triangles per setup.comp workgroup

// The coverage set-up (mask/coverage_setup.glsl, in setup.comp): what the coverage pass
// needs of triangle t, texels [t * 14, t * 14 + 14) of uvec4, so that its vertex stage only
// places a conservative polygon and its fragment stage only tests samples (no geometry
// stage: llvmpipe runs that on one thread). Two modes (coverage_setup.glsl):
//   texel 0  exact: snapped corners 0 and 1 (ivec4); homogeneous: rows 0 and 1.x (floats)
//   texel 1  exact: snapped corner 2 (ivec2, then 0, 0); homogeneous: rows 1.yz and 2.xy
//   texel 2  (flags, row 2.z, |det|, polygon corners): flags = mode | edge biases << 4 |
//            kCoverageFront (counter-clockwise in Vulkan's sense) | kCoverageDrawn (not
//            degenerate, finite)
//   texel 3  the corners' depth (exact: z / w; homogeneous: clip z), 0
//   texel 4  the corners' 1 / w (exact), 0: the alpha test's perspective-correct uv
//   texel 5, 6  the corners' uv (u0, v0, u1, v1), (u2, v2, 0, 0); texels 7-9 their colours
//   texels 10-13  the conservative polygon in screen pixels, at most 7 corners (x, y) as a
//            convex fan, two per texel
// The corners are in the set-up's order: exact triangles are reoriented so that their edge
// functions are positive inside.
WEAVE_CONSTANT(uint, kMaskCoverageSetupTexels, 14u)
WEAVE_CONSTANT(uint, kCoverageExact, 0u)       // flags bits 0-3: the mode
WEAVE_CONSTANT(uint, kCoverageHomogeneous, 1u)
WEAVE_CONSTANT(uint, kCoverageFront, 0x100u)   // the triangle faces the viewer
WEAVE_CONSTANT(uint, kCoverageDrawn, 0x200u)   // it may cover samples: it has a polygon
WEAVE_CONSTANT(uint, kMaskCoveragePolygonTexel, 10u)
WEAVE_CONSTANT(uint, kMaskCoveragePolygonCorners, 7u)
// Vertices per triangle of the coverage draw: the fan of a 7-corner polygon, 5 triangles.
WEAVE_CONSTANT(uint, kMaskCoverageVertices, 15u)

// Specialization constant ids of shade.comp (below 100: the pass's own).
WEAVE_CONSTANT(uint, kMaskPerPixelSpecId, 0u)  // bool: ShadingRate::PerPixel
WEAVE_CONSTANT(uint, kMaskAlphaTestSpecId, 1u) // bool (coverage pass): evaluate alpha masks
// The random scheme (resolve/random_interop.h): samples from the hash instead of the table,
// sample s of pixel (x, y) into layer s, texel (x, y) (the push constants' tile is 1x1).
WEAVE_CONSTANT(uint, kMaskRandomSpecId, 2u)         // bool
WEAVE_CONSTANT(uint, kMaskRandomSppSpecId, 3u)      // uint spp
WEAVE_CONSTANT(uint, kMaskRandomStrataXSpecId, 4u)  // uint strataX
WEAVE_CONSTANT(uint, kMaskRandomStrataYSpecId, 5u)  // uint strataY
WEAVE_CONSTANT(uint, kMaskRandomSeedSpecId, 6u)     // uint seed
WEAVE_CONSTANT(uint, kMaskHdrRobustSpecId, 7u)      // bool: resolving, the HDR-robust weights
WEAVE_CONSTANT(uint, kMaskColourSpecId, 8u)         // bool: a material reads the vertex colour
WEAVE_CONSTANT(uint, kMaskNormalSpecId, 9u)         // bool: a material is lit (reads the normal)

// Per-pixel shading remembers up to this many samples' triangles in registers; cells with
// more re-read the visibility buffer (correct, slower).
WEAVE_CONSTANT(uint, kMaskCachedSamples, 32u)

// One table sample as the coverage and shade passes need it, 16 bytes:
//   lattice  (i, j) = round(frac(pos) * K): the sample's lattice point inside its pixel, in [0, K)
//   layer    the sample index k (= the sample buffer's layer)
//   weight   resolving in the shade pass: the sample's weight in its pixel's gather list
//            (which then lists exactly the cell's mask, in mask order); else 0
struct MaskSampleGpu {
    uint latticeX;
    uint latticeY;
    uint layer;
    float weight;
};

// coverage.vert/.frag push constants, 48 bytes:
//   screen     (W, H, snap, K): snap = 2^subPixelPrecisionBits, the fixed-point vertex grid
//   band       (x0, y0, width, slots): the band's pixels and the coverage slots per pixel
//   draw       (material, cull, depth, tile): the draw's material (alpha test), its cull mode
//              (VkCullModeFlags: 1 front, 2 back), whether depth is tested (else the last
//              drawn triangle wins, as with no depth attachment) and the table's tile
//              (Tw | Th << 16)
// The draw of triangles [first, first + n) is vertices [15 first, 15 (first + n)): vertex v
// is corner v % 3 of fan triangle (v / 3) % 5 of triangle v / 15.
struct MaskCoveragePush {
    vec4 screen;
    uvec4 band;
    uvec4 draw;
};

// setup.comp push constants, 96 bytes:
//   viewProj         as above
//   counts           (triangles, draws, table width in triangles, 0)
//   screen           (W, H, snap, 0), as the coverage pass's
struct MaskSetupPush {
    mat4 viewProj;
    uvec4 counts;
    vec4 screen;
};

// shade.comp push constants, 96 bytes:
//   order            (s, 0, 0, 0): workgroup row j shades the band's row of workgroups
//                    (j * s) mod rows (render::shadeRowStride: a permutation that spreads
//                    every contiguous run of rows over the band)
//   background       linear RGBA of uncovered samples
//   screen           (W, H, K, 1/K)
//   band             pixels (x0, y0, width, height) of the band
//   tile             (Tw, Th, setup table width in triangles, shadingIterations)
//   slots            (coverage slots per pixel, 0, 0, 0)
struct MaskShadePush {
    uvec4 slots;
    uvec4 order;
    vec4 background;
    vec4 screen; // (W, H, K, 1/K)
    uvec4 band;  // (x0, y0, width, height) pixels
    uvec4 tile;  // (Tw, Th, setup table width, shadingIterations)
};

WEAVE_GPU_END

#ifdef __cplusplus
static_assert(sizeof(weave::gpu::MaskSampleGpu) == 16, "std430: one uvec4");
static_assert(sizeof(weave::gpu::MaskCoveragePush) == 48, "push constants: 3 x 16 bytes");
static_assert(sizeof(weave::gpu::MaskShadePush) == 96, "push constants: 6 x 16 bytes");
static_assert(sizeof(weave::gpu::MaskSetupPush) == 96, "push constants: 6 x 16 bytes");
#endif

#endif // WEAVE_SHADERS_MASK_MASK_INTEROP_H
