// Object motion over the shutter (DESIGN.md sections 4 and 5): rigid transforms evaluated at
// each sample's moment, as transforms (angle and translation), never by interpolating end
// positions. See ObjectMotion and Shutter in scene.hpp for the parameters.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "weave/scene/scene.hpp"

namespace weave::scene {

// The world-space rigid transform that carries a point of the object from its pose at scene
// time `from` to its pose at scene time `to`. The rotation angle is computed from the time
// difference, 2 pi turnsPerTime (to - from), so poses far apart in time (many turns) keep
// their precision. Identity for a static motion or from == to. motion.axis must be non-zero.
glm::dmat4 motionBetween(const ObjectMotion& motion, double from, double to);

// Scene time of a table time t in [0, 1): open + t (close - open).
double shutterTime(const Shutter& shutter, double t);

// Checks the motion's numbers (finite, axis non-zero); returns "" or what is wrong, for
// messages that name the field ("axis: must be a non-zero, finite vector").
std::string motionProblem(const ObjectMotion& motion);

} // namespace weave::scene
