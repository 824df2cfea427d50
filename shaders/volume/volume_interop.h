// What volume/slices.{vert,frag} and weave::render's volume pass (volume_pass.cpp) share:
// bindings, the frame uniform, the transfer table and the per-grid push constants.
//
// Slices are the planes of constant camera-relative depth dot(p, forward.xyz); plane i of a
// grid with slice offset s lies at depth forward.w + (i + s) slicing.x, i in [0, planes), drawn
// back to front (instance 0 = the farthest plane).
#ifndef WEAVE_SHADERS_VOLUME_VOLUME_INTEROP_H
#define WEAVE_SHADERS_VOLUME_VOLUME_INTEROP_H

#include "shared/interop.h"

WEAVE_GPU_BEGIN

WEAVE_CONSTANT(uint, kVolumeFrameBinding, 0u)    // uniform VolumeFrameGpu
WEAVE_CONSTANT(uint, kVolumeTextureBinding, 1u)  // sampler3D: R32_SFLOAT, LINEAR, CLAMP_TO_EDGE
WEAVE_CONSTANT(uint, kVolumeTransferBinding, 2u) // readonly buffer TransferPointGpu[]

struct VolumeFrameGpu {
    mat4 relFromNdc; // camera-relative world <- NDC (inverse viewProj)
    mat4 texFromRel; // volume texture coordinates <- camera-relative world
    vec4 forward;    // xyz: unit view direction; w: depth where plane 0's slab starts
    vec4 slicing;    // x: plane spacing d, y: transfer unit length, z: W, w: H (screen pixels)
    uvec4 counts;    // x: planes, y: transfer points
};

// One transfer-function control point (volume/transfer_function.hpp), sorted by value.
struct TransferPointGpu {
    vec4 colorOpacity; // linear rgb, opacity per unit length
    vec4 value;        // x: the scalar value
};

// Per grid (layer): texel (a, b) of the grid is the screen point origin.xy + (a, b) origin.zw.
struct VolumeGridPush {
    vec4 origin; // xy: the table sample's pos_k (pixels), zw: tile size (Tw, Th)
    vec4 slice;  // x: the sample's slice offset in [0, 1)
};

WEAVE_GPU_END

#endif // WEAVE_SHADERS_VOLUME_VOLUME_INTEROP_H
