#version 460
// Test shader: writes a known pattern into a storage buffer and a storage image
// (tests/vk/test_compute.cpp checks every value).
#extension GL_GOOGLE_include_directive : require

#include "test/fill.h"
#include "test/fill_pattern.glsl"

layout(local_size_x = kFillGroupSize, local_size_y = kFillGroupSize) in;

layout(binding = kFillBufferBinding, std430) writeonly buffer Values {
    uint values[];
};
layout(binding = kFillImageBinding, rgba32ui) writeonly uniform uimage2D image;

layout(push_constant) uniform Push {
    FillPushConstants pc;
};

void main() {
    uvec2 texel = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(texel, pc.size))) return;
    uint value = fillValue(texel, pc.seed);
    values[texel.y * pc.size.x + texel.x] = value;
    imageStore(image, ivec2(texel), uvec4(value, value + 1u, value + 2u, value + 3u));
}
