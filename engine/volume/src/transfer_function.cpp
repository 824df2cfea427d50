#include "weave/volume/transfer_function.hpp"

#include <algorithm>
#include <cmath>

#include "weave/volume/voxel_grid.hpp"

namespace weave::volume {

TransferFunction::Sample TransferFunction::evaluate(double value) const {
    if (value <= points.front().value) return {points.front().color, points.front().opacity};
    if (value >= points.back().value) return {points.back().color, points.back().opacity};
    const auto upper =
        std::upper_bound(points.begin(), points.end(), value,
                         [](double v, const TransferPoint& p) { return v < p.value; });
    const TransferPoint& b = *upper;
    const TransferPoint& a = *(upper - 1);
    const double t = (value - a.value) / (b.value - a.value);
    return {a.color + (b.color - a.color) * t, a.opacity + (b.opacity - a.opacity) * t};
}

double TransferFunction::segmentOpacity(double opacity, double ds, double unitLength) {
    return 1.0 - std::pow(1.0 - opacity, ds / unitLength);
}

void validateTransferFunction(const TransferFunction& tf, const std::string& what) {
    if (tf.points.empty()) throw VolumeError(what + ".points: empty (at least one control point)");
    if (tf.points.size() > kMaxTransferPoints)
        throw VolumeError(what + ".points: " + std::to_string(tf.points.size()) +
                          " control points, at most " + std::to_string(kMaxTransferPoints));
    if (!(std::isfinite(tf.unitLength) && tf.unitLength > 0.0))
        throw VolumeError(what + ".unit_length: must be a finite number > 0");
    for (std::size_t i = 0; i < tf.points.size(); ++i) {
        const TransferPoint& p = tf.points[i];
        const std::string at = what + ".points[" + std::to_string(i) + "]";
        if (!(p.value >= 0.0 && p.value <= 1.0))
            throw VolumeError(at + ".value: must lie in [0, 1]");
        if (i > 0 && !(p.value > tf.points[i - 1].value))
            throw VolumeError(at + ".value: values must increase strictly");
        for (int c = 0; c < 3; ++c)
            if (!(std::isfinite(p.color[c]) && p.color[c] >= 0.0))
                throw VolumeError(at + ".color: must be finite and >= 0");
        if (!(p.opacity >= 0.0 && p.opacity <= 1.0))
            throw VolumeError(at + ".opacity: must lie in [0, 1]");
    }
}

} // namespace weave::volume
