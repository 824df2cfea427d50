// Small mesh builders shared by the JSON format and the built-in scenes. Every mesh gets
// uv = object-space coordinates in its plane (so a checker's scale is in object units) and a
// normal; material index 0 (set Mesh::material afterwards).
#pragma once

#include <glm/glm.hpp>

#include "weave/scene/scene.hpp"

namespace weave::scene {

// Axis-aligned rectangle [min.x, max.x] x [min.y, max.y] at depth z in the xy plane, two
// triangles, normal -z (towards a pixel camera's viewer), uv = (x, y).
Mesh makeQuad(glm::dvec2 min, glm::dvec2 max, double z = 0.0);

// Horizontal rectangle centred on `center`, extending size.x along x and size.y along z, normal
// +y, uv = (x, z) of the object-space position. `divisions` x `divisions` cells (>= 1).
Mesh makePlane(glm::dvec3 center, glm::dvec2 size, int divisions = 1);

// A flat strip of constant `width` from a to b whose face points along `facing` (e.g. towards
// the camera): the four corners a +- side, b +- side with side = width/2 * unit(cross(b - a,
// facing)). uv = (distance along the strip, across it). Preconditions: a != b, facing not
// parallel to b - a.
Mesh makeRibbon(glm::dvec3 a, glm::dvec3 b, double width, glm::dvec3 facing);

// One triangle with the given corners (order kept), uv = (x, y).
Mesh makeTriangle(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c);

// Translation, rotation and scale composed as T * R * S. Rotations: about a unit axis by an
// angle in degrees (right-handed), or Euler angles in degrees applied about x, then y, then z
// (R = Rz * Ry * Rx).
glm::dmat4 translation(glm::dvec3 offset);
glm::dmat4 scaling(glm::dvec3 factors);
glm::dmat4 rotationAxisAngle(glm::dvec3 axis, double degrees);
glm::dmat4 rotationEuler(glm::dvec3 degrees);

} // namespace weave::scene
