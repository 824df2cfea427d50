// The value fill.comp writes for texel (x, y): GLSL only, an include to show (and test)
// that editing an included file rebuilds the shaders that include it.
#ifndef WEAVE_SHADERS_TEST_FILL_PATTERN_GLSL
#define WEAVE_SHADERS_TEST_FILL_PATTERN_GLSL

// Unique per texel for sizes below 2^16, offset by seed.
uint fillValue(uvec2 texel, uint seed) {
    return (texel.y << 16u) + texel.x + seed;
}

#endif
