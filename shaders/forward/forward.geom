#version 460
#extension GL_GOOGLE_include_directive : require
// grids: replicates each triangle to the layers [layerBase, layerBase + layerCount) by a
// loop (measured fastest on llvmpipe, DESIGN.md section 2), each through its layer's
// clip-space transform, so that coverage, depth and varyings are evaluated at the sample
// (a moving draw's own transforms, at each layer's moment, start at push.layerTable).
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

void main() {
    const uint count = min(push.layerCount, kForwardMaxLayersPerDraw);
    for (uint i = 0u; i < count; ++i) {
        const uint layer = push.layerBase + i;
        const mat4 clipFromWorld = forwardLayers[push.layerTable + layer].clipFromWorld;
        const mat3 normalFromWorld = mat3(forwardLayers[push.layerTable + layer].normalFromWorld);
        for (int v = 0; v < 3; ++v) {
            gl_Position = clipFromWorld * gl_in[v].gl_Position;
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
