#version 460
// Test shader: writes where it was evaluated (gl_FragCoord), for the rasterisation tests.

layout(location = 0) out vec4 color;

void main() {
    color = vec4(gl_FragCoord.xyz, 1.0);
}
