// Shade pass (included by shade.comp and shade_textured.comp): one invocation per pixel of
// the band, 8x8 per workgroup. The pixel's sample mask is its cell's list (cells[]: offsets,
// samples[] in mask order); each enabled sample reads its lattice candidate from the
// visibility buffer and, when covered, is shaded from its triangle: attributes interpolated
// with perspective-correct barycentrics, uv derivatives per screen pixel computed analytically from
// the triangle's clip-space corners (perspective-correct), the material evaluated at the
// sample's exact screen position. Uncovered samples take the background. Every enabled
// sample is written into the sample buffer: layer k, texel (x div Tw, y div Th).
// kPerPixel: one evaluation per pixel and primitive, at the primitive's first covered sample
// in mask order, its colour given to all the samples it covers.
// kRandom: the random scheme; the pixel's mask is its kRandomSpp samples from the hash
// (resolve/random_interop.h), in sample order, sample s written into layer s.
#include "mask/mask_scene.glsl"
#include "common/materials.glsl"
#include "resolve/random_interop.h"

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(constant_id = kMaskPerPixelSpecId) const bool kPerPixel = false;
layout(constant_id = kMaskRandomSpecId) const bool kRandom = false;
layout(constant_id = kMaskRandomSppSpecId) const uint kRandomSpp = 1u;
layout(constant_id = kMaskRandomStrataXSpecId) const uint kRandomStrataX = 1u;
layout(constant_id = kMaskRandomStrataYSpecId) const uint kRandomStrataY = 1u;
layout(constant_id = kMaskRandomSeedSpecId) const uint kRandomSeed = 1u;

layout(std430, set = 0, binding = kSceneDrawsBinding) readonly buffer MaskSceneDraws {
    DrawGpu maskDraws[];
};
layout(set = 0, binding = kMaskVisibilityBinding) uniform usampler2D visibility;
layout(set = 0, binding = kMaskSampleBufferBinding, rgba32f) uniform writeonly image2DArray
    sampleBuffer;
layout(std430, set = 0, binding = kMaskCellsBinding) readonly buffer MaskCells {
    uint cellOffsets[]; // cellCount + 1: cell c owns samples [cellOffsets[c], cellOffsets[c+1])
};
layout(std430, set = 0, binding = kMaskSamplesBinding) readonly buffer MaskSamples {
    MaskSampleGpu maskSamples[];
};
layout(std430, set = 0, binding = kMaskCountersBinding) buffer MaskCounters {
    uint maskCounters[];
};

layout(push_constant) uniform MaskShadePushBlock { MaskShadePush pc; };

shared uint groupShaded;

// The material of global triangle `triangle`: the last draw whose firstIndex <= 3 triangle
// (draws are in index order; empty draws share their successor's firstIndex).
uint materialOf(uint triangle) {
    uint index = triangle * 3u;
    uint lo = 0u, hi = pc.tile.z;
    while (hi - lo > 1u) {
        uint mid = (lo + hi) / 2u;
        if (maskDraws[mid].firstIndex <= index)
            lo = mid;
        else
            hi = mid;
    }
    return maskDraws[lo].material;
}

// Sample m of the pixel's mask: entry m of the table's list, or sample m of the random pattern.
MaskSampleGpu maskSample(uvec2 pixel, uint m) {
    if (!kRandom)
        return maskSamples[m];
    uint K = uint(pc.screen.z);
    uint h = randomHash(pixel.x, pixel.y, m, kRandomSeed);
    return MaskSampleGpu(randomLatticeCoord(m % kRandomStrataX, kRandomStrataX, K, h & 0xffffu),
                         randomLatticeCoord(m / kRandomStrataX, kRandomStrataY, K, h >> 16u), m, 0u);
}

uvec2 fetchVisibility(uvec2 bandPixel, MaskSampleGpu s) {
    uint K = uint(pc.screen.z);
    ivec2 texel = ivec2(bandPixel * K + uvec2(s.latticeX, s.latticeY));
    return texelFetch(visibility, texel, 0).xy;
}

// What shading a triangle needs that does not depend on the sample: its corners' attributes,
// the adjugate of its clip-space corner matrix and its material. Built once per pixel and
// triangle and reused by every sample of the pixel that the triangle covers (the same
// arithmetic as building it per sample, so the images do not change).
struct TriangleSetup {
    uint triangle;
    uint material;
    mat3 adj;
    vec2 uv0, uv1, uv2;
    vec4 color0, color1, color2;
    vec3 normal0, normal1, normal2;
};

TriangleSetup setupTriangle(uint triangle) {
    TriangleSetup t;
    t.triangle = triangle;
    uint i0 = maskSceneIndices[3u * triangle];
    uint i1 = maskSceneIndices[3u * triangle + 1u];
    uint i2 = maskSceneIndices[3u * triangle + 2u];
    t.uv0 = maskVertexUv(i0);
    t.uv1 = maskVertexUv(i1);
    t.uv2 = maskVertexUv(i2);
    t.color0 = maskVertexColor(i0);
    t.color1 = maskVertexColor(i1);
    t.color2 = maskVertexColor(i2);
    t.normal0 = maskVertexNormal(i0);
    t.normal1 = maskVertexNormal(i1);
    t.normal2 = maskVertexNormal(i2);
    // Perspective-correct barycentrics as a function of the NDC point q = (qx, qy, 1):
    // f(q) = adj(C) q with C = (c0.xyw | c1.xyw | c2.xyw), b = f / (f . 1).
    vec4 c0 = pc.viewProj * vec4(maskVertexPosition(i0), 1.0);
    vec4 c1 = pc.viewProj * vec4(maskVertexPosition(i1), 1.0);
    vec4 c2 = pc.viewProj * vec4(maskVertexPosition(i2), 1.0);
    t.adj = transpose(mat3(cross(c1.xyw, c2.xyw), cross(c2.xyw, c0.xyw), cross(c0.xyw, c1.xyw)));
    t.material = materialOf(triangle);
    return t;
}

// Shades the set-up triangle at screen position `screen` with barycentrics (b1, b2).
vec4 shadeTriangle(TriangleSetup t, vec2 b12, vec2 screen) {
    vec3 b = vec3(1.0 - b12.x - b12.y, b12.x, b12.y);
    // The barycentrics' gradient, db/dq = (df/dq - b (df/dq . 1)) / (f . 1), times
    // dq/dscreen = 2 / (W, H).
    vec3 q = vec3(screen / pc.screen.xy * 2.0 - 1.0, 1.0);
    vec3 f = t.adj * q;
    float sum = f.x + f.y + f.z;
    vec2 duvdx = vec2(0.0), duvdy = vec2(0.0);
    if (abs(sum) > 1e-30) {
        vec3 bf = f / sum;
        b = bf;
        vec3 gx = t.adj[0], gy = t.adj[1];
        vec3 dbdx = (gx - bf * (gx.x + gx.y + gx.z)) / sum * (2.0 / pc.screen.x);
        vec3 dbdy = (gy - bf * (gy.x + gy.y + gy.z)) / sum * (2.0 / pc.screen.y);
        duvdx = dbdx.x * t.uv0 + dbdx.y * t.uv1 + dbdx.z * t.uv2;
        duvdy = dbdy.x * t.uv0 + dbdy.y * t.uv1 + dbdy.z * t.uv2;
    }

    SurfacePoint p;
    p.uv = b.x * t.uv0 + b.y * t.uv1 + b.z * t.uv2;
    p.duvdx = duvdx;
    p.duvdy = duvdy;
    p.color = b.x * t.color0 + b.y * t.color1 + b.z * t.color2;
    vec3 n = b.x * t.normal0 + b.y * t.normal1 + b.z * t.normal2;
    p.normal = dot(n, n) > 0.0 ? normalize(n) : vec3(0.0, 0.0, 1.0);
    p.screen = screen;
    vec4 c = evaluateMaterial(t.material, p);
    if (pc.tile.w > 0u)
        c = shadingWork(c, pc.tile.w);
    return vec4(c.rgb, 1.0);
}

void storeSample(uvec2 pixel, uint layer, vec4 value) {
    imageStore(sampleBuffer, ivec3(ivec2(pixel / pc.tile.xy), int(layer)), value);
}

// Per sample: every covered enabled sample is one evaluation.
uint shadePerSample(uvec2 pixel, uvec2 bandPixel, uint first, uint last) {
    uint shaded = 0u;
    TriangleSetup setup;
    setup.triangle = 0xffffffffu; // none yet
    for (uint m = first; m < last; ++m) {
        MaskSampleGpu s = maskSample(pixel, m);
        uvec2 vis = fetchVisibility(bandPixel, s);
        vec4 value = pc.background;
        if (vis.x != 0u) {
            if (vis.x - 1u != setup.triangle)
                setup = setupTriangle(vis.x - 1u);
            vec2 screen = vec2(pixel) + vec2(s.latticeX, s.latticeY) * pc.screen.w;
            value = shadeTriangle(setup, unpackUnorm2x16(vis.y), screen);
            ++shaded;
        }
        storeSample(pixel, s.layer, value);
    }
    return shaded;
}

// Per pixel and primitive: samples grouped by their visibility id.
uint shadePerPixel(uvec2 pixel, uvec2 bandPixel, uint first, uint last) {
    uint ids[kMaskCachedSamples];
    uint cached = min(last - first, kMaskCachedSamples);
    for (uint m = 0u; m < cached; ++m)
        ids[m] = fetchVisibility(bandPixel, maskSample(pixel, first + m)).x;
    uint shaded = 0u;
    for (uint m = first; m < last; ++m) {
        uvec2 vis = fetchVisibility(bandPixel, maskSample(pixel, m));
        bool seen = false;
        for (uint j = first; j < m && !seen; ++j) {
            uint id = j - first < cached ? ids[j - first] : fetchVisibility(bandPixel, maskSample(pixel, j)).x;
            seen = id == vis.x;
        }
        if (seen)
            continue; // written with its primitive's first sample
        vec4 value = pc.background;
        if (vis.x != 0u) {
            MaskSampleGpu s = maskSample(pixel, m);
            vec2 screen = vec2(pixel) + vec2(s.latticeX, s.latticeY) * pc.screen.w;
            value = shadeTriangle(setupTriangle(vis.x - 1u), unpackUnorm2x16(vis.y), screen);
            ++shaded;
        }
        for (uint n = m; n < last; ++n) {
            uint id = n - first < cached ? ids[n - first] : fetchVisibility(bandPixel, maskSample(pixel, n)).x;
            if (id == vis.x)
                storeSample(pixel, maskSample(pixel, n).layer, value);
        }
    }
    return shaded;
}

void main() {
    if (gl_LocalInvocationIndex == 0u)
        groupShaded = 0u;
    barrier();
    uvec2 bandPixel = gl_GlobalInvocationID.xy;
    uint shaded = 0u;
    if (bandPixel.x < pc.band.z && bandPixel.y < pc.band.w) {
        uvec2 pixel = pc.band.xy + bandPixel;
        uint first = 0u, last = kRandomSpp;
        if (!kRandom) {
            uvec2 cell = pixel % pc.tile.xy;
            uint c = cell.y * pc.tile.x + cell.x;
            first = cellOffsets[c];
            last = cellOffsets[c + 1u];
        }
        shaded = kPerPixel ? shadePerPixel(pixel, bandPixel, first, last)
                           : shadePerSample(pixel, bandPixel, first, last);
    }
    if (shaded > 0u)
        atomicAdd(groupShaded, shaded);
    barrier();
    if (gl_LocalInvocationIndex == 0u && groupShaded > 0u)
        atomicAdd(maskCounters[0], groupShaded);
}
