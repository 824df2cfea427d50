// What shaders/temporal/reproject.comp and weave::render::GpuReprojection share: bindings,
// the per-frame uniforms, the history's per-pixel state.
#ifndef WEAVE_SHADERS_TEMPORAL_REPROJECT_INTEROP_H
#define WEAVE_SHADERS_TEMPORAL_REPROJECT_INTEROP_H

#include "shared/interop.h"

WEAVE_GPU_BEGIN

WEAVE_CONSTANT(uint, kReprojectFrameBinding, 0u)         // rgba32f image2D: this frame, W x H
WEAVE_CONSTANT(uint, kReprojectDepthBinding, 1u)         // sampler2D: this frame's D32 depth
WEAVE_CONSTANT(uint, kReprojectHistoryBinding, 2u)       // rgba32f image2D: the previous output
WEAVE_CONSTANT(uint, kReprojectHistoryStateBinding, 3u)  // rgba32f image2D: its state
WEAVE_CONSTANT(uint, kReprojectOutputBinding, 4u)        // rgba32f image2D: the new history
WEAVE_CONSTANT(uint, kReprojectOutputStateBinding, 5u)   // rgba32f image2D: its state
WEAVE_CONSTANT(uint, kReprojectUniformBinding, 6u)       // ReprojectUniforms
WEAVE_CONSTANT(uint, kReprojectCounterBinding, 7u)       // ReprojectCountersGpu
WEAVE_CONSTANT(uint, kReprojectGroupSize, 8u)

// std140. Matrices in double on the host, rounded once.
//   worldFromNdc            this frame: (ndc x, ndc y, depth, 1) -> homogeneous world
//                           relative to this frame's camera origin (CameraMatrices::origin)
//   previousClipFromWorld   the previous frame's clip from that same camera-relative world
//   previousOriginShift     xyz: the previous frame's origin minus this frame's (its state's
//                           positions are relative to its origin)
//   eye                     xyz: this frame's eye, camera-relative (pixel camera: unused)
struct ReprojectUniforms {
    mat4 worldFromNdc;
    mat4 previousClipFromWorld;
    vec4 previousOriginShift;
    vec4 eye;
    ivec2 size;              // W, H
    float alpha;             // ema weight of the newest frame, (0, 1]
    float emaCap;            // the count saturates at ceil(1 / alpha)
    uint reset;              // 1: no history (the first frame, a camera cut)
    uint clampHistory;       // 1: the history is clamped to this frame's 3x3 min / max
    float positionTolerance; // relative: |world - history's world| <= tol * max(distance, 1)
    uint pad0;
};

// Per pixel, the state: xyz the world position (relative to its frame's origin) the pixel
// saw, w the frames in its history (0: none, as a pixel whose value was never finite).
struct ReprojectCountersGpu {
    uint offScreen;      // history positions outside the previous frame
    uint disoccluded;    // history rejected by the position test
    uint clamped;        // pixels whose history the clamp changed
    uint nonFinite;      // frame pixels with a non-finite channel, kept out
};

WEAVE_GPU_END

#endif // WEAVE_SHADERS_TEMPORAL_REPROJECT_INTEROP_H
