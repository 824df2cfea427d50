// Visibility pass, fragment stage (included by visibility.frag and visibility_alpha.frag):
// writes (triangle + 1, packUnorm2x16(b1, b2)) for the lattice candidate at this texel's
// centre; depth is the fixed-function test. With WEAVE_MASK_ALPHA_TEST the material's alpha
// mask is evaluated (uv derivatives per lattice texel scaled to screen pixels by K) and
// masked-out candidates are discarded; no colour is evaluated here.
#include "mask/mask_scene.glsl"
#ifdef WEAVE_MASK_ALPHA_TEST
#include "common/materials.glsl"
#endif

layout(push_constant) uniform MaskVisibilityPushBlock { MaskVisibilityPush pc; };

layout(location = 0) in vec2 inBarycentric;
layout(location = 1) flat in uint inTriangle;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inColor;

layout(location = 0) out uvec2 outVisibility;

void main() {
#ifdef WEAVE_MASK_ALPHA_TEST
    SurfacePoint p;
    p.uv = inUv;
    p.duvdx = dFdx(inUv) * pc.screen.w;
    p.duvdy = dFdy(inUv) * pc.screen.w;
    p.color = inColor;
    p.normal = vec3(0.0, 0.0, 1.0);
    p.screen = (gl_FragCoord.xy - 0.5) / pc.screen.w + pc.bandOrigin;
    if (alphaMasked(pc.material, p))
        discard;
#endif
    outVisibility = uvec2(inTriangle + 1u, packUnorm2x16(inBarycentric));
}
