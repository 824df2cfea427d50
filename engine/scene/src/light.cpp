#include "weave/scene/light.hpp"

#include <array>
#include <cmath>

#include "weave/scene/scene.hpp"
#include "weave/scene/shapes.hpp"

namespace weave::scene {

namespace {

bool finiteCoordinates(const glm::dvec3& v) {
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(v[k]) || std::abs(v[k]) > kMaxCoordinate) return false;
    return true;
}

// An axis-aligned box [min, max] with a normal per face (24 vertices), uv = (x, y).
Mesh makeBox(glm::dvec3 min, glm::dvec3 max) {
    Mesh mesh;
    mesh.name = "box";
    const auto face = [&](glm::dvec3 origin, glm::dvec3 a, glm::dvec3 b) {
        // a x b points outwards; corners counter-clockwise seen from outside.
        const auto base = static_cast<std::uint32_t>(mesh.positions.size());
        const glm::vec3 n(glm::normalize(glm::cross(a, b)));
        for (const glm::dvec3& p : {origin, origin + a, origin + a + b, origin + b}) {
            mesh.positions.push_back(p);
            mesh.normals.push_back(n);
            mesh.uvs.emplace_back(float(p.x), float(p.y));
        }
        for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + i);
    };
    const glm::dvec3 d = max - min;
    const glm::dvec3 x(d.x, 0, 0), y(0, d.y, 0), z(0, 0, d.z);
    face(min, y, x);     // -z
    face(min + z, x, y); // +z
    face(min, z, y);     // -x
    face(min + x, y, z); // +x
    face(min, x, z);     // -y
    face(min + y, z, x); // +y
    return mesh;
}

void addFlat(Scene& scene, Mesh mesh, glm::vec3 colour, const char* name) {
    Material m;
    m.name = name;
    m.kind = MaterialKind::flat;
    m.color = colour;
    mesh.material = addMaterial(scene, m);
    addObject(scene, std::move(mesh), glm::dmat4(1.0), name);
}

} // namespace

std::string areaLightProblem(const AreaLight& light) {
    if (!finiteCoordinates(light.corner)) return "corner: not finite or beyond 1e12 units";
    if (!finiteCoordinates(light.edgeU)) return "edge_u: not finite or beyond 1e12 units";
    if (!finiteCoordinates(light.edgeV)) return "edge_v: not finite or beyond 1e12 units";
    const double u = glm::length(light.edgeU), v = glm::length(light.edgeV);
    if (!(u > 0.0)) return "edge_u: must be non-zero";
    if (!(v > 0.0)) return "edge_v: must be non-zero";
    // sin of the angle between the edges: below 1e-9 the parallelogram has no usable normal.
    if (!(glm::length(glm::cross(light.edgeU, light.edgeV)) > 1e-9 * u * v))
        return "edge_v: parallel to edge_u (a degenerate light)";
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(light.color[k]) || light.color[k] < 0.0f)
            return "color: not finite or negative";
    if (!std::isfinite(light.intensity) || light.intensity < 0.0)
        return "intensity: not finite or negative";
    if (!std::isfinite(light.ambient) || light.ambient < 0.0)
        return "ambient: not finite or negative";
    if (light.shadowMapSize < kMinShadowMapSize || light.shadowMapSize > kMaxShadowMapSize)
        return "shadow_map: " + std::to_string(light.shadowMapSize) + " outside [" +
               std::to_string(kMinShadowMapSize) + ", " + std::to_string(kMaxShadowMapSize) + "]";
    return "";
}

glm::dvec3 lightShading(const AreaLight& light, glm::dvec3 albedo, glm::dvec3 position,
                        glm::dvec3 normal, glm::dvec3 lightPoint, bool visible) {
    const glm::dvec3 toLight = lightPoint - position;
    const bool front = glm::dot(-toLight, light.normal()) > 0.0;
    const double length = glm::length(normal);
    const double cosine =
        length > 0.0 ? std::max(glm::dot(normal / length, glm::normalize(toLight)), 0.0) : 1.0;
    const double direct = visible && front ? light.intensity * cosine : 0.0;
    return albedo * (glm::dvec3(light.ambient) + glm::dvec3(light.color) * direct);
}

Scene softShadowsScene() {
    Scene scene;
    scene.camera.type = CameraType::perspective;
    scene.camera.eye = {0.5, 7.0, 8.5};
    scene.camera.target = {0.3, 0.0, 0.3};
    scene.camera.fovYDegrees = 45.0;
    scene.camera.nearPlane = 0.5;
    scene.camera.farPlane = 40.0;
    scene.background = {0.25f, 0.3f, 0.4f};

    addFlat(scene, makePlane({0.0, 0.0, 0.0}, {12.0, 12.0}), {0.8f, 0.8f, 0.78f}, "ground");
    // Penumbra width on the ground ~ light size x height / (light height - height): the post's
    // grows along its shadow, the slab's (1.6 up) is the widest, the low box's the narrowest.
    addFlat(scene, makeBox({-0.15, 0.0, -0.15}, {0.15, 2.6, 0.15}), {0.85f, 0.3f, 0.2f}, "post");
    addFlat(scene, makeBox({-3.2, 0.0, 0.8}, {-1.6, 0.35, 1.9}), {0.2f, 0.5f, 0.85f}, "low box");
    addFlat(scene, makeBox({1.2, 1.6, -1.6}, {2.6, 1.72, -0.4}), {0.3f, 0.75f, 0.35f}, "slab");
    addFlat(scene, makeBox({0.9, 0.0, 1.4}, {1.7, 0.8, 2.2}), {0.9f, 0.75f, 0.25f}, "cube");

    AreaLight light;
    light.corner = {-2.3, 5.0, -2.3};
    light.edgeU = {1.6, 0.0, 0.0};
    light.edgeV = {0.0, 0.0, 1.6};
    light.intensity = 0.85;
    light.ambient = 0.15;
    light.shadowMapSize = 512;
    scene.areaLight = light;
    return scene;
}

} // namespace weave::scene
