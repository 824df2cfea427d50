// Shared helpers of the volume tests: scene files with small volumes, the reference at the
// rays a table's grids cast, and error measures.
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "weave/io/image.hpp"
#include "weave/samplepatterns/table.hpp"
#include "weave/volume/reference.hpp"

namespace weave::volume::test {

inline std::filesystem::path tempDir(const std::string& name) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("weave-volume-" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline void writeBytes(const std::filesystem::path& file, const std::vector<std::uint8_t>& bytes) {
    std::ofstream(file, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

inline void writeText(const std::filesystem::path& file, const std::string& text) {
    std::ofstream(file) << text;
}

// A perspective camera 4 units in front of the origin looking at it, z up.
inline std::string cameraJson() {
    return R"({"type": "perspective", "eye": [0.6, -4.0, 0.8], "target": [0, 0, 0], "up": [0, 0, 1],
               "fov": 40, "near": 0.5, "far": 20})";
}

// The screen position each pixel's (box-filtered, one sample per pixel) value comes from with
// a 1-spp table: the table sample inside the pixel's tile cell, in the pixel's tile.
inline glm::dvec2 tableSamplePosition(const sp::InterleavedTable& table, int x, int y) {
    const int cx = x % table.tileWidth, cy = y % table.tileHeight;
    for (const sp::Sample& s : table.samples)
        if (int(std::floor(s.pos[0])) == cx && int(std::floor(s.pos[1])) == cy)
            return {s.pos[0] + (x - cx), s.pos[1] + (y - cy)};
    FAIL("table " << table.name << " has no sample in cell " << cx << "," << cy);
    return {};
}

// Root mean square difference over rgb.
inline double rmse(const io::Image& a, const io::Image& b) {
    REQUIRE(a.width() == b.width());
    REQUIRE(a.height() == b.height());
    double sum = 0;
    for (std::size_t i = 0; i < a.pixelCount(); ++i) {
        const io::Rgba p = a.data()[i], q = b.data()[i];
        const double dr = double(p.r) - double(q.r), dg = double(p.g) - double(q.g),
                     db = double(p.b) - double(q.b);
        sum += dr * dr + dg * dg + db * db;
    }
    return std::sqrt(sum / (3.0 * double(a.pixelCount())));
}

// A 5x5 box blur (clamped at the border): keeps depth-aliasing rings, averages fine noise,
// so the error after it is the structured part (DESIGN.md section 6's low-pass error).
inline io::Image boxBlur(const io::Image& image) {
    io::Image out(image.width(), image.height());
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            double r = 0, g = 0, b = 0, n = 0;
            for (int dy = -2; dy <= 2; ++dy)
                for (int dx = -2; dx <= 2; ++dx) {
                    const int u = x + dx, v = y + dy;
                    if (u < 0 || v < 0 || u >= image.width() || v >= image.height()) continue;
                    const io::Rgba p = image.at(u, v);
                    r += double(p.r), g += double(p.g), b += double(p.b), n += 1;
                }
            out.at(x, y) = {float(r / n), float(g / n), float(b / n), 1.0f};
        }
    return out;
}

inline bool allFinite(const io::Image& image) {
    for (std::size_t i = 0; i < image.pixelCount(); ++i) {
        const io::Rgba p = image.data()[i];
        if (!std::isfinite(p.r) || !std::isfinite(p.g) || !std::isfinite(p.b) ||
            !std::isfinite(p.a))
            return false;
    }
    return true;
}

} // namespace weave::volume::test
