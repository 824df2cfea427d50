#version 460
#extension GL_GOOGLE_include_directive : require
// forward_shadowed.frag with the scene's texture array (plans with textures).
#define WEAVE_SCENE_TEXTURES 1
#define WEAVE_FORWARD_SHADOWS 1
#include "forward/forward_shade.glsl"

vec2 sampleScreenPosition() {
    return (gl_FragCoord.xy - 0.5) * push.pixelScale.xy + forwardLayers[inLayer].screenOrigin.xy;
}
