// What resolve/gather.comp and weave::render::GpuResolve share: bindings, push constants,
// the workgroup size, the counters. The gather table's layout is resolve/gather_table.hpp's.
#ifndef WEAVE_SHADERS_RESOLVE_RESOLVE_INTEROP_H
#define WEAVE_SHADERS_RESOLVE_RESOLVE_INTEROP_H

#include "shared/interop.h"

WEAVE_GPU_BEGIN

WEAVE_CONSTANT(uint, kResolveSamplesBinding, 0u)  // rgba32f image2DArray: the sample buffer
WEAVE_CONSTANT(uint, kResolveOutputBinding, 1u)   // rgba32f image2D: W x H
WEAVE_CONSTANT(uint, kResolveOffsetsBinding, 2u)  // uint offsets[cells + 1], cellFlags[cells]
WEAVE_CONSTANT(uint, kResolveEntriesBinding, 3u)  // uvec4 entries[]
WEAVE_CONSTANT(uint, kResolveCountersBinding, 4u) // ResolveCountersGpu
WEAVE_CONSTANT(uint, kResolveGroupSize, 8u)       // 8 x 8 pixels per workgroup

// The CPU resolve's constants (cpu_resolve.hpp, gather_table.hpp).
WEAVE_CONSTANT(float, kResolveMaxMagnitude, 1e36f)
WEAVE_CONSTANT(float, kResolveMinSignedFraction, 0.25f)

struct ResolvePush {
    ivec2 size;   // W, H
    ivec2 tile;   // Tw, Th
    ivec2 texels; // ceil(W / Tw), ceil(H / Th)
    uint hdrRobust;
    uint pad0;
};

struct ResolveCountersGpu {
    uint nonFiniteSamples;
    uint emptyPixels;
    uint pad0;
    uint pad1;
};

WEAVE_GPU_END

#endif // WEAVE_SHADERS_RESOLVE_RESOLVE_INTEROP_H
