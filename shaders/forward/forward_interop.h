// What the forward backends' C++ (engine/render/src/backends/forward_pipeline.cpp) and
// shaders (forward.vert/.geom/.frag, forward_msaa.frag, downsample.comp) share. The scene
// is set 0 (common/scene_interop.h); the forward passes add set 1 and DrawPush.
//
// Set 1, binding kForwardLayersBinding: ForwardLayerGpu layers[] - one per layer of the
// target (grids/multipass: one per table sample k; ssaa/msaa: one), then, with motion blur,
// N more per moving draw: its transforms at the layers' moments. A draw renders the layers
// [DrawPush.layerBase, layerBase + layerCount) through entries DrawPush.layerTable + layer;
// screenOrigin is read from the first N (it is the same for every draw).
#ifndef WEAVE_SHADERS_FORWARD_FORWARD_INTEROP_H
#define WEAVE_SHADERS_FORWARD_FORWARD_INTEROP_H

#include "shared/interop.h"

WEAVE_GPU_BEGIN

WEAVE_CONSTANT(uint, kForwardLayersBinding, 0u)
// The geometry shader emits at most this many layers per input triangle (3 vertices each:
// 48 vertices x 15 components fits llvmpipe's 1024 total output components); grids with
// more layers issue one draw per chunk of layers.
WEAVE_CONSTANT(uint, kForwardMaxLayersPerDraw, 16u)
// Specialization constant of forward.vert: true when a geometry shader follows (it applies
// the layers' transforms), false when the vertex shader applies layer layerBase itself.
WEAVE_CONSTANT(uint, kForwardLayeredSpecId, 0u)

// std430, 144 bytes.
//   clipFromWorld    camera-relative world -> clip of this layer's target: the camera's
//                    viewProj followed by the layer's clip-space affine (grids: texel centre
//                    (a + 0.5, b + 0.5) of layer k sits at screen position pos_k + (a Tw, b Th))
//   screenOrigin     xy: screen position (pixels) of the centre of texel (0, 0) of the layer,
//                    so a fragment's sample lies at (gl_FragCoord.xy - 0.5) * pixelScale + xy
//   normalFromWorld  upper 3x3: what a world-space normal becomes in this layer, the inverse
//                    transpose of a moving draw's motion to the layer's moment (its rotation);
//                    the identity for the shared table and static draws
struct ForwardLayerGpu {
    mat4 clipFromWorld;
    vec4 screenOrigin;
    mat4 normalFromWorld;
};

// downsample.comp: box-averages factor.x * factor.y texels of the supersampled image
// (binding 0, sampled as storage image) into each texel of the output (binding 1).
WEAVE_CONSTANT(uint, kDownsampleSourceBinding, 0u)
WEAVE_CONSTANT(uint, kDownsampleTargetBinding, 1u)
WEAVE_CONSTANT(uint, kDownsampleGroupSize, 8u)
struct DownsamplePush {
    uvec2 factor; // sx, sy
    uvec2 size;   // output W, H
};

WEAVE_GPU_END

#ifdef __cplusplus
static_assert(sizeof(weave::gpu::ForwardLayerGpu) == 144, "std430: mat4 + vec4 + mat4");
static_assert(sizeof(weave::gpu::DownsamplePush) == 16, "push constants: 2 x uvec2");
#endif

#endif // WEAVE_SHADERS_FORWARD_FORWARD_INTEROP_H
