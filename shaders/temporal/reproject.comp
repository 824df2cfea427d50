#version 460
// The temporal resolve under a moving camera (render::GpuReprojection): one invocation per
// pixel finds where the surface it sees was in the previous frame (this frame's depth and the
// two cameras' matrices), fetches the previous history there (bilinear), rejects it off the
// previous frame or where the previous frame saw another surface (its stored world position
// too far from this one), clamps it to this frame's 3x3 neighbourhood (min / max per channel)
// and blends this frame in with the ema weight w = max(alpha, 1 / n).
#extension GL_GOOGLE_include_directive : require

#include "temporal/reproject_interop.h"
#include "temporal/temporal_interop.h"

layout(local_size_x = kReprojectGroupSize, local_size_y = kReprojectGroupSize) in;

layout(binding = kReprojectFrameBinding, rgba32f) uniform readonly image2D frameImage;
layout(binding = kReprojectDepthBinding) uniform sampler2D depthImage;
layout(binding = kReprojectHistoryBinding, rgba32f) uniform readonly image2D historyImage;
layout(binding = kReprojectHistoryStateBinding, rgba32f) uniform readonly image2D historyState;
layout(binding = kReprojectOutputBinding, rgba32f) uniform writeonly image2D outputImage;
layout(binding = kReprojectOutputStateBinding, rgba32f) uniform writeonly image2D outputState;
layout(std140, binding = kReprojectUniformBinding) uniform Uniforms {
    ReprojectUniforms u;
};
layout(std430, binding = kReprojectCounterBinding) buffer Counters {
    ReprojectCountersGpu counters;
};

bool allFinite(vec4 v) {
    return !any(isnan(v)) && !any(isinf(v));
}


void main() {
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= u.size.x || p.y >= u.size.y) return;

    const vec4 value = imageLoad(frameImage, p);
    const bool accepted = allFinite(value);
    if (!accepted) atomicAdd(counters.nonFinite, 1u);
    const vec4 x = clamp(value, vec4(-kTemporalMaxMagnitude), vec4(kTemporalMaxMagnitude));

    // The surface this pixel's centre sees, in this frame's camera-relative world.
    const float depth = texelFetch(depthImage, p, 0).r;
    const vec2 ndc = (vec2(p) + 0.5) / vec2(u.size) * 2.0 - 1.0;
    const vec4 worldH = u.worldFromNdc * vec4(ndc, depth, 1.0);
    const vec3 world = worldH.xyz / worldH.w;

    bool valid = u.reset == 0u;
    vec4 history = vec4(0.0);
    float count = 0.0;
    if (valid) {
        const vec4 clip = u.previousClipFromWorld * vec4(world, 1.0);
        const vec2 screen = (clip.xy / clip.w + 1.0) * 0.5 * vec2(u.size);
        if (clip.w <= 0.0 || any(lessThan(screen, vec2(0.0))) ||
            any(greaterThanEqual(screen, vec2(u.size)))) {
            valid = false;
            atomicAdd(counters.offScreen, 1u);
        } else {
            // Bilinear between the four texel centres around the position (edges repeat),
            // over the taps that saw this surface: a tap whose stored world position lies
            // farther than the tolerance from this pixel's is left out and the weights of the
            // rest renormalised; none left is a disocclusion. The count is that of the
            // heaviest tap kept.
            const vec2 q = screen - 0.5;
            const ivec2 i0 = ivec2(floor(q));
            const vec2 f = q - vec2(i0);
            const ivec2 hi = u.size - 1;
            const float limit = u.positionTolerance * max(length(world - u.eye.xyz), 1.0);
            float weightSum = 0.0, heaviest = -1.0;
            for (int t = 0; t < 4; ++t) {
                const ivec2 o = ivec2(t & 1, t >> 1);
                const ivec2 tap = clamp(i0 + o, ivec2(0), hi);
                const float weight = (o.x == 1 ? f.x : 1.0 - f.x) * (o.y == 1 ? f.y : 1.0 - f.y);
                const vec4 state = imageLoad(historyState, tap);
                if (state.w <= 0.0 ||
                    length(state.xyz + u.previousOriginShift.xyz - world) > limit)
                    continue;
                history += weight * imageLoad(historyImage, tap);
                weightSum += weight;
                if (weight > heaviest) {
                    heaviest = weight;
                    count = state.w;
                }
            }
            if (heaviest < 0.0) {
                valid = false;
                atomicAdd(counters.disoccluded, 1u);
            } else if (weightSum > 0.0) {
                history /= weightSum;
            } else { // only taps of weight 0 (the position on a texel centre's row or column)
                valid = false;
                atomicAdd(counters.disoccluded, 1u);
            }
        }
    }
    if (valid && u.clampHistory != 0u) {
        // The finite neighbours only (edges repeat); none finite: nothing to clamp to.
        vec4 lo = vec4(kTemporalMaxMagnitude), hi = vec4(-kTemporalMaxMagnitude);
        bool found = false;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const vec4 v = imageLoad(frameImage, clamp(p + ivec2(dx, dy), ivec2(0), u.size - 1));
                if (!allFinite(v)) continue;
                const vec4 c = clamp(v, vec4(-kTemporalMaxMagnitude), vec4(kTemporalMaxMagnitude));
                lo = min(lo, c);
                hi = max(hi, c);
                found = true;
            }
        if (found) {
            const vec4 clamped = clamp(history, lo, hi);
            if (clamped != history) atomicAdd(counters.clamped, 1u);
            history = clamped;
        }
    }

    vec4 result = valid ? history : vec4(0.0);
    float n = valid ? count : 0.0;
    if (accepted) {
        n = min(n + 1.0, u.emaCap);
        const float w = max(u.alpha, 1.0 / n);
        result = valid ? history + w * (x - history) : x;
    }
    imageStore(outputImage, p, result);
    imageStore(outputState, p, vec4(world, n));
}
