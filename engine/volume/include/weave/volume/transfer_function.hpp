// The 1D transfer function: scalar value -> (colour, opacity), piecewise linear between
// control points sorted by value, constant beyond the first and last (post-classification:
// applied to the reconstructed value, on the GPU and in the CPU reference alike).
//
// Compositing convention: a point's `opacity` is the opacity of a slab of thickness
// unitLength (world units) of that material, so the extinction is
// sigma = -ln(1 - opacity) / unitLength. A ray segment of length ds (a slice spacing d seen
// along the ray: ds = d / cos(angle to the view direction)) then has the opacity
//   alpha(ds) = 1 - (1 - opacity)^(ds / unitLength)      (opacity correction),
// and emits colour * alpha(ds) (emission-absorption with emission proportional to
// extinction; colours premultiplied). opacity 1 is allowed: any segment is then opaque
// (early saturation).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace weave::volume {

struct TransferPoint {
    double value = 0.0;    // in [0, 1]
    glm::dvec3 color{1.0}; // linear RGB, >= 0
    double opacity = 0.0;  // in [0, 1], per unitLength
};

// The most control points the GPU pass takes (one uniform-sized table).
inline constexpr std::size_t kMaxTransferPoints = 64;

struct TransferFunction {
    std::vector<TransferPoint> points; // strictly increasing values
    double unitLength = 1.0;           // world units, > 0

    struct Sample {
        glm::dvec3 color;
        double opacity;
    };
    Sample evaluate(double value) const; // precondition: validated
    // alpha(ds) above for the value's opacity.
    static double segmentOpacity(double opacity, double ds, double unitLength);
};

// Throws VolumeError "what: ..." for no points, more than kMaxTransferPoints, values outside
// [0, 1] or not strictly increasing, negative or non-finite colours, opacities outside
// [0, 1], unitLength not finite and > 0.
void validateTransferFunction(const TransferFunction& tf, const std::string& what);

} // namespace weave::volume
