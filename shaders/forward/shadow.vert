#version 460
#extension GL_GOOGLE_include_directive : require
// The shadow pass's vertex shader (depth only): the camera-relative position from the vertex
// input; shadow.geom applies each layer's light transform, or (no geometry shader) layer
// layerBase's transform is applied here.
#define WEAVE_SHADOW_SET 0
#include "forward/shadow_common.glsl"

layout(constant_id = kShadowLayeredSpecId) const bool kLayered = false;
layout(push_constant) uniform ShadowPushBlock {
    ShadowPush push;
};

layout(location = 0) in vec3 inPosition;

void main() {
    if (kLayered)
        gl_Position = vec4(inPosition, 1.0);
    else
        gl_Position = shadowLayers[push.layerBase].lightClipFromWorld * vec4(inPosition, 1.0);
}
