#version 460
#extension GL_GOOGLE_include_directive : require
// grids, multipass, ssaa: one sample per target texel, at its centre; the layer table says
// where texel (0, 0)'s sample lies on screen and pixelScale how far apart they are.
#include "forward/forward_shade.glsl"

vec2 sampleScreenPosition() {
    return (gl_FragCoord.xy - 0.5) * push.pixelScale.xy + forwardLayers[inLayer].screenOrigin.xy;
}
