#version 460
#extension GL_GOOGLE_include_directive : require
// Shade pass for plans without textures.
#include "mask/shade_body.glsl"
