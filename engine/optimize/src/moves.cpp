#include "weave/optimize/moves.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

namespace weave::optimize {

std::uint64_t Rng::next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

std::uint32_t Rng::below(std::uint32_t n) {
    // The top 32 bits scaled to [0, n): a product that fits 64 bits.
    return static_cast<std::uint32_t>(((next() >> 32) * n) >> 32);
}

double Rng::uniform() {
    return double(next() >> 11) * 0x1.0p-53;
}

Strata strataFor(int spp) {
    if (spp < 1) throw OptimizeError("strata: spp " + std::to_string(spp) + " must be at least 1");
    int columns = spp;
    for (int c = 1; c <= spp; ++c)
        if (spp % c == 0 && c * c >= spp) {
            columns = c;
            break;
        }
    return {columns, spp / columns};
}

std::vector<std::array<int, 2>> latticePoints(const sp::InterleavedTable& table) {
    const double k = table.lattice();
    std::vector<std::array<int, 2>> points;
    points.reserve(table.samples.size());
    for (const sp::Sample& s : table.samples)
        points.push_back({int(std::lround(s.pos[0] * k)), int(std::lround(s.pos[1] * k))});
    return points;
}

std::string stratificationProblem(const sp::InterleavedTable& table, Strata strata) {
    const int k = table.lattice();
    if (k % strata.columns != 0 || k % strata.rows != 0)
        return "the 1/" + std::to_string(k) + " px lattice does not divide into " +
               std::to_string(strata.columns) + "x" + std::to_string(strata.rows) +
               " strata per pixel";
    const int perPixel = strata.columns * strata.rows;
    std::vector<int> count(std::size_t(table.cellCount()) * std::size_t(perPixel), 0);
    for (const std::array<int, 2>& p : latticePoints(table)) {
        const int cell = (p[1] / k) * table.tileWidth + p[0] / k;
        const int stratum =
            ((p[1] % k) / (k / strata.rows)) * strata.columns + (p[0] % k) / (k / strata.columns);
        ++count[std::size_t(cell) * std::size_t(perPixel) + std::size_t(stratum)];
    }
    for (int cell = 0; cell < table.cellCount(); ++cell)
        for (int stratum = 0; stratum < perPixel; ++stratum) {
            const int n = count[std::size_t(cell) * std::size_t(perPixel) + std::size_t(stratum)];
            if (n != 1)
                return "pixel (" + std::to_string(cell % table.tileWidth) + ", " +
                       std::to_string(cell / table.tileWidth) + ") has " + std::to_string(n) +
                       " samples in its stratum (" + std::to_string(stratum % strata.columns) +
                       ", " + std::to_string(stratum / strata.columns) + ") of " +
                       std::to_string(strata.columns) + "x" + std::to_string(strata.rows) +
                       ", not 1";
        }
    return {};
}

MoveGenerator::MoveGenerator(const sp::InterleavedTable& table, bool stratified)
    : lattice_(table.lattice()), latticeWidth_(table.tileWidth * table.lattice()),
      latticeHeight_(table.tileHeight * table.lattice()), regionWidth_(table.lattice()),
      regionHeight_(table.lattice()), points_(latticePoints(table)),
      occupied_(std::size_t(latticeWidth_) * std::size_t(latticeHeight_), 0) {
    sp::validate(table, table.name);
    if (stratified) {
        const double spp = table.samplesPerPixel();
        if (spp != std::floor(spp))
            throw OptimizeError("--stratified: table " + table.name + " has " +
                                std::to_string(spp) + " samples per pixel, not a whole number");
        const Strata strata = strataFor(int(spp));
        if (const std::string problem = stratificationProblem(table, strata); !problem.empty())
            throw OptimizeError("--stratified: table " + table.name +
                                " is not stratified: " + problem +
                                " (start from a stratified table: --init "
                                "jitter:WxH:SPP, or leave out --stratified)");
        regionWidth_ = lattice_ / strata.columns;
        regionHeight_ = lattice_ / strata.rows;
    }
    for (const std::array<int, 2>& p : points_) occupied_[cellIndex(p)] = 1;
    for (std::size_t i = 0; i < points_.size(); ++i) {
        const Region r = regionOf(points_[i]);
        int used = 0;
        for (int y = r.y0; y < r.y0 + r.height; ++y)
            for (int x = r.x0; x < r.x0 + r.width; ++x) used += occupied({x, y}) ? 1 : 0;
        if (used < r.width * r.height) movable_.push_back(i);
    }
    if (movable_.empty())
        throw OptimizeError("table " + table.name +
                            ": no sample can move: every lattice point "
                            "of every pixel (or stratum) is taken");
}

MoveGenerator::Region MoveGenerator::regionOf(std::array<int, 2> p) const {
    return {p[0] / regionWidth_ * regionWidth_, p[1] / regionHeight_ * regionHeight_, regionWidth_,
            regionHeight_};
}

std::size_t MoveGenerator::cellIndex(std::array<int, 2> p) const {
    return std::size_t(p[1]) * std::size_t(latticeWidth_) + std::size_t(p[0]);
}

bool MoveGenerator::occupied(std::array<int, 2> p) const {
    return occupied_[cellIndex(p)] != 0;
}

Move MoveGenerator::propose(Rng& rng) const {
    // Moves stay inside their region, so every region keeps its count and a movable sample
    // stays movable; a region with few free points may take many draws, so after 64 misses
    // another sample is drawn.
    for (;;) {
        const std::size_t sample = movable_[rng.below(static_cast<std::uint32_t>(movable_.size()))];
        const std::array<int, 2> from = points_[sample];
        const Region r = regionOf(from);
        const bool local = rng.below(2) == 0;
        for (int attempt = 0; attempt < 64; ++attempt) {
            std::array<int, 2> to;
            if (local) {
                to = {from[0] + int(rng.below(5)) - 2, from[1] + int(rng.below(5)) - 2};
                to[0] = std::clamp(to[0], r.x0, r.x0 + r.width - 1);
                to[1] = std::clamp(to[1], r.y0, r.y0 + r.height - 1);
            } else {
                to = {r.x0 + int(rng.below(std::uint32_t(r.width))),
                      r.y0 + int(rng.below(std::uint32_t(r.height)))};
            }
            if (to != from && !occupied(to)) return {sample, from, to};
        }
    }
}

void MoveGenerator::apply(sp::InterleavedTable& table, const Move& move) {
    occupied_[cellIndex(move.from)] = 0;
    occupied_[cellIndex(move.to)] = 1;
    points_[move.sample] = move.to;
    table.samples[move.sample].pos = position(move.to);
}

std::array<double, 2> MoveGenerator::position(std::array<int, 2> p) const {
    return {double(p[0]) / lattice_, double(p[1]) / lattice_};
}

sp::InterleavedTable canonicalOrder(sp::InterleavedTable table) {
    std::vector<std::size_t> order(table.samples.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    const auto key = [&](std::size_t i) {
        const sp::Sample& s = table.samples[i];
        return std::make_tuple(table.cellOf(i), s.pos[1], s.pos[0]);
    };
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
    std::vector<sp::Sample> sorted;
    sorted.reserve(order.size());
    for (const std::size_t i : order) sorted.push_back(table.samples[i]);
    table.samples = std::move(sorted);
    return table;
}

} // namespace weave::optimize
