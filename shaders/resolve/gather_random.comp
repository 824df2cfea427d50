#version 460
// The resolve of the random scheme: one invocation per pixel, 8x8 per workgroup. Pixel (x, y)
// walks the neighbour pixels q within `reach` (rows ascending, then columns, then samples),
// recomputes each sample's lattice point from the hash (resolve/random_interop.h), weighs it
// with the filter evaluated here, and applies exactly the rules of resolve::resolveRandom
// (resolve/random_pattern.hpp): the full list's S < P/4 drops negative weights; on-screen
// samples only, non-finite ones dropped and counted by their own pixel, 1e36 clamp, HDR
// weights, S >= P/4 or the positive-only mean, empty pixels 0 and counted, output >= 0.
#extension GL_GOOGLE_include_directive : require

#include "resolve/random_interop.h"
#include "resolve/resolve_interop.h"
#include "resolve/resolve_rules.glsl"

layout(local_size_x = kRandomGroupSize, local_size_y = kRandomGroupSize) in;

layout(binding = kRandomSamplesBinding, rgba32f) uniform readonly image2DArray samples;
layout(binding = kRandomOutputBinding, rgba32f) uniform writeonly image2D outputImage;
layout(std430, binding = kRandomCountersBinding) buffer Counters {
    ResolveCountersGpu counters;
};
layout(push_constant) uniform Push {
    RandomResolvePush pc;
};

// resolve::Filter::profile in fp32 (filter.hpp), constants as there.
float profile(float d) {
    float x = abs(d);
    switch (pc.filterKind) {
    case 1u: // tent
        return x < 1.0 ? 1.0 - x : 0.0;
    case 2u: { // gaussian, sigma 0.5, radius 1.5, tail subtracted
        if (x >= 1.5) return 0.0;
        float tail = exp(-4.5);
        return (exp(-2.0 * x * x) - tail) / (1.0 - tail);
    }
    case 3u: { // mitchell, B = C = 1/3
        const float B = 1.0 / 3.0, C = 1.0 / 3.0;
        if (x < 1.0)
            return ((12.0 - 9.0 * B - 6.0 * C) * x * x * x + (-18.0 + 12.0 * B + 6.0 * C) * x * x +
                    (6.0 - 2.0 * B)) / 6.0;
        if (x < 2.0)
            return ((-B - 6.0 * C) * x * x * x + (6.0 * B + 30.0 * C) * x * x +
                    (-12.0 * B - 48.0 * C) * x + (8.0 * B + 24.0 * C)) / 6.0;
        return 0.0;
    }
    case 4u: { // lanczos3: exactly 0 at non-zero integers
        if (x >= 3.0 || (x != 0.0 && x == floor(x))) return 0.0;
        if (x == 0.0) return 1.0;
        const float pi = 3.14159265358979;
        return sin(pi * x) / (pi * x) * (sin(pi * x / 3.0) / (pi * x / 3.0));
    }
    }
    return 0.0;
}

// Filter::axisWeight: box is pixel membership; the others the profile at the offset.
float axisWeight(int pixels, float frac) {
    if (pc.filterKind == 0u) return pixels == 0 ? 1.0 : 0.0;
    return profile(float(pixels) + (frac - 0.5));
}

void main() {
    ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(pixel, pc.size))) return;
    uint spp = pc.pattern.x, strataX = pc.pattern.y, strataY = pc.pattern.z, K = pc.pattern.w;
    float invK = 1.0 / float(K);
    int reach = int(pc.reach);

    float fullSigned = 0.0, fullPositive = 0.0;
    ResolveSum sum = resolveStart();
    uint nonFiniteHere = 0u;
    for (int dy = -reach; dy <= reach; ++dy) {
        for (int dx = -reach; dx <= reach; ++dx) {
            ivec2 q = pixel + ivec2(dx, dy);
            bool onScreen = all(greaterThanEqual(q, ivec2(0))) && all(lessThan(q, pc.size));
            for (uint s = 0u; s < spp; ++s) {
                uint h = randomHash(uint(q.x), uint(q.y), s, pc.seed);
                uint i = randomLatticeCoord(s % strataX, strataX, K, h & 0xffffu);
                uint j = randomLatticeCoord(s / strataX, strataY, K, h >> 16u);
                float base = axisWeight(dx, float(i) * invK) * axisWeight(dy, float(j) * invK);
                fullSigned += base;
                if (base > 0.0) fullPositive += base;
                if (!onScreen) continue;
                vec4 c = imageLoad(samples, ivec3(q, int(s)));
                if (resolveNonFinite(c)) {
                    if (dx == 0 && dy == 0) ++nonFiniteHere;
                    continue;
                }
                resolveAdd(sum, c, base, pc.hdrRobust != 0u);
            }
        }
    }

    vec4 result = vec4(0.0);
    if (resolveEmpty(sum))
        atomicAdd(counters.emptyPixels, 1u);
    else
        result = resolveResult(sum, fullSigned < kResolveMinSignedFraction * fullPositive);
    if (nonFiniteHere > 0u) atomicAdd(counters.nonFiniteSamples, nonFiniteHere);
    imageStore(outputImage, pixel, result);
}
