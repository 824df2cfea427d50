#version 460
#extension GL_GOOGLE_include_directive : require
// Shade pass that also resolves (the plan's in-shade resolve), for plans without textures.
#define WEAVE_MASK_RESOLVE 1
#include "mask/shade_body.glsl"
