// The temporal resolve under a moving camera (README "Over frames", moving camera): a flat
// scene with a perspective camera rendered along a camera path, each frame at its own camera,
// its history carried by render::GpuReprojection (with and without neighbourhood clamping)
// and every frame scored against its own reference at that camera, next to the frame alone.
//
// Camera paths (CameraPath::parse):
//   yaw:DEG     the view turns about the eye's vertical axis by DEG per frame (a pure
//               rotation: no parallax, every surface stays visible but for the edges);
//   truck:DIST  the eye and target move by DIST world units per frame along the camera's
//               right (parallax: surfaces uncover one another).
// A camera cut at frame `cutAt` adds 40 frames' worth of the path at once and resets the
// histories (a renderer knows its cuts).
//
// The reference of each frame is compare's random reference method (reference.hpp) at that
// frame's camera: the mean of referenceSpp / 64 renders of the random scheme at 64 spp through
// mask, seeds 1000001, 1000002 ..., one RenderSession per pass brought to each camera
// (setCamera), not cached; each row carries that reference's own error estimate.
#pragma once

#include <string>
#include <vector>

#include "weave/render/gpu_reprojection.hpp"
#include "weave/scene/scene.hpp"
#include "weave/temporal/variation.hpp"
#include "weave/vk/context.hpp"

namespace weave::compare {

struct CameraPath {
    enum class Kind { Yaw, Truck };
    Kind kind = Kind::Yaw;
    double perFrame = 0.0; // degrees (yaw) or world units (truck) per frame

    // "yaw:0.5", "truck:0.02"; CompareError naming the text otherwise (also a step that is
    // not finite).
    static CameraPath parse(const std::string& text);
    std::string toString() const;
    // The camera `steps` path steps after `base` (a perspective camera).
    scene::Camera at(const scene::Camera& base, double steps) const;
};

struct MovingCameraRequest {
    std::string scene = "fence"; // flat, with a perspective camera
    int width = 128, height = 128;
    std::string table = "il-4x4-4"; // shipped name or file, xy, through mask (box filter)
    temporal::Variation variation = temporal::Variation::Static;
    CameraPath path;
    int frames = 16; // [1, 1024]
    int cutAt = -1;  // a camera cut before this frame (-1: none)
    float alpha = 0.1f;
    int referenceSpp = 256; // multiple of 128 (an even number of 64-spp passes)
};

// One row per frame and resolve: "none" (the frame alone), "reproject-clamp", "reproject".
struct MovingCameraRow {
    int frame = 0;
    std::string temporal;
    double rmse = 0, lowpassRmse = 0;
    // The frame's reference's own error (reference.hpp: rmse of its even and odd halves / 2).
    double referenceRmseEstimate = 0, referenceLowpassRmseEstimate = 0;
    render::ReprojectionCounts counts; // none: zeros
};

// CompareError naming the field: a scene that is not flat or has no perspective camera, a
// table the mask backend cannot serve, frames, cutAt, alpha or referenceSpp out of range.
std::vector<MovingCameraRow> runMovingCamera(const vulkan::Context& ctx,
                                             const MovingCameraRequest& request);

} // namespace weave::compare
