#include "weave/samplepatterns/table_report.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace weave::sp {

namespace {
constexpr int kDefaultRegionPixels = 64;
constexpr int kMaxPictureBins = 1025; // a side, so a default picture stays below ~1 Mpixel
} // namespace

int defaultPeriods(const InterleavedTable& table) {
    const int period = std::lcm(table.tileWidth, table.tileHeight);
    return std::max(1, (kDefaultRegionPixels + period - 1) / period);
}

Periodogram screenPeriodogram(const InterleavedTable& table, const SpectrumView& view) {
    const int periods = view.periods > 0 ? view.periods : defaultPeriods(table);
    const int region = periods * std::lcm(table.tileWidth, table.tileHeight);
    double maxFrequency = view.maxFrequency;
    if (maxFrequency <= 0) {
        // Twice the mean sample rate shows the first ring of replicas around every peak, but
        // at the lattice rate K every lattice-bound pattern is coherent (all phases equal), so
        // stay at or below K/2; capped so that the default picture stays small.
        maxFrequency = std::min({2.0 * std::sqrt(table.samplesPerPixel()), 0.5 * table.lattice(),
                                 double(kMaxPictureBins / 2) / region});
    }
    return tiledPeriodogram(table, periods, maxFrequency);
}

nlohmann::json describeTable(const InterleavedTable& table) {
    const PatternStats stats = analysePattern(table);
    const Periodogram screen = screenPeriodogram(table, {});
    nlohmann::json info;
    info["name"] = table.name;
    info["tile"] = {table.tileWidth, table.tileHeight};
    info["samples"] = table.sampleCount();
    info["samples_per_pixel"] = table.samplesPerPixel();
    info["subPixelBits"] = table.subPixelBits;
    info["lattice"] = table.lattice();
    info["dims"] = table.dims.names();
    info["generator"] = {{"method", table.generator.method},
                         {"seed", table.generator.seed},
                         {"parameters", table.generator.parameters}};
    info["per_cell"] = {{"min", stats.minPerCell}, {"max", stats.maxPerCell}};
    info["min_distance_px"] = stats.minDistance;
    info["delta"] = stats.delta;
    info["mean_nn_distance"] = stats.meanNearestNeighbour;
    info["low_frequency_energy"] = stats.lowFrequencyEnergy;
    info["screen_peak"] = peakPower(screen);
    info["screen_region_px"] = screen.regionPixels;
    return info;
}

GrayImage renderLogPeriodogram(const Periodogram& periodogram, int dotRadius) {
    constexpr double kLowLog = -1.0, kHighLog = 5.0;
    const int r = periodogram.radius;
    const int side = periodogram.side();
    std::vector<double> level(std::size_t(side) * std::size_t(side), -1.0);
    for (int ky = -r; ky <= r; ++ky)
        for (int kx = -r; kx <= r; ++kx) {
            const double p = periodogram.at(kx, ky);
            if ((kx == 0 && ky == 0) || !(p > 0)) continue;
            const double v = std::clamp((std::log10(p) - kLowLog) / (kHighLog - kLowLog), 0.0, 1.0);
            // A max filter: isolated peaks become visible squares.
            for (int dy = -dotRadius; dy <= dotRadius; ++dy)
                for (int dx = -dotRadius; dx <= dotRadius; ++dx) {
                    const int x = kx + r + dx, y = r - ky + dy;
                    if (x < 0 || y < 0 || x >= side || y >= side) continue;
                    double& l = level[std::size_t(y) * std::size_t(side) + std::size_t(x)];
                    l = std::max(l, v);
                }
        }
    const int scale = std::max(1, (512 + side - 1) / side);
    GrayImage image;
    image.width = image.height = side * scale;
    image.pixels.assign(std::size_t(image.width) * std::size_t(image.height), 0);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const int by = y / scale, bx = x / scale;
            double v = level[std::size_t(by) * std::size_t(side) + std::size_t(bx)];
            std::uint8_t out = v < 0 ? 0 : static_cast<std::uint8_t>(std::lround(255.0 * v));
            if (bx == r && by == r) out = 128; // DC: mid grey, a landmark for the centre
            image.pixels[std::size_t(y) * std::size_t(image.width) + std::size_t(x)] = out;
        }
    return image;
}

int spectrumDotRadius(const InterleavedTable& table, const Periodogram& periodogram) {
    if (periodogram.regionPixels <= 0) return 0;
    // Power sits every L/T bins; a dot may cover at most a third of that spacing.
    const int spacing = periodogram.regionPixels / std::max(table.tileWidth, table.tileHeight);
    return std::clamp((spacing - 1) / 3, 0, 2);
}

} // namespace weave::sp
