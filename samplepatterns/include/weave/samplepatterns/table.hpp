// The interleaved sample table: the fixed table of sample patterns that the modelled
// hardware has wired in (DESIGN.md section 1), and what follows from it for a screen.
//
// Conventions, used by every function in this library:
//  - positions are in pixels of the tile, origin at the tile's upper-left corner,
//    x to the right, y down (the Vulkan framebuffer convention);
//  - pixel (x, y) of the screen lies at tile cell (x mod Tw, y mod Th);
//  - a sample belongs to the cell whose pixel square [cx, cx+1) x [cy, cy+1) holds it.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace weave::sp {

// Thrown by parsing, validation and generation with a message that names the file,
// the field and the sample at fault; never used for programming errors.
class TableError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The pattern dimensions beyond xy that a table may carry (DESIGN.md section 1).
struct DimSet {
    bool t = false;     // shutter time in [0,1): motion blur
    bool lens = false;  // point on the lens in [0,1)^2: depth of field
    bool light = false; // point on an area light in [0,1)^2: soft shadows
    bool slice = false; // volume slice offset in [0,1)

    bool onlyXY() const { return !t && !lens && !light && !slice; }
    // Names in table order: "x", "y", then those present of "t", "lens", "light", "slice".
    std::vector<std::string> names() const;
    // Parses "xy", "xy,t", "xy,lens,t"...; throws TableError naming the bad entry.
    static DimSet parse(const std::string& list);
    // "xy", "xyt", "xys", "xyl", "xy-lens" ...: the suffix used in shipped table names.
    std::string shortName() const;
    bool operator==(const DimSet&) const = default;
};

struct Sample {
    std::array<double, 2> pos{};   // tile pixels, [0,Tw) x [0,Th)
    double t = 0.0;                // only meaningful when the table's dims have t
    std::array<double, 2> lens{};  // only with dims.lens
    std::array<double, 2> light{}; // only with dims.light
    double slice = 0.0;            // only with dims.slice
};

// How a table was made, recorded in the file so that it can be regenerated bit for bit.
struct GeneratorRecord {
    std::string method; // "bluenoise", "jitter", "halton", "random", "regular", "fixed"
    std::uint64_t seed = 0;
    nlohmann::json parameters = nlohmann::json::object();
};

struct InterleavedTable {
    std::string name;
    int tileWidth = 1;
    int tileHeight = 1;
    int subPixelBits = 0; // positions lie on the 1/K lattice, K = 2^subPixelBits
    DimSet dims;
    std::vector<Sample> samples;
    GeneratorRecord generator;

    static constexpr int kMaxSubPixelBits = 16;
    static constexpr int kMaxTileSize = 4096;

    int lattice() const { return 1 << subPixelBits; } // K
    std::size_t sampleCount() const { return samples.size(); }
    int cellCount() const { return tileWidth * tileHeight; }
    // Mean samples per pixel (N / (Tw Th)); per-cell counts may differ unless stratified.
    double samplesPerPixel() const { return double(samples.size()) / cellCount(); }
    // The cell (x, y) of the tile that holds sample k, as a row-major index y*Tw + x.
    int cellOf(std::size_t k) const;
};

// The sub-pixel precision of the modelled hardware: every Vulkan driver reports
// sampleLocationSubPixelBits = 4 (a 1/16-pixel lattice), and so would the proposed hardware.
inline constexpr int kHardwareSubPixelBits = 4;

// The default lattice for a table of `spp` samples per pixel: the hardware's 4 bits (K = 16),
// or where that leaves fewer than 4 lattice points per sample (spp > 64), the coarsest
// K = 2^b with K >= 2 sqrt(spp): at most a quarter of the candidates enabled, so that blue
// noise has room and stratification a choice (1024 spp: 6 bits, K = 64).
int defaultSubPixelBits(double spp);

// Checks every invariant of a table; throws TableError whose message starts with `where`
// (a file name or "table") and names the field or sample: tile sizes in [1, kMaxTileSize],
// subPixelBits in [0, kMaxSubPixelBits], at least one sample, finite positions inside the
// tile, positions on the 1/K lattice, no two samples on one quantised position, extra
// dimensions in [0,1).
void validate(const InterleavedTable& table, const std::string& where = "table");

// Per-cell sample masks (DESIGN.md section 1): for each cell, row-major, the indices of the
// table's samples that fall inside it, in table order. Every sample is in exactly one cell.
struct CellMasks {
    int tileWidth = 0;
    int tileHeight = 0;
    std::vector<std::uint32_t>
        offsets; // cellCount()+1 entries; cell c owns [offsets[c], offsets[c+1])
    std::vector<std::uint32_t> indices; // sample indices, contiguous per cell

    int cellCount() const { return tileWidth * tileHeight; }
    std::uint32_t count(int cell) const { return offsets[cell + 1] - offsets[cell]; }
    std::uint32_t minCount() const;
    std::uint32_t maxCount() const;
};
CellMasks buildCellMasks(const InterleavedTable& table);

// The regular grid that sample k of the table spans over a W x H screen: texel (a, b) is the
// point sample at pos_k + (a Tw, b Th). Texels whose position falls outside the screen exist
// in the grid image (it is ceil(W/Tw) x ceil(H/Th) for every k) but carry no pixel.
struct RegularGrid {
    std::size_t sample = 0;
    int texelsX = 0;                // ceil(W / Tw)
    int texelsY = 0;                // ceil(H / Th)
    double spacingX = 0;            // Tw pixels
    double spacingY = 0;            // Th pixels
    std::array<double, 2> origin{}; // screen position of texel (0, 0) = pos_k

    std::array<double, 2> screenPosition(int a, int b) const {
        return {origin[0] + a * spacingX, origin[1] + b * spacingY};
    }
    // The screen pixel that texel (a, b) falls in, or false when it lies off screen.
    bool pixelOf(int a, int b, int width, int height, int& px, int& py) const;
};
RegularGrid gridFor(const InterleavedTable& table, std::size_t k, int width, int height);

} // namespace weave::sp
