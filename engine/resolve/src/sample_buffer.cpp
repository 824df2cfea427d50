#include "weave/resolve/sample_buffer.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "weave/resolve/error.hpp"

namespace weave::resolve {

bool isFinite(const Rgba& c) {
    return std::isfinite(c[0]) && std::isfinite(c[1]) && std::isfinite(c[2]) && std::isfinite(c[3]);
}

SampleBuffer SampleBuffer::zeros(const sp::InterleavedTable& table, int width, int height) {
    if (width < 1 || height < 1) {
        throw ResolveError("sample buffer: image size " + std::to_string(width) + "x" +
                           std::to_string(height) + " must be at least 1x1");
    }
    if (table.tileWidth < 1 || table.tileHeight < 1 || table.samples.empty())
        throw ResolveError("sample buffer: the table has no tile or no samples");
    SampleBuffer buffer;
    buffer.width = width;
    buffer.height = height;
    buffer.tileWidth = table.tileWidth;
    buffer.tileHeight = table.tileHeight;
    buffer.texelsX = (width + table.tileWidth - 1) / table.tileWidth;
    buffer.texelsY = (height + table.tileHeight - 1) / table.tileHeight;
    const double floats =
        4.0 * static_cast<double>(table.samples.size()) * buffer.texelsX * buffer.texelsY;
    if (floats > static_cast<double>(std::numeric_limits<int>::max())) {
        throw ResolveError("sample buffer: " + std::to_string(table.samples.size()) +
                           " layers of " + std::to_string(buffer.texelsX) + "x" +
                           std::to_string(buffer.texelsY) + " texels exceed 2^31 floats");
    }
    buffer.layers = static_cast<int>(table.samples.size());
    buffer.rgba.assign(static_cast<std::size_t>(floats), 0.0f);
    return buffer;
}

Rgba SampleBuffer::at(int layer, int a, int b) const {
    const std::size_t i = index(layer, a, b);
    return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

void SampleBuffer::set(int layer, int a, int b, const Rgba& c) {
    const std::size_t i = index(layer, a, b);
    for (int ch = 0; ch < 4; ++ch) rgba[i + ch] = c[ch];
}

SampleBuffer shadeSampleBuffer(const sp::InterleavedTable& table, int width, int height,
                               const ShadeFunction& shade, const std::optional<Rgba>& offScreen) {
    SampleBuffer buffer = SampleBuffer::zeros(table, width, height);
    for (int k = 0; k < buffer.layers; ++k) {
        const sp::RegularGrid grid = sp::gridFor(table, static_cast<std::size_t>(k), width, height);
        for (int b = 0; b < buffer.texelsY; ++b) {
            for (int a = 0; a < buffer.texelsX; ++a) {
                const auto p = grid.screenPosition(a, b);
                int px = 0;
                int py = 0;
                const bool onScreen = grid.pixelOf(a, b, width, height, px, py);
                buffer.set(k, a, b, (!onScreen && offScreen) ? *offScreen : shade(p[0], p[1]));
            }
        }
    }
    return buffer;
}

Rgba RgbaImage::at(int x, int y) const {
    const std::size_t i = index(x, y);
    return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

void RgbaImage::set(int x, int y, const Rgba& c) {
    const std::size_t i = index(x, y);
    for (int ch = 0; ch < 4; ++ch) rgba[i + ch] = c[ch];
}

} // namespace weave::resolve
