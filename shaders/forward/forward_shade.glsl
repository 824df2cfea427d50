// The forward passes' fragment shading, included by forward*.frag after they say how a
// fragment finds its sample's screen position (sampleScreenPosition()). Materials come
// from common/materials.glsl (set 0); the SurfacePoint's uv derivatives are per SCREEN
// pixel: the hardware's are per target texel, which spans DrawPush.pixelScale screen pixels.
// With WEAVE_FORWARD_SHADOWS (forward_shadowed*.frag: scenes with an area light), materials
// whose lighting is kLightingArea are lit by layer k's light point and shadowed by its
// shadow map (forward/shadow_interop.h; the formula is scene/light.hpp's).
#include "forward/forward_common.glsl"
#include "common/materials.glsl"

#ifdef WEAVE_FORWARD_SHADOWS
#define WEAVE_SHADOW_SET kShadowSet
#include "forward/shadow_common.glsl"
layout(set = kShadowSet, binding = kShadowMapBinding) uniform sampler2DArrayShadow shadowMaps;

// ambient + radiance max(N.L, 0) V at this fragment, V the shadow test against light point
// `layer`'s map. The fragment's world position comes from its window coordinates; the lookup
// moves it along the normal by a texel-sized offset (no acne on lit faces), and outside the
// light's frustum counts as lit. PCF-free: the softness comes from the samples' light points.
vec3 areaLightFactor(uint layer, vec3 normal) {
    const ShadowLayer s = shadowLayers[layer];
    const vec4 h = s.worldFromFragment * vec4(gl_FragCoord.xyz, 1.0);
    const vec3 world = h.xyz / h.w;
    const vec3 toLight = s.lightPosition.xyz - world;
    const float distance = length(toLight);
    const float len = length(normal);
    const vec3 n = len > 0.0 ? normal / len : vec3(0.0);
    const float cosine = len > 0.0 ? max(dot(n, toLight / distance), 0.0) : 1.0;
    float visible = 0.0;
    if (cosine > 0.0 && dot(toLight, s.lightNormal.xyz) < 0.0) {
        const vec4 clip = s.lightClipFromWorld * vec4(world + n * (s.lightPosition.w * distance), 1.0);
        const vec3 ndc = clip.xyz / clip.w;
        if (clip.w <= 0.0 || any(greaterThan(abs(ndc.xy), vec2(1.0))) || ndc.z < 0.0 || ndc.z > 1.0)
            visible = 1.0;
        else
            visible = texture(shadowMaps, vec4(ndc.xy * 0.5 + 0.5, float(layer), ndc.z));
    }
    return vec3(s.radiance.a) + s.radiance.rgb * (cosine * visible);
}
#endif

// msaa defines WEAVE_FORWARD_INTERPOLATION as `sample`: without it a per-sample invocation
// may interpolate its inputs at the pixel centre (lavapipe does), not at its sample.
#ifndef WEAVE_FORWARD_INTERPOLATION
#define WEAVE_FORWARD_INTERPOLATION
#endif
layout(location = 0) WEAVE_FORWARD_INTERPOLATION in vec2 inUv;
layout(location = 1) WEAVE_FORWARD_INTERPOLATION in vec4 inColor;
layout(location = 2) WEAVE_FORWARD_INTERPOLATION in vec3 inNormal;
layout(location = 3) flat in uint inLayer;

layout(location = 0) out vec4 outColor;

vec2 sampleScreenPosition();

void main() {
    const uint material = draws[push.draw].material;
    SurfacePoint p;
    p.uv = inUv;
    p.duvdx = dFdx(p.uv) / push.pixelScale.x;
    p.duvdy = dFdy(p.uv) / push.pixelScale.y;
    p.color = inColor;
    p.normal = inNormal; // materials.glsl normalises (zero = no normal)
    p.screen = sampleScreenPosition();
    if (alphaMasked(material, p))
        discard;
    vec4 c = evaluateMaterial(material, p);
#ifdef WEAVE_FORWARD_SHADOWS
    if (sceneMaterials[material].lighting == kLightingArea)
        c.rgb *= areaLightFactor(inLayer, p.normal);
#endif
    if (push.shadingIterations > 0u)
        c = shadingWork(c, push.shadingIterations);
    outColor = vec4(c.rgb, 1.0); // every drawn sample is opaque (masked ones are discarded)
}
