// What the soft shadows' C++ (engine/render/src/backends/shadow_pass.cpp) and shaders share:
// the shadow pass (shadow.vert/.geom: depth only) and the shadowed forward fragment shaders
// (forward_shadowed*.frag through forward_shade.glsl).
//
// One ShadowLayerGpu per layer k of the sample buffer (grid k, whose light point is the
// table's light_k on the area light), in a storage buffer at kShadowLayersBinding:
//   shadow pass     set 0: draws every object into layer k of the layered D32 shadow map
//                   through lightClipFromWorld (one pass with a geometry shader looping over
//                   the layers, or one pass per layer without one, as grids / multipass)
//   forward passes  set kShadowSet (after the scene's set 0 and the layer set 1): the buffer
//                   and the shadow map as sampler2DArrayShadow (LESS_OR_EQUAL, nearest, white
//                   border: outside the map is lit) at kShadowMapBinding
#ifndef WEAVE_SHADERS_FORWARD_SHADOW_INTEROP_H
#define WEAVE_SHADERS_FORWARD_SHADOW_INTEROP_H

#include "shared/interop.h"

WEAVE_GPU_BEGIN

WEAVE_CONSTANT(uint, kShadowSet, 2u)
WEAVE_CONSTANT(uint, kShadowLayersBinding, 0u)
WEAVE_CONSTANT(uint, kShadowMapBinding, 1u)
// Specialization constant of shadow.vert: true when shadow.geom follows (it applies the
// layers' transforms), false when the vertex shader applies layer layerBase itself.
WEAVE_CONSTANT(uint, kShadowLayeredSpecId, 0u)

// std430, 176 bytes.
//   lightClipFromWorld  camera-relative world -> clip of light point k's depth map: a square
//                       perspective frustum along the light's normal fitted to the scene
//   worldFromFragment   (gl_FragCoord.xyz, 1) of forward layer k -> camera-relative world,
//                       homogeneous (divide by w): the inverse of the layer's clip transform
//                       and viewport, so the fragment shaders need no extra varying
//   lightPosition       xyz: light point k, camera-relative; w: the normal offset of the
//                       shadow lookup per unit of distance to the light (1.5 map texels)
//   radiance            rgb: intensity * colour; a: ambient
//   lightNormal         xyz: the emitting side's unit normal; w: 0
struct ShadowLayerGpu {
    mat4 lightClipFromWorld;
    mat4 worldFromFragment;
    vec4 lightPosition;
    vec4 radiance;
    vec4 lightNormal;
};

// Push constants of the shadow pass: the layers [layerBase, layerBase + layerCount) a draw
// writes (layered: at most kForwardMaxLayersPerDraw; per-layer passes: 1).
struct ShadowPush {
    uint layerBase;
    uint layerCount;
    uint pad0;
    uint pad1;
};

WEAVE_GPU_END

#ifdef __cplusplus
static_assert(sizeof(weave::gpu::ShadowLayerGpu) == 176, "std430: 2 x mat4 + 3 x vec4");
static_assert(sizeof(weave::gpu::ShadowPush) == 16, "push constants: one uvec4");
#endif

#endif // WEAVE_SHADERS_FORWARD_SHADOW_INTEROP_H
