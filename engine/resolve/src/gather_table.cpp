#include "weave/resolve/gather_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>

namespace weave::resolve {

namespace {

int floorDiv(int q, int n) {
    return q >= 0 ? q / n : -((-q + n - 1) / n);
}

std::int16_t toInt16(int v, const char* what) {
    if (v < std::numeric_limits<std::int16_t>::min() ||
        v > std::numeric_limits<std::int16_t>::max())
        throw ResolveError(std::string("gather table: ") + what + " " + std::to_string(v) +
                           " does not fit the 16-bit entry field");
    return static_cast<std::int16_t>(v);
}

// A sample's coordinate along one axis, split into its pixel inside the tile and the
// fraction inside that pixel (exact: pos - floor(pos) has no rounding).
struct AxisPos {
    int pixel = 0;
    double frac = 0.0;
};

AxisPos split(double v) {
    const double f = std::floor(v);
    return {static_cast<int>(f), v - f};
}

// One pixel, along one axis, that a sample contributes to: the pixel sits in cell `cell` of
// its tile, the sample `rel` pixels away from it and `tileOffset` tiles away from its tile.
struct AxisHit {
    int rel = 0;
    int cell = 0;
    int tileOffset = 0;
    double weight = 0.0;
};

// Every pixel along one axis whose weight for the sample is non-zero, by ascending rel (and so
// ascending tileOffset for any one cell): the order the table promises.
std::vector<AxisHit> axisHits(const Filter& filter, AxisPos p, int tile) {
    std::vector<AxisHit> hits;
    const int reach = static_cast<int>(std::ceil(filter.radius())) + 1;
    for (int rel = -reach; rel <= reach; ++rel) {
        const double w = filter.axisWeight(rel, p.frac);
        if (w == 0.0) continue;
        const int q = p.pixel - rel; // the pixel's coordinate, in the sample's tile's frame
        const int tileIndex = floorDiv(q, tile);
        hits.push_back({rel, q - tileIndex * tile, -tileIndex, w});
    }
    return hits;
}

struct SampleHits {
    std::vector<AxisHit> x, y;
};

std::vector<SampleHits> allHits(const sp::InterleavedTable& table, const Filter& filter) {
    std::vector<SampleHits> out(table.samples.size());
    for (std::size_t k = 0; k < table.samples.size(); ++k) {
        out[k].x = axisHits(filter, split(table.samples[k].pos[0]), table.tileWidth);
        out[k].y = axisHits(filter, split(table.samples[k].pos[1]), table.tileHeight);
    }
    return out;
}

GatherEntry makeEntry(std::size_t k, int da, int db, int pdx, int pdy, double weight) {
    return {static_cast<std::uint32_t>(k), toInt16(da, "texel offset"),
            toInt16(db, "texel offset"),   toInt16(pdx, "pixel offset"),
            toInt16(pdy, "pixel offset"),  static_cast<float>(weight)};
}

// The sample(s) nearest to the centre of cell (cx, cy) over the periodic pattern, with equal
// weights (see the header). Dense tables: search ring by ring of cells around the cell until
// no closer sample can remain. Sparse tables (N^2 <= cells / 2, where rings would visit many
// empty cells): scan every sample's copies in the 3x3 tiles around, which hold every nearest
// copy (a copy two tiles away is over Tw farther in x than the copy in between).
std::vector<GatherEntry> nearestSamples(const sp::InterleavedTable& table,
                                        const sp::CellMasks& masks, int cx, int cy) {
    constexpr double kTie = 1e-9;
    const int tw = table.tileWidth;
    const int th = table.tileHeight;
    struct Candidate {
        double distance;
        GatherEntry entry;
    };
    std::vector<Candidate> found;
    double best = std::numeric_limits<double>::infinity();
    const auto consider = [&](std::size_t k, int da, int db) {
        const AxisPos px = split(table.samples[k].pos[0]);
        const AxisPos py = split(table.samples[k].pos[1]);
        const int relX = px.pixel + da * tw - cx;
        const int relY = py.pixel + db * th - cy;
        const double dx = static_cast<double>(relX) + (px.frac - 0.5);
        const double dy = static_cast<double>(relY) + (py.frac - 0.5);
        const double d = std::sqrt(dx * dx + dy * dy);
        if (d > best + kTie) return;
        best = std::min(best, d);
        found.push_back({d, makeEntry(k, da, db, relX, relY, 0.0)});
    };
    const double n = static_cast<double>(table.samples.size());
    if (2.0 * n * n <= static_cast<double>(table.cellCount())) {
        for (std::size_t k = 0; k < table.samples.size(); ++k)
            for (int db = -1; db <= 1; ++db)
                for (int da = -1; da <= 1; ++da) consider(k, da, db);
    } else {
        // Samples in ring r of cells are at least r - 0.5 px away along one axis.
        const int maxRing = std::max(tw, th) + 1; // every sample has a copy within this ring
        for (int ring = 0; ring <= maxRing && ring - 0.5 <= best + kTie; ++ring) {
            for (int oy = -ring; oy <= ring; ++oy) {
                for (int ox = -ring; ox <= ring; ++ox) {
                    if (std::max(std::abs(ox), std::abs(oy)) != ring) continue;
                    const int da = floorDiv(cx + ox, tw);
                    const int db = floorDiv(cy + oy, th);
                    const int cell = (cy + oy - db * th) * tw + (cx + ox - da * tw);
                    for (std::uint32_t i = masks.offsets[cell]; i < masks.offsets[cell + 1]; ++i)
                        consider(masks.indices[i], da, db);
                }
            }
        }
    }
    std::vector<GatherEntry> out;
    for (const auto& c : found)
        if (c.distance <= best + kTie) out.push_back(c.entry);
    std::sort(out.begin(), out.end(), [](const GatherEntry& a, const GatherEntry& b) {
        return std::tie(a.layer, a.texelDy, a.texelDx) < std::tie(b.layer, b.texelDy, b.texelDx);
    });
    for (auto& e : out) e.weight = static_cast<float>(1.0 / static_cast<double>(out.size()));
    return out;
}

} // namespace

std::uint32_t GatherTable::maxCount() const {
    std::uint32_t m = 0;
    for (int c = 0; c < cellCount(); ++c) m = std::max(m, count(c));
    return m;
}

int GatherTable::fallbackCells() const {
    return static_cast<int>(std::count_if(cellFlags.begin(), cellFlags.end(),
                                          [](std::uint32_t f) { return f & kCellFallback; }));
}

int GatherTable::positiveOnlyCells() const {
    return static_cast<int>(std::count_if(cellFlags.begin(), cellFlags.end(),
                                          [](std::uint32_t f) { return f & kCellPositiveOnly; }));
}

bool GatherTable::ownPixelOnly() const {
    return std::all_of(entries.begin(), entries.end(), [](const GatherEntry& e) {
        return e.texelDx == 0 && e.texelDy == 0 && e.pixelDx == 0 && e.pixelDy == 0 &&
               e.weight > 0.0f;
    });
}

std::size_t GatherTable::byteSize() const {
    return offsets.size() * sizeof(std::uint32_t) + cellFlags.size() * sizeof(std::uint32_t) +
           entries.size() * sizeof(GatherEntry);
}

std::size_t countGatherEntries(const sp::InterleavedTable& table, const Filter& filter) {
    std::size_t total = 0;
    for (const auto& s : table.samples) {
        total += axisHits(filter, split(s.pos[0]), table.tileWidth).size() *
                 axisHits(filter, split(s.pos[1]), table.tileHeight).size();
    }
    return total;
}

GatherTable buildGatherTable(const sp::InterleavedTable& table, const Filter& filter,
                             std::size_t maxEntries) {
    sp::validate(table, table.name.empty() ? "table" : table.name);
    const std::size_t raw = countGatherEntries(table, filter);
    const std::size_t cap =
        std::min<std::size_t>(maxEntries, std::numeric_limits<std::uint32_t>::max() / 2);
    if (raw > cap) {
        std::ostringstream msg;
        msg << "gather table for table '" << table.name << "' (tile " << table.tileWidth << "x"
            << table.tileHeight << ", " << table.samples.size() << " samples) with filter "
            << filter.name() << " needs " << raw << " entries (" << raw * sizeof(GatherEntry)
            << " bytes), more than the cap of " << cap
            << " entries; use a smaller tile, fewer samples or a narrower filter";
        throw ResolveError(msg.str());
    }

    const int tw = table.tileWidth;
    const int cells = table.cellCount();
    const std::vector<SampleHits> hits = allHits(table, filter);

    // Pass 1: per cell, the signed and positive weight sums of its raw list.
    std::vector<double> signedSum(cells, 0.0), positiveSum(cells, 0.0);
    std::vector<std::uint32_t> rawCount(cells, 0), positiveCount(cells, 0);
    for (const auto& h : hits) {
        for (const auto& hy : h.y) {
            for (const auto& hx : h.x) {
                const int cell = hy.cell * tw + hx.cell;
                const double w = hx.weight * hy.weight;
                signedSum[cell] += w;
                ++rawCount[cell];
                if (w > 0.0) {
                    positiveSum[cell] += w;
                    ++positiveCount[cell];
                }
            }
        }
    }

    // Per cell: which rule applies, the normaliser, the final count.
    GatherTable out;
    out.tileWidth = tw;
    out.tileHeight = table.tileHeight;
    out.layers = static_cast<std::uint32_t>(table.samples.size());
    out.filter = filter;
    out.cellFlags.assign(cells, 0);
    out.offsets.assign(cells + 1, 0);
    std::vector<double> normaliser(cells, 1.0);
    std::vector<std::pair<int, std::vector<GatherEntry>>> fallbacks; // sparse: few cells
    const sp::CellMasks masks = sp::buildCellMasks(table);
    for (int c = 0; c < cells; ++c) {
        std::uint32_t n = rawCount[c];
        if (positiveSum[c] <= 0.0) {
            out.cellFlags[c] = kCellFallback;
            fallbacks.emplace_back(c, nearestSamples(table, masks, c % tw, c / tw));
            n = static_cast<std::uint32_t>(fallbacks.back().second.size());
        } else if (signedSum[c] < kMinSignedWeightFraction * positiveSum[c]) {
            out.cellFlags[c] = kCellPositiveOnly;
            normaliser[c] = positiveSum[c];
            n = positiveCount[c];
        } else {
            normaliser[c] = signedSum[c];
        }
        if (std::size_t{out.offsets[c]} + n > cap)
            throw ResolveError("gather table: the fallback entries pass the cap of " +
                               std::to_string(cap) + " entries");
        out.offsets[c + 1] = out.offsets[c] + n;
    }

    // Pass 2: fill, in the same order as pass 1 (layer, then db, then da within a cell).
    out.entries.resize(out.offsets[cells]);
    std::vector<std::uint32_t> cursor(out.offsets.begin(), out.offsets.end() - 1);
    for (std::size_t k = 0; k < hits.size(); ++k) {
        for (const auto& hy : hits[k].y) {
            for (const auto& hx : hits[k].x) {
                const int cell = hy.cell * tw + hx.cell;
                const double w = hx.weight * hy.weight;
                if (out.cellFlags[cell] & kCellFallback) continue;
                if ((out.cellFlags[cell] & kCellPositiveOnly) && w <= 0.0) continue;
                out.entries[cursor[cell]++] = makeEntry(k, hx.tileOffset, hy.tileOffset, hx.rel,
                                                        hy.rel, w / normaliser[cell]);
            }
        }
    }
    for (const auto& [c, list] : fallbacks)
        std::copy(list.begin(), list.end(), out.entries.begin() + out.offsets[c]);
    return out;
}

} // namespace weave::resolve
