#version 460
#extension GL_GOOGLE_include_directive : require
// grids: replicates each triangle to the layers [layerBase, layerBase + layerCount) by a
// loop (measured fastest on llvmpipe, DESIGN.md section 2), each through its layer's
// clip-space transform, so that coverage, depth and varyings are evaluated at the sample
// (a moving draw's own transforms, at each layer's moment, start at push.layerTable).
// A triangle that can cover none of a layer's samples is not emitted to that layer.
#include "forward/forward_common.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 48) out; // 3 * kForwardMaxLayersPerDraw

layout(location = 0) in vec2 inUv[];
layout(location = 1) in vec4 inColor[];
layout(location = 2) in vec3 inNormal[];
layout(location = 3) flat in uint inLayer[];

layout(location = 0) out vec2 outUv;
layout(location = 1) out vec4 outColor;
layout(location = 2) out vec3 outNormal;
layout(location = 3) flat out uint outLayer;

// How far the rasteriser may move a vertex from where this shader computes it, in texels:
// it snaps to subPixelPrecisionBits >= 4 (half a 1/16 texel) and applies the viewport in
// its own float arithmetic. 1/16 texel bounds both.
const float kSnapMargin = 1.0 / 16.0;

// Whether the triangle (clip-space corners, this layer's transform applied) can cover no
// sample of the layer: its box, widened by kSnapMargin, holds no texel centre of the target,
// or it holds at most 2 x 2 and each lies outside the triangle grown by kSnapMargin.
// Most of a fine mesh's triangles are smaller than a grid texel, and each layer samples only
// one point per texel, so most (triangle, layer) pairs cover nothing; dropping them here
// spares the rasteriser their vertices and setup (DESIGN.md section 2). Only triangles wholly
// in front of the eye are tested: their clipped parts project inside their projected corners.
bool coversNoSample(vec4 c0, vec4 c1, vec4 c2) {
    if (push.cullExtent.x == 0.0 || !(c0.w > 0.0 && c1.w > 0.0 && c2.w > 0.0))
        return false;
    const vec2 t0 = c0.xy / c0.w * push.texelFromNdc.xy + push.texelFromNdc.zw;
    const vec2 t1 = c1.xy / c1.w * push.texelFromNdc.xy + push.texelFromNdc.zw;
    const vec2 t2 = c2.xy / c2.w * push.texelFromNdc.xy + push.texelFromNdc.zw;
    const vec2 lo = min(min(t0, t1), t2) - kSnapMargin;
    const vec2 hi = max(max(t0, t1), t2) + kSnapMargin;
    // Texel a has its centre a + 0.5 in [lo, hi] for a in [ceil(lo - 0.5), floor(hi - 0.5)].
    const vec2 first = max(ceil(lo - 0.5), vec2(0.0));
    const vec2 last = min(floor(hi - 0.5), push.cullExtent - 1.0);
    if (any(greaterThan(first, last)))
        return true;
    if (any(greaterThan(last - first, vec2(1.0))))
        return false; // more than 2 x 2 candidates: let the rasteriser look
    // Up to 2 x 2 candidate centres: a centre outside the triangle grown by kSnapMargin is not
    // covered. An edge's signed distance to a centre is positive on the triangle's side.
    const float area = (t1.x - t0.x) * (t2.y - t0.y) - (t2.x - t0.x) * (t1.y - t0.y);
    const vec3 lengths = vec3(length(t1 - t0), length(t2 - t1), length(t0 - t2));
    // A sliver thinner than the margin may flip its orientation when snapped: keep it.
    if (abs(area) <= kSnapMargin * max(lengths.x, max(lengths.y, lengths.z)))
        return false;
    const float side = sign(area);
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            const vec2 p = min(first + vec2(i, j), last) + 0.5;
            const vec3 edges =
                side * vec3((t1.x - t0.x) * (p.y - t0.y) - (t1.y - t0.y) * (p.x - t0.x),
                            (t2.x - t1.x) * (p.y - t1.y) - (t2.y - t1.y) * (p.x - t1.x),
                            (t0.x - t2.x) * (p.y - t2.y) - (t0.y - t2.y) * (p.x - t2.x));
            if (all(greaterThanEqual(edges, -kSnapMargin * lengths)))
                return false;
        }
    return true;
}

void main() {
    const uint count = min(push.layerCount, kForwardMaxLayersPerDraw);
    for (uint i = 0u; i < count; ++i) {
        const uint layer = push.layerBase + i;
        const mat4 clipFromWorld = forwardLayers[push.layerTable + layer].clipFromWorld;
        const mat3 normalFromWorld = mat3(forwardLayers[push.layerTable + layer].normalFromWorld);
        const vec4 clip[3] = vec4[3](clipFromWorld * gl_in[0].gl_Position,
                                     clipFromWorld * gl_in[1].gl_Position,
                                     clipFromWorld * gl_in[2].gl_Position);
        if (coversNoSample(clip[0], clip[1], clip[2]))
            continue;
        for (int v = 0; v < 3; ++v) {
            gl_Position = clip[v];
            gl_Layer = int(layer); // the pass renders all layers of the sample buffer
            outUv = inUv[v];
            outColor = inColor[v];
            outNormal = normalFromWorld * inNormal[v];
            outLayer = layer;
            EmitVertex();
        }
        EndPrimitive();
    }
}
