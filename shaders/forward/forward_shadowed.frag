#version 460
#extension GL_GOOGLE_include_directive : require
// forward.frag for scenes with an area light (grids, multipass): layer k is lit by light
// point k and shadowed by its shadow map (forward_shade.glsl, WEAVE_FORWARD_SHADOWS).
#define WEAVE_FORWARD_SHADOWS 1
#include "forward/forward_shade.glsl"

vec2 sampleScreenPosition() {
    return (gl_FragCoord.xy - 0.5) * push.pixelScale.xy + forwardLayers[inLayer].screenOrigin.xy;
}
