#version 460
#extension GL_GOOGLE_include_directive : require
// Coverage pass fragment stage with the alpha test, textured plans.
#define WEAVE_SCENE_TEXTURES 1
#define WEAVE_MASK_ALPHA_TEST 1
#include "mask/coverage_body.glsl"
