// The shadow layer table (forward/shadow_interop.h) as the shaders declare it; include after
// defining WEAVE_SHADOW_SET (0 in the shadow pass, kShadowSet in the forward passes).
#include "forward/shadow_interop.h"

struct ShadowLayer {
    mat4 lightClipFromWorld;
    mat4 worldFromFragment;
    vec4 lightPosition;
    vec4 radiance;
    vec4 lightNormal;
};

layout(std430, set = WEAVE_SHADOW_SET, binding = kShadowLayersBinding) readonly buffer ShadowLayers {
    ShadowLayer shadowLayers[];
};
