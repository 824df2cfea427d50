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
layout(binding = kTemporalStateBinding, rgba32f) uniform image2DArray stateImage;
layout(binding = kTemporalRingBinding, rgba32f) uniform image2DArray ringImage;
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
    const vec4 nan = vec4(uintBitsToFloat(0x7fc00000u));

    const vec4 value = imageLoad(frameImage, p);
    const bool accepted = allFinite(value);
    if (!accepted) atomicAdd(counters.rejectedPixels, 1u);
    const vec4 x = clamp(value, vec4(-kTemporalMaxMagnitude), vec4(kTemporalMaxMagnitude));

    if (push.mode == kTemporalModeNone) {
        imageStore(outputImage, p, accepted ? x : vec4(0.0));
        return;
    }

    vec4 sum = imageLoad(stateImage, ivec3(p, 0));
    vec4 compensation = imageLoad(stateImage, ivec3(p, 1));
    float count = imageLoad(stateImage, ivec3(p, 2)).x;
    if (push.reset != 0u) {
        sum = vec4(0.0);
        compensation = vec4(0.0);
        count = 0.0;
        if (push.mode == kTemporalModeMean)
            for (uint i = 0u; i < push.window; ++i) imageStore(ringImage, ivec3(p, int(i)), nan);
    }
    vec4 result = vec4(0.0);
    if (push.mode == kTemporalModeMean) {
        const ivec3 slot = ivec3(p, int(push.slot));
        const vec4 old = imageLoad(ringImage, slot);
        if (allFinite(old)) {
            precise vec4 term = -(old * push.invWindow);
            compensatedAdd(sum, compensation, term);
            count -= 1.0;
        }
        if (accepted) {
            imageStore(ringImage, slot, x);
            precise vec4 term = x * push.invWindow;
            compensatedAdd(sum, compensation, term);
            count += 1.0;
        } else {
            imageStore(ringImage, slot, nan);
        }
        if (push.renormalise != 0u) {
            sum = vec4(0.0);
            compensation = vec4(0.0);
            count = 0.0;
            for (uint i = 0u; i < push.window; ++i) {
                const vec4 v = imageLoad(ringImage, ivec3(p, int(i)));
                if (!allFinite(v)) continue;
                precise vec4 term = v * push.invWindow;
                compensatedAdd(sum, compensation, term);
                count += 1.0;
            }
        }
        if (count <= 0.0) {
            sum = vec4(0.0);
            compensation = vec4(0.0);
        } else {
            const float scale = float(push.window) / count;
            result = (sum + compensation) * scale;
        }
    } else { // kTemporalModeEma
        if (accepted) {
            count = min(count + 1.0, push.emaCap);
            const float w = max(push.alpha, 1.0 / count);
            precise vec4 term = w * (x - (sum + compensation));
            compensatedAdd(sum, compensation, term);
        }
        if (count > 0.0) result = sum + compensation;
    }
    imageStore(stateImage, ivec3(p, 0), sum);
    imageStore(stateImage, ivec3(p, 1), compensation);
    imageStore(stateImage, ivec3(p, 2), vec4(count, 0.0, 0.0, 0.0));
    imageStore(outputImage, p, result);
}
