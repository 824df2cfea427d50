// Discrete blue-noise relaxation on the sub-pixel lattice (detail/relaxation.hpp): void and
// cluster moves under a toroidal soft-disk energy, with argmax/argmin trees so that each
// move costs O(kernel taps * log(lattice points)).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "weave/samplepatterns/detail/relaxation.hpp"

namespace weave::sp::detail {

namespace {

// The pair energy is the continuous relaxation's soft disk, (1 - r/R)^2 for r < R with R
// the hexagonal spacing of the density, so both paths minimise the same thing; in integers
// (scaled by kWeightScale) so sums are exact and do not depend on their order.
constexpr double kWeightScale = 1 << 18;
constexpr int kMaxRounds = 16;
// Extra energy of 4-neighbouring samples: on a quarter-density lattice the soft disk alone
// may keep such a pair when per-cell counts pin the samples down (stratified tables).
constexpr double kAdjacentPenalty = 4.0;

struct KernelTap {
    int dx, dy;
    std::int32_t weight;
};

// pointsPerSample: lattice points per sample (>= 1).
std::vector<KernelTap> softDiskKernel(double pointsPerSample) {
    const double radius = std::sqrt(2.0 * pointsPerSample / std::sqrt(3.0));
    const int reach = int(std::ceil(radius));
    std::vector<KernelTap> taps;
    for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx) {
            const double r = std::sqrt(double(dx * dx + dy * dy));
            if (r >= radius) continue;
            const double e =
                (1.0 - r / radius) * (1.0 - r / radius) + (r == 1.0 ? kAdjacentPenalty : 0.0);
            const auto w = std::int32_t(kWeightScale * e + 0.5);
            if (w > 0) taps.push_back({dx, dy, w});
        }
    return taps;
}

// Lattice points in cell-major order (index = cell * K^2 + ly * K + lx), so that one
// pixel cell's points are a contiguous range of the trees.
class LatticeRelaxer {
public:
    LatticeRelaxer(const Lattice& lattice, std::size_t samples, bool keepInCells)
        : lattice_(lattice), keepInCells_(keepInCells) {
        while ((1 << bits_) < lattice.k) ++bits_;
        count_ = lattice.pointCount();
        leaves_ = 2; // node 1, the root, exists even for a single lattice point
        while (leaves_ < count_) leaves_ *= 2;
        const double perSample = double(count_) / double(std::max<std::size_t>(samples, 1));
        kernel_ = softDiskKernel(perSample);
        field_.assign(count_, 0);
        state_.assign(count_, kFree);
        clusters_.assign(leaves_, -1);
        voids_.assign(leaves_, -1);
    }

    void place(const std::vector<std::uint64_t>& keys) {
        for (std::uint64_t key : keys) {
            const std::uint64_t i = indexOf(key);
            if (state_[i] != kFree) throw std::logic_error("relaxOnLattice: duplicate key");
            state_[i] = kOccupied;
            addField(i, +1, Trees::kSkip);
        }
        for (std::uint64_t n = leaves_ - 1; n >= 1; --n) {
            clusters_[n] = pick(child(2 * n, true), child(2 * n + 1, true), true);
            voids_[n] = pick(child(2 * n, false), child(2 * n + 1, false), false);
        }
    }

    std::size_t relax(std::size_t maxMoves) {
        std::size_t attempts = 0, moves = 0;
        for (int round = 0; round < kMaxRounds && attempts < maxMoves; ++round) {
            if (round > 0) thawAll();
            std::size_t movedThisRound = 0;
            while (attempts < maxMoves && clusters_[1] >= 0) {
                ++attempts;
                // Lift the sample out, then put it at the lowest free point if that is
                // strictly lower than where it was (the total energy drops), else back.
                const auto from = std::uint64_t(clusters_[1]);
                setState(from, kFree);
                addField(from, -1, Trees::kUpdate);
                const std::uint64_t to = bestVoidFor(from);
                if (to != from && field_[to] < field_[from]) {
                    setState(to, kOccupied);
                    addField(to, +1, Trees::kUpdateAndThaw);
                    addField(from, 0, Trees::kUpdateAndThaw);
                    ++moves;
                    ++movedThisRound;
                } else {
                    setState(from, kFrozen);
                    addField(from, +1, Trees::kUpdate);
                }
            }
            if (movedThisRound == 0) break;
        }
        return moves;
    }

    std::vector<std::uint64_t> keys() const {
        std::vector<std::uint64_t> out;
        for (std::uint64_t i = 0; i < count_; ++i)
            if (state_[i] != kFree) out.push_back(keyOf(i));
        return out;
    }

private:
    enum State : std::uint8_t { kFree, kOccupied, kFrozen }; // frozen: occupied, no move found

    std::uint64_t indexOf(std::uint64_t key) const {
        const auto gx = std::uint64_t(lattice_.gx(key)), gy = std::uint64_t(lattice_.gy(key));
        const std::uint64_t mask = std::uint64_t(lattice_.k) - 1;
        const std::uint64_t cell =
            (gy >> bits_) * std::uint64_t(lattice_.tileWidth) + (gx >> bits_);
        return (cell << (2 * bits_)) | ((gy & mask) << bits_) | (gx & mask);
    }
    std::uint64_t keyOf(std::uint64_t index) const {
        const std::uint64_t mask = std::uint64_t(lattice_.k) - 1;
        const std::uint64_t cell = index >> (2 * bits_);
        const auto tw = std::uint64_t(lattice_.tileWidth);
        const std::uint64_t gx = (cell % tw << bits_) | (index & mask);
        const std::uint64_t gy = (cell / tw << bits_) | ((index >> bits_) & mask);
        return lattice_.key(std::int64_t(gx), std::int64_t(gy));
    }

    // The best of two tree entries (-1: none): highest energy among movable samples for the
    // cluster tree, lowest among free points for the void tree; ties to the lower index.
    std::int32_t pick(std::int32_t a, std::int32_t b, bool cluster) const {
        if (a < 0) return b;
        if (b < 0) return a;
        const std::int32_t fa = field_[std::size_t(a)], fb = field_[std::size_t(b)];
        if (fa == fb) return std::min(a, b);
        return (cluster ? fa > fb : fa < fb) ? a : b;
    }
    // Tree node n (internal in [1, leaves), leaf in [leaves, 2 leaves)) -> its best entry.
    std::int32_t child(std::uint64_t n, bool cluster) const {
        if (n < leaves_) return cluster ? clusters_[n] : voids_[n];
        const std::uint64_t i = n - leaves_;
        if (i >= count_) return -1;
        const bool eligible = cluster ? state_[i] == kOccupied : state_[i] == kFree;
        return eligible ? std::int32_t(i) : -1;
    }
    void updatePath(std::uint64_t i) {
        for (std::uint64_t n = (i + leaves_) / 2; n >= 1; n /= 2) {
            clusters_[n] = pick(child(2 * n, true), child(2 * n + 1, true), true);
            voids_[n] = pick(child(2 * n, false), child(2 * n + 1, false), false);
        }
    }
    void setState(std::uint64_t i, State s) {
        state_[i] = s;
        updatePath(i);
    }
    void thawAll() {
        for (std::uint64_t i = 0; i < count_; ++i)
            if (state_[i] == kFrozen) state_[i] = kOccupied;
        for (std::uint64_t n = leaves_ - 1; n >= 1; --n)
            clusters_[n] = pick(child(2 * n, true), child(2 * n + 1, true), true);
    }

    enum class Trees { kSkip, kUpdate, kUpdateAndThaw };
    // Adds (sign +1) or removes (-1) the kernel of a sample at lattice index i. After a
    // move, the samples whose energy changed may have a move again, so they thaw.
    void addField(std::uint64_t i, int sign, Trees trees) {
        const std::int64_t w = lattice_.width(), h = lattice_.height();
        const std::uint64_t key = keyOf(i);
        const std::int64_t gx = lattice_.gx(key), gy = lattice_.gy(key);
        for (const KernelTap& tap : kernel_) {
            const std::int64_t x = wrap(gx + tap.dx, w), y = wrap(gy + tap.dy, h);
            const std::uint64_t j = indexOf(lattice_.key(x, y));
            field_[j] += sign * tap.weight;
            if (trees == Trees::kSkip) continue;
            if (trees == Trees::kUpdateAndThaw && state_[j] == kFrozen) state_[j] = kOccupied;
            updatePath(j);
        }
    }
    static std::int64_t wrap(std::int64_t v, std::int64_t extent) {
        if (v >= 0 && v < extent) return v;
        return ((v % extent) + extent) % extent;
    }

    // The free lattice point of lowest energy: anywhere, or in the cell of `from`.
    std::uint64_t bestVoidFor(std::uint64_t from) const {
        if (!keepInCells_) return std::uint64_t(voids_[1]);
        const std::uint64_t cellSize = std::uint64_t(1) << (2 * bits_);
        std::uint64_t lo = from / cellSize * cellSize + leaves_, hi = lo + cellSize;
        std::int32_t best = -1;
        while (lo < hi) {
            if (lo & 1) best = pick(best, child(lo++, false), false);
            if (hi & 1) best = pick(best, child(--hi, false), false);
            lo /= 2;
            hi /= 2;
        }
        return std::uint64_t(best); // `from` itself is free, so best >= 0
    }

    Lattice lattice_;
    bool keepInCells_;
    int bits_ = 0;
    std::uint64_t count_ = 0, leaves_ = 1;
    std::vector<KernelTap> kernel_;
    std::vector<std::int32_t> field_;
    std::vector<State> state_;
    std::vector<std::int32_t> clusters_, voids_; // internal nodes 1..leaves-1
};

} // namespace

std::size_t relaxOnLattice(std::vector<std::uint64_t>& occupied, const Lattice& lattice,
                           bool keepInCells, std::size_t maxMoves) {
    if (lattice.pointCount() > std::uint64_t(std::numeric_limits<std::int32_t>::max()))
        throw std::logic_error("relaxOnLattice: lattice too large for the discrete path");
    LatticeRelaxer relaxer(lattice, occupied.size(), keepInCells);
    relaxer.place(occupied);
    const std::size_t moves = relaxer.relax(maxMoves);
    occupied = relaxer.keys();
    return moves;
}

} // namespace weave::sp::detail
