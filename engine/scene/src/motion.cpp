#include "weave/scene/motion.hpp"

#include <cmath>
#include <numbers>

namespace weave::scene {

namespace {

bool finite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

glm::dmat4 translate(const glm::dvec3& offset) {
    glm::dmat4 m(1.0);
    m[3] = glm::dvec4(offset, 1.0);
    return m;
}

// Right-handed rotation by `angle` radians about the unit axis `u` (Rodrigues).
glm::dmat4 rotate(const glm::dvec3& u, double angle) {
    const double c = std::cos(angle), s = std::sin(angle), k = 1.0 - c;
    glm::dmat4 m(1.0);
    m[0] = glm::dvec4(c + u.x * u.x * k, u.y * u.x * k + u.z * s, u.z * u.x * k - u.y * s, 0.0);
    m[1] = glm::dvec4(u.x * u.y * k - u.z * s, c + u.y * u.y * k, u.z * u.y * k + u.x * s, 0.0);
    m[2] = glm::dvec4(u.x * u.z * k + u.y * s, u.y * u.z * k - u.x * s, c + u.z * u.z * k, 0.0);
    return m;
}

} // namespace

glm::dmat4 motionBetween(const ObjectMotion& motion, double from, double to) {
    if (!motion.moves() || from == to) return glm::dmat4(1.0);
    // Pose(tau) = T(v tau) T(c) R(w tau) T(-c), so Pose(to) Pose(from)^-1 =
    // T(v to) T(c) R(w (to - from)) T(-c) T(-v from).
    const double angle = 2.0 * std::numbers::pi * motion.turnsPerTime * (to - from);
    return translate(motion.velocity * to) * translate(motion.center) *
           rotate(glm::normalize(motion.axis), angle) * translate(-motion.center) *
           translate(-motion.velocity * from);
}

double shutterTime(const Shutter& shutter, double t) {
    return shutter.open + t * (shutter.close - shutter.open);
}

std::string motionProblem(const ObjectMotion& motion) {
    if (!finite(motion.center)) return "center: not finite";
    if (!finite(motion.axis) || !(glm::length(motion.axis) > 0.0))
        return "axis: must be a non-zero, finite vector";
    if (!std::isfinite(motion.turnsPerTime)) return "turns: not finite";
    if (!finite(motion.velocity)) return "velocity: not finite";
    return {};
}

} // namespace weave::scene
