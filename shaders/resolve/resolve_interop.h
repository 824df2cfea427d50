// What resolve/gather_main.glsl and weave::render::GpuResolve share: bindings, push constants,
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
// Workgroups of kResolveGroupInvocations texels of one tile cell, a row as wide as the grid
// allows (GpuResolve picks the shape; see gather_main.glsl), through these specialization ids.
WEAVE_CONSTANT(uint, kResolveGroupInvocations, 64u)
WEAVE_CONSTANT(uint, kResolveGroupWidthSpecId, 0u)
WEAVE_CONSTANT(uint, kResolveGroupHeightSpecId, 1u)
// True when every gather list is its own pixel's samples with positive weights
// (resolve::GatherTable::ownPixelOnly: the box filter): the lean loop of gather_main.glsl.
WEAVE_CONSTANT(uint, kResolveOwnPixelSpecId, 2u)
// The filter's HDR-robust weights (a specialization constant, so the loop has no branch on it).
WEAVE_CONSTANT(uint, kResolveHdrRobustSpecId, 3u)
// resolve/gather_uniform.comp's uniform buffer of entries: 4096 uvec4, 64 KiB. Tables with
// more entries (or devices whose maxUniformBufferRange is smaller) take resolve/gather.comp.
WEAVE_CONSTANT(uint, kResolveUniformEntries, 4096u)

// The CPU resolve's constants (cpu_resolve.hpp, gather_table.hpp).
WEAVE_CONSTANT(float, kResolveMaxMagnitude, 1e36f)
WEAVE_CONSTANT(float, kResolveMinSignedFraction, 0.25f)

struct ResolvePush {
    ivec2 size;   // W, H
    ivec2 tile;   // Tw, Th
    ivec2 texels; // ceil(W / Tw), ceil(H / Th)
    uint pad0;
    uint pad1;
};

struct ResolveCountersGpu {
    uint nonFiniteSamples;
    uint emptyPixels;
    uint pad0;
    uint pad1;
};

WEAVE_GPU_END

#endif // WEAVE_SHADERS_RESOLVE_RESOLVE_INTEROP_H
