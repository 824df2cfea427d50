// The area light of soft shadows (issue 5; the paper's section 3 after Brotman and Badler):
// a parallelogram that emits towards one side, sampled at one point per grid from the table's
// `light` dimension. A scene holds at most one; without one nothing here is used and every
// scene renders exactly as before (no shadow maps, no lighting change).
//
// Scene JSON (an entry of "objects", it adds no geometry):
//   {"type": "area_light",
//    "corner": [x, y, z],     world position of the parallelogram's corner
//    "edge_u": [x, y, z],     the two edges from the corner (world units, non-zero, not
//    "edge_v": [x, y, z],     parallel); light sample (u, v) in [0,1)^2 is the point
//                             corner + u edge_u + v edge_v
//    "color": [r, g, b],      linear, >= 0 (default [1, 1, 1])
//    "intensity": s,          >= 0, scales color (default 1)
//    "ambient": a,            >= 0, the unshadowed ambient fraction (default 0.15)
//    "shadow_map": n}         side of each light sample's square depth map, in [16, 4096]
//                             (default 512)
// Emission is one-sided, towards normal() = normalize(cross(edge_u, edge_v)).
//
// Shading with an area light (every material, in grids and multipass; lightShading() is the
// CPU statement of what forward_shade.glsl computes): a surface point x with albedo c and
// unit normal N, lit by light point p, shades to
//   c * (ambient + intensity * color * max(N . L, 0) * V),   L = normalize(p - x),
// V = 1 when x lies on the emitting side of the light's plane and p sees x (the shadow map
// of p), else 0. No distance fall-off and no emitter cosine, so that lit regions have a
// simple analytic value; the softness comes from averaging the samples' point lights.
#pragma once

#include <cstdint>
#include <string>

#include <glm/glm.hpp>

namespace weave::scene {

struct Scene;

struct AreaLight {
    glm::dvec3 corner{0.0, 4.0, 0.0};
    glm::dvec3 edgeU{1.0, 0.0, 0.0};
    glm::dvec3 edgeV{0.0, 0.0, 1.0}; // cross(edgeU, edgeV) = -y: emits downwards
    glm::vec3 color{1.0f};
    double intensity = 1.0;
    double ambient = 0.15;
    std::uint32_t shadowMapSize = 512;

    // corner + u edgeU + v edgeV.
    glm::dvec3 point(double u, double v) const { return corner + u * edgeU + v * edgeV; }
    glm::dvec3 center() const { return point(0.5, 0.5); }
    glm::dvec3 normal() const { return glm::normalize(glm::cross(edgeU, edgeV)); }
};

inline constexpr std::uint32_t kMinShadowMapSize = 16;
inline constexpr std::uint32_t kMaxShadowMapSize = 4096;

// "" when the light is valid, else "field: problem" (field one of corner, edge_u, edge_v,
// color, intensity, ambient, shadow_map): NaN/Inf, coordinates beyond 1e12, zero or parallel
// edges (a degenerate parallelogram), negative colour, intensity or ambient, a map size
// outside [kMinShadowMapSize, kMaxShadowMapSize].
std::string areaLightProblem(const AreaLight& light);

// The shaded value of a surface point of albedo `albedo` and normal `normal` (need not be
// unit length) at `position`, lit by the light's point `lightPoint`, with visibility
// `visible` (the shadow test): the formula of the header, in double.
glm::dvec3 lightShading(const AreaLight& light, glm::dvec3 albedo, glm::dvec3 position,
                        glm::dvec3 normal, glm::dvec3 lightPoint, bool visible);

// The built-in scene `soft-shadows`: a perspective camera over a light grey ground plane
// (12 x 12, y = 0) with occluders at different heights above it - a tall thin post, a low
// wide box, a floating slab and a cube on the ground - under a 1.6 x 1.6 area light at height
// 5, so that penumbrae of different widths show (width ~ light size x gap / light height).
Scene softShadowsScene();

} // namespace weave::scene
