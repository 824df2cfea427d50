// What shaders/temporal/accumulate.comp and weave::render::GpuTemporal share, and the rules
// the CPU reference (weave/temporal/history.hpp) follows step for step: modes, bindings,
// the push constants, the per-pixel state.
#ifndef WEAVE_SHADERS_TEMPORAL_TEMPORAL_INTEROP_H
#define WEAVE_SHADERS_TEMPORAL_TEMPORAL_INTEROP_H

#include "shared/interop.h"

WEAVE_GPU_BEGIN

WEAVE_CONSTANT(uint, kTemporalModeNone, 0u)
WEAVE_CONSTANT(uint, kTemporalModeMean, 1u)
WEAVE_CONSTANT(uint, kTemporalModeEma, 2u)

WEAVE_CONSTANT(uint, kTemporalInputBinding, 0u)   // rgba32f image2D: the frame, W x H
WEAVE_CONSTANT(uint, kTemporalOutputBinding, 1u)  // rgba32f image2D: the accumulated image
WEAVE_CONSTANT(uint, kTemporalStateBinding, 2u)   // rgba32f image2DArray W x H x 3: sum, compensation, count
WEAVE_CONSTANT(uint, kTemporalRingBinding, 3u)    // rgba32f image2DArray W x H x window (mean only)
WEAVE_CONSTANT(uint, kTemporalCounterBinding, 4u) // TemporalCountersGpu
WEAVE_CONSTANT(uint, kTemporalGroupSize, 8u)      // 8 x 8 pixels per workgroup

// Values are clamped to this magnitude before they enter the history (as the resolve clamps
// its samples): N of them summed in float stay finite.
WEAVE_CONSTANT(float, kTemporalMaxMagnitude, 1e36f)
WEAVE_CONSTANT(int, kTemporalMaxWindow, 256)

struct TemporalPush {
    ivec2 size;       // W, H
    uint mode;        // kTemporalMode*
    uint window;      // mean: N frames
    float alpha;      // ema: the weight of the new frame, (0, 1]
    uint slot;        // mean: the ring slot of this frame (frame index mod N)
    uint reset;       // 1: the history is cleared before this frame enters it
    uint renormalise; // 1: mean's sum is recomputed from the ring after this frame
    float invWindow;  // mean: 1 / N, rounded once on the host
    float emaCap;     // ema: the count saturates here, ceil(1 / alpha)
    uint pad0;
    uint pad1;
};

// Per pixel, the state's three layers: the compensated sum (mean: of value / N; ema: the
// history itself), its compensation term (Neumaier), and in count.x the frames in the history
// (mean: valid ring entries; ema: accepted frames, saturating at ceil(1 / alpha)). Images, not
// buffers, so that no storage buffer range limits the size (lavapipe: 128 MiB).
WEAVE_CONSTANT(uint, kTemporalStateLayers, 3u)

struct TemporalCountersGpu {
    uint rejectedPixels; // pixels of this frame with a non-finite channel, kept out
    uint pad0;
    uint pad1;
    uint pad2;
};

WEAVE_GPU_END

#endif // WEAVE_SHADERS_TEMPORAL_TEMPORAL_INTEROP_H
