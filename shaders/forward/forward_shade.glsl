// The forward passes' fragment shading, included by forward*.frag after they say how a
// fragment finds its sample's screen position (sampleScreenPosition()). Materials come
// from common/materials.glsl (set 0); the SurfacePoint's uv derivatives are per SCREEN
// pixel: the hardware's are per target texel, which spans DrawPush.pixelScale screen pixels.
#include "forward/forward_common.glsl"
#include "common/materials.glsl"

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
    if (push.shadingIterations > 0u)
        c = shadingWork(c, push.shadingIterations);
    outColor = vec4(c.rgb, 1.0); // every drawn sample is opaque (masked ones are discarded)
}
