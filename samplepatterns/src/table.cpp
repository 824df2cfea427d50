#include "weave/samplepatterns/table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <sstream>
#include <utility>

namespace weave::sp {

std::vector<std::string> DimSet::names() const {
    std::vector<std::string> out{"x", "y"};
    if (t) out.emplace_back("t");
    if (lens) out.emplace_back("lens");
    if (light) out.emplace_back("light");
    if (slice) out.emplace_back("slice");
    return out;
}

DimSet DimSet::parse(const std::string& list) {
    DimSet dims;
    bool sawXY = false;
    std::stringstream stream(list);
    std::string item;
    while (std::getline(stream, item, ',')) {
        if (item == "xy") {
            sawXY = true;
        } else if (item == "t") {
            dims.t = true;
        } else if (item == "lens") {
            dims.lens = true;
        } else if (item == "light") {
            dims.light = true;
        } else if (item == "slice") {
            dims.slice = true;
        } else {
            throw TableError("--dims: unknown dimension '" + item +
                             "' (expected xy, then any of t, lens, light, slice)");
        }
    }
    if (!sawXY) throw TableError("--dims: '" + list + "' must start with xy (e.g. xy or xy,t)");
    return dims;
}

std::string DimSet::shortName() const {
    // Single-letter suffixes for the common one-extra-dimension tables (xyt, xys, xyl);
    // longer combinations spell each dimension out.
    if (onlyXY()) return "xy";
    if (t && !lens && !light && !slice) return "xyt";
    if (slice && !t && !lens && !light) return "xys";
    if (light && !t && !lens && !slice) return "xyl";
    std::string out = "xy";
    for (const auto& n : names())
        if (n != "x" && n != "y") out += "-" + n;
    return out;
}

int InterleavedTable::cellOf(std::size_t k) const {
    const auto& p = samples[k].pos;
    const int cx = std::clamp(static_cast<int>(std::floor(p[0])), 0, tileWidth - 1);
    const int cy = std::clamp(static_cast<int>(std::floor(p[1])), 0, tileHeight - 1);
    return cy * tileWidth + cx;
}

int defaultSubPixelBits(double spp) {
    const double needed = 2.0 * std::sqrt(std::max(spp, 1.0));
    int bits = kHardwareSubPixelBits;
    while ((1 << bits) < needed && bits < InterleavedTable::kMaxSubPixelBits) ++bits;
    return bits;
}

namespace {

std::string sampleWhere(const std::string& where, std::size_t k, const char* field) {
    return where + ": samples[" + std::to_string(k) + "]." + field;
}

void checkUnit(double v, const std::string& what) {
    if (!std::isfinite(v)) throw TableError(what + " is not finite");
    if (v < 0.0 || v >= 1.0) {
        std::ostringstream s;
        s << what << " = " << v << " is outside [0,1)";
        throw TableError(s.str());
    }
}

} // namespace

void validate(const InterleavedTable& table, const std::string& where) {
    const int maxTile = InterleavedTable::kMaxTileSize;
    if (table.tileWidth < 1 || table.tileHeight < 1 || table.tileWidth > maxTile ||
        table.tileHeight > maxTile) {
        throw TableError(where + ": tile " + std::to_string(table.tileWidth) + "x" +
                         std::to_string(table.tileHeight) + " must be between 1x1 and " +
                         std::to_string(maxTile) + "x" + std::to_string(maxTile));
    }
    if (table.subPixelBits < 0 || table.subPixelBits > InterleavedTable::kMaxSubPixelBits) {
        throw TableError(where + ": subPixelBits " + std::to_string(table.subPixelBits) +
                         " must be between 0 and " +
                         std::to_string(InterleavedTable::kMaxSubPixelBits));
    }
    if (table.samples.empty()) throw TableError(where + ": samples: the table has no samples");

    const double k = table.lattice();
    std::set<std::pair<long long, long long>> occupied;
    for (std::size_t i = 0; i < table.samples.size(); ++i) {
        const Sample& s = table.samples[i];
        for (int axis = 0; axis < 2; ++axis) {
            const double v = s.pos[axis];
            const double extent = axis == 0 ? table.tileWidth : table.tileHeight;
            const std::string what = sampleWhere(where, i, axis == 0 ? "pos[0]" : "pos[1]");
            if (!std::isfinite(v)) throw TableError(what + " is not finite");
            if (v < 0.0 || v >= extent) {
                std::ostringstream msg;
                msg << what << " = " << v << " is outside the tile [0," << extent << ")";
                throw TableError(msg.str());
            }
            const double scaled = v * k;
            if (std::abs(scaled - std::round(scaled)) > 1e-9 * std::max(1.0, scaled)) {
                // The shortest text that reads back as v: 0.3 as the file wrote it, not
                // 0.29999999999999999.
                std::array<char, 32> text{};
                const auto end = std::to_chars(text.data(), text.data() + text.size(), v).ptr;
                std::ostringstream msg;
                msg << what << " = " << std::string(text.data(), end) << " is not on the 1/"
                    << table.lattice() << " lattice of subPixelBits " << table.subPixelBits;
                throw TableError(msg.str());
            }
        }
        const auto key = std::make_pair(std::llround(s.pos[0] * k), std::llround(s.pos[1] * k));
        if (!occupied.insert(key).second) {
            std::ostringstream msg;
            msg << sampleWhere(where, i, "pos") << " = [" << s.pos[0] << ", " << s.pos[1]
                << "] duplicates the quantised position of an earlier sample";
            throw TableError(msg.str());
        }
        if (table.dims.t) checkUnit(s.t, sampleWhere(where, i, "t"));
        if (table.dims.lens) {
            checkUnit(s.lens[0], sampleWhere(where, i, "lens[0]"));
            checkUnit(s.lens[1], sampleWhere(where, i, "lens[1]"));
        }
        if (table.dims.light) {
            checkUnit(s.light[0], sampleWhere(where, i, "light[0]"));
            checkUnit(s.light[1], sampleWhere(where, i, "light[1]"));
        }
        if (table.dims.slice) checkUnit(s.slice, sampleWhere(where, i, "slice"));
    }
}

std::uint32_t CellMasks::minCount() const {
    std::uint32_t m = ~0u;
    for (int c = 0; c < cellCount(); ++c) m = std::min(m, count(c));
    return m;
}

std::uint32_t CellMasks::maxCount() const {
    std::uint32_t m = 0;
    for (int c = 0; c < cellCount(); ++c) m = std::max(m, count(c));
    return m;
}

CellMasks buildCellMasks(const InterleavedTable& table) {
    CellMasks masks;
    masks.tileWidth = table.tileWidth;
    masks.tileHeight = table.tileHeight;
    const int cells = table.cellCount();
    masks.offsets.assign(cells + 1, 0);
    for (std::size_t k = 0; k < table.samples.size(); ++k) ++masks.offsets[table.cellOf(k) + 1];
    for (int c = 0; c < cells; ++c) masks.offsets[c + 1] += masks.offsets[c];
    masks.indices.resize(table.samples.size());
    std::vector<std::uint32_t> cursor(masks.offsets.begin(), masks.offsets.end() - 1);
    for (std::size_t k = 0; k < table.samples.size(); ++k)
        masks.indices[cursor[table.cellOf(k)]++] = static_cast<std::uint32_t>(k);
    return masks;
}

bool RegularGrid::pixelOf(int a, int b, int width, int height, int& px, int& py) const {
    const auto p = screenPosition(a, b);
    if (p[0] < 0.0 || p[1] < 0.0 || p[0] >= width || p[1] >= height) return false;
    px = static_cast<int>(std::floor(p[0]));
    py = static_cast<int>(std::floor(p[1]));
    return true;
}

RegularGrid gridFor(const InterleavedTable& table, std::size_t k, int width, int height) {
    if (k >= table.samples.size())
        throw TableError("gridFor: sample " + std::to_string(k) + " is not in the table");
    if (width < 1 || height < 1)
        throw TableError("gridFor: image size " + std::to_string(width) + "x" +
                         std::to_string(height) + " must be at least 1x1");
    RegularGrid grid;
    grid.sample = k;
    grid.texelsX = (width + table.tileWidth - 1) / table.tileWidth;
    grid.texelsY = (height + table.tileHeight - 1) / table.tileHeight;
    grid.spacingX = table.tileWidth;
    grid.spacingY = table.tileHeight;
    grid.origin = table.samples[k].pos;
    return grid;
}

} // namespace weave::sp
