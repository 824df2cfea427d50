#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
// Coverage pass geometry stage for plans without alpha-masked materials.
#include "mask/coverage_geom.glsl"
