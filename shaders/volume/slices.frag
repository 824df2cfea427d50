#version 460
#extension GL_GOOGLE_include_directive : require
// Texture-based slicing after Cabral et al. (volume_interop.h): the fragment of plane i is the
// point where this grid texel's viewing ray crosses the plane; it samples the 3D texture
// (trilinear), classifies the value with the transfer function and emits the opacity-corrected
// premultiplied colour of the ray's slab of length ds = d |dir| / |dir . forward|, blended
// back to front (ONE, ONE_MINUS_SRC_ALPHA). Points outside the box add nothing.
#include "volume/volume_interop.h"

layout(std140, set = 0, binding = kVolumeFrameBinding) uniform Frame { VolumeFrameGpu frame; };
layout(set = 0, binding = kVolumeTextureBinding) uniform sampler3D densities;
layout(std430, set = 0, binding = kVolumeTransferBinding) readonly buffer Transfer {
    TransferPointGpu points[];
};
layout(push_constant) uniform Push { VolumeGridPush grid; };

layout(location = 0) flat in uint plane;
layout(location = 0) out vec4 outColor;

// Piecewise linear, constant beyond the ends (TransferFunction::evaluate).
vec4 classify(float value) {
    const uint n = frame.counts.y;
    if (value <= points[0].value.x) return points[0].colorOpacity;
    for (uint i = 1u; i < n; ++i) {
        const float hi = points[i].value.x;
        if (value < hi) {
            const float lo = points[i - 1u].value.x;
            return mix(points[i - 1u].colorOpacity, points[i].colorOpacity, (value - lo) / (hi - lo));
        }
    }
    return points[n - 1u].colorOpacity;
}

void main() {
    const vec2 screen = grid.origin.xy + floor(gl_FragCoord.xy) * grid.origin.zw;
    const vec2 ndc = screen / frame.slicing.zw * 2.0 - 1.0;
    const vec4 a = frame.relFromNdc * vec4(ndc, 0.0, 1.0);
    const vec4 b = frame.relFromNdc * vec4(ndc, 0.5, 1.0);
    const vec3 origin = a.xyz / a.w;
    const vec3 dir = b.xyz / b.w - origin;
    const vec3 forward = frame.forward.xyz;
    const float along = dot(dir, forward);
    const float depth = frame.forward.w + (float(plane) + grid.slice.x) * frame.slicing.x;
    const vec3 p = origin + dir * ((depth - dot(origin, forward)) / along);
    const vec3 uvw = (frame.texFromRel * vec4(p, 1.0)).xyz;
    if (any(lessThan(uvw, vec3(0.0))) || any(greaterThan(uvw, vec3(1.0)))) {
        outColor = vec4(0.0);
        return;
    }
    const vec4 c = classify(texture(densities, uvw).r);
    const float ds = frame.slicing.x * length(dir) / abs(along);
    const float alpha = 1.0 - pow(1.0 - c.a, ds / frame.slicing.y);
    outColor = vec4(c.rgb * alpha, alpha);
}
