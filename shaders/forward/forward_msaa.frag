#version 460
#extension GL_GOOGLE_include_directive : require
// msaa, shaded per sample: the sample is the pixel's corner plus gl_SamplePosition (the
// standard location of this invocation's sample, in [0,1)^2).
#define WEAVE_FORWARD_INTERPOLATION sample
#include "forward/forward_shade.glsl"

vec2 sampleScreenPosition() {
    return floor(gl_FragCoord.xy) + gl_SamplePosition;
}
