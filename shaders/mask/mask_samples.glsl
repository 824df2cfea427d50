// A pixel's sample mask, as the coverage pass (mask/coverage_body.glsl) and the shade pass
// (mask/shade_body.glsl) both read it: the table's cell lists (cells[]: offsets, samples[] in
// mask order), or for the random scheme the pixel's kRandomSpp samples from the hash
// (resolve/random_interop.h), sample s in layer s.
#ifndef WEAVE_SHADERS_MASK_MASK_SAMPLES_GLSL
#define WEAVE_SHADERS_MASK_MASK_SAMPLES_GLSL

#extension GL_EXT_samplerless_texture_functions : require
#include "mask/mask_interop.h"
#include "resolve/random_interop.h"

layout(constant_id = kMaskRandomSpecId) const bool kRandom = false;
layout(constant_id = kMaskRandomSppSpecId) const uint kRandomSpp = 1u;
layout(constant_id = kMaskRandomStrataXSpecId) const uint kRandomStrataX = 1u;
layout(constant_id = kMaskRandomStrataYSpecId) const uint kRandomStrataY = 1u;
layout(constant_id = kMaskRandomSeedSpecId) const uint kRandomSeed = 1u;

// Both as uniform texel buffers (utextureBuffer: a sampled buffer image is deprecated SPIR-V,
// which Mesa 25 warns of), which llvmpipe gathers (a storage buffer it loads lane by
// lane, even where every lane reads the same entry).
// R32_UINT, cellCount + 1: cell c owns samples [cellOffsets[c], cellOffsets[c+1]).
layout(set = 0, binding = kMaskCellsBinding) uniform utextureBuffer cellOffsets;
// R32G32B32A32_UINT: MaskSampleGpu, the weight's bits in .w.
layout(set = 0, binding = kMaskSamplesBinding) uniform utextureBuffer maskSamples;

// The pixel's mask as [first, last): entries of maskSamples[], or the random samples 0..spp.
uvec2 maskRange(uvec2 pixel, uvec2 tile) {
    if (kRandom)
        return uvec2(0u, kRandomSpp);
    uvec2 cell = pixel % tile;
    uint c = cell.y * tile.x + cell.x;
    return uvec2(texelFetch(cellOffsets, int(c)).x, texelFetch(cellOffsets, int(c + 1u)).x);
}

// Sample m of the pixel's mask (m in maskRange) on the K x K lattice of its pixel.
MaskSampleGpu maskSample(uvec2 pixel, uint m, uint K) {
    if (!kRandom) {
        uvec4 s = texelFetch(maskSamples, int(m));
        return MaskSampleGpu(s.x, s.y, s.z, uintBitsToFloat(s.w));
    }
    uint h = randomHash(pixel.x, pixel.y, m, kRandomSeed);
    return MaskSampleGpu(randomLatticeCoord(m % kRandomStrataX, kRandomStrataX, K, h & 0xffffu),
                         randomLatticeCoord(m / kRandomStrataX, kRandomStrataY, K, h >> 16u), m, 0u);
}

#endif // WEAVE_SHADERS_MASK_MASK_SAMPLES_GLSL
