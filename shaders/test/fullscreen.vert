#version 460
// Test shader: one triangle, (-1,-1) (3,-1) (-1,3) in clip space, covering the viewport.

void main() {
    vec2 corner = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    gl_Position = vec4(corner * 2.0 - 1.0, 0.5, 1.0);
}
