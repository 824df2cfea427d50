// The forward-rendering backends (DESIGN.md section 2): the geometry is rasterised by the
// driver's own pipeline, once per sample grid (`grids`: all grids as the layers of one
// layered pass; `multipass`: one pass per grid), once at sx*W x sy*H (`ssaa`), or with the
// driver's native 4x MSAA (`msaa`).
//
// Each factory takes what makeBackend (backend.hpp) takes and throws RenderError for a
// request it cannot serve (ssaa/msaa with a filter other than box, msaa with spp != 4,
// grids without a table or with more layers than the device can render at once...).
// The returned backend keeps references to ctx, plan and scene: they must outlive it.
#pragma once

#include <memory>

#include "weave/render/frame.hpp"

namespace weave::vulkan {
class Context;
}

namespace weave::render {

class Backend;
struct FramePlan;
struct GpuScene;

// One supersampled image of sx*W x sy*H (sx*sy = spp: sx = sy = sqrt(spp) for squares,
// otherwise sx = 2 sy), box-downsampled by a compute pass.
std::unique_ptr<Backend> makeSsaaBackend(const vulkan::Context& ctx, const FramePlan& plan,
                                         const GpuScene& scene, const RenderSettings& settings);

// The table's N grids rendered into the N layers of the GPU sample buffer (frame.hpp),
// then core's GpuResolve. multipass = false: one layered pass, a geometry shader loops the
// triangles over the layers; multipass = true: one pass and draw set per layer.
std::unique_ptr<Backend> makeGridsBackend(const vulkan::Context& ctx, const FramePlan& plan,
                                          const GpuScene& scene, const RenderSettings& settings,
                                          bool multipass);

// The driver's native 4x MSAA at the standard locations, shaded per sample, resolved with
// vkCmdResolveImage (the average of the 4 samples = the box filter).
std::unique_ptr<Backend> makeMsaaBackend(const vulkan::Context& ctx, const FramePlan& plan,
                                         const GpuScene& scene, const RenderSettings& settings);

} // namespace weave::render
