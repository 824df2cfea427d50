#version 460
// The gather resolve (resolve/gather_main.glsl) with the table's entries in a uniform
// buffer of kResolveUniformEntries uvec4 (64 KiB): GpuResolve takes it wherever the table
// fits and the device's maxUniformBufferRange holds that much (every box filter up to
// 64 spp on a 4x4 tile). Every invocation of a workgroup reads the same entry, the access
// uniform buffers are made for. On llvmpipe (Mesa 22.3) it is a vector load, where a
// storage buffer load is a scalar loop over the lanes with a bounds test in each: fence
// at 16 spp, 1024x1024, box, resolves in about two thirds of gather.comp's time.
#extension GL_GOOGLE_include_directive : require

#include "resolve/resolve_interop.h"

layout(std140, binding = kResolveEntriesBinding) uniform Entries {
    uvec4 entries[kResolveUniformEntries];
};

uvec4 gatherEntry(uint i) {
    return entries[i];
}

#include "resolve/gather_main.glsl"
