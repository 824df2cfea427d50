#include "weave/resolve/random_pattern.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "resolve/random_interop.h"

namespace weave::resolve {

std::array<std::uint32_t, 2> RandomPattern::candidate(int x, int y, int sample) const {
    const auto ux = static_cast<std::uint32_t>(x), uy = static_cast<std::uint32_t>(y);
    const auto s = static_cast<std::uint32_t>(sample);
    const auto k = static_cast<std::uint32_t>(lattice());
    const auto sx = static_cast<std::uint32_t>(strataX), sy = static_cast<std::uint32_t>(strataY);
    return {gpu::randomLatticeX(ux, uy, s, seed, sx, k),
            gpu::randomLatticeY(ux, uy, s, seed, sx, sy, k)};
}

std::array<double, 2> RandomPattern::position(int x, int y, int sample) const {
    const auto [i, j] = candidate(x, y, sample);
    const double k = lattice();
    return {x + i / k, y + j / k};
}

RandomPattern makeRandomPattern(int spp, std::uint32_t seed) {
    if (spp < 1 || spp > kMaxRandomSpp)
        throw ResolveError("pattern random: spp " + std::to_string(spp) + " must lie in [1, " +
                           std::to_string(kMaxRandomSpp) + "]");
    RandomPattern p;
    p.spp = spp;
    p.seed = seed;
    for (int d = 1; d * d <= spp; ++d)
        if (spp % d == 0) p.strataY = d;
    p.strataX = spp / p.strataY;
    p.subPixelBits = kRandomMinSubPixelBits; // the hardware's 1/16 px, as every table
    while ((1 << p.subPixelBits) < 2 * p.strataX) ++p.subPixelBits;
    return p;
}

int randomResolveReach(const Filter& filter) {
    return static_cast<int>(std::ceil(filter.radius() - 0.5));
}

SampleBuffer randomSampleBuffer(const RandomPattern& pattern, int width, int height) {
    if (width < 1 || height < 1)
        throw ResolveError("random sample buffer: size " + std::to_string(width) + "x" +
                           std::to_string(height) + " is below 1x1");
    const std::size_t floats =
        std::size_t(width) * std::size_t(height) * std::size_t(pattern.spp) * 4;
    if (floats > (std::size_t{1} << 31))
        throw ResolveError("random sample buffer: " + std::to_string(floats) +
                           " floats pass the 2^31 limit");
    SampleBuffer b;
    b.width = b.texelsX = width;
    b.height = b.texelsY = height;
    b.tileWidth = b.tileHeight = 1;
    b.layers = pattern.spp;
    b.rgba.assign(floats, 0.0f);
    return b;
}

SampleBuffer shadeRandomSampleBuffer(const RandomPattern& pattern, int width, int height,
                                     const ShadeFunction& shade) {
    SampleBuffer b = randomSampleBuffer(pattern, width, height);
    for (int s = 0; s < pattern.spp; ++s)
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                const auto [px, py] = pattern.position(x, y, s);
                b.set(s, x, y, shade(px, py));
            }
    return b;
}

ResolveResult resolveRandom(const RandomPattern& pattern, const Filter& filter,
                            const SampleBuffer& samples) {
    const int W = samples.width, H = samples.height;
    if (W < 1 || H < 1 || samples.tileWidth != 1 || samples.tileHeight != 1 ||
        samples.layers != pattern.spp || samples.texelsX != W || samples.texelsY != H ||
        samples.rgba.size() != std::size_t(W) * std::size_t(H) * std::size_t(pattern.spp) * 4)
        throw ResolveError("resolve random: the sample buffer is not " +
                           std::to_string(pattern.spp) + " layers of the screen with a 1x1 tile");
    const int reach = randomResolveReach(filter);
    const float k = static_cast<float>(pattern.lattice());
    ResolveResult out{RgbaImage(W, H), {}};
    for (int y = 0; y < H; ++y) {
        for (int x = 0; x < W; ++x) {
            float fullSigned = 0, fullPositive = 0; // the full list's S and P
            float signedSum = 0, positiveSum = 0;
            float signedColour[4] = {0, 0, 0, 0}, positiveColour[4] = {0, 0, 0, 0};
            for (int qy = y - reach; qy <= y + reach; ++qy) {
                for (int qx = x - reach; qx <= x + reach; ++qx) {
                    const bool onScreen = qx >= 0 && qy >= 0 && qx < W && qy < H;
                    const bool own = qx == x && qy == y;
                    for (int s = 0; s < pattern.spp; ++s) {
                        const auto [i, j] = pattern.candidate(qx, qy, s);
                        const auto base = static_cast<float>(filter.weight(
                            qx - x, static_cast<float>(i) / k, qy - y, static_cast<float>(j) / k));
                        fullSigned += base;
                        if (base > 0) fullPositive += base;
                        if (!onScreen) continue;
                        Rgba c = samples.at(s, qx, qy);
                        if (!isFinite(c)) { // rule 2
                            if (own) ++out.stats.nonFiniteSamples;
                            continue;
                        }
                        for (float& v : c)
                            v = std::clamp(v, -kMaxSampleMagnitude, kMaxSampleMagnitude);
                        const float w = filter.hdrRobust ? base * hdrWeightScale(c) : base;
                        signedSum += w;
                        for (int ch = 0; ch < 4; ++ch) signedColour[ch] += w * c[ch];
                        if (w > 0) {
                            positiveSum += w;
                            for (int ch = 0; ch < 4; ++ch) positiveColour[ch] += w * c[ch];
                        }
                    }
                }
            }
            Rgba result{0, 0, 0, 0};
            if (!(positiveSum > 0)) {
                ++out.stats.emptyPixels;
            } else {
                // The full list's rule drops the negative weights (S = P then); else rule 5.
                const bool listPositiveOnly =
                    fullSigned < static_cast<float>(kMinSignedWeightFraction) * fullPositive;
                const bool keepSigned =
                    !listPositiveOnly &&
                    signedSum >= static_cast<float>(kMinSignedWeightFraction) * positiveSum;
                if (!listPositiveOnly && !keepSigned) ++out.stats.positiveOnlyPixels;
                for (int ch = 0; ch < 4; ++ch)
                    result[ch] = std::max(keepSigned ? signedColour[ch] / signedSum
                                                     : positiveColour[ch] / positiveSum,
                                          0.0f);
            }
            out.image.set(x, y, result);
        }
    }
    return out;
}

} // namespace weave::resolve
