// Coverage pass, fragment stage (included by coverage.frag and the alpha-test variants): one
// invocation per pixel that the triangle's conservative polygon (coverage.vert) reaches. It
// fetches the triangle's coverage set-up (mask/coverage_setup.glsl, made by setup.comp),
// tests each sample of the pixel's mask (mask/mask_samples.glsl) against it, exactly, and
// keeps the nearest covering triangle per sample in the coverage buffer by a 64-bit atomic
// min of (depth bits << 32) | ~triangle: the smallest depth wins, and at equal depth the
// later triangle (LESS_OR_EQUAL, draws in index order); without a depth test every key's
// depth is 0, so the last drawn wins, as with no depth attachment. The work per pixel is its
// mask, whatever the table's sub-pixel precision.
// With WEAVE_MASK_ALPHA_TEST the material's alpha mask is evaluated at each covered sample
// (uv perspective-correct, its derivatives over one pixel), and masked-out samples stay
// uncovered.
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_atomic_int64 : require
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_EXT_samplerless_texture_functions : require
#include "mask/mask_samples.glsl"
#ifdef WEAVE_MASK_ALPHA_TEST
#include "common/materials.glsl"
#endif

layout(push_constant) uniform MaskCoveragePushBlock { MaskCoveragePush pc; };

layout(std430, set = 0, binding = kMaskCoverageBinding) buffer MaskCoverage {
    uint64_t coverage[];
};
layout(std430, set = 0, binding = kMaskCountersBinding) buffer MaskCoverageCounters {
    uint shadeCounters[4];
    uint64_t sampleTests;
};
// R32G32B32A32_UINT: the coverage set-up, kMaskCoverageSetupTexels per triangle.
layout(set = 0, binding = kMaskCoverageSetupBinding) uniform utextureBuffer coverageSetup;

layout(location = 0) flat in uint inTriangle;

// Edge function of edge (a -> b) at p, in (1 / snap px)^2: positive inside (the set-up
// orients the triangle so). |coordinates| < 2^30 keeps the products below 2^61.
int64_t edge(ivec2 a, ivec2 b, ivec2 p) {
    ivec2 d = b - a, r = p - a; // |d|, |r| < 2^30: exact in 32 bits
    return int64_t(d.x) * int64_t(r.y) - int64_t(d.y) * int64_t(r.x);
}

#ifdef WEAVE_MASK_ALPHA_TEST
// The corners' attributes, in the set-up's corner order.
vec4 uv01;
vec2 uv2;
vec4 color0, color1, color2;

// The surface point at screen-linear (exact) or homogeneous barycentric weights w (each
// corner's share before the perspective divide's normalisation) and its neighbours one
// pixel to the right and below, for the uv derivatives.
vec2 uvAt(vec3 w) {
    vec3 b = w / (w.x + w.y + w.z);
    return b.x * uv01.xy + b.y * uv01.zw + b.z * uv2;
}

bool alphaRejects(vec3 w, vec3 wx, vec3 wy, vec2 screen) {
    SurfacePoint p;
    vec3 b = w / (w.x + w.y + w.z);
    p.uv = uvAt(w);
    p.duvdx = uvAt(wx) - p.uv;
    p.duvdy = uvAt(wy) - p.uv;
    p.color = b.x * color0 + b.y * color1 + b.z * color2;
    p.normal = vec3(0.0, 0.0, 1.0);
    p.screen = screen;
    return alphaMasked(pc.draw.x, p);
}
#endif

void main() {
    int base = int(inTriangle * kMaskCoverageSetupTexels);
    uvec4 t0 = texelFetch(coverageSetup, base);
    uvec4 t1 = texelFetch(coverageSetup, base + 1);
    uvec4 t2 = texelFetch(coverageSetup, base + 2);
    vec3 cornerDepth = uintBitsToFloat(texelFetch(coverageSetup, base + 3).xyz);
    // Homogeneous: the edge functions' rows, signed so that inside is positive, and |det|.
    vec3 row0 = uintBitsToFloat(t0.xyz);
    vec3 row1 = uintBitsToFloat(uvec3(t0.w, t1.xy));
    vec3 row2 = uintBitsToFloat(uvec3(t1.zw, t2.y));
    float det = uintBitsToFloat(t2.z);
#ifdef WEAVE_MASK_ALPHA_TEST
    vec3 invW = uintBitsToFloat(texelFetch(coverageSetup, base + 4).xyz);
    uv01 = uintBitsToFloat(texelFetch(coverageSetup, base + 5));
    uv2 = uintBitsToFloat(texelFetch(coverageSetup, base + 6).xy);
    color0 = uintBitsToFloat(texelFetch(coverageSetup, base + 7));
    color1 = uintBitsToFloat(texelFetch(coverageSetup, base + 8));
    color2 = uintBitsToFloat(texelFetch(coverageSetup, base + 9));
#endif

    uvec2 pixel = uvec2(gl_FragCoord.xy);
    uvec2 tile = uvec2(pc.draw.w & 0xffffu, pc.draw.w >> 16u);
    uvec2 range = maskRange(pixel, tile);
    uint K = uint(pc.screen.w);
    int step = int(pc.screen.z) / int(K); // snap units per lattice step (K <= snap)
    uint mode = t2.x & 0xfu;
    uint biases = (t2.x >> 4u) & 7u;
    uint slot0 = ((pixel.y - pc.band.y) * pc.band.z + (pixel.x - pc.band.x)) * pc.band.w;
    uint64_t noTriangle = uint64_t(~inTriangle) & 0xffffffffUL;

    // Exact: the snapped corners.
    ivec2 c0 = ivec2(t0.xy), c1 = ivec2(t0.zw), c2 = ivec2(t1.xy);
    // Exact: twice the area, for the depth's screen-linear weights.
    float area = float(edge(c0, c1, c2));
    for (uint m = range.x; m < range.y; ++m) {
        MaskSampleGpu s = maskSample(pixel, m, K);
        vec3 w;     // the corners' screen-linear (exact) or homogeneous weights
        float depth;
        bool inside;
        if (mode == kCoverageExact) {
            ivec2 p = ivec2(pixel) * int(pc.screen.z) + ivec2(s.latticeX, s.latticeY) * step;
            // A sample exactly on an edge is covered when the edge is top-left (bias 1).
            int64_t e0 = edge(c0, c1, p) + int64_t(biases & 1u);
            int64_t e1 = edge(c1, c2, p) + int64_t((biases >> 1u) & 1u);
            int64_t e2 = edge(c2, c0, p) + int64_t((biases >> 2u) & 1u);
            inside = e0 > 0 && e1 > 0 && e2 > 0;
            // Corner i's weight is the edge opposite it over the area (biases removed).
            w = vec3(float(e1 - int64_t((biases >> 1u) & 1u)),
                     float(e2 - int64_t((biases >> 2u) & 1u)),
                     float(e0 - int64_t(biases & 1u))) / area;
            depth = dot(w, cornerDepth);
        } else {
            vec2 q = (vec2(pixel) + vec2(s.latticeX, s.latticeY) / float(K)) / pc.screen.xy * 2.0 - 1.0;
            w = vec3(dot(row0, vec3(q, 1.0)), dot(row1, vec3(q, 1.0)), dot(row2, vec3(q, 1.0)));
            inside = w.x > 0.0 && w.y > 0.0 && w.z > 0.0;
            depth = dot(w, cornerDepth) / det;
        }
        // The clip volume's depth range (z in [0, w]), as the native path clips.
        inside = inside && depth >= 0.0 && depth <= 1.0;
#ifdef WEAVE_MASK_ALPHA_TEST
        if (inside) {
            vec2 screen = vec2(pixel) + vec2(s.latticeX, s.latticeY) / float(K);
            vec3 wx, wy;
            if (mode == kCoverageExact) {
                // One pixel along x and y moves edge (a -> b) by (-(b - a).y, (b - a).x) snap.
                float snap = pc.screen.z;
                vec3 dx = vec3(-(c2.y - c1.y), -(c0.y - c2.y), -(c1.y - c0.y)) * snap / area;
                vec3 dy = vec3(c2.x - c1.x, c0.x - c2.x, c1.x - c0.x) * snap / area;
                w *= invW.xyz;
                wx = w + dx * invW.xyz;
                wy = w + dy * invW.xyz;
            } else {
                vec2 dq = 2.0 / pc.screen.xy;
                wx = w + dq.x * vec3(row0.x, row1.x, row2.x);
                wy = w + dq.y * vec3(row0.y, row1.y, row2.y);
            }
            inside = !alphaRejects(w, wx, wy, screen);
        }
#endif
        if (inside) {
            uint64_t key = (uint64_t(floatBitsToUint(max(depth, 0.0)) & 0x7fffffffu) << 32) | noTriangle;
            if (pc.draw.z == 0u)
                key = noTriangle;
            uint slot = slot0 + (m - range.x);
            if (key < coverage[slot]) // most occluded samples need no atomic
                atomicMin(coverage[slot], key);
        }
    }

    // The emulator's own count of sample tests: one atomic per subgroup, from a lane that is
    // not a helper (helpers write no memory).
    uint tested = gl_HelperInvocation ? 0u : range.y - range.x;
    uint subgroupTested = subgroupAdd(tested);
    uvec4 live = subgroupBallot(!gl_HelperInvocation);
    if (!gl_HelperInvocation && gl_SubgroupInvocationID == subgroupBallotFindLSB(live) &&
        subgroupTested > 0u)
        atomicAdd(sampleTests, uint64_t(subgroupTested));
}
