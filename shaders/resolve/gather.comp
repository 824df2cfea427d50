#version 460
// The gather resolve (resolve/gather_main.glsl) with the table's entries in a storage
// buffer: any size of table. GpuResolve takes it where the entries do not fit the uniform
// buffer of resolve/gather_uniform.comp.
#extension GL_GOOGLE_include_directive : require

#include "resolve/resolve_interop.h"

layout(std430, binding = kResolveEntriesBinding) readonly buffer Entries {
    uvec4 entries[];
};

uvec4 gatherEntry(uint i) {
    return entries[i];
}

#include "resolve/gather_main.glsl"
