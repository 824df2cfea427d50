#version 460
#extension GL_GOOGLE_include_directive : require
// Visibility pass fragment stage for scenes without alpha-masked materials.
#include "mask/visibility_body.glsl"
