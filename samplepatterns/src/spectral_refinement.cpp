// Flattening the peaks of a small tile's periodogram (detail/relaxation.hpp).
//
// A relaxed pattern of a few hundred samples on a torus tends to crystallise: a handful of
// tile harmonics carry a large share of the power, and tiling turns them into the very
// regular-grid aliasing that interleaving is meant to break up (the paper's Figure 1).
#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "portable_math.hpp"
#include "prng.hpp"
#include "weave/samplepatterns/detail/relaxation.hpp"

namespace weave::sp::detail {

namespace {

// Harmonics up to twice the mean sample rate, in cycles per unit-area tile (sqrt(N) is the
// rate), hold the principal peak and the first ring beyond it.
constexpr double kBandPerRate = 2.0;
// Power at harmonic k is judged against the envelope clamp(|k|^2 / N, kEnvelopeFloor, 1):
// blue noise may keep the principal ring near 1 but must stay far below it at low
// frequencies.
constexpr double kEnvelopeFloor = 0.03;
// Moves are at most this share of the hexagonal spacing.
constexpr double kMoveReach = 0.3;

struct Harmonic {
    int kx, ky;
    double inverseEnvelope;
};

class SpectrumFlattener {
public:
    SpectrumFlattener(std::vector<std::uint64_t>& keys, const Lattice& lattice, bool keepInCells,
                      double spacingFloor)
        : keys_(keys), lattice_(lattice), keepInCells_(keepInCells), count_(double(keys.size())) {
        const double n = count_;
        const double scaleX = std::sqrt(double(lattice.tileHeight) / lattice.tileWidth);
        const double scaleY = 1.0 / scaleX;
        const double band = kBandPerRate * std::sqrt(n);
        rx_ = int(band / scaleX);
        ry_ = int(band / scaleY);
        // Half the plane (P(-k) = P(k)); harmonics where every lattice point has phase 1
        // are fixed at N and left out.
        for (int ky = 0; ky <= ry_; ++ky)
            for (int kx = -rx_; kx <= rx_; ++kx) {
                if (ky == 0 && kx <= 0) continue;
                const double fx = kx * scaleX, fy = ky * scaleY;
                const double f2 = fx * fx + fy * fy;
                if (f2 > band * band) continue;
                if (kx % (lattice.k * lattice.tileWidth) == 0 &&
                    ky % (lattice.k * lattice.tileHeight) == 0)
                    continue;
                harmonics_.push_back({kx, ky, 1.0 / std::clamp(f2 / n, kEnvelopeFloor, 1.0)});
            }
        sums_.assign(harmonics_.size(), Phasor{});
        for (std::uint64_t key : keys_) {
            phasors(key, phaseX_, phaseY_);
            for (std::size_t h = 0; h < harmonics_.size(); ++h)
                sums_[h] = sums_[h] + phase(h, phaseX_, phaseY_);
        }
        for (std::uint64_t key : keys_) taken_.insert(key);

        double minD2 = INFINITY;
        for (std::size_t i = 0; i < keys_.size(); ++i)
            for (std::size_t j = i + 1; j < keys_.size(); ++j)
                minD2 = std::min(minD2, distance2(keys_[i], keys_[j]));
        const double spacing = std::sqrt(2.0 * double(lattice.pointCount()) / (std::sqrt(3.0) * n));
        minDistance2_ = std::min(minD2, spacingFloor * spacingFloor * spacing * spacing);
        reach_ = std::max<std::int64_t>(1, std::int64_t(std::ceil(kMoveReach * spacing)));
    }

    // One round: every sample in turn tries one random move; returns the moves kept.
    std::size_t round(Rng& rng) {
        std::size_t moved = 0;
        for (std::size_t j = 0; j < keys_.size(); ++j) {
            const std::uint64_t from = keys_[j];
            const auto span = std::uint64_t(2 * reach_ + 1);
            std::int64_t gx = lattice_.gx(from) + std::int64_t(rng.below(span)) - reach_;
            std::int64_t gy = lattice_.gy(from) + std::int64_t(rng.below(span)) - reach_;
            if (keepInCells_) {
                const std::int64_t x0 = lattice_.gx(from) / lattice_.k * lattice_.k;
                const std::int64_t y0 = lattice_.gy(from) / lattice_.k * lattice_.k;
                if (gx < x0 || gx >= x0 + lattice_.k || gy < y0 || gy >= y0 + lattice_.k) continue;
            }
            gx = (gx % lattice_.width() + lattice_.width()) % lattice_.width();
            gy = (gy % lattice_.height() + lattice_.height()) % lattice_.height();
            const std::uint64_t to = lattice_.key(gx, gy);
            if (taken_.count(to) || !keepsSpacing(j, to)) continue;
            if (tryMove(from, to)) {
                taken_.erase(from);
                taken_.insert(to);
                keys_[j] = to;
                ++moved;
            }
        }
        return moved;
    }

private:
    // exp(-2 pi i k x / W) for k in [-rx, rx] and exp(-2 pi i k y / H) for k in [0, ry].
    void phasors(std::uint64_t key, std::vector<Phasor>& px, std::vector<Phasor>& py) const {
        const double u = double(lattice_.gx(key)) / double(lattice_.width());
        const double v = double(lattice_.gy(key)) / double(lattice_.height());
        px.assign(std::size_t(2 * rx_ + 1), Phasor{1.0, 0.0});
        py.assign(std::size_t(ry_ + 1), Phasor{1.0, 0.0});
        const Phasor bx = portableUnitPhasor(u), by = portableUnitPhasor(v);
        for (int k = 1; k <= rx_; ++k) {
            px[std::size_t(rx_ + k)] = px[std::size_t(rx_ + k - 1)] * bx;
            px[std::size_t(rx_ - k)] = px[std::size_t(rx_ + k)].conj();
        }
        for (int k = 1; k <= ry_; ++k) py[std::size_t(k)] = py[std::size_t(k - 1)] * by;
    }
    Phasor phase(std::size_t h, const std::vector<Phasor>& px,
                 const std::vector<Phasor>& py) const {
        return px[std::size_t(harmonics_[h].kx + rx_)] * py[std::size_t(harmonics_[h].ky)];
    }

    // The soft maximum sum (P / envelope)^4 falls: peaks shrink, low frequencies stay low.
    bool tryMove(std::uint64_t from, std::uint64_t to) {
        phasors(from, phaseX_, phaseY_);
        phasors(to, newX_, newY_);
        double change = 0.0;
        trial_.resize(sums_.size());
        for (std::size_t h = 0; h < harmonics_.size(); ++h) {
            trial_[h] = sums_[h] - phase(h, phaseX_, phaseY_) + phase(h, newX_, newY_);
            const double before = sums_[h].norm() / count_ * harmonics_[h].inverseEnvelope;
            const double after = trial_[h].norm() / count_ * harmonics_[h].inverseEnvelope;
            change += (after * after) * (after * after) - (before * before) * (before * before);
        }
        if (!(change < 0.0)) return false;
        sums_.swap(trial_);
        return true;
    }

    double distance2(std::uint64_t a, std::uint64_t b) const {
        std::int64_t dx = std::abs(lattice_.gx(a) - lattice_.gx(b));
        std::int64_t dy = std::abs(lattice_.gy(a) - lattice_.gy(b));
        dx = std::min(dx, lattice_.width() - dx);
        dy = std::min(dy, lattice_.height() - dy);
        return double(dx) * double(dx) + double(dy) * double(dy);
    }
    bool keepsSpacing(std::size_t j, std::uint64_t to) const {
        for (std::size_t i = 0; i < keys_.size(); ++i)
            if (i != j && distance2(keys_[i], to) < minDistance2_) return false;
        return true;
    }

    std::vector<std::uint64_t>& keys_;
    Lattice lattice_;
    bool keepInCells_;
    double count_;
    int rx_ = 0, ry_ = 0;
    std::vector<Harmonic> harmonics_;
    std::vector<Phasor> sums_, trial_, phaseX_, phaseY_, newX_, newY_;
    std::unordered_set<std::uint64_t> taken_; // membership only
    double minDistance2_ = 0.0;
    std::int64_t reach_ = 1;
};

} // namespace

std::size_t flattenSpectrum(std::vector<std::uint64_t>& keys, const Lattice& lattice,
                            bool keepInCells, double spacingFloor, int rounds, std::uint64_t seed) {
    if (keys.size() < 2 || rounds <= 0) return 0;
    SpectrumFlattener flattener(keys, lattice, keepInCells, spacingFloor);
    Rng rng(seed);
    std::size_t moves = 0;
    for (int r = 0; r < rounds; ++r) moves += flattener.round(rng);
    return moves;
}

} // namespace weave::sp::detail
