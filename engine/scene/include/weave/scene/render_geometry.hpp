// Render-ready geometry: what a backend uploads. Every object is pre-transformed to world space
// and made camera-relative in double before the conversion to float, so that a camera 1e6 units
// from the origin keeps float precision where it looks. Moving objects are placed in their
// pose at shutter open (Scene::shutter); a backend that samples time moves them from there.
//
// Layout for the GPU:
//  - one vertex buffer of RenderVertex (48 bytes, tightly packed, std430-compatible):
//      location 0: position  vec3  world position - matrices.origin
//      location 1: normal    vec3  world space, unit length (generated when the mesh has none:
//                                  area-weighted face normals)
//      location 2: uv        vec2  the mesh's uv (0 when absent)
//      location 3: color     vec4  linear RGBA vertex colour (1 when absent)
//  - one uint32 index buffer (triangle list); indices are absolute into the vertex buffer, so
//    every draw uses vertexOffset 0;
//  - one DrawRecord per object, in scene order: vkCmdDrawIndexed(indexCount, 1, firstIndex, 0,
//    0) with the material and object id pushed; gl_PrimitiveID counts from 0 within a draw.
//  - matrices: see camera.hpp (clip = viewProjF() * vec4(position, 1), Vulkan conventions).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "weave/scene/camera.hpp"
#include "weave/scene/scene.hpp"

namespace weave::scene {

struct RenderVertex {
    glm::vec3 position;
    glm::vec3 normal;
    glm::vec2 uv;
    glm::vec4 color;
};
static_assert(sizeof(RenderVertex) == 48, "RenderVertex is uploaded as is");

struct DrawRecord {
    std::uint32_t firstIndex = 0;
    std::uint32_t indexCount = 0;  // 3 * triangles
    std::uint32_t material = 0;    // index into Scene::materials
    std::uint32_t object = 0;      // index into Scene::objects (the "instance id")
    std::uint32_t mesh = 0;        // index into Scene::meshes
    std::uint32_t firstVertex = 0; // the object's vertices: [firstVertex, + vertexCount)
    std::uint32_t vertexCount = 0;
    // The material is single-sided (glTF doubleSided false): back faces are culled. The
    // indices are wound so that counter-clockwise on screen is the front face even where the
    // object's transform mirrors (negative determinant, glTF's rule).
    bool cullBackFaces = false;
};

struct RenderGeometry {
    std::vector<RenderVertex> vertices;
    std::vector<std::uint32_t> indices;
    std::vector<DrawRecord> draws;
    CameraMatrices matrices;
    Camera camera; // the scene's camera with the pixel depth range resolved
    Bounds worldBounds;

    std::size_t triangleCount() const { return indices.size() / 3; }
};

// Builds the render geometry of a validated scene for a width x height framebuffer (each in
// [1, kMaxFramebufferSize]). Throws SceneError naming the scene when the size is out of range
// or a camera-relative position does not fit a finite float.
// Objects are posed at shutter open (animation.hpp: rigid motion, rig animation, skinning).
RenderGeometry buildRenderGeometry(const Scene& scene, int width, int height);

// Appends object `object`'s vertices posed at scene time `time`, made relative to `origin`
// (the camera matrices' origin), as buildRenderGeometry lays them out: what a backend with a
// time dimension uploads for a grid's moment. Throws SceneError as buildRenderGeometry.
void appendObjectVertices(const Scene& scene, std::size_t object, double time,
                          const glm::dvec3& origin, std::vector<RenderVertex>& out);
inline constexpr int kMaxFramebufferSize = 65536;

} // namespace weave::scene
