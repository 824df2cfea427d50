// Measures of a table's sample pattern: spacing, per-cell counts and its power spectrum,
// on the tile torus and tiled over a screen region (the paper's Figure 1 periodograms).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "weave/samplepatterns/table.hpp"

namespace weave::sp {

struct PatternStats {
    std::size_t samples = 0;
    // Smallest distance between two samples in tile pixels, on the torus (the tile repeats),
    // including a sample's own periodic images at min(Tw, Th): defined for N = 1 too.
    double minDistance = 0;
    // minDistance normalised: on the tile scaled to unit area (d / sqrt(Tw Th)), divided by
    // the spacing sqrt(2 / (sqrt(3) N)) of N points in a hexagonal lattice. Poisson-disk
    // patterns reach ~0.75, white noise ~0.02 at N = 1000, a hexagonal lattice 1.
    double delta = 0;
    double meanNearestNeighbour = 0; // mean over samples of the toroidal NN distance, like delta
    // Mean tilePeriodogram power over integer frequencies 0 < |k| < sqrt(N)/4, |k| measured
    // in cycles per unit-area tile (kx sqrt(Th/Tw), ky sqrt(Tw/Th)). White noise ~1, blue
    // noise << 1. 0 when no frequency qualifies (N <= 16).
    double lowFrequencyEnergy = 0;
    std::uint32_t minPerCell = 0, maxPerCell = 0; // samples per pixel cell
};

// Precondition: a table that passes validate(). O(N) for the distances (a bin grid),
// O(N^2 / 16) for the low-frequency energy.
PatternStats analysePattern(const InterleavedTable& table);

// Power over the integer frequencies k in [-radius, radius]^2 of a periodogram grid.
struct Periodogram {
    int radius = 0;
    // Cycles per pixel between neighbouring bins along x and y: bin (kx, ky) is the
    // frequency (kx * frequencyStep[0], ky * frequencyStep[1]).
    std::array<double, 2> frequencyStep{};
    std::vector<double> power; // (2r+1)^2, row-major with ky major: index (ky+r)(2r+1) + kx+r
    int regionPixels = 0;      // side L of the screen region (tiled periodograms); 0 for the tile's

    int side() const { return 2 * radius + 1; }
    // Precondition: |kx|, |ky| <= radius.
    double at(int kx, int ky) const {
        return power[std::size_t(ky + radius) * std::size_t(side()) + std::size_t(kx + radius)];
    }
};

// Exact DFT on the tile torus: P(k) = |sum_j exp(-2 pi i (kx x_j / Tw + ky y_j / Th))|^2 / N,
// so P(0) = N and white noise averages 1. frequencyStep = (1/Tw, 1/Th). radius >= 0;
// cost O(N radius^2).
Periodogram tilePeriodogram(const InterleavedTable& table, int radius);

// The pattern tiled over a square screen region of L x L pixels, L = periods * lcm(Tw, Th):
// P(f) = |sum over the M = N L^2 / (Tw Th) samples in the region of exp(-2 pi i f.x)|^2 / M
// on the grid f = k / L cycles per pixel, |kx|, |ky| <= floor(maxFrequency * L). Being
// periodic, the pattern has power only where f is a multiple of (1/Tw, 1/Th), and there
// P = (L^2 / (Tw Th)) * tilePeriodogram at k = (f Tw, f Th); other bins are exactly 0.
// Computed exactly from the tile DFT. Throws TableError when periods < 1, maxFrequency <= 0
// or the grid would exceed 4097 bins a side. Mind the lattice: every table on the 1/K
// lattice has P = M at multiples of K cycles per pixel (all phases are 1 there), so peaks
// only compare tables below maxFrequency = K.
Periodogram tiledPeriodogram(const InterleavedTable& table, int periods, double maxFrequency);
// The same over a region of regionPixels x regionPixels, which must be a multiple of
// lcm(Tw, Th) (TableError otherwise): compares tables of different tile size on one region.
Periodogram tiledPeriodogramOverRegion(const InterleavedTable& table, int regionPixels,
                                       double maxFrequency);

// Radially averaged power spectrum: annulus i >= 1 holds the bins with |f| in
// [(i - 1/2) w, (i + 1/2) w), w = the larger frequency step, |f| in cycles per pixel;
// DC (k = 0) is left out, and so are annuli with no bins and those reaching past the grid's
// inscribed circle. anisotropyDb = 10 log10(variance / mean^2) over the annulus (Ulichney;
// white noise ~0 dB), -100 dB when the variance is 0 (or the annulus has one bin or a mean
// of 0).
struct RapsBin {
    double frequency = 0; // annulus centre, cycles per pixel
    double power = 0;     // mean power in the annulus
    double anisotropyDb = 0;
    std::size_t bins = 0; // how many frequencies were averaged
};
std::vector<RapsBin> radialPowerSpectrum(const Periodogram& periodogram);

// The largest power over k != 0 (0 when the grid has only k = 0).
double peakPower(const Periodogram& periodogram);

} // namespace weave::sp
