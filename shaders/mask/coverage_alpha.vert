#version 460
#extension GL_GOOGLE_include_directive : require
// Coverage pass vertex stage with the corners' uv and colour for the alpha test.
#define WEAVE_MASK_ALPHA_TEST 1
#include "mask/coverage_vert.glsl"
