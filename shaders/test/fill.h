// What fill.comp and its C++ test share: binding numbers, the push constants, the
// workgroup size. The one place these are declared (see shared/interop.h).
#ifndef WEAVE_SHADERS_TEST_FILL_H
#define WEAVE_SHADERS_TEST_FILL_H

#include "shared/interop.h"

WEAVE_GPU_BEGIN

WEAVE_CONSTANT(uint, kFillBufferBinding, 0u) // storage buffer, one uint per texel
WEAVE_CONSTANT(uint, kFillImageBinding, 1u)  // storage image, rgba32ui
WEAVE_CONSTANT(uint, kFillGroupSize, 8u)     // workgroups are kFillGroupSize^2 invocations

struct FillPushConstants {
    uvec2 size; // texels written: [0, size.x) x [0, size.y)
    uint seed;  // mixed into every value, so a stale result cannot pass
    uint pad0;
};

WEAVE_GPU_END

#endif // WEAVE_SHADERS_TEST_FILL_H
