#include "weave/scene/render_geometry.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "weave/scene/animation.hpp"

namespace weave::scene {

namespace {

// Area-weighted vertex normals in object space (the cross product's length is twice the area).
std::vector<glm::dvec3> generatedNormals(const Mesh& mesh) {
    std::vector<glm::dvec3> normals(mesh.positions.size(), glm::dvec3(0.0));
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        const glm::dvec3 n = glm::cross(mesh.positions[b] - mesh.positions[a],
                                        mesh.positions[c] - mesh.positions[a]);
        normals[a] += n;
        normals[b] += n;
        normals[c] += n;
    }
    return normals;
}

glm::vec3 unitOrDefault(const glm::dvec3& n) {
    const double length = glm::length(n);
    if (!(length > 0.0) || !std::isfinite(length)) return {0.0f, 0.0f, 1.0f};
    return glm::vec3(n / length);
}

bool fitsFloat(const glm::dvec3& p) {
    const double limit = double(std::numeric_limits<float>::max());
    return std::abs(p.x) < limit && std::abs(p.y) < limit && std::abs(p.z) < limit;
}

} // namespace

void appendObjectVertices(const Scene& scene, std::size_t o, double time, const glm::dvec3& origin,
                          std::vector<RenderVertex>& out) {
    const Object& object = scene.objects[o];
    const Mesh& mesh = scene.meshes[static_cast<std::size_t>(object.mesh)];
    // Skinned objects are posed per vertex (world space); the others by one transform.
    SkinnedVertices skinned;
    if (object.skin >= 0) skinned = skinObject(scene, object, time);
    const std::vector<glm::dvec3>& positions =
        object.skin >= 0 ? skinned.positions : mesh.positions;
    const glm::dmat4 transform = objectTransformAt(scene, object, time);
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(glm::dmat3(transform)));
    std::vector<glm::dvec3> generated;
    if (mesh.normals.empty() && object.skin < 0)
        generated = generatedNormals(mesh);
    else if (mesh.normals.empty()) { // from the posed positions
        Mesh posed;
        posed.positions = positions;
        posed.indices = mesh.indices;
        generated = generatedNormals(posed);
    }
    for (std::size_t v = 0; v < positions.size(); ++v) {
        const glm::dvec3 world = glm::dvec3(transform * glm::dvec4(positions[v], 1.0));
        const glm::dvec3 relative = world - origin;
        if (!fitsFloat(relative))
            throw SceneError(scene.name + ": objects[" + std::to_string(o) +
                             "]: camera-relative position does not fit a float");
        const glm::dvec3 n =
            !mesh.normals.empty()
                ? (object.skin >= 0 ? skinned.normals[v] : glm::dvec3(mesh.normals[v]))
                : generated[v];
        RenderVertex vertex;
        vertex.position = glm::vec3(relative);
        vertex.normal = unitOrDefault(normalMatrix * n);
        vertex.uv = mesh.uvs.empty() ? glm::vec2(0.0f) : mesh.uvs[v];
        vertex.color = mesh.colors.empty() ? glm::vec4(1.0f) : mesh.colors[v];
        out.push_back(vertex);
    }
}

RenderGeometry buildRenderGeometry(const Scene& scene, int width, int height) {
    if (width < 1 || height < 1 || width > kMaxFramebufferSize || height > kMaxFramebufferSize)
        throw SceneError(scene.name + ": framebuffer size " + std::to_string(width) + "x" +
                         std::to_string(height) + " outside 1x1.." +
                         std::to_string(kMaxFramebufferSize) + "^2");
    RenderGeometry geometry;
    geometry.worldBounds = scene.bounds();
    geometry.camera = scene.camera;
    resolveDepthRange(geometry.camera, geometry.worldBounds);
    geometry.matrices = cameraMatrices(geometry.camera, width, height);
    const glm::dvec3 origin = geometry.matrices.origin;

    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        const Object& object = scene.objects[o];
        const Mesh& mesh = scene.meshes[static_cast<std::size_t>(object.mesh)];
        if (geometry.vertices.size() + mesh.positions.size() >
            std::numeric_limits<std::uint32_t>::max())
            throw SceneError(scene.name + ": more than 2^32 vertices");
        const auto base = static_cast<std::uint32_t>(geometry.vertices.size());
        // Moving objects are uploaded in their pose at shutter open; backends that sample
        // time pose them at each sample's moment from there.
        appendObjectVertices(scene, o, scene.shutter.open, origin, geometry.vertices);

        DrawRecord draw;
        draw.firstIndex = static_cast<std::uint32_t>(geometry.indices.size());
        draw.indexCount = static_cast<std::uint32_t>(mesh.indices.size());
        draw.material = static_cast<std::uint32_t>(mesh.material);
        draw.object = static_cast<std::uint32_t>(o);
        draw.mesh = static_cast<std::uint32_t>(object.mesh);
        draw.firstVertex = base;
        draw.vertexCount = static_cast<std::uint32_t>(mesh.positions.size());
        draw.cullBackFaces = !scene.materials[static_cast<std::size_t>(mesh.material)].doubleSided;
        // A mirroring transform turns the mesh's counter-clockwise fronts clockwise (glTF:
        // the determinant of the global transform defines the winding): swap two corners.
        const bool mirrored =
            glm::determinant(glm::dmat3(objectTransformAt(scene, object, scene.shutter.open))) <
            0.0;
        for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
            geometry.indices.push_back(base + mesh.indices[t]);
            geometry.indices.push_back(base + mesh.indices[t + (mirrored ? 2 : 1)]);
            geometry.indices.push_back(base + mesh.indices[t + (mirrored ? 1 : 2)]);
        }
        geometry.draws.push_back(draw);
    }
    return geometry;
}

} // namespace weave::scene
