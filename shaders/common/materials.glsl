// Material evaluation, the same in every shader that shades scene samples (forward fragment
// shaders, mask's compute shading), so that backends differ only in where samples lie.
//
// Include after common/scene_interop.h is reachable (this file includes it). Declares the
// materials buffer (set 0, kSceneMaterialsBinding) and, when WEAVE_SCENE_TEXTURES is defined
// before the include, the texture array (kSceneTexturesBinding). Without WEAVE_SCENE_TEXTURES
// a texture material is its factor times the vertex colour (the plan has no texture images).
//
//   SurfacePoint  uv           the surface's uv at the sample
//                 duvdx/duvdy  d(uv)/d(screen x), d(uv)/d(screen y), per SCREEN pixel
//                              (forward grids scale hardware derivatives: a grid texel is
//                              Tw x Th screen pixels; mask computes them analytically)
//                 color        interpolated linear vertex colour (RGBA)
//                 normal       world-space normal (need not be unit length; zero = none)
//                 screen       the sample's framebuffer position, pixels (the zone plate is
//                              evaluated there, DESIGN.md / scene.hpp)
//   evaluateMaterial(m, p)  linear RGBA; alpha is 1 except for texture materials
//   evaluateMaterialOf(material, p)  the same, from the loaded MaterialGpu
//   alphaMasked(m, p)       true where an alpha-mask material does not cover the sample
//   shadingWork(c, n)       n iterations of dependent ALU work that leave c's value as it is
//
// Lighting (MaterialGpu::lighting, chosen by the C++ side): unlit, or for glTF texture
// materials under a perspective camera colour * (kAmbient + (1 - kAmbient) max(N.L, 0)),
// L = kLightDirection. Alpha is never lit.
#ifndef WEAVE_SHADERS_COMMON_MATERIALS_GLSL
#define WEAVE_SHADERS_COMMON_MATERIALS_GLSL

#include "common/scene_interop.h"

struct SurfacePoint {
    vec2 uv;
    vec2 duvdx;
    vec2 duvdy;
    vec4 color;
    vec3 normal;
    vec2 screen;
};

layout(std430, set = 0, binding = kSceneMaterialsBinding) readonly buffer SceneMaterials {
    MaterialGpu sceneMaterials[];
};

// The material kinds the scene has (kSceneMaterialKindsSpecId; all unless the pipeline says):
// llvmpipe executes every branch of evaluateMaterialOf, so the kinds no material has are
// folded away where a pipeline specialises this.
layout(constant_id = kSceneMaterialKindsSpecId) const uint kSceneMaterialKinds = 0xffffffffu;
bool sceneHasKind(uint kind) { return (kSceneMaterialKinds & (1u << kind)) != 0u; }

const vec3 kLightDirection = vec3(0.4, 0.8, 0.45) / length(vec3(0.4, 0.8, 0.45));
const float kPi = 3.14159265358979;

#ifdef WEAVE_SCENE_TEXTURES
layout(constant_id = kSceneTextureCountSpecId) const uint kSceneTextureSlots = 1u;
layout(set = 0, binding = kSceneTexturesBinding) uniform sampler2D sceneTextures[kMaxSceneTextures];

// Constant indices only (see scene_interop.h): one case per element, and none beyond the
// scene's real slots (kSceneTextureSlots folds the rest away: llvmpipe would otherwise
// sample every case for every evaluation, as it executes both sides of every branch).
vec4 sampleSceneTexture(int slot, SurfacePoint p) {
#define WEAVE_TEXTURE_CASE(i) \
    case i: \
        if (i < kSceneTextureSlots) return textureGrad(sceneTextures[i], p.uv, p.duvdx, p.duvdy); \
        break;
    switch (slot) {
        WEAVE_TEXTURE_CASE(0) WEAVE_TEXTURE_CASE(1) WEAVE_TEXTURE_CASE(2) WEAVE_TEXTURE_CASE(3)
        WEAVE_TEXTURE_CASE(4) WEAVE_TEXTURE_CASE(5) WEAVE_TEXTURE_CASE(6) WEAVE_TEXTURE_CASE(7)
        WEAVE_TEXTURE_CASE(8) WEAVE_TEXTURE_CASE(9) WEAVE_TEXTURE_CASE(10) WEAVE_TEXTURE_CASE(11)
        WEAVE_TEXTURE_CASE(12) WEAVE_TEXTURE_CASE(13) WEAVE_TEXTURE_CASE(14) WEAVE_TEXTURE_CASE(15)
    }
#undef WEAVE_TEXTURE_CASE
    return vec4(1.0);
}
#else
vec4 sampleSceneTexture(int slot, SurfacePoint p) { return vec4(1.0); }
#endif

// factor * texel * vertex colour of a texture material (RGBA, unlit).
vec4 textureMaterialColor(MaterialGpu m, SurfacePoint p) {
    vec4 texel = m.texture == kNoTexture ? vec4(1.0) : sampleSceneTexture(m.texture, p);
    return m.colorA * texel * p.color;
}

// The material's colour at p, from the material itself (a caller that shades many samples of
// one triangle loads it once: llvmpipe loads a storage buffer lane by lane).
vec4 evaluateMaterialOf(MaterialGpu m, SurfacePoint p) {
    vec4 c = vec4(m.colorA.rgb, 1.0);
    if (sceneHasKind(kMaterialVertexColor) && m.kind == kMaterialVertexColor) {
        c = vec4(m.colorA.rgb * p.color.rgb, 1.0);
    } else if (sceneHasKind(kMaterialChecker) && m.kind == kMaterialChecker) {
        ivec2 square = ivec2(floor(p.uv / m.params.x));
        c = ((square.x + square.y) & 1) == 0 ? vec4(m.colorA.rgb, 1.0) : vec4(m.colorB.rgb, 1.0);
    } else if (sceneHasKind(kMaterialZonePlate) && m.kind == kMaterialZonePlate) {
        vec2 d = p.screen - m.params.xy;
        float phase = dot(d, d) / m.params.z; // in units of pi; reduced mod 2 for precision
        phase -= 2.0 * floor(0.5 * phase);
        float intensity = 0.5 + 0.5 * cos(kPi * phase);
        c = vec4(mix(m.colorA.rgb, m.colorB.rgb, intensity), 1.0);
    } else if (sceneHasKind(kMaterialTexture) && m.kind == kMaterialTexture) {
        c = textureMaterialColor(m, p);
    }
    if (m.lighting == kLightingLambert) {
        float len = length(p.normal);
        float nl = len > 0.0 ? max(dot(p.normal / len, kLightDirection), 0.0) : 1.0;
        c.rgb *= kAmbient + (1.0 - kAmbient) * nl;
    }
    return c;
}

vec4 evaluateMaterial(uint material, SurfacePoint p) {
    return evaluateMaterialOf(sceneMaterials[material], p);
}

bool alphaMasked(uint material, SurfacePoint p) {
    MaterialGpu m = sceneMaterials[material];
    if (m.kind != kMaterialTexture || m.alphaMode != kAlphaMask) return false;
    return textureMaterialColor(m, p).a < m.alphaCutoff;
}

// Expensive shading: a chain of dependent sin/cos the compiler cannot fold (it starts from c
// and runs a run-time number of times). Its bounded result (|x| <= 2.7) enters c only as
// x * 1e-30, and only into channels with |c| >= 1e-20, whose half ulp (>= 4e-28) that never
// reaches, so every channel keeps its value exactly; channels below 1e-20 get x * 0.
vec4 shadingWork(vec4 c, uint iterations) {
    float x = c.r + 0.5 * c.g + 0.25 * c.b + 0.125;
    for (uint i = 0u; i < iterations; ++i) x = 1.7 * sin(x) + cos(0.9 * x);
    return c + vec4(x * 1e-30) * step(vec4(1e-20), abs(c));
}

#endif // WEAVE_SHADERS_COMMON_MATERIALS_GLSL
