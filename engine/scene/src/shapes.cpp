#include "weave/scene/shapes.hpp"

#include <cmath>
#include <numbers>

namespace weave::scene {

Mesh makeQuad(glm::dvec2 min, glm::dvec2 max, double z) {
    Mesh mesh;
    mesh.name = "quad";
    mesh.positions = {{min.x, min.y, z}, {max.x, min.y, z}, {max.x, max.y, z}, {min.x, max.y, z}};
    for (const auto& p : mesh.positions) {
        mesh.uvs.emplace_back(float(p.x), float(p.y));
        mesh.normals.emplace_back(0.0f, 0.0f, -1.0f);
    }
    mesh.indices = {0, 2, 1, 0, 3, 2}; // counter-clockwise about the normal
    return mesh;
}

Mesh makePlane(glm::dvec3 center, glm::dvec2 size, int divisions) {
    Mesh mesh;
    mesh.name = "plane";
    const int n = divisions < 1 ? 1 : divisions;
    for (int j = 0; j <= n; ++j) {
        for (int i = 0; i <= n; ++i) {
            const double x = center.x + size.x * (double(i) / n - 0.5);
            const double z = center.z + size.y * (double(j) / n - 0.5);
            mesh.positions.emplace_back(x, center.y, z);
            mesh.uvs.emplace_back(float(x), float(z));
            mesh.normals.emplace_back(0.0f, 1.0f, 0.0f);
        }
    }
    const auto row = static_cast<std::uint32_t>(n + 1);
    for (std::uint32_t j = 0; j < std::uint32_t(n); ++j) {
        for (std::uint32_t i = 0; i < std::uint32_t(n); ++i) {
            const std::uint32_t a = j * row + i, b = a + 1, c = a + row, d = c + 1;
            // Counter-clockwise seen from +y.
            mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
        }
    }
    return mesh;
}

Mesh makeRibbon(glm::dvec3 a, glm::dvec3 b, double width, glm::dvec3 facing) {
    const glm::dvec3 along = b - a;
    const glm::dvec3 side = glm::normalize(glm::cross(along, facing)) * (width * 0.5);
    const glm::vec3 normal(glm::normalize(facing));
    const auto length = float(glm::length(along));
    const auto half = float(width * 0.5);
    Mesh mesh;
    mesh.name = "ribbon";
    mesh.positions = {a - side, b - side, b + side, a + side};
    mesh.uvs = {{0.0f, -half}, {length, -half}, {length, half}, {0.0f, half}};
    mesh.normals = {normal, normal, normal, normal};
    mesh.indices = {0, 2, 1, 0, 3, 2}; // counter-clockwise about `facing`
    return mesh;
}

Mesh makeTriangle(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
    Mesh mesh;
    mesh.name = "triangle";
    mesh.positions = {a, b, c};
    for (const auto& p : mesh.positions) mesh.uvs.emplace_back(float(p.x), float(p.y));
    mesh.indices = {0, 1, 2};
    return mesh;
}

glm::dmat4 translation(glm::dvec3 offset) {
    glm::dmat4 m(1.0);
    m[3] = glm::dvec4(offset, 1.0);
    return m;
}

glm::dmat4 scaling(glm::dvec3 factors) {
    glm::dmat4 m(1.0);
    m[0][0] = factors.x;
    m[1][1] = factors.y;
    m[2][2] = factors.z;
    return m;
}

glm::dmat4 rotationAxisAngle(glm::dvec3 axis, double degrees) {
    const glm::dvec3 u = glm::normalize(axis);
    const double angle = degrees * std::numbers::pi / 180.0;
    const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
    glm::dmat4 m(1.0);
    // Rodrigues' formula, column-major: m[column][row].
    m[0][0] = t * u.x * u.x + c;
    m[0][1] = t * u.x * u.y + s * u.z;
    m[0][2] = t * u.x * u.z - s * u.y;
    m[1][0] = t * u.x * u.y - s * u.z;
    m[1][1] = t * u.y * u.y + c;
    m[1][2] = t * u.y * u.z + s * u.x;
    m[2][0] = t * u.x * u.z + s * u.y;
    m[2][1] = t * u.y * u.z - s * u.x;
    m[2][2] = t * u.z * u.z + c;
    return m;
}

glm::dmat4 rotationEuler(glm::dvec3 degrees) {
    return rotationAxisAngle({0, 0, 1}, degrees.z) * rotationAxisAngle({0, 1, 0}, degrees.y) *
           rotationAxisAngle({1, 0, 0}, degrees.x);
}

} // namespace weave::scene
