#version 460
#extension GL_GOOGLE_include_directive : require
// The ssaa backend's resolve: each output pixel is the box average of its factor.x x
// factor.y supersampled texels (DESIGN.md section 2, `ssaa`), accumulated in fp32.
#include "forward/forward_interop.h"

layout(local_size_x = kDownsampleGroupSize, local_size_y = kDownsampleGroupSize) in;

layout(set = 0, binding = kDownsampleSourceBinding, rgba32f) uniform readonly image2D source;
layout(set = 0, binding = kDownsampleTargetBinding, rgba32f) uniform writeonly image2D target;

layout(push_constant) uniform Push {
    uvec2 factor;
    uvec2 size;
} push;

void main() {
    const uvec2 pixel = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(pixel, push.size)))
        return;
    vec4 sum = vec4(0.0);
    for (uint j = 0u; j < push.factor.y; ++j)
        for (uint i = 0u; i < push.factor.x; ++i)
            sum += imageLoad(source, ivec2(pixel * push.factor + uvec2(i, j)));
    imageStore(target, ivec2(pixel), sum / float(push.factor.x * push.factor.y));
}
