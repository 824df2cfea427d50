// Textures: RGBA8 images with their whole mip chain built on the CPU, so that a backend only
// uploads levels (and the mask backend's compute shading can pick levels itself).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace weave::scene {

enum class WrapMode { repeat, clampToEdge, mirroredRepeat };
enum class FilterMode { nearest, linear };

// Vulkan sampler terms. mipmapped false = sample level 0 only (glTF NEAREST / LINEAR min
// filters); otherwise mipmapMode picks between or within levels. glTF leaves filters undefined
// by default: weave then uses linear, linear, trilinear.
struct Sampler {
    WrapMode wrapU = WrapMode::repeat;
    WrapMode wrapV = WrapMode::repeat;
    FilterMode magFilter = FilterMode::linear;
    FilterMode minFilter = FilterMode::linear;
    bool mipmapped = true;
    FilterMode mipmapMode = FilterMode::linear;
};

struct TextureLevel {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba; // width * height * 4 bytes, rows top to bottom
};

struct Texture {
    std::string name;
    // true: colour channels are sRGB-encoded (upload as R8G8B8A8_SRGB); alpha is always linear.
    bool srgb = true;
    // levels[0] is the image; level i is max(1, w >> i) x max(1, h >> i), down to 1x1.
    std::vector<TextureLevel> levels;

    int width() const { return levels.empty() ? 0 : levels[0].width; }
    int height() const { return levels.empty() ? 0 : levels[0].height; }
};

// Number of levels of a full chain for a w x h image: floor(log2(max(w, h))) + 1.
int mipLevelCount(int width, int height);

// Replaces texture.levels by level 0 followed by the full chain. Each texel of level i+1 is the
// area-weighted box average of the level-i texels its footprint covers (exact for odd sizes),
// computed in linear space (sRGB decoded first when texture.srgb), colours weighted by alpha
// so that fully transparent texels do not bleed their colour into cut-out edges.
// Precondition: levels[0] has a size >= 1x1 and width*height*4 bytes.
void buildMipChain(Texture& texture);

// Makes a texture from RGBA8 pixels and builds its chain.
Texture makeTexture(std::string name, int width, int height, std::vector<std::uint8_t> rgba,
                    bool srgb);

// sRGB transfer functions on [0,1] (IEC 61966-2-1).
float srgbToLinear(float encoded);
float linearToSrgb(float linear);

} // namespace weave::scene
