#version 460
#extension GL_GOOGLE_include_directive : require
// Coverage pass vertex stage for plans without alpha-masked materials.
#include "mask/coverage_vert.glsl"
