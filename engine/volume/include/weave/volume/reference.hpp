// The CPU reference of texture-based volume rendering: the emission-absorption integral
// along each viewing ray in double precision, with the reconstruction (trilinear,
// voxel_grid.hpp) and transfer function (transfer_function.hpp: post-classification,
// opacity per unitLength) of the GPU slicing, so that it is the exact limit the slicing
// converges to as the plane spacing d goes to 0:
//   C = integral_{t0}^{t1} c(s) sigma(s) T(s) ds + T(t1) background,
//   T(s) = exp(-integral_{t0}^{s} sigma), sigma = -ln(1 - opacity) / unitLength,
// over the ray's stretch [t0, t1] inside the box, evaluated front to back by the midpoint rule
// with steps of about `step` world units, each step composited exactly as a slab
// (alpha = 1 - (1 - opacity)^(h / unitLength)).
//
// The view: every ray starts on the near plane (NDC z = 0) of a camera whose clip-from-world
// transform is inverted into worldFromNdc; the same rays the GPU pass casts (volume_pass.cpp
// unprojects the same way, in float).
#pragma once

#include <functional>

#include <glm/glm.hpp>

#include "weave/io/image.hpp"
#include "weave/volume/volume.hpp"

namespace weave::volume {

struct VolumeView {
    int width = 1; // framebuffer, pixels
    int height = 1;
    glm::dmat4 worldFromNdc{1.0}; // inverse(viewProj) with the camera's origin added back
    glm::dvec3 forward{0, 0, 1};  // unit view direction (slice normal)

    struct Ray {
        glm::dvec3 origin;    // on the near plane
        glm::dvec3 direction; // unit length
    };
    // The ray through framebuffer position `screen` (pixels, y down).
    Ray ray(glm::dvec2 screen) const;
    // Slices are the planes of constant depth(p) = dot(p, forward) (world units).
    double depth(const glm::dvec3& world) const { return glm::dot(world, forward); }
};

// The depth range the slices span: the box corners' depths, the near end clamped to the near
// plane (so that planes behind the camera are never drawn). first < last unless the box lies
// wholly behind the near plane (then first >= last: nothing to draw).
struct DepthRange {
    double first = 0.0;
    double last = 0.0;
};
DepthRange sliceDepthRange(const Volume& volume, const VolumeView& view);

// The integral along one ray; `step` > 0 in world units.
glm::dvec3 integrateRay(const Volume& volume, const VolumeView::Ray& ray,
                        const glm::dvec3& background, double step);

// The reference image: pixel (x, y) integrates the ray through positionOf(x, y) (framebuffer
// pixels; the pixel centre (x + 0.5, y + 0.5) when positionOf is empty), with steps of the
// smallest voxel side / stepsPerVoxel. Alpha is 1.
io::Image referenceImage(const Volume& volume, const VolumeView& view, const glm::dvec3& background,
                         double stepsPerVoxel = 32.0,
                         const std::function<glm::dvec2(int x, int y)>& positionOf = {});

} // namespace weave::volume
