#version 460
#extension GL_GOOGLE_include_directive : require
// The forward passes' vertex shader: RenderVertex from the vertex input; without a
// geometry shader it applies layer layerBase's transform itself, with one it passes the
// camera-relative position on (forward.geom applies each layer's). A moving draw's transforms
// start at push.layerTable; outLayer stays the layer (its screen origin is the same).
#include "forward/forward_common.glsl"

layout(constant_id = kForwardLayeredSpecId) const bool kLayered = false;

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inColor;

layout(location = 0) out vec2 outUv;
layout(location = 1) out vec4 outColor;
layout(location = 2) out vec3 outNormal;
layout(location = 3) flat out uint outLayer;

void main() {
    outUv = inUv;
    outColor = inColor;
    outNormal = kLayered ? inNormal // forward.geom turns it per layer
                         : mat3(forwardLayers[push.layerTable + push.layerBase].normalFromWorld) * inNormal;
    outLayer = push.layerBase;
    if (kLayered)
        gl_Position = vec4(inPosition, 1.0);
    else
        gl_Position = forwardLayers[push.layerTable + push.layerBase].clipFromWorld *
                      vec4(inPosition, 1.0);
}
