#include "weave/scene/texture.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace weave::scene {

namespace {

struct Texel {
    float r, g, b, a;
};

// The source texels one destination texel covers along an axis, with their overlap lengths.
struct Footprint {
    int first = 0;
    std::array<float, 4> weights{}; // a texel of the smaller level covers at most 3 (s=3, d=1)
    int count = 0;
};

std::vector<Footprint> footprints(int source, int dest) {
    std::vector<Footprint> result(static_cast<std::size_t>(dest));
    const double ratio = double(source) / double(dest);
    for (int d = 0; d < dest; ++d) {
        const double lo = d * ratio;
        const double hi = (d + 1) * ratio;
        Footprint& f = result[static_cast<std::size_t>(d)];
        f.first = int(std::floor(lo));
        for (int s = f.first; s < source && double(s) < hi && f.count < 4; ++s) {
            const double overlap = std::min(hi, double(s + 1)) - std::max(lo, double(s));
            f.weights[static_cast<std::size_t>(f.count++)] = float(overlap / ratio);
        }
    }
    return result;
}

const std::array<float, 256>& srgbTable() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i)
            t[static_cast<std::size_t>(i)] = srgbToLinear(float(i) / 255.0f);
        return t;
    }();
    return table;
}

std::uint8_t quantise(float v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

// One box-filter step from a source level (fetched through `at`) to the next level.
template <typename Fetch>
std::vector<Texel> downsample(int sw, int sh, int dw, int dh, Fetch at) {
    const auto fx = footprints(sw, dw);
    const auto fy = footprints(sh, dh);
    std::vector<Texel> out(static_cast<std::size_t>(dw) * static_cast<std::size_t>(dh));
    for (int y = 0; y < dh; ++y) {
        const Footprint& py = fy[static_cast<std::size_t>(y)];
        for (int x = 0; x < dw; ++x) {
            const Footprint& px = fx[static_cast<std::size_t>(x)];
            double wac[3] = {0, 0, 0}, wc[3] = {0, 0, 0}, wa = 0, w = 0;
            for (int j = 0; j < py.count; ++j) {
                for (int i = 0; i < px.count; ++i) {
                    const double weight = double(py.weights[static_cast<std::size_t>(j)]) *
                                          double(px.weights[static_cast<std::size_t>(i)]);
                    const Texel t = at(px.first + i, py.first + j);
                    const double c[3] = {t.r, t.g, t.b};
                    for (int k = 0; k < 3; ++k) {
                        wac[k] += weight * double(t.a) * c[k];
                        wc[k] += weight * c[k];
                    }
                    wa += weight * double(t.a);
                    w += weight;
                }
            }
            Texel& o = out[static_cast<std::size_t>(y) * static_cast<std::size_t>(dw) +
                           static_cast<std::size_t>(x)];
            const bool weighted = wa > 1e-6;
            o.r = float(weighted ? wac[0] / wa : wc[0] / w);
            o.g = float(weighted ? wac[1] / wa : wc[1] / w);
            o.b = float(weighted ? wac[2] / wa : wc[2] / w);
            o.a = float(wa / w);
        }
    }
    return out;
}

TextureLevel encode(const std::vector<Texel>& texels, int w, int h, bool srgb) {
    TextureLevel level{w, h, std::vector<std::uint8_t>(texels.size() * 4)};
    for (std::size_t i = 0; i < texels.size(); ++i) {
        const Texel& t = texels[i];
        const float c[3] = {t.r, t.g, t.b};
        for (std::size_t k = 0; k < 3; ++k)
            level.rgba[i * 4 + k] = quantise(srgb ? linearToSrgb(c[k]) : c[k]);
        level.rgba[i * 4 + 3] = quantise(t.a);
    }
    return level;
}

} // namespace

float srgbToLinear(float e) {
    return e <= 0.04045f ? e / 12.92f : std::pow((e + 0.055f) / 1.055f, 2.4f);
}

float linearToSrgb(float l) {
    return l <= 0.0031308f ? l * 12.92f : 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f;
}

int mipLevelCount(int width, int height) {
    int levels = 1;
    for (int size = std::max(width, height); size > 1; size /= 2) ++levels;
    return levels;
}

void buildMipChain(Texture& texture) {
    if (texture.levels.empty()) throw std::invalid_argument("buildMipChain: no level 0");
    texture.levels.resize(1);
    const TextureLevel& base = texture.levels[0];
    if (base.width < 1 || base.height < 1 ||
        base.rgba.size() != std::size_t(base.width) * std::size_t(base.height) * 4)
        throw std::invalid_argument("buildMipChain: level 0 has a bad size");

    const auto& table = srgbTable();
    const bool srgb = texture.srgb;
    auto fromBase = [&](int x, int y) {
        const std::uint8_t* p =
            &base.rgba[(std::size_t(y) * std::size_t(base.width) + std::size_t(x)) * 4];
        auto channel = [&](int k) { return srgb ? table[p[k]] : float(p[k]) / 255.0f; };
        return Texel{channel(0), channel(1), channel(2), float(p[3]) / 255.0f};
    };

    const int count = mipLevelCount(base.width, base.height);
    int w = base.width, h = base.height;
    std::vector<Texel> previous;
    for (int level = 1; level < count; ++level) {
        const int dw = std::max(1, w / 2), dh = std::max(1, h / 2);
        std::vector<Texel> next;
        if (level == 1) {
            next = downsample(w, h, dw, dh, fromBase);
        } else {
            next = downsample(w, h, dw, dh, [&](int x, int y) {
                return previous[std::size_t(y) * std::size_t(w) + std::size_t(x)];
            });
        }
        texture.levels.push_back(encode(next, dw, dh, srgb));
        previous = std::move(next);
        w = dw;
        h = dh;
    }
}

Texture makeTexture(std::string name, int width, int height, std::vector<std::uint8_t> rgba,
                    bool srgb) {
    Texture texture;
    texture.name = std::move(name);
    texture.srgb = srgb;
    texture.levels.push_back(TextureLevel{width, height, std::move(rgba)});
    buildMipChain(texture);
    return texture;
}

} // namespace weave::scene
