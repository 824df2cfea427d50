// Frames for the temporal tests: deterministic pseudo-random images with optional stiff
// pixels (NaN, +-Inf, 1e30) at known places.
#pragma once

#include <cstdint>
#include <limits>

#include "weave/io/image.hpp"

namespace weave::temporal::testing {

// A value in [0, 1) from (frame, pixel, channel): a splitmix64 hash.
inline float hashUnit(std::uint64_t frame, std::uint64_t pixel, std::uint64_t channel) {
    std::uint64_t z = frame * 0x9E3779B97F4A7C15ull + pixel * 0xBF58476D1CE4E5B9ull +
                      channel * 0x94D049BB133111EBull + 1;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return float(double(z >> 40) / double(1ull << 24));
}

// base + scale * hash per channel; with `stiff`, pixel p of frame f is NaN when (p + f) % 11 == 0,
// +Inf when % 11 == 3, -Inf in blue when % 13 == 5, 1e30 when % 7 == 2.
inline io::Image noiseFrame(int width, int height, std::uint64_t frame, float base = 0.0f,
                            float scale = 1.0f, bool stiff = false) {
    io::Image image(width, height);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    for (std::uint64_t p = 0; p < image.pixelCount(); ++p) {
        io::Rgba& c = image.data()[p];
        c = {base + scale * hashUnit(frame, p, 0), base + scale * hashUnit(frame, p, 1),
             base + scale * hashUnit(frame, p, 2), 1.0f};
        if (!stiff) continue;
        if ((p + frame) % 11 == 0) c.g = nan;
        if ((p + frame) % 11 == 3) c.r = inf;
        if ((p + frame) % 13 == 5) c.b = -inf;
        if ((p + frame) % 7 == 2) c.r = 1e30f;
    }
    return image;
}

} // namespace weave::temporal::testing
