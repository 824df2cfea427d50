// The triangle set-up that coverage.geom hands to coverage_body.glsl, declared once for both
// (WEAVE_COVERAGE_VARYING: `out` in the geometry stage, `in` in the fragment stage).
//   corner01, corner2  exact: the snapped corners, in 1 / screen.z px units
//   triangle           (triangle, mode | biases << 4): the mode (kModeExact,
//                      kModeHomogeneous) and the edges' top-left biases (bit i: edge i, from
//                      corner i to i + 1, covers samples exactly on it)
//   cornerDepth        the corners' z (exact: z / w; homogeneous: clip z)
//   invW               (1 / w_i; homogeneous: |det| in .w)
//   row0..2            homogeneous: the edge functions' rows, signed so that inside is positive
//   uv01, uv2, color*  the corners' attributes for the alpha test
layout(location = 0) flat WEAVE_COVERAGE_VARYING ivec4 corner01;
layout(location = 1) flat WEAVE_COVERAGE_VARYING ivec2 corner2;
layout(location = 2) flat WEAVE_COVERAGE_VARYING uvec2 triangle;
layout(location = 3) flat WEAVE_COVERAGE_VARYING vec3 cornerDepth;
layout(location = 4) flat WEAVE_COVERAGE_VARYING vec4 invW;
layout(location = 5) flat WEAVE_COVERAGE_VARYING vec3 row0;
layout(location = 6) flat WEAVE_COVERAGE_VARYING vec3 row1;
layout(location = 7) flat WEAVE_COVERAGE_VARYING vec3 row2;
#ifdef WEAVE_MASK_ALPHA_TEST
layout(location = 8) flat WEAVE_COVERAGE_VARYING vec4 uv01;
layout(location = 9) flat WEAVE_COVERAGE_VARYING vec2 uv2;
layout(location = 10) flat WEAVE_COVERAGE_VARYING vec4 color0;
layout(location = 11) flat WEAVE_COVERAGE_VARYING vec4 color1;
layout(location = 12) flat WEAVE_COVERAGE_VARYING vec4 color2;
#endif
