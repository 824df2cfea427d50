#include "weave/io/image.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace weave::io {

Image::Image(int width, int height, Rgba fill) : width_(width), height_(height) {
    if (width < 1 || height < 1 || width > 65536 || height > 65536)
        throw std::invalid_argument("image size " + std::to_string(width) + "x" +
                                    std::to_string(height) +
                                    " must be between 1x1 and 65536x65536");
    pixels_.assign(std::size_t(width) * std::size_t(height), fill);
}

float linearToSrgb(float linear) {
    if (!(linear > 0.0f)) return 0.0f; // also maps NaN to 0
    const float v = std::min(linear, 1.0f);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

float srgbToLinear(float encoded) {
    const float v = std::clamp(encoded, 0.0f, 1.0f);
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

} // namespace weave::io
