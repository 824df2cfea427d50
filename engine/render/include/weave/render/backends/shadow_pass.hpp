// Soft shadows from an area light (issue 5, the paper's section 3 after Brotman and Badler):
// every grid k renders with its own point light, light_k of the table's `light` dimension on
// the scene's area light (scene/light.hpp), and the resolve's average over the grids is the
// soft shadow. The ShadowPass renders the N depth maps, one per light point, as the layers of
// one layered D32 image; the grids' fragment shaders then test layer k against map k
// (forward/shadow_interop.h). Only scenes with an area light have any of this (frame plan).
//
//   grids      one pass over all N layers, a geometry shader looping each triangle over them
//              (chunks of kForwardMaxLayersPerDraw layers per draw), as the grids themselves
//   multipass  one pass per layer into a one-layer view, no geometry shader
//
// Light point k's map: a square perspective frustum from the point along the light's normal,
// its half-angle fitted to the scene's bounds in front of the light (at most 80 degrees; what
// lies outside counts as lit), far just past the farthest corner, near = far / 1000. The
// pass draws every object as an opaque caster (alpha masks are not tested) with a
// slope-scaled depth bias; the lookup adds a normal offset of 1.5 map texels.
// Not supported (the plan says so): an area light together with motion.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "forward/forward_interop.h"
#include "forward/shadow_interop.h"
#include "weave/render/frame_plan.hpp"
#include "weave/render/gpu_scene.hpp"
#include "weave/samplepatterns/table.hpp"
#include "weave/vk/descriptors.hpp"
#include "weave/vk/memory.hpp"

namespace weave::vulkan {
class Context;
}

namespace weave::render {

// The frame plan's part (frame_plan.cpp calls these): planAreaLight records the scene's
// light in the plan (and refuses one with motion); addShadowMaps adds the shadow map
// attachment, its pass(es) before the grids and its pipeline; shadowPlanJson is the plan
// JSON's "shadows" object (map_size, layers, bytes).
void planAreaLight(FramePlan& plan, const scene::SceneFeatures& features);
void addShadowMaps(FramePlan& plan, const PlanLimits& limits, bool multipass);
nlohmann::json shadowPlanJson(const FramePlan& plan);

// The ShadowLayerGpu of each layer: light point k = light.point(light_k) of `table`,
// worldFromFragment the inverse of forwardLayers[k]'s clip transform and of the viewport
// (origin -guard, size grid + 2 guard texels), as the grids render it. Throws RenderError
// without an area light or when the layer counts differ.
std::vector<gpu::ShadowLayerGpu>
shadowLayers(const GpuScene& scene, const sp::InterleavedTable& table,
             const std::vector<gpu::ForwardLayerGpu>& forwardLayers, glm::uvec2 grid,
             glm::uvec2 guard, std::uint32_t mapSize);

class ShadowPass {
public:
    // Everything for plan.shadowMapSize^2 maps, one per layer of forwardLayers; layered needs
    // geometry shaders (RenderError otherwise: use multipass).
    ShadowPass(const vulkan::Context& ctx, const FramePlan& plan, const GpuScene& scene,
               const sp::InterleavedTable& table,
               const std::vector<gpu::ForwardLayerGpu>& forwardLayers, glm::uvec2 grid,
               glm::uvec2 guard, bool layered);

    // A new camera (Backend::updateView): recomputes the layer table from the GpuScene's new
    // matrices and `forwardLayers` (as many as before, for the same table) and rewrites it in
    // its buffer; maps, sets and pipeline stay. Precondition: no recorded pass is executing.
    // Throws RenderError as shadowLayers, or when the layer count differs.
    void updateView(const sp::InterleavedTable& table,
                    const std::vector<gpu::ForwardLayerGpu>& forwardLayers);

    // Renders every map (from Undefined: cleared to 1) and leaves them in
    // SHADER_READ_ONLY_OPTIMAL for the fragment shaders that follow.
    void record(const vk::raii::CommandBuffer& cmd) const;

    // The forward passes' set kShadowSet: the layer buffer and the maps (compare sampler).
    vk::DescriptorSetLayout forwardSetLayout() const { return *forwardSetLayout_; }
    vk::DescriptorSet forwardSet() const { return forwardSet_; }
    std::uint64_t primitives() const; // triangles sent to the rasteriser, all layers
    std::uint32_t layers() const { return layers_; }

private:
    const GpuScene* scene_;
    bool layered_;
    std::uint32_t layers_ = 0;
    std::uint32_t size_ = 0;
    glm::uvec2 grid_{0, 0}, guard_{0, 0}; // as shadowLayers takes them
    vulkan::Buffer layerBuffer_;
    vulkan::Image maps_;
    std::vector<vk::raii::ImageView> layerViews_; // per-layer passes: one 2D view per layer
    vk::raii::Sampler sampler_ = nullptr;
    vk::raii::DescriptorSetLayout passSetLayout_ = nullptr;
    vk::raii::DescriptorSetLayout forwardSetLayout_ = nullptr;
    std::vector<vulkan::DescriptorPool> pools_;
    vk::DescriptorSet passSet_;
    vk::DescriptorSet forwardSet_;
    vk::raii::PipelineLayout layout_ = nullptr;
    vk::raii::Pipeline pipeline_ = nullptr;
};

} // namespace weave::render
