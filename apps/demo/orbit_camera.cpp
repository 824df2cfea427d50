#include "orbit_camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace weave::demo {

namespace {

constexpr double kSwing = 20.0 * std::numbers::pi / 180.0;
constexpr double kPeriod = 12.0;
constexpr double kMaxElevation = 80.0 * std::numbers::pi / 180.0;

} // namespace

OrbitCamera::OrbitCamera(const scene::Camera& home) : home_(home) {
    reset();
}

void OrbitCamera::reset() {
    const glm::dvec3 offset = home_.eye - home_.target;
    distance_ = glm::length(offset);
    const glm::dvec3 up = glm::normalize(home_.up);
    homeElevation_ = std::asin(std::clamp(glm::dot(offset, up) / distance_, -1.0, 1.0));
    azimuth_ = 0;
    elevation_ = 0;
    clock_ = 0;
}

void OrbitCamera::drag(double dx, double dy, double height) {
    const double perPixel = std::numbers::pi / std::max(height, 1.0);
    azimuth_ -= dx * perPixel;
    elevation_ =
        std::clamp(homeElevation_ + elevation_ + dy * perPixel, -kMaxElevation, kMaxElevation) -
        homeElevation_;
}

void OrbitCamera::zoom(double steps) {
    distance_ *= std::pow(0.9, steps);
}

void OrbitCamera::advance(double dt) {
    clock_ += dt;
}

scene::Camera OrbitCamera::camera() const {
    const glm::dvec3 up = glm::normalize(home_.up);
    const glm::dvec3 offset = glm::normalize(home_.eye - home_.target);
    // Split the home offset into its horizontal direction and elevation about `up`, then
    // rebuild it at the new angles.
    glm::dvec3 horizontal = offset - glm::dot(offset, up) * up;
    if (glm::length(horizontal) < 1e-9)
        horizontal = glm::abs(up.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
    horizontal = glm::normalize(horizontal - glm::dot(horizontal, up) * up);
    const double swing = kSwing * std::sin(2.0 * std::numbers::pi * clock_ / kPeriod);
    const glm::dquat turn = glm::angleAxis(azimuth_ + swing, up);
    const glm::dvec3 h = turn * horizontal;
    const double elevation = homeElevation_ + elevation_;
    scene::Camera c = home_;
    c.eye = home_.target + distance_ * (std::cos(elevation) * h + std::sin(elevation) * up);
    return c;
}

} // namespace weave::demo
