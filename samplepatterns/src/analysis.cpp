// Pattern analysis (analysis.hpp): toroidal spacing and exact periodograms.
#include "weave/samplepatterns/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace weave::sp {

namespace {

double minImage(double d, double extent) {
    if (d > 0.5 * extent) return d - extent;
    if (d < -0.5 * extent) return d + extent;
    return d;
}

// Toroidal nearest-neighbour distance of every sample, by rings of a bin grid of about one
// sample per bin.
std::vector<double> nearestNeighbourDistances(const InterleavedTable& table) {
    const double w = table.tileWidth, h = table.tileHeight;
    const std::size_t n = table.samples.size();
    const double spacing = std::sqrt(w * h / double(std::max<std::size_t>(n, 1)));
    const int nx = std::clamp(int(w / spacing), 1, 4096),
              ny = std::clamp(int(h / spacing), 1, 4096);
    const double binW = w / nx, binH = h / ny;
    const auto binX = [&](double x) { return std::min(nx - 1, int(x / binW)); };
    const auto binY = [&](double y) { return std::min(ny - 1, int(y / binH)); };

    std::vector<std::size_t> start(std::size_t(nx) * std::size_t(ny) + 1, 0), items(n);
    const auto binOf = [&](std::size_t k) {
        return std::size_t(binY(table.samples[k].pos[1])) * std::size_t(nx) +
               std::size_t(binX(table.samples[k].pos[0]));
    };
    for (std::size_t k = 0; k < n; ++k) ++start[binOf(k) + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t k = 0; k < n; ++k) items[fill[binOf(k)]++] = k;

    std::vector<double> nearest(n);
    const int maxRing = std::max(nx, ny);
    for (std::size_t i = 0; i < n; ++i) {
        const auto& p = table.samples[i].pos;
        const int bx = binX(p[0]), by = binY(p[1]);
        double best = std::min(w, h); // the sample's own periodic image
        for (int r = 0; r <= maxRing; ++r) {
            for (int oy = -r; oy <= r; ++oy) {
                const int step = (oy == -r || oy == r || r == 0) ? 1 : 2 * r;
                for (int ox = -r; ox <= r; ox += step) {
                    const std::size_t b =
                        std::size_t(((by + oy) % ny + ny) % ny) * std::size_t(nx) +
                        std::size_t(((bx + ox) % nx + nx) % nx);
                    for (std::size_t s = start[b]; s < start[b + 1]; ++s) {
                        const std::size_t j = items[s];
                        if (j == i) continue;
                        const double dx = minImage(p[0] - table.samples[j].pos[0], w);
                        const double dy = minImage(p[1] - table.samples[j].pos[1], h);
                        best = std::min(best, std::sqrt(dx * dx + dy * dy));
                    }
                }
            }
            // Bins beyond ring r are at least r bins away along one axis.
            if (best <= r * std::min(binW, binH)) break;
        }
        nearest[i] = best;
    }
    return nearest;
}

// |sum_j exp(-2 pi i (m x_j / Tw + n y_j / Th))|^2 / N for |m| <= rx, |n| <= ry, row-major
// with n major. Phases are reduced to [0,1) turns before the trigonometry.
std::vector<double> tileDft(const InterleavedTable& table, int rx, int ry) {
    const std::size_t sx = std::size_t(2 * rx + 1), sy = std::size_t(2 * ry + 1);
    const std::size_t half = std::size_t(ry) + 1; // n >= 0; P(-k) = P(k)
    std::vector<double> re(half * sx, 0.0), im(half * sx, 0.0);
    std::vector<double> exRe(sx), exIm(sx), eyRe(half), eyIm(half);
    const auto turn = [](double phase, double& c, double& s) {
        const double a = -2.0 * std::numbers::pi * (phase - std::floor(phase));
        c = std::cos(a);
        s = std::sin(a);
    };
    for (const Sample& sample : table.samples) {
        const double u = sample.pos[0] / table.tileWidth, v = sample.pos[1] / table.tileHeight;
        for (int m = -rx; m <= rx; ++m)
            turn(m * u, exRe[std::size_t(m + rx)], exIm[std::size_t(m + rx)]);
        for (int n = 0; n <= ry; ++n) turn(n * v, eyRe[std::size_t(n)], eyIm[std::size_t(n)]);
        for (std::size_t n = 0; n < half; ++n) {
            double* rowRe = &re[n * sx];
            double* rowIm = &im[n * sx];
            const double ar = eyRe[n], ai = eyIm[n];
            for (std::size_t m = 0; m < sx; ++m) {
                rowRe[m] += ar * exRe[m] - ai * exIm[m];
                rowIm[m] += ar * exIm[m] + ai * exRe[m];
            }
        }
    }
    const double count = double(table.samples.size());
    std::vector<double> power(sx * sy);
    for (std::size_t n = 0; n < half; ++n)
        for (std::size_t m = 0; m < sx; ++m) {
            const double p =
                (re[n * sx + m] * re[n * sx + m] + im[n * sx + m] * im[n * sx + m]) / count;
            power[(n + std::size_t(ry)) * sx + m] = p;            // (m, n)
            power[(std::size_t(ry) - n) * sx + (sx - 1 - m)] = p; // (-m, -n)
        }
    return power;
}

} // namespace

PatternStats analysePattern(const InterleavedTable& table) {
    PatternStats stats;
    stats.samples = table.samples.size();
    if (stats.samples == 0) return stats;
    const double n = double(stats.samples);
    const double area = double(table.tileWidth) * double(table.tileHeight);
    const double hexSpacing = std::sqrt(2.0 / (std::sqrt(3.0) * n)) * std::sqrt(area);

    const std::vector<double> nearest = nearestNeighbourDistances(table);
    stats.minDistance = *std::min_element(nearest.begin(), nearest.end());
    stats.delta = stats.minDistance / hexSpacing;
    stats.meanNearestNeighbour =
        std::accumulate(nearest.begin(), nearest.end(), 0.0) / n / hexSpacing;

    // Frequencies in cycles per unit-area tile: kx sqrt(Th/Tw), ky sqrt(Tw/Th).
    const double limit = std::sqrt(n) / 4.0;
    const double scaleX = std::sqrt(double(table.tileHeight) / table.tileWidth);
    const double scaleY = 1.0 / scaleX;
    const int rx = int(std::floor(limit / scaleX)), ry = int(std::floor(limit / scaleY));
    if (rx > 0 || ry > 0) {
        const std::vector<double> power = tileDft(table, rx, ry);
        double sum = 0.0;
        std::size_t bins = 0;
        for (int ky = -ry; ky <= ry; ++ky)
            for (int kx = -rx; kx <= rx; ++kx) {
                const double fx = kx * scaleX, fy = ky * scaleY;
                const double f2 = fx * fx + fy * fy;
                if (f2 == 0.0 || f2 >= limit * limit) continue;
                sum += power[std::size_t(ky + ry) * std::size_t(2 * rx + 1) + std::size_t(kx + rx)];
                ++bins;
            }
        stats.lowFrequencyEnergy = bins > 0 ? sum / double(bins) : 0.0;
    }

    const CellMasks masks = buildCellMasks(table);
    stats.minPerCell = masks.minCount();
    stats.maxPerCell = masks.maxCount();
    return stats;
}

Periodogram tilePeriodogram(const InterleavedTable& table, int radius) {
    if (radius < 0)
        throw TableError("periodogram: radius " + std::to_string(radius) + " must be >= 0");
    Periodogram p;
    p.radius = radius;
    p.frequencyStep = {1.0 / table.tileWidth, 1.0 / table.tileHeight};
    p.power = tileDft(table, radius, radius);
    return p;
}

Periodogram tiledPeriodogramOverRegion(const InterleavedTable& table, int regionPixels,
                                       double maxFrequency) {
    const long long tw = table.tileWidth, th = table.tileHeight;
    const long long lcm = std::lcm(tw, th);
    if (regionPixels < 1 || regionPixels % lcm != 0)
        throw TableError(
            "periodogram: region of " + std::to_string(regionPixels) +
            " pixels is not a positive multiple of lcm(tile) = " + std::to_string(lcm));
    if (!(maxFrequency > 0.0))
        throw TableError("periodogram: maximum frequency must be > 0 cycles per pixel");
    const double region = regionPixels;
    const double bins = std::floor(maxFrequency * region);
    if (bins > 2048.0)
        throw TableError("periodogram: " + std::to_string(regionPixels) + " pixels up to " +
                         std::to_string(maxFrequency) +
                         " cycles per pixel needs more than 4097 bins a side");

    Periodogram p;
    p.radius = int(bins);
    p.frequencyStep = {1.0 / region, 1.0 / region};
    p.regionPixels = regionPixels;
    p.power.assign(std::size_t(p.side()) * std::size_t(p.side()), 0.0);
    // Bin u is the tile frequency u / (L / T) when L / T divides u, and empty otherwise.
    const int repeatX = int(regionPixels / tw), repeatY = int(regionPixels / th);
    const int rx = p.radius / repeatX, ry = p.radius / repeatY;
    const std::vector<double> tile = tileDft(table, rx, ry);
    const double copies = double(repeatX) * double(repeatY);
    for (int n = -ry; n <= ry; ++n)
        for (int m = -rx; m <= rx; ++m) {
            const double value =
                tile[std::size_t(n + ry) * std::size_t(2 * rx + 1) + std::size_t(m + rx)];
            const std::size_t u = std::size_t(m * repeatX + p.radius),
                              v = std::size_t(n * repeatY + p.radius);
            p.power[v * std::size_t(p.side()) + u] = copies * value;
        }
    return p;
}

Periodogram tiledPeriodogram(const InterleavedTable& table, int periods, double maxFrequency) {
    const long long lcm = std::lcm(static_cast<long long>(table.tileWidth), table.tileHeight);
    if (periods < 1 || double(periods) * double(lcm) > 1e9)
        throw TableError("periodogram: periods " + std::to_string(periods) +
                         " must be in [1, 1e9 / lcm(tile)]");
    return tiledPeriodogramOverRegion(table, int(periods * lcm), maxFrequency);
}

std::vector<RapsBin> radialPowerSpectrum(const Periodogram& p) {
    const double sx = p.frequencyStep[0], sy = p.frequencyStep[1];
    const double width = std::max(sx, sy);
    const double inscribed = p.radius * std::min(sx, sy);
    const int annuli = int(std::floor(inscribed / width - 0.5));
    if (annuli < 1) return {};
    std::vector<double> sum(std::size_t(annuli) + 1, 0.0), sum2(sum.size(), 0.0);
    std::vector<std::size_t> count(sum.size(), 0);
    for (int ky = -p.radius; ky <= p.radius; ++ky)
        for (int kx = -p.radius; kx <= p.radius; ++kx) {
            const double f = std::hypot(kx * sx, ky * sy);
            const auto i = std::size_t(std::floor(f / width + 0.5));
            if (i == 0 || i > std::size_t(annuli)) continue;
            const double v = p.at(kx, ky);
            sum[i] += v;
            sum2[i] += v * v;
            ++count[i];
        }
    std::vector<RapsBin> out;
    for (std::size_t i = 1; i < sum.size(); ++i) {
        if (count[i] == 0) continue;
        const double c = double(count[i]);
        const double mean = sum[i] / c;
        const double variance =
            count[i] > 1 ? std::max(0.0, (sum2[i] - c * mean * mean) / (c - 1.0)) : 0.0;
        const double db =
            (variance > 0.0 && mean > 0.0) ? 10.0 * std::log10(variance / (mean * mean)) : -100.0;
        out.push_back({double(i) * width, mean, std::max(db, -100.0), count[i]});
    }
    return out;
}

double peakPower(const Periodogram& p) {
    double peak = 0.0;
    for (int ky = -p.radius; ky <= p.radius; ++ky)
        for (int kx = -p.radius; kx <= p.radius; ++kx)
            if (kx != 0 || ky != 0) peak = std::max(peak, p.at(kx, ky));
    return peak;
}

} // namespace weave::sp
