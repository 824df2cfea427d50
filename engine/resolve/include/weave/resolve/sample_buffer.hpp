// The sample buffer that every backend produces and the resolve reads (DESIGN.md sections 1
// and 2), on the CPU: N layers of ceil(W/Tw) x ceil(H/Th) RGBA float texels, layer k being the
// regular grid of sample k of the table, texel (a, b) the point sample at screen position
// pos_k + (a Tw, b Th). Also the RGBA32F image that the resolve writes.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "weave/samplepatterns/table.hpp"

namespace weave::resolve {

using Rgba = std::array<float, 4>;

// True when all four channels are finite (neither NaN nor +-Inf).
bool isFinite(const Rgba& c);

struct SampleBuffer {
    int width = 0; // the screen W x H the buffer was made for
    int height = 0;
    int tileWidth = 1; // the table's tile
    int tileHeight = 1;
    int layers = 0;  // N, the table's sample count
    int texelsX = 0; // ceil(W / Tw)
    int texelsY = 0; // ceil(H / Th)
    // Layer-major, then rows, then texels, 4 floats each: texel (a, b) of layer k starts at
    // ((k * texelsY + b) * texelsX + a) * 4 — the layout of a layered RGBA32F image read back.
    std::vector<float> rgba;

    // An all-zero buffer of the right size for `table` over a width x height screen; throws
    // ResolveError for a size below 1x1 or a buffer beyond 2^31 floats.
    static SampleBuffer zeros(const sp::InterleavedTable& table, int width, int height);

    std::size_t index(int layer, int a, int b) const {
        return ((static_cast<std::size_t>(layer) * texelsY + b) * texelsX + a) * 4;
    }
    Rgba at(int layer, int a, int b) const;
    void set(int layer, int a, int b, const Rgba& c);
};

// A function of the screen position (pixels, x right, y down) giving a sample's value.
using ShadeFunction = std::function<Rgba(double x, double y)>;

// Fills a sample buffer by evaluating `shade` at every texel's exact screen position
// pos_k + (a Tw, b Th) (as sp::gridFor gives it). Texels whose position lies off screen are
// shaded too (a GPU backend renders them as well), unless `offScreen` is given: then they get
// that value, which lets tests prove that the resolve never reads them.
SampleBuffer shadeSampleBuffer(const sp::InterleavedTable& table, int width, int height,
                               const ShadeFunction& shade,
                               const std::optional<Rgba>& offScreen = std::nullopt);

// A W x H RGBA32F image, rows top to bottom, 4 floats per pixel.
struct RgbaImage {
    int width = 0;
    int height = 0;
    std::vector<float> rgba;

    RgbaImage() = default;
    RgbaImage(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4) {}
    std::size_t index(int x, int y) const { return (static_cast<std::size_t>(y) * width + x) * 4; }
    Rgba at(int x, int y) const;
    void set(int x, int y, const Rgba& c);
};

} // namespace weave::resolve
