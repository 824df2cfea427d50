#include "weave/volume/reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace weave::volume {

void validateVolume(const Volume& volume, const std::string& what) {
    validateGrid(volume.grid, what);
    validateTransferFunction(volume.transfer, what + ".transfer");
    const glm::dvec3 size = volume.boxSize();
    for (int a = 0; a < 3; ++a)
        if (!(std::isfinite(volume.boxMin[a]) && std::isfinite(volume.boxMax[a]) && size[a] > 0.0))
            throw VolumeError(what + ": the world box must be finite with a positive size");
}

VolumeView::Ray VolumeView::ray(glm::dvec2 screen) const {
    const glm::dvec2 ndc(2.0 * screen.x / width - 1.0, 2.0 * screen.y / height - 1.0);
    const glm::dvec4 a = worldFromNdc * glm::dvec4(ndc, 0.0, 1.0);
    const glm::dvec4 b = worldFromNdc * glm::dvec4(ndc, 0.5, 1.0);
    const glm::dvec3 origin = glm::dvec3(a) / a.w;
    return {origin, glm::normalize(glm::dvec3(b) / b.w - origin)};
}

DepthRange sliceDepthRange(const Volume& volume, const VolumeView& view) {
    DepthRange range{std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()};
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 corner((c & 1) ? volume.boxMax.x : volume.boxMin.x,
                                (c & 2) ? volume.boxMax.y : volume.boxMin.y,
                                (c & 4) ? volume.boxMax.z : volume.boxMin.z);
        range.first = std::min(range.first, view.depth(corner));
        range.last = std::max(range.last, view.depth(corner));
    }
    const glm::dvec4 nearPoint = view.worldFromNdc * glm::dvec4(0.0, 0.0, 0.0, 1.0);
    range.first = std::max(range.first, view.depth(glm::dvec3(nearPoint) / nearPoint.w));
    return range;
}

glm::dvec3 integrateRay(const Volume& volume, const VolumeView::Ray& ray,
                        const glm::dvec3& background, double step) {
    // Slab intersection with the box, starting at the ray origin (the near plane).
    double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
        const double inv = 1.0 / ray.direction[a];
        double lo = (volume.boxMin[a] - ray.origin[a]) * inv;
        double hi = (volume.boxMax[a] - ray.origin[a]) * inv;
        if (std::isnan(lo) || std::isnan(hi)) { // parallel to the slab and on its boundary
            lo = -std::numeric_limits<double>::infinity();
            hi = std::numeric_limits<double>::infinity();
        }
        if (lo > hi) std::swap(lo, hi);
        t0 = std::max(t0, lo);
        t1 = std::min(t1, hi);
    }
    if (!(t1 > t0)) return background;
    const long steps = std::max(1L, long(std::ceil((t1 - t0) / step)));
    const double h = (t1 - t0) / double(steps);
    const TransferFunction& tf = volume.transfer;
    glm::dvec3 colour(0.0);
    double transmittance = 1.0;
    for (long i = 0; i < steps && transmittance > 0.0; ++i) {
        const glm::dvec3 p = ray.origin + ray.direction * (t0 + (double(i) + 0.5) * h);
        const double value = sampleTrilinear(volume.grid, volume.textureCoordinates(p));
        const TransferFunction::Sample s = tf.evaluate(value);
        const double alpha = TransferFunction::segmentOpacity(s.opacity, h, tf.unitLength);
        colour += transmittance * alpha * s.color;
        transmittance *= 1.0 - alpha;
    }
    return colour + transmittance * background;
}

io::Image referenceImage(const Volume& volume, const VolumeView& view, const glm::dvec3& background,
                         double stepsPerVoxel,
                         const std::function<glm::dvec2(int x, int y)>& positionOf) {
    const glm::dvec3 voxel = volume.boxSize() / glm::dvec3(volume.grid.dims);
    const double step = std::min({voxel.x, voxel.y, voxel.z}) / stepsPerVoxel;
    io::Image image(view.width, view.height);
    for (int y = 0; y < view.height; ++y)
        for (int x = 0; x < view.width; ++x) {
            const glm::dvec2 screen = positionOf ? positionOf(x, y) : glm::dvec2(x + 0.5, y + 0.5);
            const glm::dvec3 c = integrateRay(volume, view.ray(screen), background, step);
            image.at(x, y) = {float(c.r), float(c.g), float(c.b), 1.0f};
        }
    return image;
}

} // namespace weave::volume
