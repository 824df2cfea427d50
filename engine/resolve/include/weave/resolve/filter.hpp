// Reconstruction filters of the resolve (DESIGN.md section 3).
//
// Every filter is separable: the weight of a sample at offset (dx, dy) from the pixel
// centre, in pixels, is profile(dx) * profile(dy). The support is therefore the square
// |dx| < radius, |dy| < radius ("within r of the centre" is meant per axis). Every profile
// is 0 at |d| >= radius, so a sample exactly on the support's edge never contributes.
//
//   box       the paper's filter: the average of the pixel's own samples, i.e. those whose
//             position lies in the pixel square [x, x+1) x [y, y+1) (half-open: a sample at
//             x = 1.0 belongs to pixel 1). profile(d) = 1 for -0.5 <= d < 0.5. radius 0.5.
//   tent      profile(d) = 1 - |d|. radius 1.
//   gaussian  sigma 0.5 px, truncated at radius 1.5 (3 sigma) with the tail value subtracted
//             so that it reaches 0 there: (g(d) - g(1.5)) / (1 - g(1.5)), g(d) =
//             exp(-d^2 / (2 sigma^2)); 1 at the centre.
//   mitchell  Mitchell-Netravali with B = C = 1/3, radius 2; (6 - 2B)/6 = 8/9 at 0, B/6 =
//             1/18 at 1, 0 at 2, negative between 1 and 2.
//   lanczos3  sinc(d) sinc(d/3), sinc(x) = sin(pi x)/(pi x), radius 3; exactly 0 at
//             non-zero integers; negative lobes.
//
// HDR-robust variant (flag `hdrRobust`, name suffix "-hdr", e.g. "mitchell-hdr"): a
// tone-mapped ("Karis") average. Each sample's filter weight w is multiplied at resolve
// time by 1 / (1 + l), l = max(0, luma(c)) with Rec. 709 luma, and the pixel is
//     c = (sum w c / (1 + l)) / (sum w / (1 + l)),
// i.e. the normalisation by the scaled weights undoes the tone map. Because it needs each
// sample's value, it is applied by the resolve, never baked into the gather table. All four
// channels (alpha included) use the same weights, so a constant image stays constant.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "weave/resolve/error.hpp"

namespace weave::resolve {

enum class FilterKind { Box, Tent, Gaussian, Mitchell, Lanczos3 };

struct Filter {
    FilterKind kind = FilterKind::Box;
    bool hdrRobust = false;

    static constexpr double kGaussianSigma = 0.5;
    static constexpr double kGaussianRadius = 1.5;
    static constexpr double kMitchellB = 1.0 / 3.0;
    static constexpr double kMitchellC = 1.0 / 3.0;

    // Half-width of the (square) support, in pixels: 0.5, 1, 1.5, 2, 3.
    double radius() const;
    // The continuous 1D kernel at offset d (pixels) from the pixel centre; 0 for |d| >= radius
    // (box: 1 exactly on [-0.5, 0.5)).
    double profile(double d) const;
    // 1D weight of a sample lying in the pixel `pixels` away along this axis (a signed
    // integer), at fraction `frac` in [0,1) inside that pixel: profile(pixels + frac - 0.5).
    // Pixel membership is exact this way: box gives 1 iff pixels == 0, whatever the rounding.
    double axisWeight(int pixels, double frac) const;
    // Separable 2D weight: axisWeight(pixelsX, fracX) * axisWeight(pixelsY, fracY).
    double weight(int pixelsX, double fracX, int pixelsY, double fracY) const {
        return axisWeight(pixelsX, fracX) * axisWeight(pixelsY, fracY);
    }
    // True for filters with negative lobes (mitchell, lanczos3).
    bool hasNegativeLobes() const;

    // "box", "tent", "gaussian", "mitchell", "lanczos3", with "-hdr" appended when hdrRobust:
    // exactly what parseFilter accepts.
    std::string name() const;
    bool operator==(const Filter&) const = default;
};

// The filter names without the "-hdr" suffix, in the order above.
const std::vector<std::string>& filterNames();

// Parses a name as written by Filter::name(); throws ResolveError listing the valid names.
Filter parseFilter(const std::string& name);

// Rec. 709 luma of a linear RGB(A) value, 0.2126 r + 0.7152 g + 0.0722 b, in fp32 as the
// shader computes it.
float luma(const std::array<float, 4>& rgba);

// The HDR-robust factor 1 / (1 + max(0, luma)), in fp32. For a finite sample it lies in
// (0, 1]; for |channels| <= 1e30 it stays a normal float (>= 1e-30), so no weight is flushed.
float hdrWeightScale(const std::array<float, 4>& rgba);

} // namespace weave::resolve
