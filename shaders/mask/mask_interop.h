// What the mask backend's C++ and its shaders (mask/visibility.*, mask/shade.comp) share.
// The scene set's bindings 0-4 come from common/scene_interop.h; the mask passes add theirs
// to the same set 0, from binding 16 on.
#ifndef WEAVE_SHADERS_MASK_MASK_INTEROP_H
#define WEAVE_SHADERS_MASK_MASK_INTEROP_H

#include "shared/interop.h"

WEAVE_GPU_BEGIN

// shade.comp, set 0 (after the scene's bindings):
WEAVE_CONSTANT(uint, kMaskVisibilityBinding, 16u)   // usampler2D: the band's visibility
WEAVE_CONSTANT(uint, kMaskSampleBufferBinding, 17u) // image2DArray rgba32f: the sample buffer
WEAVE_CONSTANT(uint, kMaskCellsBinding, 18u)        // uint cellOffsets[cells + 1], then samples
WEAVE_CONSTANT(uint, kMaskSamplesBinding, 19u)      // MaskSampleGpu samples[N]
WEAVE_CONSTANT(uint, kMaskCountersBinding, 20u)     // uint counters[4]: [0] samples shaded

// Specialization constant ids of shade.comp (below 100: the pass's own).
WEAVE_CONSTANT(uint, kMaskPerPixelSpecId, 0u)  // bool: ShadingRate::PerPixel
WEAVE_CONSTANT(uint, kMaskAlphaTestSpecId, 1u) // bool (visibility.frag): evaluate alpha masks
// The random scheme (resolve/random_interop.h): samples from the hash instead of the table,
// sample s of pixel (x, y) into layer s, texel (x, y) (the push constants' tile is 1x1).
WEAVE_CONSTANT(uint, kMaskRandomSpecId, 2u)         // bool
WEAVE_CONSTANT(uint, kMaskRandomSppSpecId, 3u)      // uint spp
WEAVE_CONSTANT(uint, kMaskRandomStrataXSpecId, 4u)  // uint strataX
WEAVE_CONSTANT(uint, kMaskRandomStrataYSpecId, 5u)  // uint strataY
WEAVE_CONSTANT(uint, kMaskRandomSeedSpecId, 6u)     // uint seed

// Per-pixel shading remembers up to this many samples' triangles in registers; cells with
// more re-read the visibility buffer (correct, slower).
WEAVE_CONSTANT(uint, kMaskCachedSamples, 32u)

// One table sample as the shade pass needs it, 16 bytes:
//   lattice  (i, j) = round(frac(pos) * K): the candidate inside its pixel, in [0, K)
//   layer    the sample index k (= the sample buffer's layer)
struct MaskSampleGpu {
    uint latticeX;
    uint latticeY;
    uint layer;
    uint pad0;
};

// visibility.vert/.frag push constants, 112 bytes:
//   viewProj         camera-relative world -> clip, unshifted (scene::CameraMatrices)
//   latticeScale     (sx, sy, ox, oy): clip.xy' = clip.xy * (sx, sy) + clip.w * (ox, oy) maps
//                    screen pixels onto the band's lattice texels (texel centre = i/K)
//   screen           (W, H, snap, K): snap = 2^subPixelPrecisionBits (0: no snapping)
//   material         index into materials[] of the draw (alpha test)
//   bandOrigin       screen pixel of the band's first lattice texel (alpha test's position)
struct MaskVisibilityPush {
    mat4 viewProj;
    vec4 latticeScale;
    vec4 screen;
    uint material;
    uint pad0;
    vec2 bandOrigin;
};

// shade.comp push constants, 128 bytes:
//   viewProj         as above (analytic derivatives, perspective-correct)
//   background       linear RGBA of uncovered samples
//   screen           (W, H, K, 1/K)
//   band             pixels (x0, y0, width, height) of the band
//   tile             (Tw, Th, drawCount, shadingIterations)
struct MaskShadePush {
    mat4 viewProj;
    vec4 background;
    vec4 screen; // (W, H, K, 1/K)
    uvec4 band;  // (x0, y0, width, height) pixels
    uvec4 tile;  // (Tw, Th, drawCount, shadingIterations)
};

WEAVE_GPU_END

#ifdef __cplusplus
static_assert(sizeof(weave::gpu::MaskSampleGpu) == 16, "std430: one uvec4");
static_assert(sizeof(weave::gpu::MaskVisibilityPush) == 112, "push constants: 7 x 16 bytes");
static_assert(sizeof(weave::gpu::MaskShadePush) == 128, "push constants: 8 x 16 bytes");
#endif

#endif // WEAVE_SHADERS_MASK_MASK_INTEROP_H
