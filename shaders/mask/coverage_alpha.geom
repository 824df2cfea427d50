#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
// Coverage pass geometry stage that passes the corners' uv and colour on for the alpha test.
#define WEAVE_MASK_ALPHA_TEST 1
#include "mask/coverage_geom.glsl"
