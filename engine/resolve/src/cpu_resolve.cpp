#include "weave/resolve/cpu_resolve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace weave::resolve {

namespace {

void checkBuffer(const SampleBuffer& s, int tileWidth, int tileHeight, std::size_t layers) {
    const auto fail = [](const std::string& what) {
        throw ResolveError("resolve: the sample buffer does not match the table: " + what);
    };
    if (s.width < 1 || s.height < 1) fail("image size below 1x1");
    if (s.tileWidth != tileWidth || s.tileHeight != tileHeight) fail("tile differs");
    if (static_cast<std::size_t>(s.layers) != layers)
        fail(std::to_string(s.layers) + " layers for " + std::to_string(layers) + " samples");
    if (s.texelsX != (s.width + tileWidth - 1) / tileWidth ||
        s.texelsY != (s.height + tileHeight - 1) / tileHeight)
        fail("texel counts are not ceil(W/Tw) x ceil(H/Th)");
    if (s.rgba.size() != static_cast<std::size_t>(s.layers) * s.texelsX * s.texelsY * 4)
        fail("data size");
}

Rgba clampMagnitude(Rgba c) {
    for (float& v : c) v = std::clamp(v, -kMaxSampleMagnitude, kMaxSampleMagnitude);
    return c;
}

// Rules 4-6 over the samples a pixel uses, accumulated in T (float as on the GPU, or double).
template <typename T>
struct Accumulator {
    T signedSum = 0, positiveSum = 0;
    T signedColour[4] = {0, 0, 0, 0}, positiveColour[4] = {0, 0, 0, 0};

    void add(T w, const Rgba& c) {
        signedSum += w;
        for (int ch = 0; ch < 4; ++ch) signedColour[ch] += w * static_cast<T>(c[ch]);
        if (w > 0) {
            positiveSum += w;
            for (int ch = 0; ch < 4; ++ch) positiveColour[ch] += w * static_cast<T>(c[ch]);
        }
    }

    Rgba finish(ResolveStats& stats) const {
        if (!(positiveSum > 0)) {
            ++stats.emptyPixels;
            return {0.0f, 0.0f, 0.0f, 0.0f};
        }
        const bool keepSigned = signedSum >= static_cast<T>(kMinSignedWeightFraction) * positiveSum;
        if (!keepSigned) ++stats.positiveOnlyPixels;
        Rgba out{};
        for (int ch = 0; ch < 4; ++ch) {
            const T v =
                keepSigned ? signedColour[ch] / signedSum : positiveColour[ch] / positiveSum;
            out[ch] = static_cast<float>(std::max(v, T(0)));
        }
        return out;
    }
};

// Rules 2-4 for one sample; false when it contributes nothing.
bool usableSample(const Rgba& raw, bool ownPixel, ResolveStats& stats, Rgba& c) {
    if (!isFinite(raw)) {
        if (ownPixel) ++stats.nonFiniteSamples;
        return false;
    }
    c = clampMagnitude(raw);
    return true;
}

} // namespace

ResolveResult resolveWithGatherTable(const GatherTable& gather, const SampleBuffer& samples) {
    checkBuffer(samples, gather.tileWidth, gather.tileHeight, gather.layers);
    const int W = samples.width;
    const int H = samples.height;
    ResolveResult out{RgbaImage(W, H), {}};
    for (int y = 0; y < H; ++y) {
        for (int x = 0; x < W; ++x) {
            const int cell = (y % gather.tileHeight) * gather.tileWidth + x % gather.tileWidth;
            const int a0 = x / gather.tileWidth;
            const int b0 = y / gather.tileHeight;
            if (gather.cellFlags[cell] & kCellFallback) ++out.stats.fallbackPixels;
            Accumulator<float> acc;
            for (const GatherEntry& e : gather.cellEntries(cell)) {
                const int sx = x + e.pixelDx;
                const int sy = y + e.pixelDy;
                const int a = a0 + e.texelDx;
                const int b = b0 + e.texelDy;
                if (sx < 0 || sy < 0 || sx >= W || sy >= H) continue;
                if (a < 0 || b < 0 || a >= samples.texelsX || b >= samples.texelsY) continue;
                Rgba c;
                const bool own = e.pixelDx == 0 && e.pixelDy == 0;
                if (!usableSample(samples.at(static_cast<int>(e.layer), a, b), own, out.stats, c))
                    continue;
                const float w = gather.filter.hdrRobust ? e.weight * hdrWeightScale(c) : e.weight;
                acc.add(w, c);
            }
            out.image.set(x, y, acc.finish(out.stats));
        }
    }
    return out;
}

namespace {

// One sample of the periodic pattern around a pixel, as the brute force sees it.
struct Candidate {
    int k, a, b;
    int relX, relY; // the sample's screen pixel minus the pixel
    double weight;
};

} // namespace

ResolveResult bruteForceResolve(const sp::InterleavedTable& table, const Filter& filter,
                                const SampleBuffer& samples) {
    checkBuffer(samples, table.tileWidth, table.tileHeight, table.samples.size());
    const int W = samples.width;
    const int H = samples.height;
    const int tw = table.tileWidth;
    const int th = table.tileHeight;
    // Tiles searched each way: the filter's support, and the nearest samples of a fallback
    // (within half the tile's diagonal), with a margin.
    const int span = static_cast<int>(std::ceil(filter.radius())) + std::max(tw, th);
    const int reachX = span / tw + 2;
    const int reachY = span / th + 2;
    ResolveResult out{RgbaImage(W, H), {}};

    // Rule 2's count, found independently: every on-screen texel with a non-finite channel.
    for (int k = 0; k < samples.layers; ++k) {
        const auto& pos = table.samples[k].pos;
        for (int b = 0; b < samples.texelsY; ++b) {
            for (int a = 0; a < samples.texelsX; ++a) {
                const int px = static_cast<int>(std::floor(pos[0])) + a * tw;
                const int py = static_cast<int>(std::floor(pos[1])) + b * th;
                if (px < W && py < H && !isFinite(samples.at(k, a, b)))
                    ++out.stats.nonFiniteSamples;
            }
        }
    }

    std::vector<Candidate> window, used;
    for (int y = 0; y < H; ++y) {
        for (int x = 0; x < W; ++x) {
            // Every sample copy of the window, with its filter weight.
            window.clear();
            double signedSum = 0.0, positiveSum = 0.0;
            for (int k = 0; k < samples.layers; ++k) {
                const auto& pos = table.samples[k].pos;
                const int ix = static_cast<int>(std::floor(pos[0]));
                const int iy = static_cast<int>(std::floor(pos[1]));
                const double fx = pos[0] - std::floor(pos[0]);
                const double fy = pos[1] - std::floor(pos[1]);
                for (int b = y / th - reachY; b <= y / th + reachY; ++b) {
                    for (int a = x / tw - reachX; a <= x / tw + reachX; ++a) {
                        const int relX = ix + a * tw - x;
                        const int relY = iy + b * th - y;
                        const double w = filter.weight(relX, fx, relY, fy);
                        window.push_back({k, a, b, relX, relY, w});
                        signedSum += w;
                        if (w > 0.0) positiveSum += w;
                    }
                }
            }
            // The cell-level rules, on the pixel's full (periodic, off-screen included) list.
            used.clear();
            if (positiveSum <= 0.0) {
                ++out.stats.fallbackPixels;
                double best = std::numeric_limits<double>::infinity();
                std::vector<double> d(window.size());
                for (std::size_t i = 0; i < window.size(); ++i) {
                    const auto& pos = table.samples[window[i].k].pos;
                    const double dx = window[i].relX + (pos[0] - std::floor(pos[0]) - 0.5);
                    const double dy = window[i].relY + (pos[1] - std::floor(pos[1]) - 0.5);
                    d[i] = std::sqrt(dx * dx + dy * dy);
                    best = std::min(best, d[i]);
                }
                for (std::size_t i = 0; i < window.size(); ++i) {
                    if (d[i] <= best + 1e-9) {
                        used.push_back(window[i]);
                        used.back().weight = 1.0;
                    }
                }
            } else {
                const bool dropNegative = signedSum < kMinSignedWeightFraction * positiveSum;
                for (const auto& c : window)
                    if (c.weight > 0.0 || (c.weight < 0.0 && !dropNegative)) used.push_back(c);
            }
            // Rules 1-6 over the samples on screen.
            Accumulator<double> acc;
            ResolveStats ignored; // rule 2 was counted above, per texel
            for (const auto& c : used) {
                if (x + c.relX < 0 || y + c.relY < 0 || x + c.relX >= W || y + c.relY >= H)
                    continue;
                if (c.a < 0 || c.b < 0 || c.a >= samples.texelsX || c.b >= samples.texelsY)
                    continue;
                Rgba colour;
                if (!usableSample(samples.at(c.k, c.a, c.b), false, ignored, colour)) continue;
                const double w = filter.hdrRobust
                                     ? c.weight * static_cast<double>(hdrWeightScale(colour))
                                     : c.weight;
                acc.add(w, colour);
            }
            out.image.set(x, y, acc.finish(out.stats));
        }
    }
    return out;
}

} // namespace weave::resolve
