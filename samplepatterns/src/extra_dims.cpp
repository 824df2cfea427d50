// Extra dimensions of generated tables (extra_dims.hpp).
#include "extra_dims.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "prng.hpp"

namespace weave::sp::detail {

namespace {

// The largest double below 1: values built as (stratum + offset) / n may round up to 1.
double belowOne(double v) {
    return std::min(v, std::nextafter(1.0, 0.0));
}

std::vector<std::uint32_t> permutation(std::size_t n, Rng& rng) {
    std::vector<std::uint32_t> p(n);
    std::iota(p.begin(), p.end(), 0u);
    rng.shuffle(p);
    return p;
}

// The samples of each cell, as [begin, end) ranges into table.samples.
struct CellRanges {
    std::vector<std::size_t> begin; // cellCount + 1
    bool uniform = true;            // every cell holds the same count
    std::size_t count(std::size_t c) const { return begin[c + 1] - begin[c]; }
};

CellRanges cellRanges(const InterleavedTable& table) {
    CellRanges r;
    r.begin.assign(std::size_t(table.cellCount()) + 1, 0);
    for (std::size_t k = 0; k < table.samples.size(); ++k)
        ++r.begin[std::size_t(table.cellOf(k)) + 1];
    for (std::size_t c = 1; c < r.begin.size(); ++c) r.begin[c] += r.begin[c - 1];
    for (std::size_t c = 1; c + 1 < r.begin.size(); ++c)
        r.uniform = r.uniform && r.count(c) == r.count(0);
    return r;
}

// The offset inside stratum `slot` of cell `cell`: with uniform counts, each cell takes
// its own sub-stratum (a per-slot permutation of the cells), so that over the table the
// values fill N strata; otherwise plain jitter.
class StratumOffsets {
public:
    StratumOffsets(const CellRanges& cells, Rng& rng) : rng_(rng) {
        cellCount_ = cells.begin.size() - 1;
        if (!cells.uniform) return;
        const std::size_t n = cells.count(0);
        for (std::size_t s = 0; s < n; ++s) perSlot_.push_back(permutation(cellCount_, rng));
    }
    double operator()(std::size_t slot, std::size_t cell) {
        if (perSlot_.empty()) return rng_.uniform();
        return (perSlot_[slot][cell] + rng_.uniform()) / double(cellCount_);
    }

private:
    Rng& rng_;
    std::size_t cellCount_ = 0;
    std::vector<std::vector<std::uint32_t>> perSlot_;
};

template <class Set>
void assign1D(InterleavedTable& table, const CellRanges& cells, Rng rng, Set set) {
    StratumOffsets offsets(cells, rng);
    for (std::size_t c = 0; c + 1 < cells.begin.size(); ++c) {
        const std::size_t n = cells.count(c);
        const auto slots = permutation(n, rng);
        for (std::size_t j = 0; j < n; ++j)
            set(table.samples[cells.begin[c] + j],
                belowOne((slots[j] + offsets(slots[j], c)) / double(n)));
    }
}

template <class Set>
void assign2D(InterleavedTable& table, const CellRanges& cells, Rng rng, Set set) {
    StratumOffsets uOffsets(cells, rng), vOffsets(cells, rng);
    for (std::size_t c = 0; c + 1 < cells.begin.size(); ++c) {
        const std::size_t n = cells.count(c);
        std::size_t a = std::size_t(std::sqrt(double(n)));
        while (a > 1 && n % a != 0) --a;
        const std::size_t b = n / std::max<std::size_t>(a, 1);
        // Multi-jittered: point (i, j) is in 2D stratum (i, j) of a x b, and in 1D slot
        // i*b + colPerm[i][j] of u and j*a + rowPerm[j][i] of v.
        std::vector<std::vector<std::uint32_t>> colPerm, rowPerm;
        for (std::size_t i = 0; i < a; ++i) colPerm.push_back(permutation(b, rng));
        for (std::size_t j = 0; j < b; ++j) rowPerm.push_back(permutation(a, rng));
        const auto order = permutation(n, rng);
        for (std::size_t p = 0; p < n; ++p) {
            const std::size_t i = order[p] / b, j = order[p] % b;
            const std::size_t uSlot = i * b + colPerm[i][j], vSlot = j * a + rowPerm[j][i];
            const double u = belowOne((double(uSlot) + uOffsets(uSlot, c)) / double(n));
            const double v = belowOne((double(vSlot) + vOffsets(vSlot, c)) / double(n));
            set(table.samples[cells.begin[c] + p], u, v);
        }
    }
}

} // namespace

double radicalInverse(std::uint64_t i, unsigned base) {
    const double inverseBase = 1.0 / base;
    double value = 0.0, scale = inverseBase;
    while (i > 0) {
        value += double(i % base) * scale;
        i /= base;
        scale *= inverseBase;
    }
    return belowOne(value);
}

void assignStratifiedDims(InterleavedTable& table, std::uint64_t seed) {
    const CellRanges cells = cellRanges(table);
    const DimSet& d = table.dims;
    if (d.t)
        assign1D(table, cells, Rng::stream(seed, kStreamT), [](Sample& s, double v) { s.t = v; });
    if (d.slice)
        assign1D(table, cells, Rng::stream(seed, kStreamSlice),
                 [](Sample& s, double v) { s.slice = v; });
    if (d.lens)
        assign2D(table, cells, Rng::stream(seed, kStreamLens), [](Sample& s, double u, double v) {
            s.lens = {u, v};
        });
    if (d.light)
        assign2D(table, cells, Rng::stream(seed, kStreamLight), [](Sample& s, double u, double v) {
            s.light = {u, v};
        });
}

void assignHaltonDims(InterleavedTable& table, const std::vector<std::uint64_t>& sequenceIndex,
                      std::uint64_t seed) {
    const auto rotated = [&](std::size_t k, unsigned base, double shift) {
        const double v = radicalInverse(sequenceIndex[k], base) + shift;
        return belowOne(v >= 1.0 ? v - 1.0 : v);
    };
    Rng rng = Rng::stream(seed, kStreamT);
    const double tShift = rng.uniform(), lensU = rng.uniform(), lensV = rng.uniform();
    const double lightU = rng.uniform(), lightV = rng.uniform(), sliceShift = rng.uniform();
    for (std::size_t k = 0; k < table.samples.size(); ++k) {
        Sample& s = table.samples[k];
        if (table.dims.t) s.t = rotated(k, 5, tShift);
        if (table.dims.lens) s.lens = {rotated(k, 7, lensU), rotated(k, 11, lensV)};
        if (table.dims.light) s.light = {rotated(k, 13, lightU), rotated(k, 17, lightV)};
        if (table.dims.slice) s.slice = rotated(k, 19, sliceShift);
    }
}

} // namespace weave::sp::detail
