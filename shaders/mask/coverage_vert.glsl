// Coverage pass, vertex stage (included by coverage.vert and, with WEAVE_MASK_ALPHA_TEST,
// coverage_alpha.vert): a non-indexed draw over the draw's index range pulls each
// corner through the index buffer (so the triangle is gl_VertexIndex / 3 in the scene's
// global numbering) and hands its clip position, unsnapped, to coverage.geom, which snaps
// and sets the triangle up.
#include "mask/mask_scene.glsl"

layout(push_constant) uniform MaskCoveragePushBlock { MaskCoveragePush pc; };

layout(location = 0) flat out uint outTriangle;
#ifdef WEAVE_MASK_ALPHA_TEST
layout(location = 1) out vec2 outUv;
layout(location = 2) out vec4 outColor;
#endif

void main() {
    uint vertexIndex = uint(gl_VertexIndex);
    uint index = maskSceneIndices[vertexIndex];
    gl_Position = pc.viewProj * vec4(maskVertexPosition(index), 1.0);
    outTriangle = vertexIndex / 3u;
#ifdef WEAVE_MASK_ALPHA_TEST
    outUv = maskVertexUv(index);
    outColor = maskVertexColor(index);
#endif
}
