// Declarations shared by the forward shaders: the per-draw push constants (DrawPush of
// common/scene_interop.h), the scene's draw records (set 0)
// and the layer table of set 1.
#include "common/scene_interop.h"
#include "forward/forward_interop.h"

layout(push_constant) uniform DrawPushBlock {
    DrawPush push; // the struct of scene_interop.h, so C++ and GLSL share one declaration
};

layout(std430, set = 0, binding = kSceneDrawsBinding) readonly buffer SceneDraws {
    DrawGpu draws[];
};

layout(std430, set = 1, binding = kForwardLayersBinding) readonly buffer ForwardLayers {
    ForwardLayerGpu forwardLayers[]; // forward_interop.h, shared with the C++
};
