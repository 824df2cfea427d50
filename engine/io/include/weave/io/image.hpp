// An RGBA32F image in linear light, row-major from the top-left pixel: the value every
// stage of weave hands on (resolve output, references, error images).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace weave::io {

struct Rgba {
    float r = 0, g = 0, b = 0, a = 0;
};

class Image {
public:
    Image() = default;
    // Throws std::invalid_argument for sizes below 1x1 or above 65536 on a side.
    Image(int width, int height, Rgba fill = {});

    int width() const { return width_; }
    int height() const { return height_; }
    std::size_t pixelCount() const { return pixels_.size(); }
    bool empty() const { return pixels_.empty(); }

    Rgba& at(int x, int y) {
        return pixels_[std::size_t(y) * std::size_t(width_) + std::size_t(x)];
    }
    const Rgba& at(int x, int y) const {
        return pixels_[std::size_t(y) * std::size_t(width_) + std::size_t(x)];
    }
    Rgba* data() { return pixels_.data(); }
    const Rgba* data() const { return pixels_.data(); }

private:
    int width_ = 0;
    int height_ = 0;
    std::vector<Rgba> pixels_;
};

// Rec. 709 luminance of linear RGB.
inline float luminance(const Rgba& c) {
    return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
}

// The sRGB transfer function of a linear value, clamped to [0,1] first.
float linearToSrgb(float linear);
float srgbToLinear(float encoded);

} // namespace weave::io
