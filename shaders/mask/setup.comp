#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
// Triangle setup (mask backend), once per frame before the bands: one invocation per
// triangle writes
//   - its planes and snapped corners (mask_interop.h, "The triangle setup table"), so that
//     the shade pass fetches at most 9 texels per pixel and triangle instead of pulling three
//     corners' vertices through the index buffer, transforming them and searching the draw
//     list per pixel;
//   - its coverage set-up and conservative polygon (mask/coverage_setup.glsl), so that the
//     coverage pass needs no geometry stage.
#include "mask/mask_scene.glsl"
#include "mask/coverage_setup.glsl"

layout(local_size_x = kMaskSetupGroupSize, local_size_y = 1, local_size_z = 1) in;

layout(std430, set = 0, binding = kSceneDrawsBinding) readonly buffer MaskSetupDraws {
    DrawGpu setupDraws[];
};
layout(set = 0, binding = kMaskSetupStoreBinding, rgba32f) uniform writeonly image2D setupTable;

layout(push_constant) uniform MaskSetupPushBlock { MaskSetupPush pc; };

// The material of global triangle `triangle`: the last draw whose firstIndex <= 3 triangle
// (draws are in index order; empty draws share their successor's firstIndex).
uint materialOf(uint triangle) {
    uint index = triangle * 3u;
    uint lo = 0u, hi = pc.counts.y;
    while (hi - lo > 1u) {
        uint mid = (lo + hi) / 2u;
        if (setupDraws[mid].firstIndex <= index)
            lo = mid;
        else
            hi = mid;
    }
    return setupDraws[lo].material;
}

// The rows (as `rows` in main) of the snapped corners' screen-space barycentrics over q:
// b_i = coefficient 0 . q.x + coefficient 1 . q.y + coefficient 2, which sum to 1 (a third
// each where the snapped corners are collinear).
mat3 screenBarycentricRows(vec4 clip[3]) {
    vec2 v[3];
    for (int i = 0; i < 3; ++i)
        v[i] = round((clip[i].xy / clip[i].w * 0.5 + 0.5) * pc.screen.xy * pc.screen.z) / pc.screen.z;
    float area = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[1].y - v[0].y) * (v[2].x - v[0].x);
    mat3 rows = mat3(vec3(0.0), vec3(0.0), vec3(1.0 / 3.0));
    if (area == 0.0 || isnan(area) || isinf(area))
        return rows;
    vec2 halfScreen = pc.screen.xy * 0.5; // screen = (q + 1) * halfScreen
    for (int i = 0; i < 3; ++i) {
        // b_i is the edge opposite corner i, from a to b, at the screen point, over the area.
        vec2 a = v[(i + 1) % 3], d = v[(i + 2) % 3] - a;
        vec3 screenRow = vec3(-d.y, d.x, d.y * a.x - d.x * a.y) / area;
        rows[0][i] = screenRow.x * halfScreen.x;
        rows[1][i] = screenRow.y * halfScreen.y;
        rows[2][i] = screenRow.x * halfScreen.x + screenRow.y * halfScreen.y + screenRow.z;
    }
    return rows;
}

void main() {
    uint t = gl_GlobalInvocationID.x;
    if (t >= pc.counts.x) return;
    uint i0 = maskSceneIndices[3u * t];
    uint i1 = maskSceneIndices[3u * t + 1u];
    uint i2 = maskSceneIndices[3u * t + 2u];
    vec4 c0 = pc.viewProj * vec4(maskVertexPosition(i0), 1.0);
    vec4 c1 = pc.viewProj * vec4(maskVertexPosition(i1), 1.0);
    vec4 c2 = pc.viewProj * vec4(maskVertexPosition(i2), 1.0);
    // f_i(q) = r_i . q are the unnormalised barycentrics (b = f / (f . 1)).
    vec3 r0 = cross(c1.xyw, c2.xyw);
    vec3 r1 = cross(c2.xyw, c0.xyw);
    vec3 r2 = cross(c0.xyw, c1.xyw);
    // The corners' attributes, one column per plane of a group: P = r0 a0 + r1 a1 + r2 a2.
    vec2 uv0 = maskVertexUv(i0), uv1 = maskVertexUv(i1), uv2 = maskVertexUv(i2);
    vec3 n0 = maskVertexNormal(i0), n1 = maskVertexNormal(i1), n2 = maskVertexNormal(i2);
    mat3x4 corners0 = mat3x4(vec4(1.0, uv0, 0.0), vec4(1.0, uv1, 0.0), vec4(1.0, uv2, 0.0));
    mat3x4 corners1 = mat3x4(maskVertexColor(i0), maskVertexColor(i1), maskVertexColor(i2));
    mat3x4 corners2 = mat3x4(vec4(n0, 0.0), vec4(n1, 0.0), vec4(n2, 0.0));
    mat3 rows = transpose(mat3(r0, r1, r2)); // column k: the three r_i's coefficient k
    vec4 clip[3] = vec4[3](c0, c1, c2);
    // A triangle seen edge-on has no perspective planes (their normaliser P(1) vanishes), yet
    // it may cover samples once snapped: it gets the screen-space barycentrics of its snapped
    // corners instead, as planes whose normaliser is 1, so that the shade pass has one path.
    vec3 normaliser = vec3(rows[0].x + rows[0].y + rows[0].z, rows[1].x + rows[1].y + rows[1].z,
                           rows[2].x + rows[2].y + rows[2].z);
    if (abs(normaliser.x) + abs(normaliser.y) + abs(normaliser.z) <= 1e-30)
        rows = screenBarycentricRows(clip);
    float material = float(materialOf(t)); // exact: materials are far fewer than 2^24

    uint width = pc.counts.z;
    ivec2 base = ivec2(int(t % width), int((t / width) * kMaskSetupTexels));
    for (int k = 0; k < 3; ++k) {
        vec4 g0 = corners0 * rows[k];
        g0.w = k == 0 ? material : 0.0;
        imageStore(setupTable, base + ivec2(0, 3 * k), g0);
        imageStore(setupTable, base + ivec2(0, 3 * k + 1), corners1 * rows[k]);
        imageStore(setupTable, base + ivec2(0, 3 * k + 2), corners2 * rows[k]);
    }
    CoverageCorners corners;
    corners.clip = clip;
    corners.uv = vec2[3](uv0, uv1, uv2);
    corners.color = vec4[3](corners1[0], corners1[1], corners1[2]);
    coverageSetupOf(t, corners, pc.screen.xyz);
}
