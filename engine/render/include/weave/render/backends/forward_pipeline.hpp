// The graphics pipeline every forward backend draws the scene with (shaders/forward/*):
// RenderVertex vertex input, the scene's set 0, a layer table as set 1 (one clip-space
// transform per layer of the target, forward/forward_interop.h), DrawPush per draw, the cull
// mode per draw (single-sided materials cull back faces), optional D32 depth
// (LESS_OR_EQUAL), dynamic viewport and scissor, dynamic rendering (no render pass objects).
//
// Layer transforms (forwardLayer): a target whose texel (i, j) is the point sample at
// screen position origin + (i Tx, j Ty) - a grid (T = tile, origin = pos_k), the ssaa image
// (T = 1/s, origin = 0.5/s) or the screen itself - gets clip' = A * viewProj, A the affine
// that maps screen position origin + (i Tx, j Ty) to the target's texel centre (i + 0.5,
// j + 0.5). Done in clip space (A scales x, y and adds the offset times w), so coverage,
// depth and varyings are evaluated at the sample; computed in double, rounded once.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "forward/forward_interop.h"
#include "weave/render/frame_plan.hpp"
#include "weave/render/gpu_scene.hpp"
#include "weave/vk/descriptors.hpp"
#include "weave/vk/memory.hpp"

namespace weave::vulkan {
class Context;
}

namespace weave::render {

// A target of `texels` texels whose texel (i, j) samples the screen point
// origin + (i, j) * texelSize (pixels) of a width x height screen seen through `matrices`.
// With a guard band the clip-space transform maps onto a viewport `guard` texels larger on
// every side (at viewport origin -guard), so that primitives crossing the target's edge are
// not clipped there (lavapipe clips xy at the viewport, without a guard band, and clipping
// moves the new vertices by float rounding; see DESIGN.md section 2).
gpu::ForwardLayerGpu forwardLayer(const scene::CameraMatrices& matrices, int width, int height,
                                  glm::dvec2 origin, glm::dvec2 texelSize, glm::uvec2 texels,
                                  glm::uvec2 guard = {0, 0});

// The guard band (texels per side) for a target of `texels` texels under the device's
// maxViewportDimensions: up to one target size per side, 0 where the target alone fills it.
std::uint32_t guardBand(std::uint32_t texels, std::uint32_t maxViewportDimension);

// The viewport forwardLayer's transforms assume: `guard` texels beyond the target on every side.
vk::Viewport forwardViewport(glm::uvec2 texels, glm::uvec2 guard);

class ShadowPass;

struct ForwardPipelineDesc {
    std::string name; // debug name prefix, e.g. "grids"
    vk::Format colorFormat = vk::Format::eR32G32B32A32Sfloat;
    vk::SampleCountFlagBits samples = vk::SampleCountFlagBits::e1;
    bool depth = false;                       // D32_SFLOAT attachment, LESS_OR_EQUAL
    bool layered = false;                     // geometry shader replicates to the layers
    bool perSampleShading = false;            // msaa: sampleShadingEnable, minSampleShading 1
    std::vector<gpu::ForwardLayerGpu> layers; // the layer table (at least one)
    // Motion blur: the moving draws' own layer tables, layers.size() entries each, at each
    // layer's moment; drawTable[d] = m >= 1 makes draw d use the m-th of them, 0 (or an empty
    // drawTable: every draw) the shared `layers`.
    std::vector<gpu::ForwardLayerGpu> movingLayers{};
    std::vector<std::uint32_t> drawTable{};
    // Skinned animation: posedVertices holds such draws' vertices posed at each layer's moment,
    // layers.size() copies per draw (camera-relative, as the scene's vertex buffer). A draw d
    // with posedFirst[d] != kNotPosed (an empty posedFirst: none) draws copy k, which starts
    // at posedFirst[d] + k * vertexCount, into layer k only, through the shared `layers`.
    std::vector<scene::RenderVertex> posedVertices{};
    std::vector<std::uint32_t> posedFirst{};
    static constexpr std::uint32_t kNotPosed = ~0u;
    glm::vec2 pixelScale{1.0f}; // screen pixels per target texel (DrawPush)
    // Layered: the target the layer transforms map onto (forwardLayer's texels and guard; the
    // caller renders with forwardViewport(targetTexels, guard)), and whether the geometry
    // shader drops a triangle from a layer where it can cover none of the layer's texel
    // centres (FramePlan::cullSampleMisses, forward.geom's coversNoSample; needs targetTexels).
    glm::uvec2 targetTexels{0};
    glm::uvec2 guard{0};
    bool cullSampleMisses = false;
    // Soft shadows (scenes with an area light): the shadowed fragment shaders and the pass's
    // set kShadowSet (shadow_pass.hpp); it must outlive the pipeline.
    const ShadowPass* shadows = nullptr;
};

inline constexpr vk::Format kForwardDepthFormat = vk::Format::eD32Sfloat;

class ForwardPipeline {
public:
    // Builds the pipeline variant the plan needs (textured fragment shader only with
    // plan.needsTextures) and its descriptor sets. Throws RenderError when the device lacks
    // geometry shaders (layered) or sample-rate shading (perSampleShading).
    ForwardPipeline(const vulkan::Context& ctx, const FramePlan& plan, const GpuScene& scene,
                    ForwardPipelineDesc desc);

    // A new view (Backend::updateView): `desc` must be the one the pipeline was made with but
    // for the view-dependent fields - layers, movingLayers and posedVertices (same sizes),
    // recomputed for the GpuScene's new camera and shutter. Rewrites the layer table and posed
    // vertices in their buffers; pipeline, layouts and descriptor sets stay. Precondition: no
    // recorded draw is executing. Throws RenderError when anything else differs.
    void updateView(ForwardPipelineDesc desc);

    // Inside a rendering scope whose viewport/scissor the caller set: binds everything and
    // draws every object into layers [layerBase, layerBase + layerCount) - layered: in
    // chunks of kForwardMaxLayersPerDraw layers per draw; otherwise layerCount must be 1.
    void recordDraws(const vk::raii::CommandBuffer& cmd, std::uint32_t layerBase,
                     std::uint32_t layerCount) const;

    // One single-layer pass over `extent`: attachment barriers, clear of the colour (to the
    // scene's background, alpha 1) and of the depth (to 1, when given), viewport and scissor
    // over the extent, recordDraws(cmd, 0, 1), end. The ssaa and msaa frames. The depth is
    // stored only with keepDepth (DepthPass), else its contents are left undefined.
    void recordClearedPass(const vk::raii::CommandBuffer& cmd, const vulkan::Image& color,
                           const vulkan::Image* depth, vk::Extent2D extent,
                           bool keepDepth = false) const;

    // Triangles the draws of recordDraws(…, layerCount) submit to the rasteriser.
    std::uint64_t primitives(std::uint32_t layerCount) const;
    const ForwardPipelineDesc& desc() const { return desc_; }

private:
    // Writes desc_'s layer tables and posed vertices into their buffers.
    void writeLayerTables() const;
    // A skinned draw's layers [push.layerBase, + layerCount), each from its posed copy.
    void recordPosedDraw(const vk::raii::CommandBuffer& cmd, vk::ShaderStageFlags stages,
                         gpu::DrawPush push, const scene::DrawRecord& draw,
                         std::uint32_t first) const;

    const vulkan::Context* ctx_;
    const GpuScene* scene_;
    ForwardPipelineDesc desc_;
    gpu::DrawPush pushTemplate_{};
    vulkan::Buffer layerBuffer_;
    std::optional<vulkan::Buffer> posedBuffer_; // desc_.posedVertices, VERTEX
    vk::raii::DescriptorSetLayout sceneSetLayout_ = nullptr;
    vk::raii::DescriptorSetLayout layerSetLayout_ = nullptr;
    vk::raii::PipelineLayout layout_ = nullptr;
    vk::raii::Pipeline pipeline_ = nullptr;
    std::vector<vulkan::DescriptorPool> pools_;
    vk::DescriptorSet sceneSet_;
    vk::DescriptorSet layerSet_;
};

// A colour or depth attachment barrier pair, spelled out: Undefined -> attachment layout
// before a pass that clears it.
void beginAttachmentWrites(const vk::raii::CommandBuffer& cmd, const vulkan::Image& color,
                           const vulkan::Image* depth);
// The depth half of it: earlier depth tests finish, the contents are discarded, and the next
// pass may clear and test (multipass between its passes, shadow passes).
void beginDepthWrites(const vk::raii::CommandBuffer& cmd, const vulkan::Image& depth);

} // namespace weave::render
