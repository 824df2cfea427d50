// What C++ and every scene-drawing shader (forward fragment shaders, mask's compute shading)
// share about the scene set: binding numbers of set 0, the material and draw records, the
// per-draw push constants. The one place they are declared (see shared/interop.h).
//
// Set 0 (weave::render::sceneBindings / writeSceneDescriptors):
//   binding 0  RenderVertex vertices[]   48 bytes each: vec3 position, vec3 normal, vec2 uv,
//                                        vec4 color (read as floats, see kVertexFloats)
//   binding 1  uint indices[]            absolute triangle-list indices
//   binding 2  MaterialGpu materials[]
//   binding 3  DrawGpu draws[]           one per scene object, in scene order
//   binding 4  sampler2D sceneTextures[kMaxSceneTextures]  only in shaders compiled with
//              WEAVE_SCENE_TEXTURES (plans with textures). A fixed size, indexed only with
//              constants (materials.glsl switches over the slot): lavapipe 22.3 offers neither
//              shaderSampledImageArrayDynamicIndexing nor descriptor indexing. Elements past
//              the scene's slots repeat slot 0. The specialization constant
//              kSceneTextureCountSpecId carries the number of real slots (>= 1).
#ifndef WEAVE_SHADERS_COMMON_SCENE_INTEROP_H
#define WEAVE_SHADERS_COMMON_SCENE_INTEROP_H

#include "shared/interop.h"

WEAVE_GPU_BEGIN

WEAVE_CONSTANT(uint, kSceneVerticesBinding, 0u)
WEAVE_CONSTANT(uint, kSceneIndicesBinding, 1u)
WEAVE_CONSTANT(uint, kSceneMaterialsBinding, 2u)
WEAVE_CONSTANT(uint, kSceneDrawsBinding, 3u)
WEAVE_CONSTANT(uint, kSceneTexturesBinding, 4u)
WEAVE_CONSTANT(uint, kMaxSceneTextures, 16u)
// Specialization constant id of the number of texture slots (ids below 100 are the passes' own).
WEAVE_CONSTANT(uint, kSceneTextureCountSpecId, 100u)
// Specialization constant (uint): the material kinds the scene has, bit k for kind k
// (default all), so that a shader folds away the kinds no material has.
WEAVE_CONSTANT(uint, kSceneMaterialKindsSpecId, 101u)
// A RenderVertex is 12 floats: position 0-2, normal 3-5, uv 6-7, color 8-11.
WEAVE_CONSTANT(uint, kVertexFloats, 12u)

// MaterialGpu::kind, as scene::MaterialKind.
WEAVE_CONSTANT(uint, kMaterialFlat, 0u)
WEAVE_CONSTANT(uint, kMaterialVertexColor, 1u)
WEAVE_CONSTANT(uint, kMaterialChecker, 2u)
WEAVE_CONSTANT(uint, kMaterialZonePlate, 3u)
WEAVE_CONSTANT(uint, kMaterialTexture, 4u)

// MaterialGpu::alphaMode (blend is rendered as mask, as the scene loader says).
WEAVE_CONSTANT(uint, kAlphaOpaque, 0u)
WEAVE_CONSTANT(uint, kAlphaMask, 1u)

// MaterialGpu::lighting. Unlit: the material colour as it is (every flat 2D scene, the
// checker plane, the zone plate: exact references hold). Lambert (texture materials, i.e.
// glTF meshes, under a perspective camera): colour * (kAmbient + (1 - kAmbient) max(N.L, 0))
// with the fixed world-space direction towards the light kLightDirection (materials.glsl:
// normalize(0.4, 0.8, 0.45), from above, right and front).
WEAVE_CONSTANT(uint, kLightingUnlit, 0u)
WEAVE_CONSTANT(uint, kLightingLambert, 1u)
// Area light (scenes with one, every material; forward/shadow_interop.h): evaluateMaterial
// leaves the colour unlit and the shadowed forward shaders apply the light's point and its
// shadow map (scene/light.hpp states the formula).
WEAVE_CONSTANT(uint, kLightingArea, 2u)
WEAVE_CONSTANT(float, kAmbient, 0.3f)

// No texture: MaterialGpu::texture.
WEAVE_CONSTANT(int, kNoTexture, -1)

// std430, 80 bytes. What each kind reads:
//   flat         colorA.rgb
//   vertexColor  colorA.rgb * vertex colour
//   checker      colorA.rgb / colorB.rgb on squares of side params.x in uv units:
//                colour = (floor(u/s) + floor(v/s)) even ? colorA : colorB
//   zoneplate    mix(colorA.rgb, colorB.rgb, (1 + cos(pi |p - params.xy|^2 / params.z)) / 2)
//                at the sample's framebuffer position p (pixels)
//   texture      colorA (baseColorFactor, rgba) * texel * vertex colour; texture = slot in
//                sceneTextures or kNoTexture (white)
// Alpha is 1 except for texture materials; alphaMode/alphaCutoff decide coverage there.
struct MaterialGpu {
    vec4 colorA;
    vec4 colorB;
    vec4 params;
    uint kind;
    int texture;
    uint alphaMode;
    float alphaCutoff;
    uint lighting;
    uint pad0;
    uint pad1;
    uint pad2;
};

// std430, 16 bytes: scene::DrawRecord as the GPU sees it.
struct DrawGpu {
    uint firstIndex;
    uint indexCount;
    uint material; // index into materials[]
    uint object;   // the scene object ("instance id")
};

// Per-draw push constants of the forward passes, 64 bytes.
//   texelFromNdc       the viewport as a map from NDC to the target's texels: texel
//                      coordinate = ndc * xy + zw (texel (a, b) has its centre at a + 0.5, b + 0.5)
//   pixelScale         screen pixels per framebuffer texel in x, in y: grids Tw, Th
//                      (multiply hardware uv derivatives by 1/pixelScale), ssaa 1/sqrt(S)
//   cullExtent         layered (forward.geom): the target's extent in texels, whose texel centres
//                      are the layer's samples - the geometry shader drops a triangle from a layer
//                      where it can cover none of them; (0, 0): every triangle reaches every layer
//   draw               index into draws[] (gives material and object)
//   layerBase/Count    the layers of the sample buffer this draw writes (grids: all N;
//                      multipass: one)
//   shadingIterations  0 for cheap shading, kExpensiveShadingIterations for expensive
//   layerTable         first entry of this draw's layer transforms in the layer table: 0 for
//                      every static draw; a moving draw (motion blur) has its own N entries,
//                      layer k's transform at sample k's moment (forward/forward_interop.h)
struct DrawPush {
    vec4 texelFromNdc;
    vec2 pixelScale;
    vec2 cullExtent;
    uint draw;
    uint layerBase;
    uint layerCount;
    uint shadingIterations;
    uint layerTable;
    uint pad0;
    uint pad1;
    uint pad2;
};

WEAVE_GPU_END

#ifdef __cplusplus
static_assert(sizeof(weave::gpu::MaterialGpu) == 80, "std430: 5 x 16 bytes");
static_assert(sizeof(weave::gpu::DrawGpu) == 16, "std430: one uvec4");
static_assert(sizeof(weave::gpu::DrawPush) == 64, "push constants: 4 x 16 bytes");
#endif

#endif // WEAVE_SHADERS_COMMON_SCENE_INTEROP_H
