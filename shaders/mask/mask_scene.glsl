// The mask passes' view of the scene set: vertex pulling from the vertex and index buffers
// (common/scene_interop.h bindings 0 and 1), so that the visibility pass knows each corner
// and the shade pass can fetch a triangle from its id alone.
#include "common/scene_interop.h"
#include "mask/mask_interop.h"

layout(std430, set = 0, binding = kSceneVerticesBinding) readonly buffer MaskSceneVertices {
    float maskVertexFloats[];
};
layout(std430, set = 0, binding = kSceneIndicesBinding) readonly buffer MaskSceneIndices {
    uint maskSceneIndices[];
};

vec3 maskVertexPosition(uint v) {
    uint b = v * kVertexFloats;
    return vec3(maskVertexFloats[b], maskVertexFloats[b + 1u], maskVertexFloats[b + 2u]);
}
vec3 maskVertexNormal(uint v) {
    uint b = v * kVertexFloats + 3u;
    return vec3(maskVertexFloats[b], maskVertexFloats[b + 1u], maskVertexFloats[b + 2u]);
}
vec2 maskVertexUv(uint v) {
    uint b = v * kVertexFloats + 6u;
    return vec2(maskVertexFloats[b], maskVertexFloats[b + 1u]);
}
vec4 maskVertexColor(uint v) {
    uint b = v * kVertexFloats + 8u;
    return vec4(maskVertexFloats[b], maskVertexFloats[b + 1u], maskVertexFloats[b + 2u],
                maskVertexFloats[b + 3u]);
}
