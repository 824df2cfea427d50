// The spinning wheel (issue 5, the paper's Figure 4): n spokes, annular sectors of angular
// width duty 2 pi / n between two radii, turning about their centre in the pixel camera's
// plane (WheelShape in scene.hpp). Its exact time-averaged coverage has a closed form, so
// motion-blurred references need no sampling in time.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "weave/scene/scene.hpp"

namespace weave::scene {

// Largest distance (pixels) between a true arc of a spoke and its tessellation: the sagitta
// r (1 - cos(a / 2)) of the segments' angle a at the outer radius. Far below the sampling
// errors measured (>= 1e-2 at 16 spp): a pixel's coverage moves by at most this much.
inline constexpr double kWheelMaxSagitta = 1e-3;

// The spokes as one mesh in the plane z = 0 (pixel camera coordinates), at their pose of
// time 0: per spoke, segments of equal angle, as many as keep the sagitta <= maxSagitta.
// uv = (x, y). At most 2^20 segments in all (a radius beyond about 1e7 pixels then exceeds
// the sagitta bound). Preconditions: the shape's numbers are valid (wheelProblem returns "").
Mesh makeWheelMesh(const WheelShape& wheel, double maxSagitta = kWheelMaxSagitta);

// The rotation of the wheel about its centre (axis +z: from +x towards +y, clockwise on the
// y-down screen).
ObjectMotion wheelMotion(const WheelShape& wheel);

// The fraction of scene time in [t0, t1] during which `point` (pixels) lies inside a spoke:
// exact (issue 5): with u(t) = n (phi - w t) / (2 pi), w = 2 pi turnsPerTime, and
// F(u) = floor(u) duty + min(frac(u), duty), it is |F(u(t0)) - F(u(t1))| / |u(t0) - u(t1)|;
// for t0 == t1 or a still wheel, 1 inside a spoke (frac(u) < duty) and 0 outside. Points
// with radius outside [radiusIn, radiusOut] get 0. Precondition: t1 >= t0.
double wheelCoverage(const WheelShape& wheel, glm::dvec2 point, double t0, double t1);

// The box-filtered pixel (x, y) of a scene of `background` with the wheel drawn over it,
// integrated over the shutter: the mean of background + coverage (color - background) over an
// n x n grid of points at the centres of the pixel's n x n sub-squares (n >= 1; the error of
// the spatial quadrature is at most the edge length crossing the pixel / n).
glm::dvec3 wheelPixel(const WheelShape& wheel, glm::vec3 background, const Shutter& shutter, int x,
                      int y, int n);

// Appends the wheel to the scene: a flat material of its colour, the mesh, an object that
// turns with wheelMotion, and the shape in Scene::wheels. Returns the object index.
int addWheel(Scene& scene, const WheelShape& wheel, std::string name = "wheel");

// The built-in `wheel` scene's wheel for a width x height frame: centre of the frame, radii
// 0.15 and 0.45 min(W, H), 16 spokes, duty 0.5, 0.04 turns per unit time (0.64 of the
// spoke period over the default shutter: spokes stay visible, blurred), warm white.
WheelShape builtinWheel(int width, int height);
// The built-in `wheel` scene: builtinWheel on a dark background, shutter [0, 1].
Scene wheelScene(int width, int height);

// "" when the shape is valid, else the field and what is wrong ("radius_out: must exceed
// radius_in"), in the scene JSON's key names.
std::string wheelProblem(const WheelShape& wheel);

} // namespace weave::scene
