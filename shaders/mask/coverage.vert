#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_samplerless_texture_functions : require
// Coverage pass, vertex stage: places each triangle's conservative polygon, which setup.comp
// made (mask/coverage_setup.glsl), as a fan of 5 triangles, so that every pixel that may own
// a covered sample gets one fragment (coverage_body.glsl), which then tests its mask's
// samples (DESIGN.md section 2). A non-indexed draw of 15 vertices per triangle: vertex v is
// corner v % 3 of fan triangle (v / 3) % 5 of triangle v / 15 (mask_interop.h). It culls by
// the draw's mode (the set-up records Vulkan's facing of the snapped triangle); fan
// triangles beyond the polygon's corners, and culled or empty triangles, are placed outside
// the clip volume, where the rasteriser drops them.
#include "mask/mask_interop.h"

layout(push_constant) uniform MaskCoveragePushBlock { MaskCoveragePush pc; };

// R32G32B32A32_UINT: the coverage set-up, kMaskCoverageSetupTexels per triangle.
layout(set = 0, binding = kMaskCoverageSetupBinding) uniform utextureBuffer coverageSetup;

layout(location = 0) flat out uint outTriangle;

bool culled(uint flags) {
    uint face = (flags & kCoverageFront) != 0u ? 1u : 2u; // VK_CULL_MODE_FRONT_BIT, _BACK_BIT
    return (pc.draw.y & face) != 0u;
}

void main() {
    uint v = uint(gl_VertexIndex);
    uint t = v / kMaskCoverageVertices;
    uint fan = (v % kMaskCoverageVertices) / 3u;
    uint corner = v % 3u;
    int base = int(t * kMaskCoverageSetupTexels);
    uvec4 info = texelFetch(coverageSetup, base + 2); // (flags, -, -, polygon corners)
    outTriangle = t;
    if ((info.x & kCoverageDrawn) == 0u || culled(info.x) || fan + 2u >= info.w) {
        gl_Position = vec4(-2.0, -2.0, 0.5, 1.0);
        return;
    }
    uint i = corner == 0u ? 0u : fan + corner;
    uvec4 pair = texelFetch(coverageSetup, base + int(kMaskCoveragePolygonTexel + i / 2u));
    vec2 p = uintBitsToFloat((i & 1u) == 0u ? pair.xy : pair.zw);
    gl_Position = vec4(p / pc.screen.xy * 2.0 - 1.0, 0.5, 1.0);
}
