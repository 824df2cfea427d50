// The gather resolve (DESIGN.md section 3), included by resolve/gather.comp and
// resolve/gather_uniform.comp, which differ only in where the gather list's entries live
// (uvec4 gatherEntry(uint i)): one invocation per pixel. Pixel (x, y) walks the
// gather list of its tile cell and applies exactly the rules of
// resolve::resolveWithGatherTable (engine/resolve/include/weave/resolve/cpu_resolve.hpp),
// accumulating in fp32 in list order.
//
// Invocations are laid out by cell: workgroup (gx, gy, c) holds the pixels of cell c in the
// tiles (Gw gx .. Gw gx + Gw - 1, Gh gy .. Gh gy + Gh - 1), invocation (a, b) the pixel
// (a Tw + cx, b Th + cy). So every invocation of a workgroup walks the same list (uniform
// loop, uniform entry loads, no divergence) and neighbouring invocations read neighbouring
// texels of the same layer. The group is a row of Gw x Gh = 64 texels, Gw = 64 where the
// grid is that wide (GpuResolve picks it): each list entry then reads one contiguous 1 KiB
// run of a layer, where 8 x 8 groups read 8 runs of 128 bytes from 8 rows, and llvmpipe
// resolves box-filtered grids about 1.7x faster (fence, 16 layers per cell).
//
// Where every list is the pixel's own samples with positive weights (kOwnPixel, the box
// filter), the on-screen test cannot fail and the signed sums are the positive ones: the
// loop is just load, test, add, another 1.3x.
//
// Included after the includer's #version, include extension and gatherEntry.
#include "resolve/resolve_interop.h"
#include "resolve/resolve_rules.glsl"

layout(local_size_x_id = kResolveGroupWidthSpecId, local_size_y_id = kResolveGroupHeightSpecId) in;
layout(constant_id = kResolveOwnPixelSpecId) const bool kOwnPixel = false;
layout(constant_id = kResolveHdrRobustSpecId) const bool kHdrRobust = false;

layout(binding = kResolveSamplesBinding, rgba32f) uniform readonly image2DArray samples;
layout(binding = kResolveOutputBinding, rgba32f) uniform writeonly image2D outputImage;
layout(std430, binding = kResolveOffsetsBinding) readonly buffer Offsets {
    uint offsets[]; // cells + 1 offsets (the cell flags follow; the resolve needs none)
};
layout(std430, binding = kResolveCountersBinding) buffer Counters {
    ResolveCountersGpu counters;
};
layout(push_constant) uniform Push {
    ResolvePush pc;
};

void main() {
    uint c = gl_WorkGroupID.z;
    ivec2 cell = ivec2(int(c) % pc.tile.x, int(c) / pc.tile.x);
    ivec2 ownTexel = ivec2(gl_GlobalInvocationID.xy);
    ivec2 pixel = ownTexel * pc.tile + cell;
    if (any(greaterThanEqual(pixel, pc.size))) return;
    uint begin = offsets[c];
    uint end = offsets[c + 1u];

    ResolveSum sum = resolveStart();
    uint nonFiniteHere = 0u;
    if (kOwnPixel) {
        for (uint i = begin; i < end; ++i) {
            uvec4 e = gatherEntry(i);
            vec4 s = imageLoad(samples, ivec3(ownTexel, int(e.x)));
            bool dropped = resolveNonFinite(s);
            nonFiniteHere += dropped ? 1u : 0u;
            resolveAddPositive(sum, s, uintBitsToFloat(e.w), dropped, kHdrRobust);
        }
        resolveOwnPixelDone(sum);
    } else {
        for (uint i = begin; i < end; ++i) {
            uvec4 e = gatherEntry(i);
            ivec2 texelOffset = ivec2(bitfieldExtract(int(e.y), 0, 16), bitfieldExtract(int(e.y), 16, 16));
            ivec2 pixelOffset = ivec2(bitfieldExtract(int(e.z), 0, 16), bitfieldExtract(int(e.z), 16, 16));
            ivec2 samplePixel = pixel + pixelOffset;
            ivec2 texel = ownTexel + texelOffset;
            // Rule 1: on screen (which implies a texel inside the grid; both tested as the CPU does).
            if (any(lessThan(samplePixel, ivec2(0))) || any(greaterThanEqual(samplePixel, pc.size)) ||
                any(lessThan(texel, ivec2(0))) || any(greaterThanEqual(texel, pc.texels)))
                continue;
            vec4 s = imageLoad(samples, ivec3(texel, int(e.x)));
            if (resolveNonFinite(s)) {
                if (pixelOffset == ivec2(0)) ++nonFiniteHere; // counted by the pixel it lies in
                continue;
            }
            resolveAdd(sum, s, uintBitsToFloat(e.w), kHdrRobust);
        }
    }

    vec4 result = vec4(0.0);
    if (resolveEmpty(sum))
        atomicAdd(counters.emptyPixels, 1u);
    else
        result = resolveResult(sum, false);
    if (nonFiniteHere > 0u) atomicAdd(counters.nonFiniteSamples, nonFiniteHere);
    imageStore(outputImage, pixel, result);
}
