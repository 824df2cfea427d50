#version 460
#extension GL_GOOGLE_include_directive : require
// forward_msaa.frag with the scene's texture array (plans with textures).
#define WEAVE_SCENE_TEXTURES 1
#define WEAVE_FORWARD_INTERPOLATION sample
#include "forward/forward_shade.glsl"

vec2 sampleScreenPosition() {
    return floor(gl_FragCoord.xy) + gl_SamplePosition;
}
