// The mask backend's pipelines: the visibility pass (graphics, dynamic rendering, vertex
// pulling) and the shade pass (compute), with their set-0 bindings. Private to mask_*.cpp.
#pragma once

#include <cstdint>
#include <vector>

#include "weave/render/gpu_scene.hpp"
#include "weave/resolve/random_pattern.hpp"
#include "weave/vk/descriptors.hpp"
#include "weave/vk/pipelines.hpp"
#include "weave/vk/vulkan.hpp"

namespace weave::vulkan {
class Context;
}

namespace weave::render::mask {

inline constexpr vk::Format kVisibilityFormat = vk::Format::eR32G32Uint;
inline constexpr vk::Format kDepthFormat = vk::Format::eD32Sfloat;

struct VisibilityPipeline {
    vk::raii::DescriptorSetLayout setLayout = nullptr;
    vk::raii::PipelineLayout layout = nullptr;
    vk::raii::Pipeline pipeline = nullptr;
    std::vector<vulkan::DescriptorBinding> bindings;
};

// alphaTest: the fragment stage evaluates alpha masks (with the scene texture array when the
// scene has one). depth: a D32 attachment, LESS_OR_EQUAL.
VisibilityPipeline makeVisibilityPipeline(const vulkan::Context& ctx, const GpuScene& scene,
                                          bool alphaTest, bool depth);

// The shade pass's set-0 bindings: the scene's, then the mask's (mask_interop.h).
std::vector<vulkan::DescriptorBinding> shadeBindings(const GpuScene& scene);

// random: the random scheme's variant (samples from the hash), else the table's.
vulkan::ComputePipeline makeShadePipeline(const vulkan::Context& ctx, const GpuScene& scene,
                                          bool perPixel,
                                          const resolve::RandomPattern* random = nullptr);

} // namespace weave::render::mask
