// Internal entry points of the blue-noise generator, exposed for tests and benchmarks.
// Not a stable API: generateTable() (generator.hpp) is what programs call.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace weave::sp::detail {

using Point = std::array<double, 2>; // tile pixels

// Toroidal soft-disk repulsion over a Tw x Th tile. Moves `points` in place for
// `iterations` Jacobi steps; every distance is taken on the torus, so the tile repeats
// without seams. With `keepInCells`, each point stays in the pixel cell it starts in (the
// cell of its initial position after wrapping). Robust to any start: coincident or nearly
// coincident points are pushed apart along a hashed direction, steps are bounded, and the
// result is finite and inside [0,Tw) x [0,Th) (points that come in non-finite are first
// reset to the tile origin). Deterministic: same input, same output, bit for bit.
void relaxContinuous(std::vector<Point>& points, int tileWidth, int tileHeight, int iterations,
                     bool keepInCells = false);

// The 1/K sub-pixel lattice of a tile: lattice point (gx, gy), gx in [0, K Tw), gy in
// [0, K Th), lies at (gx/K, gy/K) pixels. Keys are gy * K Tw + gx.
struct Lattice {
    int tileWidth = 1;
    int tileHeight = 1;
    int k = 1;

    std::int64_t width() const { return std::int64_t(k) * tileWidth; }
    std::int64_t height() const { return std::int64_t(k) * tileHeight; }
    std::uint64_t pointCount() const { return std::uint64_t(width()) * std::uint64_t(height()); }
    std::uint64_t key(std::int64_t gx, std::int64_t gy) const {
        return std::uint64_t(gy * width() + gx);
    }
    std::int64_t gx(std::uint64_t key) const { return std::int64_t(key % std::uint64_t(width())); }
    std::int64_t gy(std::uint64_t key) const { return std::int64_t(key / std::uint64_t(width())); }
    Point position(std::uint64_t key) const { return {double(gx(key)) / k, double(gy(key)) / k}; }
    int cellOf(std::uint64_t key) const { return int(gy(key) / k) * tileWidth + int(gx(key) / k); }
};

// Maps points to distinct lattice points: each to the lattice point at the lower-left of
// the 1/K square that holds it (uniform points give uniform lattice points); a point
// whose lattice point is taken moves to the nearest free one (toroidal distance, within
// its pixel cell when `keepInCells`). Points are handled in order. Precondition: fewer
// points than lattice points (than K^2 per cell with `keepInCells`), points inside the tile.
std::vector<std::uint64_t> snapToLattice(const std::vector<Point>& points, const Lattice& lattice,
                                         bool keepInCells);

// Discrete blue-noise relaxation on the lattice, in the manner of void and cluster
// (Ulichney 1993): repeatedly lifts the sample of highest energy (the tightest cluster) and
// puts it on the free lattice point of lowest energy (the largest void) when that lowers
// the total, under the toroidal soft-disk pair energy of relaxContinuous. With
// `keepInCells` a sample only moves inside its pixel cell, so per-cell counts are kept.
// `occupied` holds distinct keys of `lattice` and is replaced by the final keys (same
// count). Stops when no sample can improve or after `maxMoves` tries. Needs
// about 21 bytes per lattice point; throws std::logic_error above 2^31 lattice points.
// Returns the number of moves made.
std::size_t relaxOnLattice(std::vector<std::uint64_t>& occupied, const Lattice& lattice,
                           bool keepInCells, std::size_t maxMoves);

// Lowers the highest peaks of the tile periodogram (tilePeriodogram in analysis.hpp) of a
// lattice pattern: `rounds` times, every sample in turn tries one random move of up to 0.3
// hexagonal spacings (inside its cell with `keepInCells`) and keeps it when the sum of
// (P(k) / envelope(k))^4 over the harmonics up to twice the sample rate falls, envelope
// clamp(|k|^2 / N, 0.03, 1) so that low frequencies stay low. The minimum distance never
// drops below min(its starting value, spacingFloor hexagonal spacings). O(rounds N^2)
// time; meant for N up to about a thousand. Deterministic for a given seed. Returns the
// moves kept.
std::size_t flattenSpectrum(std::vector<std::uint64_t>& keys, const Lattice& lattice,
                            bool keepInCells, double spacingFloor, int rounds, std::uint64_t seed);

} // namespace weave::sp::detail
