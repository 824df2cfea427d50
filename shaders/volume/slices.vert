#version 460
#extension GL_GOOGLE_include_directive : require
// One view-aligned plane per instance, back to front: a triangle over the whole grid (the
// scissor limits it to the volume's screen rectangle); the fragment shader puts it at its depth.
#include "volume/volume_interop.h"

layout(std140, set = 0, binding = kVolumeFrameBinding) uniform Frame { VolumeFrameGpu frame; };

layout(location = 0) flat out uint outPlane;

void main() {
    const vec2 corner = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
    outPlane = frame.counts.x - 1u - uint(gl_InstanceIndex);
}
