// The volume pass (paper section 3.3, after Cabral et al.): texture-based slicing of a
// scene's volume into the grids of an xys table, resolved by the gather resolve.
//
// For every grid k of the table (a ceil(W/Tw) x ceil(H/Th) image whose texel (a, b) is the
// ray through screen position pos_k + (a Tw, b Th), DESIGN.md section 1) `planes`
// view-aligned planes at spacing d = (depth range of the volume's box) / planes, plane i at
// depth first + (i + slice_k) d, are drawn back to front into a framebuffer of the chosen
// format (rgba8 UNORM, rgba16f, rgba32f) cleared to the background, each fragment sampling
// the 3D texture (R32_SFLOAT, trilinear, clamp to edge), classifying with the transfer
// function and blending its opacity-corrected slab (ONE, ONE_MINUS_SRC_ALPHA; convention in
// volume/transfer_function.hpp). With accum-1x1-1-xys this is the classic method (one grid,
// the full-resolution image); with il-TxT-1-xys the T x T low-resolution images of Figure 3,
// each with its own plane offset. The framebuffer's layers are then converted to the RGBA32F
// sample buffer (a blit; rgba32f renders into the sample buffer directly) and the gather
// resolve combines them into the W x H image (frame.hpp's contract: layer k = grid k).
//
// Planes are drawn as triangles over the grid, scissored to the screen rectangle of the box
// (the whole grid when a corner lies behind the near plane); fragments outside the box add
// nothing. The CPU reference (volume/reference.hpp) casts the same rays.
#pragma once

#include <memory>

#include <nlohmann/json.hpp>

#include "weave/render/backend.hpp"
#include "weave/render/frame_plan.hpp"
#include "weave/scene/camera.hpp"
#include "weave/scene/scene.hpp"
#include "weave/volume/reference.hpp"

namespace weave::vulkan {
class Context;
}

namespace weave::render {

// Plans a volume scene for grids or multipass (planSceneDims has checked the slice
// dimension): attachments "volume" (the 3D texture: width x height x layers = the grid's
// dims), "framebuffer" (the blend target, only when not rgba32f), "samples", and the passes
// "volume grid k" (graphics, one per grid), "to samples" (transfer, with "framebuffer"),
// "resolve"; pipelines "volume.slices" and "resolve.gather". RenderError for planes outside
// [1, kMaxVolumePlanes], more grids than maxImageArrayLayers or a volume side beyond the
// image limit.
void planVolume(FramePlan& plan, const scene::SceneFeatures& features,
                const RenderSettings& settings, const PlanLimits& limits);
nlohmann::json volumePlanJson(const FramePlan& plan); // planes, framebuffer, grids
vk::Format framebufferVkFormat(FramebufferFormat format);

// The rays of a scene's camera for a width x height frame, as the pass and the reference
// cast them (forward = the camera's view direction; pixel camera: +z).
volume::VolumeView volumeView(const scene::Camera& camera, int width, int height);

// The backend of a plan with hasVolume (grids or multipass render the same passes: each grid
// is its own pass). `scene` must hold the volume and outlive the backend. Throws RenderError
// when the device cannot filter R32_SFLOAT linearly or blit the framebuffer format.
std::unique_ptr<Backend> makeVolumeBackend(const vulkan::Context& ctx, const FramePlan& plan,
                                           const scene::Scene& scene,
                                           const RenderSettings& settings);

} // namespace weave::render
