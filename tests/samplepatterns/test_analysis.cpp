// Pattern analysis against cases with known answers: exact periodograms of lattices,
// brute-force sums, white noise, and the paper's Figure 1 as a number.
#include <cmath>
#include <complex>
#include <numbers>

#include <catch2/catch.hpp>

#include "weave/samplepatterns/analysis.hpp"
#include "weave/samplepatterns/generator.hpp"

using namespace weave::sp;

namespace {

InterleavedTable tableOf(int tw, int th, int bits,
                         const std::vector<std::array<double, 2>>& positions) {
    InterleavedTable t;
    t.tileWidth = tw;
    t.tileHeight = th;
    t.subPixelBits = bits;
    for (const auto& p : positions) t.samples.push_back(Sample{p});
    validate(t);
    return t;
}

InterleavedTable generated(Method m, int tile, int spp, std::optional<int> bits = {}) {
    GeneratorOptions o;
    o.method = m;
    o.tileWidth = o.tileHeight = tile;
    o.spp = spp;
    o.subPixelBits = bits;
    return generateTable(o);
}

// |sum over points of exp(-2 pi i f.x)|^2 / count, the definition, term by term.
double bruteForcePower(const std::vector<std::array<double, 2>>& points, double fx, double fy) {
    std::complex<double> sum = 0;
    for (const auto& p : points)
        sum += std::polar(1.0, -2.0 * std::numbers::pi * (fx * p[0] + fy * p[1]));
    return std::norm(sum) / double(points.size());
}

} // namespace

TEST_CASE("a 2x2 grid per pixel: exact distances and periodogram") {
    const InterleavedTable t =
        generated(Method::Regular, 1, 4); // (0.25, 0.25) (0.75, 0.25) (0.25, 0.75) (0.75, 0.75)
    const PatternStats s = analysePattern(t);
    CHECK(s.minDistance == 0.5); // the grid step, also across the torus seam
    // delta = 0.5 / sqrt(2 / (sqrt(3) 4)): a square grid is 0.93 of the hexagonal spacing.
    CHECK(s.delta == Approx(0.5 / std::sqrt(2.0 / (std::sqrt(3.0) * 4.0))));
    CHECK(s.meanNearestNeighbour == Approx(s.delta));
    CHECK(s.lowFrequencyEnergy == 0.0); // N = 4: no integer k with 0 < |k| < 0.5
    CHECK(s.minPerCell == 4);
    CHECK(s.maxPerCell == 4);

    const Periodogram p = tilePeriodogram(t, 4);
    CHECK(p.frequencyStep == std::array<double, 2>{1.0, 1.0});
    CHECK(p.regionPixels == 0);
    // A grid of step 1/2 sums to N at even k (all phases 1 or all -1) and cancels elsewhere.
    for (int ky = -4; ky <= 4; ++ky)
        for (int kx = -4; kx <= 4; ++kx) {
            const bool even = kx % 2 == 0 && ky % 2 == 0;
            CHECK(p.at(kx, ky) == Approx(even ? 4.0 : 0.0).margin(1e-9));
        }
    CHECK(peakPower(p) == Approx(4.0));
}

TEST_CASE("distances are toroidal, and one sample is spaced by its own images") {
    // 0.25 and 3.75 are 0.5 apart through the seam of a 4-pixel tile, not 3.5.
    const InterleavedTable seam = tableOf(4, 1, 2, {{0.25, 0.5}, {3.75, 0.5}});
    CHECK(analysePattern(seam).minDistance == 0.5);
    // A lone sample's nearest neighbour is its copy one tile away (the shorter side).
    const InterleavedTable lone = tableOf(3, 2, 1, {{1.5, 0.5}});
    CHECK(analysePattern(lone).minDistance == 2.0);
    CHECK(analysePattern(lone).delta ==
          Approx(2.0 / std::sqrt(6.0) / std::sqrt(2.0 / std::sqrt(3.0))));
}

TEST_CASE("the tile periodogram is the DFT on the torus, also for non-square tiles") {
    GeneratorOptions o;
    o.method = Method::Random;
    o.tileWidth = 4;
    o.tileHeight = 2;
    o.spp = 3;
    o.subPixelBits = 3;
    const InterleavedTable table = generateTable(o);
    std::vector<std::array<double, 2>> points;
    for (const Sample& s : table.samples) points.push_back(s.pos);
    const Periodogram p = tilePeriodogram(table, 5);
    CHECK(p.frequencyStep == std::array<double, 2>{0.25, 0.5});
    CHECK(p.at(0, 0) == Approx(24.0)); // P(0) = N
    for (int ky = -5; ky <= 5; ++ky)
        for (int kx = -5; kx <= 5; ++kx)
            CHECK(p.at(kx, ky) == Approx(bruteForcePower(points, kx / 4.0, ky / 2.0)).margin(1e-9));
}

TEST_CASE("the tiled periodogram equals the sum over every sample of the screen region") {
    // Tile 2x3: lcm 6, one period = a 6x6 region holding 9 copies of the 12 samples.
    GeneratorOptions o;
    o.method = Method::BlueNoise;
    o.tileWidth = 2;
    o.tileHeight = 3;
    o.spp = 2;
    const InterleavedTable table = generateTable(o);
    const int region = 6;
    std::vector<std::array<double, 2>> screen;
    for (int a = 0; a < region / 2; ++a)
        for (int b = 0; b < region / 3; ++b)
            for (const Sample& s : table.samples)
                screen.push_back({s.pos[0] + 2 * a, s.pos[1] + 3 * b});
    const Periodogram p = tiledPeriodogram(table, 1, 1.0);
    CHECK(p.regionPixels == region);
    CHECK(p.radius == 6); // 1 cycle per pixel in steps of 1/6
    CHECK(p.frequencyStep == std::array<double, 2>{1.0 / 6, 1.0 / 6});
    CHECK(p.at(0, 0) == Approx(double(screen.size()))); // P(0) = M
    // Every bin, the empty ones between the tile's harmonics included.
    for (int ky = -p.radius; ky <= p.radius; ++ky)
        for (int kx = -p.radius; kx <= p.radius; ++kx)
            CHECK(p.at(kx, ky) == Approx(bruteForcePower(screen, kx / 6.0, ky / 6.0)).margin(1e-8));
    // A region given in pixels is the same periodogram.
    const Periodogram q = tiledPeriodogramOverRegion(table, 6, 1.0);
    CHECK(q.power == p.power);
}

TEST_CASE("periodogram arguments out of range throw") {
    const InterleavedTable t = generated(Method::Jitter, 2, 4);
    CHECK_THROWS_AS(tiledPeriodogram(t, 0, 1.0), TableError);
    CHECK_THROWS_AS(tiledPeriodogram(t, 1, 0.0), TableError);
    CHECK_THROWS_AS(tiledPeriodogramOverRegion(t, 5, 1.0), TableError); // not a multiple of 2
    CHECK_THROWS_AS(tiledPeriodogram(t, 1000, 8.0), TableError);        // 32001 bins a side
    CHECK_THROWS_AS(tilePeriodogram(t, -1), TableError);
}

TEST_CASE("white noise has a flat spectrum: power 1 and 0 dB anisotropy") {
    const InterleavedTable t = generated(Method::Random, 32, 4, 10);
    const Periodogram p = tilePeriodogram(t, 64);
    const auto raps = radialPowerSpectrum(p);
    REQUIRE(raps.size() >= 60);
    double meanPower = 0, meanDb = 0;
    for (const RapsBin& b : raps) {
        meanPower += b.power / double(raps.size());
        meanDb += b.anisotropyDb / double(raps.size());
    }
    // An exponential distribution has variance = mean^2: 0 dB; power averages 1.
    CHECK(meanPower == Approx(1.0).margin(0.05));
    CHECK(meanDb == Approx(0.0).margin(0.5));
    CHECK(analysePattern(t).lowFrequencyEnergy == Approx(1.0).margin(0.2));
}

TEST_CASE("radial averages: annulus centres, counts, and the -100 dB floor") {
    Periodogram p;
    p.radius = 3;
    p.frequencyStep = {0.5, 0.5};
    p.power.assign(49, 2.0);
    const auto raps = radialPowerSpectrum(p);
    // Annuli 1 and 2 fit in the radius-3 grid (2.5 steps); DC is left out.
    REQUIRE(raps.size() == 2);
    CHECK(raps[0].frequency == 0.5);
    CHECK(raps[0].bins == 8); // |k| in [0.5, 1.5): the 4 axis and 4 diagonal neighbours
    CHECK(raps[0].power == 2.0);
    CHECK(raps[0].anisotropyDb == -100.0); // constant power: no variance
    CHECK(raps[1].frequency == 1.0);
    p.power[std::size_t(3 * 7 + 4)] = 10.0; // k = (1, 0)
    CHECK(peakPower(p) == 10.0);
    CHECK(radialPowerSpectrum(p)[0].anisotropyDb > -100.0);
}

TEST_CASE("Figure 1 as a number: a 2x2 tile lowers the peak of the tiled periodogram") {
    // 4 spp over the same 16x16-pixel region, below the coarsest lattice's own frequency
    // (1/4 px: 4 cycles per pixel, where every lattice pattern sums to N), on it, on the
    // default 1/16 lattice and on a fine one. The 1x1 pattern repeats every pixel and piles
    // its power on the integer frequencies.
    for (std::optional<int> bits :
         {std::optional<int>{2}, std::optional<int>{}, std::optional<int>{8}})
        for (std::uint64_t seed : {1, 2, 3}) {
            GeneratorOptions o;
            o.spp = 4;
            o.subPixelBits = bits;
            o.seed = seed;
            const InterleavedTable accum = generateTable(o);
            o.tileWidth = o.tileHeight = 2;
            const InterleavedTable interleaved = generateTable(o);
            const double accumPeak = peakPower(tiledPeriodogram(accum, 16, 3.5));
            const double interleavedPeak = peakPower(tiledPeriodogram(interleaved, 8, 3.5));
            INFO("bits " << accum.subPixelBits << " seed " << seed << ": peaks " << accumPeak
                         << " vs " << interleavedPeak);
            CHECK(interleavedPeak < accumPeak);
        }
}

TEST_CASE("small bluenoise tiles do not crystallise into strong harmonics") {
    // Relaxed alone, 64 and 256 samples on a torus form near-lattices whose strongest
    // harmonic holds 15-50 (white noise: about 5); the flattening pass keeps it low.
    for (int tile : {4, 8})
        for (std::optional<int> bits :
             {std::optional<int>{2}, std::optional<int>{}, std::optional<int>{8}}) {
            const InterleavedTable t = generated(Method::BlueNoise, tile, 4, bits);
            // Up to twice the sample rate, short of the lattice's own frequency K * T.
            const int radius = std::min(4 * tile, t.lattice() * tile - 1);
            const double peak = peakPower(tilePeriodogram(t, radius));
            INFO(t.name << " bits " << t.subPixelBits << ": peak " << peak);
            CHECK(peak < 12.0);
        }
}

TEST_CASE("blue noise beats jitter beats white noise at low frequencies") {
    // Jitter removes the power below the pixel rate; relaxation removes it up to near the
    // sample rate; white noise keeps 1 everywhere.
    const double blue = analysePattern(generated(Method::BlueNoise, 16, 4, 8)).lowFrequencyEnergy;
    const double jitter = analysePattern(generated(Method::Jitter, 16, 4, 8)).lowFrequencyEnergy;
    const double white = analysePattern(generated(Method::Random, 16, 4, 8)).lowFrequencyEnergy;
    CHECK(blue < jitter);
    CHECK(jitter < white);
}
