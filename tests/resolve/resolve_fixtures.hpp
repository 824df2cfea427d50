// Hand-made tables for the resolve tests (independent of the pattern generators).
#pragma once

#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "weave/resolve/filter.hpp"
#include "weave/samplepatterns/table.hpp"

namespace weave::resolve::test {

// A table from explicit positions on the 1/2^bits lattice.
inline sp::InterleavedTable handTable(const std::string& name, int tw, int th, int bits,
                                      const std::vector<std::pair<double, double>>& positions) {
    sp::InterleavedTable t;
    t.name = name;
    t.tileWidth = tw;
    t.tileHeight = th;
    t.subPixelBits = bits;
    for (const auto& [x, y] : positions) {
        sp::Sample s;
        s.pos = {x, y};
        t.samples.push_back(s);
    }
    t.generator.method = "fixed";
    return t;
}

// n x n samples per pixel at the centres of an n x n sub-grid: ((i + 0.5)/n), n in {1, 2, 4}.
inline sp::InterleavedTable regularTable(int tw, int th, int n) {
    std::vector<std::pair<double, double>> p;
    for (int cy = 0; cy < th; ++cy)
        for (int cx = 0; cx < tw; ++cx)
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) p.emplace_back(cx + (i + 0.5) / n, cy + (j + 0.5) / n);
    const int bits = n == 1 ? 1 : (n == 2 ? 2 : 3);
    return handTable("regular", tw, th, bits, p);
}

// A small deterministic generator (splitmix64), so tests need no generator of the library.
struct TestRng {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
};

// Random distinct positions on the 1/16 lattice, drawn inside chosen rectangles of pixels.
struct LatticeDraw {
    TestRng rng;
    std::set<std::pair<int, int>> used;
    std::vector<std::pair<double, double>> positions;
    void inside(int x0, int y0, int w, int h) {
        for (;;) {
            const int ix = x0 * 16 + rng.below(w * 16);
            const int iy = y0 * 16 + rng.below(h * 16);
            if (used.insert({ix, iy}).second) {
                positions.emplace_back(ix / 16.0, iy / 16.0);
                return;
            }
        }
    }
};

// perCell = true: `count` random samples in every cell (stratified, "jitter"); false: `count`
// samples anywhere in the tile, so some cells may have none ("random").
inline sp::InterleavedTable randomTable(int tw, int th, int count, bool perCell,
                                        std::uint64_t seed) {
    LatticeDraw d{TestRng{seed}, {}, {}};
    if (perCell) {
        for (int cy = 0; cy < th; ++cy)
            for (int cx = 0; cx < tw; ++cx)
                for (int i = 0; i < count; ++i) d.inside(cx, cy, 1, 1);
    } else {
        for (int i = 0; i < count; ++i) d.inside(0, 0, tw, th);
    }
    return handTable(perCell ? "jitter" : "random", tw, th, 4, d.positions);
}

// Tile 8x8 with 10 samples, all in its top-left 2x2 pixels: most cells are empty and their
// nearest samples lie several cells away (the fallback's ring search must go far).
inline sp::InterleavedTable clusteredTable(std::uint64_t seed) {
    LatticeDraw d{TestRng{seed}, {}, {}};
    for (int i = 0; i < 10; ++i) d.inside(0, 0, 2, 2);
    return handTable("cluster", 8, 8, 4, d.positions);
}

// Tile 8x1, samples at x = 0 and x = 1 (y = 0.5): under lanczos3, cell 2 sees +0.024 at
// d = -2.5 and -0.135 at d = -1.5 (S < P/4: positive-only), cell 4 sees nothing within 3 px
// (fallback to the two samples at distance 3.5), cells 5-7 see only copies in the next tile.
inline sp::InterleavedTable lobeTable() {
    return handTable("lobes", 8, 1, 1, {{0.0, 0.5}, {1.0, 0.5}});
}

inline std::vector<Filter> allFilters(bool withHdr) {
    std::vector<Filter> out;
    for (const auto& name : filterNames()) {
        out.push_back(parseFilter(name));
        if (withHdr) out.push_back(parseFilter(name + "-hdr"));
    }
    return out;
}

} // namespace weave::resolve::test
