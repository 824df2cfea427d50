// The dimensions beyond xy (t, lens, light, slice) of generated tables. Private to the
// library; generator.cpp calls these after the positions are final and sorted.
#pragma once

#include <cstdint>
#include <vector>

#include "weave/samplepatterns/table.hpp"

namespace weave::sp::detail {

// Stratified values for every extra dimension of `table.dims`, decorrelated from xy: in
// each pixel cell of n samples, a 1D dimension takes one value in each of the n strata
// [s/n, (s+1)/n) and a 2D one is multi-jittered (a x b strata with a * b = n, and n
// strata in each coordinate), assigned to the cell's samples in a random order. When all
// cells hold the same count the values are also stratified over the whole table (N
// strata per coordinate). Precondition: samples are grouped by cell. Values in [0,1).
void assignStratifiedDims(InterleavedTable& table, std::uint64_t seed);

// Halton values for the extra dimensions: sample k takes the radical inverses of
// sequenceIndex[k] in fixed bases (t: 5, lens: 7 and 11, light: 13 and 17, slice: 19),
// each shifted by a seeded random rotation (Cranley-Patterson). Values in [0,1).
void assignHaltonDims(InterleavedTable& table, const std::vector<std::uint64_t>& sequenceIndex,
                      std::uint64_t seed);

// The radical inverse of i in `base` (van der Corput), in [0,1).
double radicalInverse(std::uint64_t i, unsigned base);

// Stream purposes for Rng::stream, fixed so that each dimension draws the same values
// whatever else the table carries.
enum StreamPurpose : std::uint64_t {
    kStreamPositions = 0,
    kStreamT = 1,
    kStreamLens = 2,
    kStreamLight = 3,
    kStreamSlice = 4,
};

} // namespace weave::sp::detail
