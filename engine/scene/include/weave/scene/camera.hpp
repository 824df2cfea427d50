// Camera matrices in Vulkan's conventions, computed in double around a camera-relative origin.
//
// clip = proj * view * (worldPosition - origin), then ndc = clip.xyz / clip.w and, with the
// viewport {x = 0, y = 0, width = W, height = H, minDepth = 0, maxDepth = 1} (positive height):
//   framebuffer x = (ndc.x + 1) / 2 * W, framebuffer y = (ndc.y + 1) / 2 * H (y down),
//   depth = ndc.z in [0, 1], 0 at the near plane; test with LESS_OR_EQUAL (equal depths: the
//   later draw wins, as without a depth buffer).
// pixel camera: origin = (0,0,0), view = identity and world (x, y) lands on framebuffer (x, y):
//   world [0,W] x [0,H] covers the framebuffer exactly (to float rounding of 2/W).
// perspective camera: origin = eye, so view is a pure rotation (right-handed look-at, camera
//   looks down its -z, world `up` appears up on screen); proj has proj[1][1] < 0 for y down.
#pragma once

#include <glm/glm.hpp>

#include "weave/scene/scene.hpp"

namespace weave::scene {

struct CameraMatrices {
    int width = 0; // framebuffer size the projection was made for
    int height = 0;
    glm::dvec3 origin{0.0}; // world point subtracted from every position
    glm::dmat4 view{1.0};   // camera-relative world -> view
    glm::dmat4 proj{1.0};   // view -> clip
    glm::dmat4 viewProj{1.0};
    // Camera frame in world space (perspective; pixel: +x, +y, +z).
    glm::dvec3 right{1, 0, 0}, up{0, 1, 0}, forward{0, 0, 1};

    glm::mat4 viewF() const { return glm::mat4(view); }
    glm::mat4 projF() const { return glm::mat4(proj); }
    glm::mat4 viewProjF() const { return glm::mat4(viewProj); }

    // World position -> (framebuffer x, framebuffer y, depth), in double (for references/tests).
    glm::dvec3 toFramebuffer(const glm::dvec3& world) const;
};

// The matrices for a framebuffer of width x height (>= 1). For the pixel camera the depth range
// must be resolved (Camera::autoDepthRange false or filled in by resolveDepthRange).
// lensPoint: a point on the lens in the unit disk (see lensSampleToDisk); it moves the eye by
// lensPoint * aperture / 2 along (right, up) and shears the frustum so that the plane at
// focusDistance projects exactly as with the pinhole: one rasterisation per lens sample gives
// thin-lens depth of field. Geometry stays relative to the same origin (the pinhole eye).
// Throws SceneError for sizes < 1.
CameraMatrices cameraMatrices(const Camera& camera, int width, int height,
                              glm::dvec2 lensPoint = glm::dvec2(0.0));

// A pattern's lens sample in [0,1)^2 -> the unit disk, Shirley-Chiu concentric mapping
// (area-preserving, so stratified lens samples stay stratified).
glm::dvec2 lensSampleToDisk(glm::dvec2 sample);

// For the pixel camera with autoDepthRange: [zmin - 1, zmax + 1] of the scene bounds.
void resolveDepthRange(Camera& camera, const Bounds& bounds);

// A perspective camera that shows the whole of `bounds` for the aspect ratio width/height, from
// a 3/4 front view (glTF's front is +z, up +y): azimuth 35 degrees towards +x, elevation 20
// degrees, fov 40 degrees, near/far bracketing the bounding sphere. Bounds must not be empty.
Camera fitCamera(const Bounds& bounds, int width, int height);

} // namespace weave::scene
