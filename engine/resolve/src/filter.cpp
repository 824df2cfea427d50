#include "weave/resolve/filter.hpp"

#include <cmath>
#include <numbers>

namespace weave::resolve {

namespace {

double gaussianRaw(double d) {
    const double s = Filter::kGaussianSigma;
    return std::exp(-d * d / (2.0 * s * s));
}

double mitchell(double d) {
    constexpr double B = Filter::kMitchellB;
    constexpr double C = Filter::kMitchellC;
    const double x = std::abs(d);
    if (x < 1.0) {
        return ((12.0 - 9.0 * B - 6.0 * C) * x * x * x + (-18.0 + 12.0 * B + 6.0 * C) * x * x +
                (6.0 - 2.0 * B)) /
               6.0;
    }
    if (x < 2.0) {
        return ((-B - 6.0 * C) * x * x * x + (6.0 * B + 30.0 * C) * x * x +
                (-12.0 * B - 48.0 * C) * x + (8.0 * B + 24.0 * C)) /
               6.0;
    }
    return 0.0;
}

double sinc(double x) {
    if (x == 0.0) return 1.0;
    const double px = std::numbers::pi * x;
    return std::sin(px) / px;
}

double lanczos3(double d) {
    const double x = std::abs(d);
    if (x >= 3.0) return 0.0;
    // sin(pi n) is not exactly 0 in floating point; the kernel is, at every non-zero integer.
    if (x != 0.0 && x == std::floor(x)) return 0.0;
    return sinc(x) * sinc(x / 3.0);
}

struct NamedKind {
    const char* name;
    FilterKind kind;
};

constexpr NamedKind kKinds[] = {{"box", FilterKind::Box},
                                {"tent", FilterKind::Tent},
                                {"gaussian", FilterKind::Gaussian},
                                {"mitchell", FilterKind::Mitchell},
                                {"lanczos3", FilterKind::Lanczos3}};

constexpr const char* kHdrSuffix = "-hdr";

} // namespace

double Filter::radius() const {
    switch (kind) {
    case FilterKind::Box:
        return 0.5;
    case FilterKind::Tent:
        return 1.0;
    case FilterKind::Gaussian:
        return kGaussianRadius;
    case FilterKind::Mitchell:
        return 2.0;
    case FilterKind::Lanczos3:
        return 3.0;
    }
    return 0.0;
}

double Filter::profile(double d) const {
    switch (kind) {
    case FilterKind::Box:
        return (d >= -0.5 && d < 0.5) ? 1.0 : 0.0;
    case FilterKind::Tent:
        return std::abs(d) < 1.0 ? 1.0 - std::abs(d) : 0.0;
    case FilterKind::Gaussian: {
        if (std::abs(d) >= kGaussianRadius) return 0.0;
        const double tail = gaussianRaw(kGaussianRadius);
        return (gaussianRaw(d) - tail) / (1.0 - tail);
    }
    case FilterKind::Mitchell:
        return mitchell(d);
    case FilterKind::Lanczos3:
        return lanczos3(d);
    }
    return 0.0;
}

double Filter::axisWeight(int pixels, double frac) const {
    if (kind == FilterKind::Box) return pixels == 0 ? 1.0 : 0.0;
    return profile(static_cast<double>(pixels) + (frac - 0.5));
}

bool Filter::hasNegativeLobes() const {
    return kind == FilterKind::Mitchell || kind == FilterKind::Lanczos3;
}

std::string Filter::name() const {
    for (const auto& k : kKinds)
        if (k.kind == kind) return std::string(k.name) + (hdrRobust ? kHdrSuffix : "");
    return "?";
}

const std::vector<std::string>& filterNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out;
        for (const auto& k : kKinds) out.emplace_back(k.name);
        return out;
    }();
    return names;
}

Filter parseFilter(const std::string& name) {
    Filter filter;
    std::string base = name;
    const std::string suffix = kHdrSuffix;
    if (base.size() > suffix.size() && base.ends_with(suffix)) {
        filter.hdrRobust = true;
        base.resize(base.size() - suffix.size());
    }
    for (const auto& k : kKinds) {
        if (base == k.name) {
            filter.kind = k.kind;
            return filter;
        }
    }
    std::string list;
    for (const auto& n : filterNames()) list += (list.empty() ? "" : ", ") + n;
    throw ResolveError("unknown filter '" + name + "' (expected one of " + list +
                       ", optionally with the suffix -hdr for the HDR-robust variant, "
                       "e.g. mitchell-hdr)");
}

float luma(const std::array<float, 4>& rgba) {
    return 0.2126f * rgba[0] + 0.7152f * rgba[1] + 0.0722f * rgba[2];
}

float hdrWeightScale(const std::array<float, 4>& rgba) {
    const float l = luma(rgba);
    return 1.0f / (1.0f + (l > 0.0f ? l : 0.0f));
}

} // namespace weave::resolve
