// The `grids` and `multipass` backends (DESIGN.md section 2): sample k of the table spans
// the regular grid pos_k + (a Tw, b Th); grid k is rendered as layer k of the GPU sample
// buffer (frame.hpp's contract), then GpuResolve turns the layers into pixels.
//   grids      one layered pass over all N layers; a geometry shader loops each triangle
//              over the layers (chunks of kForwardMaxLayersPerDraw layers per draw)
//   multipass  one pass and draw set per layer into a one-layer view, no geometry shader
// Dimensions beyond xy (only those the plan lists): with "lens", grid k sees the scene through
// its lens point (lensSampleToDisk(lens_k), the thin-lens shear of cameraMatrices); with "t",
// every moving draw gets its own N layer transforms, layer k carrying the draw's vertices to
// their pose at shutter time t_k (motionBetween; animated glTF nodes: objectMotionBetween),
// skinned glTF draws whose joints move draw layer k from their vertices posed at t_k
// (ForwardPipelineDesc::posedVertices), while static draws share the plain table and render
// exactly as without motion.
// Exposed (rather than only through makeGridsBackend) so that tests can read the sample
// buffer before the resolve.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "weave/render/backend.hpp"
#include "weave/render/backends/forward_pipeline.hpp"
#include "weave/render/backends/shadow_pass.hpp"
#include "weave/render/gpu_resolve.hpp"
#include "weave/vk/timestamps.hpp"

namespace weave::render {

class GridsBackend final : public Backend {
public:
    // Throws RenderError without a table, for a plan of another backend, or for more layers
    // than the device renders in one pass (grids).
    GridsBackend(const vulkan::Context& ctx, const FramePlan& plan, const GpuScene& scene,
                 const RenderSettings& settings, bool multipass);

    BackendKind kind() const override {
        return multipass_ ? BackendKind::Multipass : BackendKind::Grids;
    }
    FrameResult renderFrame() override;
    // New layer transforms, moving layers, posed vertices and shadow frusta, made as the
    // constructor makes them; everything else stays.
    void updateView(const scene::Scene& scene) override;

    // The sample buffer of the last frame, layer after layer (ceil(W/Tw) x ceil(H/Th)
    // RGBA32F texels each, row-major): texel (a, b) of layer k is the sample at
    // pos_k + (a Tw, b Th). Call after renderFrame().
    std::vector<float> downloadSampleBuffer() const;
    std::uint32_t gridWidth() const { return gridWidth_; }
    std::uint32_t gridHeight() const { return gridHeight_; }
    std::uint32_t layers() const { return layers_; }

private:
    // The pipeline's description for the GpuScene's current camera and shutter (shadows
    // not set).
    ForwardPipelineDesc pipelineDesc() const;
    void record(const vk::raii::CommandBuffer& cmd);

    const vulkan::Context& ctx_;
    const FramePlan& plan_;
    const GpuScene& scene_;
    sp::InterleavedTable table_;
    bool multipass_;
    std::uint32_t layers_ = 0;
    std::uint32_t gridWidth_ = 0;
    std::uint32_t gridHeight_ = 0;
    glm::uvec2 guard_{0, 0}; // guard band of the viewport, texels per side (forwardLayer)
    vulkan::Image samples_;
    std::optional<vulkan::Image> depth_;
    std::vector<vk::raii::ImageView> layerViews_; // multipass: one 2D view per layer
    std::optional<ShadowPass>
        shadows_; // scenes with an area light; before pipeline_ (it refers to it)
    std::optional<ForwardPipeline> pipeline_;
    std::optional<GpuResolve> resolve_;
    vulkan::Image output_;
    std::optional<OutputReadback> readback_;
    std::optional<vulkan::TimestampQueries> timer_;
};

} // namespace weave::render
