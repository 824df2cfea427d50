// The moves of pattern optimisation (pattern_optimize.hpp): one sample of the table goes to
// another point of the table's 1/K lattice inside its own pixel, or with stratification
// inside its own stratum of that pixel, never onto a point another sample holds. A move
// therefore keeps every pixel's sample count, and with strata every stratum's one sample: the
// table stays valid (sp::validate) and keeps its masks' sizes, which is what lets a mask
// session swap it in place (Backend::setTable).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "weave/samplepatterns/table.hpp"

namespace weave::optimize {

class OptimizeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// SplitMix64 (Steele, Lea and Flood 2014): small, fast and the same sequence on every
// platform, which std's distributions are not. Same seed, same moves, same table.
class Rng {
public:
    explicit Rng(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next();
    std::uint32_t below(std::uint32_t n); // in [0, n), n >= 1: multiply-shift, bias < n / 2^32
    double uniform();                     // [0, 1), 53 bits

private:
    std::uint64_t state_;
};

// A pixel split into columns x rows strata of equal size, one sample each (spp = columns x
// rows): columns the smallest divisor of spp that is at least sqrt(spp), rows spp / columns
// (4: 2x2, 8: 4x2, 16: 4x4, 2: 2x1, 3: 3x1).
struct Strata {
    int columns = 1;
    int rows = 1;
};
Strata strataFor(int spp);

// Where `table` breaks stratification: "" when every pixel has columns x rows samples, one in
// each stratum, and the lattice divides into the strata; else a sentence naming the first
// pixel (or the lattice) at fault.
std::string stratificationProblem(const sp::InterleavedTable& table, Strata strata);

struct Move {
    std::size_t sample = 0;
    std::array<int, 2> from{}; // lattice coordinates in the tile: position * K
    std::array<int, 2> to{};
};

class MoveGenerator {
public:
    // `table` must be valid (positions on its lattice, none shared); with `stratified` it
    // must be stratified (stratificationProblem), else OptimizeError with that sentence.
    MoveGenerator(const sp::InterleavedTable& table, bool stratified);

    // A move of a sample chosen uniformly: half the time a step of at most 2 lattice points
    // in x and y, else a point drawn uniformly from the sample's region (pixel or stratum);
    // always to a free point of that region and never to where the sample is. A sample alone
    // in a region with no free point is never chosen; OptimizeError when no sample can move.
    Move propose(Rng& rng) const;
    // Applies `move` to `table` (the generator's table as it is now) and to the occupancy.
    void apply(sp::InterleavedTable& table, const Move& move);
    // The position of lattice point `point`, in tile pixels.
    std::array<double, 2> position(std::array<int, 2> point) const;

private:
    struct Region {
        int x0, y0, width, height; // in lattice points of the tile
    };
    Region regionOf(std::array<int, 2> point) const;
    bool occupied(std::array<int, 2> point) const;
    std::size_t cellIndex(std::array<int, 2> point) const;

    int lattice_;      // K
    int latticeWidth_; // Tw K
    int latticeHeight_;
    int regionWidth_; // K, or K / columns with strata
    int regionHeight_;
    std::vector<std::array<int, 2>> points_; // each sample's lattice point
    std::vector<std::uint8_t> occupied_;     // latticeWidth x latticeHeight
    std::vector<std::size_t> movable_;       // samples whose region has a free point
};

// The lattice point of every sample of `table` (position * K, exact on a valid table).
std::vector<std::array<int, 2>> latticePoints(const sp::InterleavedTable& table);

// `table` with its samples in the generators' order (by cell, row-major; then by y, then x):
// the order a written optimised table has, whatever order its moves left.
sp::InterleavedTable canonicalOrder(sp::InterleavedTable table);

} // namespace weave::optimize
