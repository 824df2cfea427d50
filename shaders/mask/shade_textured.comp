#version 460
#extension GL_GOOGLE_include_directive : require
// Shade pass for textured plans (the scene texture array compiled in).
#define WEAVE_SCENE_TEXTURES 1
#include "mask/shade_body.glsl"
