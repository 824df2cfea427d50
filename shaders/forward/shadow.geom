#version 460
#extension GL_GOOGLE_include_directive : require
// The shadow pass's replication (as forward.geom does for the grids): each triangle goes to
// the layers [layerBase, layerBase + layerCount), layer k through light point k's transform.
#define WEAVE_SHADOW_SET 0
#include "forward/forward_interop.h"
#include "forward/shadow_common.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 48) out; // 3 * kForwardMaxLayersPerDraw

layout(push_constant) uniform ShadowPushBlock {
    ShadowPush push;
};

void main() {
    const uint count = min(push.layerCount, kForwardMaxLayersPerDraw);
    for (uint i = 0u; i < count; ++i) {
        const uint layer = push.layerBase + i;
        const mat4 lightClipFromWorld = shadowLayers[layer].lightClipFromWorld;
        for (int v = 0; v < 3; ++v) {
            gl_Position = lightClipFromWorld * gl_in[v].gl_Position;
            gl_Layer = int(layer);
            EmitVertex();
        }
        EndPrimitive();
    }
}
