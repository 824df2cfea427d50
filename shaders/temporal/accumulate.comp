#version 460
// The temporal resolve on the GPU (render::GpuTemporal): one invocation per pixel adds the
// frame to its history and writes the accumulated image. Step for step the CPU reference,
// temporal::TemporalHistory::accumulate (weave/temporal/history.hpp; the rules are in
// weave/temporal/temporal.hpp); `precise` keeps the compensated sums as written.
#extension GL_GOOGLE_include_directive : require

#include "temporal/temporal_interop.h"

layout(local_size_x = kTemporalGroupSize, local_size_y = kTemporalGroupSize) in;

layout(binding = kTemporalInputBinding, rgba32f) uniform readonly image2D frameImage;
layout(binding = kTemporalOutputBinding, rgba32f) uniform writeonly image2D outputImage;
layout(std430, binding = kTemporalStateBinding) buffer State {
    TemporalPixelState state[];
};
layout(std430, binding = kTemporalRingBinding) buffer Ring {
    vec4 ring[];
};
layout(std430, binding = kTemporalCounterBinding) buffer Counters {
    TemporalCountersGpu counters;
};
layout(push_constant) uniform Push {
    TemporalPush push;
};

bool allFinite(vec4 v) {
    return !any(isnan(v)) && !any(isinf(v));
}

// Neumaier (temporal::compensatedAdd), per channel.
void compensatedAdd(inout vec4 sum, inout vec4 compensation, vec4 term) {
    precise vec4 t = sum + term;
    precise vec4 big = (sum - t) + term;
    precise vec4 small = (term - t) + sum;
    precise vec4 c = compensation + mix(small, big, greaterThanEqual(abs(sum), abs(term)));
    compensation = c;
    sum = t;
}

void main() {
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= push.size.x || p.y >= push.size.y) return;
    const uint pixels = uint(push.size.x) * uint(push.size.y);
    const uint index = uint(p.y) * uint(push.size.x) + uint(p.x);
    const vec4 nan = vec4(uintBitsToFloat(0x7fc00000u));

    const vec4 value = imageLoad(frameImage, p);
    const bool accepted = allFinite(value);
    if (!accepted) atomicAdd(counters.rejectedPixels, 1u);
    const vec4 x = clamp(value, vec4(-kTemporalMaxMagnitude), vec4(kTemporalMaxMagnitude));

    if (push.mode == kTemporalModeNone) {
        imageStore(outputImage, p, accepted ? x : vec4(0.0));
        return;
    }

    TemporalPixelState s = state[index];
    if (push.reset != 0u) {
        s.sum = vec4(0.0);
        s.compensation = vec4(0.0);
        s.count = vec4(0.0);
        if (push.mode == kTemporalModeMean)
            for (uint i = 0u; i < push.window; ++i) ring[i * pixels + index] = nan;
    }
    vec4 result = vec4(0.0);
    if (push.mode == kTemporalModeMean) {
        const uint slotIndex = push.slot * pixels + index;
        const vec4 old = ring[slotIndex];
        if (allFinite(old)) {
            precise vec4 term = -(old * push.invWindow);
            compensatedAdd(s.sum, s.compensation, term);
            s.count.x -= 1.0;
        }
        if (accepted) {
            ring[slotIndex] = x;
            precise vec4 term = x * push.invWindow;
            compensatedAdd(s.sum, s.compensation, term);
            s.count.x += 1.0;
        } else {
            ring[slotIndex] = nan;
        }
        if (push.renormalise != 0u) {
            s.sum = vec4(0.0);
            s.compensation = vec4(0.0);
            s.count.x = 0.0;
            for (uint i = 0u; i < push.window; ++i) {
                const vec4 v = ring[i * pixels + index];
                if (!allFinite(v)) continue;
                precise vec4 term = v * push.invWindow;
                compensatedAdd(s.sum, s.compensation, term);
                s.count.x += 1.0;
            }
        }
        if (s.count.x <= 0.0) {
            s.sum = vec4(0.0);
            s.compensation = vec4(0.0);
        } else {
            const float scale = float(push.window) / s.count.x;
            result = (s.sum + s.compensation) * scale;
        }
    } else { // kTemporalModeEma
        if (accepted) {
            s.count.x = min(s.count.x + 1.0, push.emaCap);
            const float w = max(push.alpha, 1.0 / s.count.x);
            precise vec4 term = w * (x - (s.sum + s.compensation));
            compensatedAdd(s.sum, s.compensation, term);
        }
        if (s.count.x > 0.0) result = s.sum + s.compensation;
    }
    state[index] = s;
    imageStore(outputImage, p, result);
}
