// Shade pass (included by shade.comp and shade_textured.comp): one invocation per pixel of the
// band, 8x8 per workgroup, rows of workgroups in a spread order (main). The pixel's sample mask is
// its cell's list (mask/mask_samples.glsl); each enabled sample reads its triangle from its slot
// of the coverage buffer (mask/coverage_body.glsl) and, when covered, is shaded from its triangle's
// planes in the setup table (setup.comp): attributes perspective-correct, uv derivatives per screen
// pixel analytic, the material evaluated at the sample's exact screen position. Uncovered samples
// take the background. Every enabled sample is written into the sample buffer (layer k, texel (x
// div Tw, y div Th)) for the gather resolve; or, with WEAVE_MASK_RESOLVE (shade_resolve*.comp: the
// plan's in-shade resolve, where each pixel's gather list is exactly its own mask), added to the
// pixel's sums by the gather rules and the pixel written: in mask order, so per-sample shading
// gives the gather resolve's image bit for bit (per-pixel shading adds a primitive's samples
// together: the same up to rounding).
// kPerPixel: one evaluation per pixel and primitive, at the primitive's first covered sample in
// mask order, its colour given to all the samples it covers.
// kRandom: the random scheme; the pixel's mask is its kRandomSpp samples from the hash
// (resolve/random_interop.h), in sample order, sample s written into layer s.
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_EXT_samplerless_texture_functions : require
#include "mask/mask_scene.glsl"
#include "mask/mask_samples.glsl"
#include "common/materials.glsl"
#ifdef WEAVE_MASK_RESOLVE
#include "resolve/resolve_rules.glsl"
#endif

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(constant_id = kMaskPerPixelSpecId) const bool kPerPixel = false;
layout(constant_id = kMaskHdrRobustSpecId) const bool kHdrRobust = false;
layout(constant_id = kMaskColourSpecId) const bool kColour = true;
layout(constant_id = kMaskNormalSpecId) const bool kNormal = true;

// The coverage slots as (low, high) words: a texel buffer view of the coverage pass's
// storage buffer (llvmpipe gathers texel fetches, but loads a storage buffer lane by lane).
layout(set = 0, binding = kMaskCoverageBinding) uniform utextureBuffer coverage;
layout(set = 0, binding = kMaskSetupBinding) uniform sampler2D setupTable;
#ifdef WEAVE_MASK_RESOLVE
layout(set = 0, binding = kMaskOutputBinding, rgba32f) uniform writeonly image2D outputImage;
#else
layout(set = 0, binding = kMaskSampleBufferBinding, rgba32f) uniform writeonly image2DArray
    sampleBuffer;
#endif
layout(std430, set = 0, binding = kMaskCountersBinding) buffer MaskCounters {
    uint maskCounters[];
};

layout(push_constant) uniform MaskShadePushBlock { MaskShadePush pc; };


// The coverage slots of the band pixel's mask start here (mask_interop.h).
uint firstSlot(uvec2 bandPixel) { return (bandPixel.y * pc.band.z + bandPixel.x) * pc.slots.x; }

// The triangle covering a slot's sample, plus 1; 0 where none does.
uint coveringTriangle(uint slot) {
    uvec2 key = texelFetch(coverage, int(slot)).xy;
    if (key.y == 0xffffffffu)
        return 0u; // the clear value, all ones: no triangle (a key's depth is at most 1.0)
    return ~key.x + 1u; // the key's low word is ~triangle
}

MaskSampleGpu pixelSample(uvec2 pixel, uint m) { return maskSample(pixel, m, uint(pc.screen.z)); }

// What shading a triangle needs that does not depend on the sample: its planes (9 texels) from
// the setup table (mask_interop.h) and its material, fetched once per pixel and triangle and
// reused by every sample of the pixel that the triangle covers.
struct TriangleSetup {
    uint triangle;
    MaterialGpu material;
    vec4 planes[9]; // [3 k + g]: coefficient k of group g
};

// Texel `row` of triangle `triangle` in the setup table (mask_interop.h).
ivec2 setupTexel(uint triangle, uint row) {
    uint width = pc.tile.z;
    return ivec2(int(triangle % width), int((triangle / width) * kMaskSetupTexels + row));
}

TriangleSetup setupTriangle(uint triangle) {
    TriangleSetup t;
    t.triangle = triangle;
    ivec2 base = setupTexel(triangle, 0u);
    // Group 0 always; the colour and normal planes where a material reads them (kColour,
    // kNormal: else their values are never used, so the image is the same).
    for (int k = 0; k < 3; ++k) {
        t.planes[3 * k] = texelFetch(setupTable, base + ivec2(0, 3 * k), 0);
        t.planes[3 * k + 1] =
            kColour ? texelFetch(setupTable, base + ivec2(0, 3 * k + 1), 0) : vec4(0.0);
        t.planes[3 * k + 2] =
            kNormal ? texelFetch(setupTable, base + ivec2(0, 3 * k + 2), 0) : vec4(0.0);
    }
    t.material = sceneMaterials[uint(t.planes[0].w + 0.5)];
    return t;
}

// Shades the set-up triangle at screen position `screen`.
vec4 shadeTriangle(TriangleSetup t, vec2 screen) {
    // Each group at q: h = P_x qx + P_y qy + P_1; the attribute is h / den with den = h0.x,
    // its screen derivative (P_x - (h / den) P_x.x) / den * dq/dscreen, dq/dscreen = 2 / (W, H).
    vec2 q = screen / pc.screen.xy * 2.0 - 1.0;
    vec4 h0 = t.planes[0] * q.x + t.planes[3] * q.y + t.planes[6];
    // Nonzero on the triangle: setup.comp gives an edge-on triangle screen-space planes.
    float den = h0.x;
    float inv = abs(den) > 1e-30 ? 1.0 / den : 0.0;
    vec4 h1 = t.planes[1] * q.x + t.planes[4] * q.y + t.planes[7];
    vec4 h2 = t.planes[2] * q.x + t.planes[5] * q.y + t.planes[8];
    SurfacePoint p;
    p.uv = h0.yz * inv;
    p.duvdx = (t.planes[0].yz - p.uv * t.planes[0].x) * inv * (2.0 / pc.screen.x);
    p.duvdy = (t.planes[3].yz - p.uv * t.planes[3].x) * inv * (2.0 / pc.screen.y);
    p.color = h1 * inv;
    p.normal = h2.xyz * inv;
    p.normal = dot(p.normal, p.normal) > 0.0 ? normalize(p.normal) : vec3(0.0, 0.0, 1.0);
    p.screen = screen;
    vec4 c = evaluateMaterialOf(t.material, p);
    if (pc.tile.w > 0u)
        c = shadingWork(c, pc.tile.w);
    return vec4(c.rgb, 1.0);
}

#ifdef WEAVE_MASK_RESOLVE
// Resolving here: the invocation's pixel's sums (resolve/resolve_rules.glsl).
ResolveSum pixelSum;
uint pixelNonFinite;
#endif

// An enabled sample's value: into the sample buffer (layer k, texel (x div Tw, y div Th)),
// or, resolving here, into the pixel's sums with its gather weight.
void emitSample(uvec2 pixel, MaskSampleGpu s, vec4 value) {
#ifdef WEAVE_MASK_RESOLVE
    if (resolveNonFinite(value))
        ++pixelNonFinite;
    else
        resolveAdd(pixelSum, value, s.weight, kHdrRobust);
#else
    imageStore(sampleBuffer, ivec3(ivec2(pixel / pc.tile.xy), int(s.layer)), value);
#endif
}

// Per sample: every covered enabled sample is one evaluation. The outer loop runs once per
// covered sample, its inner loop first emits the uncovered samples before it (the
// background), so every sample is emitted once, in mask order, as a plain loop over the
// mask would. The shape is for llvmpipe, which executes both sides of every branch but
// leaves a loop once no invocation of the SIMD row is left in it: a row of pixels with no
// covered sample shades once (masked), not once per sample, and one with few covered
// samples as many times as its most covered pixel has.
uint shadePerSample(uvec2 pixel, uvec2 bandPixel, uint first, uint last) {
    uint shaded = 0u;
    uint slot0 = firstSlot(bandPixel) - first;
    TriangleSetup setup;
    setup.triangle = 0xffffffffu; // none yet
    uint m = first;
    for (;;) {
        MaskSampleGpu s;
        uint covering = 0u;
        for (; m < last; ++m) {
            s = pixelSample(pixel, m);
            covering = coveringTriangle(slot0 + m);
            if (covering != 0u)
                break;
            emitSample(pixel, s, pc.background);
        }
        if (m >= last)
            break;
        if (covering - 1u != setup.triangle)
            setup = setupTriangle(covering - 1u);
        vec2 screen = vec2(pixel) + vec2(s.latticeX, s.latticeY) * pc.screen.w;
        emitSample(pixel, s, shadeTriangle(setup, screen));
        ++shaded;
        ++m;
    }
    return shaded;
}

// Per pixel and primitive: samples grouped by their covering triangle.
uint shadePerPixel(uvec2 pixel, uvec2 bandPixel, uint first, uint last) {
    uint slot0 = firstSlot(bandPixel) - first;
    uint ids[kMaskCachedSamples];
    uint cached = min(last - first, kMaskCachedSamples);
    for (uint m = 0u; m < cached; ++m)
        ids[m] = coveringTriangle(slot0 + first + m);
    uint shaded = 0u;
    for (uint m = first; m < last; ++m) {
        uint covering = m - first < cached ? ids[m - first] : coveringTriangle(slot0 + m);
        bool seen = false;
        for (uint j = first; j < m && !seen; ++j) {
            uint id = j - first < cached ? ids[j - first] : coveringTriangle(slot0 + j);
            seen = id == covering;
        }
        if (seen)
            continue; // written with its primitive's first sample
        vec4 value = pc.background;
        if (covering != 0u) {
            MaskSampleGpu s = pixelSample(pixel, m);
            vec2 screen = vec2(pixel) + vec2(s.latticeX, s.latticeY) * pc.screen.w;
            value = shadeTriangle(setupTriangle(covering - 1u), screen);
            ++shaded;
        }
        for (uint n = m; n < last; ++n) {
            uint id = n - first < cached ? ids[n - first] : coveringTriangle(slot0 + n);
            if (id == covering)
                emitSample(pixel, pixelSample(pixel, n), value);
        }
    }
    return shaded;
}

void main() {
    // Rows of workgroups in the order of pc.order.x (mask_interop.h): llvmpipe gives each of
    // its threads one contiguous share of a dispatch's workgroups, and in image order the
    // thread with the sky would idle while the other shades the ground.
    uint groupRow = (gl_WorkGroupID.y * pc.order.x) % gl_NumWorkGroups.y;
    uvec2 bandPixel =
        uvec2(gl_GlobalInvocationID.x, groupRow * gl_WorkGroupSize.y + gl_LocalInvocationID.y);
    uint shaded = 0u;
    if (bandPixel.x < pc.band.z && bandPixel.y < pc.band.w) {
        uvec2 pixel = pc.band.xy + bandPixel;
        uvec2 range = maskRange(pixel, pc.tile.xy);
        uint first = range.x, last = range.y;
#ifdef WEAVE_MASK_RESOLVE
        pixelSum = resolveStart();
        pixelNonFinite = 0u;
#endif
        shaded = kPerPixel ? shadePerPixel(pixel, bandPixel, first, last)
                           : shadePerSample(pixel, bandPixel, first, last);
#ifdef WEAVE_MASK_RESOLVE
        vec4 result = vec4(0.0);
        if (resolveEmpty(pixelSum))
            atomicAdd(maskCounters[2], 1u);
        else
            result = resolveResult(pixelSum, false);
        if (pixelNonFinite > 0u)
            atomicAdd(maskCounters[1], pixelNonFinite);
        imageStore(outputImage, ivec2(pixel), result);
#endif
    }
    // One atomic per subgroup (a workgroup-wide sum would need barriers, which cost llvmpipe
    // its registers across them: measured 4-8 % of the frame).
    uint subgroupShaded = subgroupAdd(shaded);
    if (subgroupElect() && subgroupShaded > 0u)
        atomicAdd(maskCounters[0], subgroupShaded);
}
