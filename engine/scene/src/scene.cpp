#include "weave/scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "weave/scene/motion.hpp"
#include "weave/scene/wheel.hpp"

namespace weave::scene {

namespace {

bool finite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool finite(const glm::dmat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

template <typename Vec>
bool finiteVec(const Vec& v) {
    for (int i = 0; i < Vec::length(); ++i)
        if (!std::isfinite(v[i])) return false;
    return true;
}

struct ObjectExtent {
    Bounds bounds;
    bool planarZ = true; // all z equal (pixel camera: a flat layer)
};

// Whether every point lies in one plane (within a tolerance relative to the scene's size).
bool coplanar(const std::vector<glm::dvec3>& points, double size) {
    const double tolerance = 1e-9 * std::max(size, 1e-300);
    glm::dvec3 normal(0.0);
    const glm::dvec3 a = points.empty() ? glm::dvec3(0.0) : points[0];
    for (std::size_t i = 1; i + 1 < points.size() && glm::length(normal) == 0.0; ++i)
        for (std::size_t j = i + 1; j < points.size() && j < i + 8; ++j) {
            const glm::dvec3 n = glm::cross(points[i] - a, points[j] - a);
            if (glm::length(n) > tolerance * size) {
                normal = glm::normalize(n);
                break;
            }
        }
    if (glm::length(normal) == 0.0) return true; // collinear or a single point
    return std::all_of(points.begin(), points.end(), [&](const glm::dvec3& p) {
        return std::abs(glm::dot(p - a, normal)) <= tolerance;
    });
}

bool overlapXY(const Bounds& a, const Bounds& b) {
    return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y;
}

bool needsDepth(const Scene& scene, const std::vector<glm::dvec3>& world,
                const std::vector<ObjectExtent>& extents) {
    if (coplanar(world, glm::length(scene.bounds().extent()))) return false;
    if (scene.camera.type != CameraType::pixel || extents.size() > 4096) return true;
    for (std::size_t i = 0; i < extents.size(); ++i) {
        if (!extents[i].planarZ) return true;
        for (std::size_t j = i + 1; j < extents.size(); ++j)
            if (extents[i].bounds.min.z != extents[j].bounds.min.z &&
                overlapXY(extents[i].bounds, extents[j].bounds))
                return true;
    }
    return false;
}

std::string numberText(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", v);
    return text;
}

[[noreturn]] void fail(const Scene& scene, const std::string& field, const std::string& message) {
    throw SceneError(scene.name + ": " + field + ": " + message);
}

void validateMesh(const Scene& scene, const Mesh& mesh, const std::string& field) {
    const std::size_t n = mesh.positions.size();
    if (mesh.indices.empty() || mesh.indices.size() % 3 != 0)
        fail(scene, field + ".indices",
             "needs a positive multiple of 3 entries, has " + std::to_string(mesh.indices.size()));
    for (std::size_t i = 0; i < mesh.indices.size(); ++i)
        if (mesh.indices[i] >= n)
            fail(scene, field + ".indices[" + std::to_string(i) + "]",
                 std::to_string(mesh.indices[i]) + " out of range (" + std::to_string(n) +
                     " positions)");
    auto sized = [&](std::size_t size, const char* name) {
        if (size != 0 && size != n)
            fail(scene, field + "." + name,
                 std::to_string(size) + " entries for " + std::to_string(n) + " positions");
    };
    sized(mesh.normals.size(), "normals");
    sized(mesh.uvs.size(), "uvs");
    sized(mesh.colors.size(), "colors");
    for (const auto& p : mesh.positions)
        if (!finite(p)) fail(scene, field + ".positions", "not finite");
    for (const auto& v : mesh.normals)
        if (!finiteVec(v)) fail(scene, field + ".normals", "not finite");
    for (const auto& v : mesh.uvs)
        if (!finiteVec(v)) fail(scene, field + ".uvs", "not finite");
    for (const auto& v : mesh.colors)
        if (!finiteVec(v) || v.r < 0 || v.g < 0 || v.b < 0 || v.a < 0)
            fail(scene, field + ".colors", "not finite or negative");
    if (mesh.material < 0 || std::size_t(mesh.material) >= scene.materials.size())
        fail(scene, field + ".material",
             std::to_string(mesh.material) + " out of range (" +
                 std::to_string(scene.materials.size()) + " materials)");
}

void validateMaterial(const Scene& scene, const Material& m, const std::string& field) {
    if (!finiteVec(m.color) || m.color.r < 0 || m.color.g < 0 || m.color.b < 0)
        fail(scene, field + ".color", "not finite or negative");
    if (m.kind == MaterialKind::checker && !(m.checker.scale > 0 && std::isfinite(m.checker.scale)))
        fail(scene, field + ".scale", "must be a positive number");
    if (m.kind == MaterialKind::zoneplate &&
        !(m.zoneplate.radius > 0 && std::isfinite(m.zoneplate.radius)))
        fail(scene, field + ".radius", "must be a positive number");
    const int t = m.texture.baseColorTexture;
    if (m.kind == MaterialKind::texture && (t < -1 || t >= int(scene.textures.size())))
        fail(scene, field + ".baseColorTexture", std::to_string(t) + " out of range");
}

void validateCamera(const Scene& scene, const Camera& c) {
    if (c.type == CameraType::pixel) {
        if (!c.autoDepthRange && !(c.depthFar > c.depthNear))
            fail(scene, "camera.depth_range", "far must exceed near");
        return;
    }
    if (!finite(c.eye) || !finite(c.target) || !finite(c.up)) fail(scene, "camera", "not finite");
    const glm::dvec3 forward = c.target - c.eye;
    if (!(glm::length(forward) > 0.0)) fail(scene, "camera.target", "equals eye");
    if (!(glm::length(glm::cross(glm::normalize(forward), c.up)) > 1e-9))
        fail(scene, "camera.up", "zero or parallel to the view direction");
    if (!(c.fovYDegrees > 0 && c.fovYDegrees < 180)) fail(scene, "camera.fov", "outside (0, 180)");
    if (!(c.nearPlane > 0 && std::isfinite(c.nearPlane))) fail(scene, "camera.near", "must be > 0");
    if (!(c.farPlane > c.nearPlane && std::isfinite(c.farPlane)))
        fail(scene, "camera.far", "must be finite and > near");
    if (!(c.aperture >= 0 && std::isfinite(c.aperture)))
        fail(scene, "camera.aperture", "must be >= 0");
    if (!(c.focusDistance > 0 && std::isfinite(c.focusDistance)))
        fail(scene, "camera.focus_distance", "must be > 0");
}

} // namespace

const char* toString(MaterialKind kind) {
    switch (kind) {
    case MaterialKind::flat:
        return "flat";
    case MaterialKind::vertexColor:
        return "vertex_color";
    case MaterialKind::checker:
        return "checker";
    case MaterialKind::zoneplate:
        return "zoneplate";
    case MaterialKind::texture:
        return "texture";
    }
    return "?";
}

void Bounds::add(const glm::dvec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
}

Bounds Scene::bounds() const {
    Bounds b;
    for (const Object& object : objects)
        for (const glm::dvec3& p : meshes[static_cast<std::size_t>(object.mesh)].positions)
            b.add(glm::dvec3(object.transform * glm::dvec4(p, 1.0)));
    return b;
}

Bounds Scene::framingBounds() const {
    Bounds b = bounds();
    if (volume) {
        b.add(volume->boxMin);
        b.add(volume->boxMax);
    }
    return b;
}

SceneFeatures Scene::features() const {
    SceneFeatures f;
    f.perspective = camera.type == CameraType::perspective;
    f.hasAperture = f.perspective && camera.aperture > 0.0;
    f.hasVolume = volume.has_value();
    if (volume) f.volumeDims = volume->grid.dims;
    f.hasAreaLight = areaLight.has_value();
    if (areaLight) f.shadowMapSize = areaLight->shadowMapSize;
    f.objectCount = objects.size();
    std::vector<glm::dvec3> world;
    std::vector<ObjectExtent> extents;
    for (const Object& object : objects) {
        const Mesh& mesh = meshes[static_cast<std::size_t>(object.mesh)];
        const Material& m = materials[static_cast<std::size_t>(mesh.material)];
        f.triangleCount += mesh.triangleCount();
        f.vertexCount += mesh.positions.size();
        if (objectMoves(*this, object) && shutter.close > shutter.open) {
            ++f.movingObjects;
            // As the grids pose them: a rigid motion first, else the skin's joints.
            if (!object.motion.moves() && object.skin >= 0) {
                ++f.posedObjects;
                f.posedVertices += mesh.positions.size();
            }
        }
        f.usesFlat = f.usesFlat || m.kind == MaterialKind::flat;
        f.usesVertexColor = f.usesVertexColor || m.kind == MaterialKind::vertexColor;
        f.usesChecker = f.usesChecker || m.kind == MaterialKind::checker;
        f.usesZonePlate = f.usesZonePlate || m.kind == MaterialKind::zoneplate;
        const bool textured = m.kind == MaterialKind::texture;
        f.usesTexture = f.usesTexture || textured;
        f.hasTextures = f.hasTextures || (textured && m.texture.baseColorTexture >= 0);
        f.usesAlphaMask = f.usesAlphaMask || (textured && m.texture.alphaMode != AlphaMode::opaque);
        f.hasVertexColours =
            f.hasVertexColours ||
            (!mesh.colors.empty() && (textured || m.kind == MaterialKind::vertexColor));
        ObjectExtent extent;
        for (const glm::dvec3& p : mesh.positions) {
            world.push_back(glm::dvec3(object.transform * glm::dvec4(p, 1.0)));
            extent.bounds.add(world.back());
        }
        extent.planarZ = extent.bounds.min.z == extent.bounds.max.z;
        extents.push_back(extent);
    }
    f.hasMotion = f.movingObjects > 0;
    // The overlap analysis sees the objects at time 0 only: a moving object may cross others.
    f.needsDepth = needsDepth(*this, world, extents) || (f.hasMotion && objects.size() > 1);
    return f;
}

namespace {

// An object's rig, node and skin (animation.hpp) exist, a skinned mesh carries joints and
// weights for every vertex, naming joints of its skin.
void validateRigging(const Scene& scene, const Object& object, const std::string& field) {
    if (object.rig < 0) {
        if (object.skin >= 0) fail(scene, field + ".skin", "without a rig");
        return;
    }
    if (std::size_t(object.rig) >= scene.rigs.size()) fail(scene, field + ".rig", "out of range");
    const Rig& rig = scene.rigs[std::size_t(object.rig)];
    if (object.node < 0 || std::size_t(object.node) >= rig.nodes.size())
        fail(scene, field + ".node", "out of range");
    if (rig.active >= int(rig.animations.size())) fail(scene, field + ".rig", "plays no animation");
    if (object.skin < 0) return;
    if (std::size_t(object.skin) >= rig.skins.size()) fail(scene, field + ".skin", "out of range");
    const Skin& skin = rig.skins[std::size_t(object.skin)];
    const Mesh& mesh = scene.meshes[std::size_t(object.mesh)];
    if (mesh.joints.size() != mesh.positions.size() || mesh.weights.size() != mesh.positions.size())
        fail(scene, field + ".skin", "the mesh has no joints and weights for every vertex");
    for (const glm::uvec4& j : mesh.joints)
        if (glm::any(glm::greaterThanEqual(j, glm::uvec4(unsigned(skin.joints.size())))))
            fail(scene, field + ".skin", "a vertex names a joint beyond the skin's");
}

} // namespace

void validateScene(const Scene& scene) {
    if (scene.objects.empty() && !scene.volume) fail(scene, "objects", "the scene has no objects");
    if (scene.volume) {
        if (!scene.objects.empty())
            fail(scene, "volume",
                 "a scene with a volume holds no other objects (not supported yet)");
        try {
            volume::validateVolume(*scene.volume, "volume");
        } catch (const volume::VolumeError& e) {
            throw SceneError(scene.name + ": " + e.what());
        }
    }
    validateCamera(scene, scene.camera);
    if (scene.areaLight) {
        if (scene.volume)
            fail(scene, "area_light", "volumes are not lit (a volume scene holds no light)");
        if (const std::string problem = areaLightProblem(*scene.areaLight); !problem.empty())
            fail(scene, "area_light." + problem.substr(0, problem.find(':')),
                 problem.substr(problem.find(':') + 2));
    }
    if (!finiteVec(scene.background) || scene.background.r < 0 || scene.background.g < 0 ||
        scene.background.b < 0)
        fail(scene, "background", "not finite or negative");
    for (std::size_t i = 0; i < scene.materials.size(); ++i)
        validateMaterial(scene, scene.materials[i], "materials[" + std::to_string(i) + "]");
    for (std::size_t i = 0; i < scene.meshes.size(); ++i)
        validateMesh(scene, scene.meshes[i], "meshes[" + std::to_string(i) + "]");
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& object = scene.objects[i];
        const std::string field = "objects[" + std::to_string(i) + "]";
        if (object.mesh < 0 || std::size_t(object.mesh) >= scene.meshes.size())
            fail(scene, field + ".mesh", std::to_string(object.mesh) + " out of range");
        if (!finite(object.transform)) fail(scene, field + ".transform", "not finite");
        if (const std::string problem = motionProblem(object.motion); !problem.empty())
            fail(scene, field + ".motion." + problem.substr(0, problem.find(':')),
                 problem.substr(problem.find(':') + 2));
        validateRigging(scene, object, field);
        for (const glm::dvec3& p : scene.meshes[std::size_t(object.mesh)].positions) {
            const glm::dvec3 w = glm::dvec3(object.transform * glm::dvec4(p, 1.0));
            if (!finite(w) || glm::any(glm::greaterThan(glm::abs(w), glm::dvec3(kMaxCoordinate))))
                fail(scene, field, "world positions not finite or beyond 1e12 units");
        }
    }
    if (!std::isfinite(scene.shutter.open) || !std::isfinite(scene.shutter.close))
        fail(scene, "shutter", "not finite");
    if (scene.shutter.close < scene.shutter.open)
        fail(scene, "shutter",
             "closes (" + numberText(scene.shutter.close) + ") before it opens (" +
                 numberText(scene.shutter.open) + ")");
    for (std::size_t i = 0; i < scene.wheels.size(); ++i)
        if (const std::string problem = wheelProblem(scene.wheels[i]); !problem.empty())
            fail(scene, "wheels[" + std::to_string(i) + "]." + problem.substr(0, problem.find(':')),
                 problem.substr(problem.find(':') + 2));
    for (std::size_t i = 0; i < scene.textures.size(); ++i) {
        const Texture& t = scene.textures[i];
        if (t.levels.empty() || t.width() < 1 || t.height() < 1)
            fail(scene, "textures[" + std::to_string(i) + "]", "has no image");
    }
}

int addObject(Scene& scene, Mesh mesh, const glm::dmat4& transform, std::string name) {
    scene.meshes.push_back(std::move(mesh));
    Object object;
    object.name = std::move(name);
    object.mesh = int(scene.meshes.size()) - 1;
    object.transform = transform;
    scene.objects.push_back(std::move(object));
    return int(scene.objects.size()) - 1;
}

int addMaterial(Scene& scene, Material material) {
    scene.materials.push_back(std::move(material));
    return int(scene.materials.size()) - 1;
}

} // namespace weave::scene
