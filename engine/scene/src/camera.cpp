#include "weave/scene/camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace weave::scene {

namespace {

double radians(double degrees) {
    return degrees * std::numbers::pi / 180.0;
}

CameraMatrices pixelMatrices(const Camera& camera, int width, int height) {
    CameraMatrices m;
    const double range = camera.depthFar - camera.depthNear;
    m.proj = glm::dmat4(1.0);
    m.proj[0][0] = 2.0 / width;
    m.proj[3][0] = -1.0;
    m.proj[1][1] = 2.0 / height;
    m.proj[3][1] = -1.0;
    m.proj[2][2] = 1.0 / range;
    m.proj[3][2] = -camera.depthNear / range;
    m.right = {1, 0, 0};
    m.up = {0, 1, 0};
    m.forward = {0, 0, 1};
    return m;
}

CameraMatrices perspectiveMatrices(const Camera& camera, int width, int height,
                                   glm::dvec2 lensPoint) {
    CameraMatrices m;
    m.origin = camera.eye;
    m.forward = glm::normalize(camera.target - camera.eye);
    m.right = glm::normalize(glm::cross(m.forward, camera.up));
    m.up = glm::cross(m.right, m.forward);

    // Rows right, up, -forward: the camera looks down its -z.
    glm::dmat4 rotation(1.0);
    for (int i = 0; i < 3; ++i) {
        rotation[i][0] = m.right[i];
        rotation[i][1] = m.up[i];
        rotation[i][2] = -m.forward[i];
    }
    const glm::dvec2 shift = lensPoint * (camera.aperture * 0.5);
    glm::dmat4 lensShift(1.0);
    lensShift[3] = glm::dvec4(-shift.x, -shift.y, 0.0, 1.0);
    m.view = lensShift * rotation;

    const double t = std::tan(radians(camera.fovYDegrees) * 0.5);
    const double aspect = double(width) / double(height);
    const double n = camera.nearPlane, f = camera.farPlane;
    glm::dmat4 proj(0.0);
    proj[0][0] = 1.0 / (aspect * t);
    proj[1][1] = -1.0 / t; // Vulkan framebuffer y points down
    proj[2][2] = -f / (f - n);
    proj[2][3] = -1.0;
    proj[3][2] = -f * n / (f - n);
    // Shear so that the plane at the focus distance keeps its projection under the lens shift.
    glm::dmat4 shear(1.0);
    shear[2][0] = -shift.x / camera.focusDistance;
    shear[2][1] = -shift.y / camera.focusDistance;
    m.proj = proj * shear;
    return m;
}

} // namespace

glm::dvec3 CameraMatrices::toFramebuffer(const glm::dvec3& world) const {
    const glm::dvec4 clip = viewProj * glm::dvec4(world - origin, 1.0);
    const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
    return {(ndc.x + 1.0) * 0.5 * width, (ndc.y + 1.0) * 0.5 * height, ndc.z};
}

CameraMatrices cameraMatrices(const Camera& camera, int width, int height, glm::dvec2 lensPoint) {
    if (width < 1 || height < 1)
        throw SceneError("camera: framebuffer size " + std::to_string(width) + "x" +
                         std::to_string(height) + " must be at least 1x1");
    CameraMatrices m = camera.type == CameraType::pixel
                           ? pixelMatrices(camera, width, height)
                           : perspectiveMatrices(camera, width, height, lensPoint);
    m.width = width;
    m.height = height;
    m.viewProj = m.proj * m.view;
    return m;
}

glm::dvec2 lensSampleToDisk(glm::dvec2 sample) {
    const glm::dvec2 o = sample * 2.0 - 1.0;
    if (o.x == 0.0 && o.y == 0.0) return {0.0, 0.0};
    const double quarter = std::numbers::pi / 4.0;
    double r, theta;
    if (std::abs(o.x) > std::abs(o.y)) {
        r = o.x;
        theta = quarter * (o.y / o.x);
    } else {
        r = o.y;
        theta = 2.0 * quarter - quarter * (o.x / o.y);
    }
    return {r * std::cos(theta), r * std::sin(theta)};
}

void resolveDepthRange(Camera& camera, const Bounds& bounds) {
    if (camera.type != CameraType::pixel || !camera.autoDepthRange) return;
    camera.depthNear = bounds.empty() ? -1.0 : bounds.min.z - 1.0;
    camera.depthFar = bounds.empty() ? 1.0 : bounds.max.z + 1.0;
}

Camera fitCamera(const Bounds& bounds, int width, int height) {
    const double azimuth = radians(35.0), elevation = radians(20.0), fov = 40.0;
    const double aspect = double(std::max(width, 1)) / double(std::max(height, 1));
    double radius = 0.5 * glm::length(bounds.extent());
    if (!(radius > 0.0)) radius = 1.0;
    const double halfV = radians(fov) * 0.5;
    const double halfH = std::atan(std::tan(halfV) * aspect);
    const double distance = radius / std::sin(std::min(halfV, halfH)) * 1.02;
    const glm::dvec3 direction(std::sin(azimuth) * std::cos(elevation), std::sin(elevation),
                               std::cos(azimuth) * std::cos(elevation));
    Camera camera;
    camera.type = CameraType::perspective;
    camera.target = bounds.center();
    camera.eye = camera.target + direction * distance;
    camera.up = {0.0, 1.0, 0.0};
    camera.fovYDegrees = fov;
    camera.nearPlane = std::max((distance - radius) * 0.9, distance * 1e-4);
    camera.farPlane = distance + radius * 1.1;
    camera.focusDistance = distance;
    return camera;
}

} // namespace weave::scene
