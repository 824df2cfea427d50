// Textures: the CPU mip chain (sizes, linear-space box filter, alpha weighting).
#include <catch2/catch.hpp>

#include "weave/scene/texture.hpp"

using namespace weave::scene;

namespace {

std::vector<std::uint8_t> solid(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b,
                                std::uint8_t a) {
    std::vector<std::uint8_t> px;
    for (int i = 0; i < w * h; ++i) px.insert(px.end(), {r, g, b, a});
    return px;
}

} // namespace

TEST_CASE("mip chains halve down to 1x1") {
    const int sizes[][2] = {{1, 1}, {2, 1}, {17, 9}, {512, 512}, {640, 3}};
    for (const auto& s : sizes) {
        const Texture t = makeTexture("t", s[0], s[1], solid(s[0], s[1], 10, 20, 30, 255), true);
        // floor(log2(max)) + 1 levels: 1, 2, 5, 10, 10.
        REQUIRE(int(t.levels.size()) == mipLevelCount(s[0], s[1]));
        for (std::size_t i = 0; i < t.levels.size(); ++i) {
            CHECK(t.levels[i].width == std::max(1, s[0] >> i));
            CHECK(t.levels[i].height == std::max(1, s[1] >> i));
            CHECK(t.levels[i].rgba.size() ==
                  std::size_t(t.levels[i].width * t.levels[i].height * 4));
        }
        CHECK(t.levels.back().width == 1);
        CHECK(t.levels.back().height == 1);
    }
    CHECK(mipLevelCount(1024, 1024) == 11);
}

TEST_CASE("a constant image stays constant on every level") {
    const Texture t = makeTexture("t", 13, 7, solid(13, 7, 200, 100, 3, 128), true);
    // A box filter of equal values returns the value; sRGB decode/encode round trips 8-bit values.
    for (const auto& level : t.levels)
        for (std::size_t i = 0; i < level.rgba.size(); i += 4) {
            CHECK(int(level.rgba[i]) == 200);
            CHECK(int(level.rgba[i + 1]) == 100);
            CHECK(int(level.rgba[i + 2]) == 3);
            CHECK(int(level.rgba[i + 3]) == 128);
        }
}

TEST_CASE("sRGB textures are averaged in linear space") {
    // Black and white texels: the linear mean 0.5 encodes to sRGB 188, not the naive 128.
    std::vector<std::uint8_t> px = {0, 0, 0, 255, 255, 255, 255, 255};
    const Texture srgb = makeTexture("s", 2, 1, px, true);
    CHECK(int(srgb.levels[1].rgba[0]) == 188);
    const Texture linear = makeTexture("l", 2, 1, px, false);
    CHECK(int(linear.levels[1].rgba[0]) == 128); // round(127.5)
    CHECK(int(srgb.levels[1].rgba[3]) == 255);
}

TEST_CASE("odd sizes use an exact area-weighted box") {
    // 3x1 -> 1x1: each source texel covers a third of the destination texel.
    std::vector<std::uint8_t> px = {0, 0, 0, 255, 0, 0, 0, 255, 255, 0, 0, 255};
    const Texture t = makeTexture("t", 3, 1, px, false);
    REQUIRE(t.levels.size() == 2);
    CHECK(int(t.levels[1].rgba[0]) == 85); // 255 / 3
}

TEST_CASE("transparent texels do not bleed their colour") {
    // Red opaque next to green fully transparent: the colour stays red, alpha halves.
    std::vector<std::uint8_t> px = {255, 0, 0, 255, 0, 255, 0, 0};
    const Texture t = makeTexture("t", 2, 1, px, true);
    CHECK(int(t.levels[1].rgba[0]) == 255);
    CHECK(int(t.levels[1].rgba[1]) == 0);
    CHECK(int(t.levels[1].rgba[3]) == 128);
}

TEST_CASE("sRGB transfer functions invert each other") {
    for (int i = 0; i <= 255; ++i) {
        const float e = float(i) / 255.0f;
        CHECK(linearToSrgb(srgbToLinear(e)) == Approx(e).margin(1e-5));
    }
    CHECK(srgbToLinear(1.0f) == Approx(1.0f));
}
