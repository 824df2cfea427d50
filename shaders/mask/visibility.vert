#version 460
#extension GL_GOOGLE_include_directive : require
// Visibility pass, vertex stage: a non-indexed draw over the draw's index range pulls each
// corner through the index buffer, so the corner is gl_VertexIndex % 3 and its barycentric
// varying (1,0,0)/(0,1,0)/(0,0,1) interpolates perspective-correctly to the fragment's
// barycentrics. The position is snapped to the device's sub-pixel grid in screen pixels
// (what the native rasteriser does at W x H) and then mapped onto the band's lattice.
#include "mask/mask_scene.glsl"

layout(push_constant) uniform MaskVisibilityPushBlock { MaskVisibilityPush pc; };

layout(location = 0) out vec2 outBarycentric; // (b1, b2)
layout(location = 1) flat out uint outTriangle;
layout(location = 2) out vec2 outUv;
layout(location = 3) out vec4 outColor;

void main() {
    uint vertexIndex = uint(gl_VertexIndex);
    uint index = maskSceneIndices[vertexIndex];
    vec4 clip = pc.viewProj * vec4(maskVertexPosition(index), 1.0);
    if (pc.screen.z > 0.0 && clip.w > 0.0) {
        vec2 screen = (clip.xy / clip.w * 0.5 + 0.5) * pc.screen.xy;
        screen = round(screen * pc.screen.z) / pc.screen.z;
        clip.xy = (screen / pc.screen.xy * 2.0 - 1.0) * clip.w;
    }
    gl_Position = vec4(clip.xy * pc.latticeScale.xy + clip.w * pc.latticeScale.zw, clip.zw);

    uint corner = vertexIndex % 3u;
    outBarycentric = vec2(corner == 1u ? 1.0 : 0.0, corner == 2u ? 1.0 : 0.0);
    outTriangle = vertexIndex / 3u;
    outUv = maskVertexUv(index);
    outColor = maskVertexColor(index);
}
