// The mask backend's pipelines: the coverage pass (graphics, dynamic rendering without
// attachments, vertex pulling from the coverage set-up), the triangle setup and shade passes
// (compute), with their set-0 bindings.
// Private to mask_*.cpp.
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

struct CoveragePipeline {
    vk::raii::DescriptorSetLayout setLayout = nullptr;
    vk::raii::PipelineLayout layout = nullptr;
    vk::raii::Pipeline pipeline = nullptr;      // draws without an alpha mask
    vk::raii::Pipeline alphaPipeline = nullptr; // with alphaTest: draws of alpha-masked materials
    std::vector<vulkan::DescriptorBinding> bindings;
};

// alphaTest: also a pipeline whose fragment stage evaluates alpha masks (with the scene
// texture array when the scene has one), for the draws that need it only: llvmpipe runs a
// fragment shader's texture fetch whether or not a lane's material reads it. random: the
// random scheme's pattern (else the table's cell lists).
CoveragePipeline makeCoveragePipeline(const vulkan::Context& ctx, const GpuScene& scene,
                                      bool alphaTest, const resolve::RandomPattern* random);

// The shade pass's set-0 bindings: the scene's, then the mask's (mask_interop.h): the sample
// buffer, or with `resolve` the output image.
std::vector<vulkan::DescriptorBinding> shadeBindings(const GpuScene& scene, bool resolve);

struct ShadeVariant {
    bool perPixel = false;                          // ShadingRate::PerPixel
    const resolve::RandomPattern* random = nullptr; // the random scheme (samples from the hash)
    bool resolve = false;   // the plan's resolveInShade: shade_resolve*.comp
    bool hdrRobust = false; // with resolve: the filter's HDR-robust weights
};
vulkan::ComputePipeline makeShadePipeline(const vulkan::Context& ctx, const GpuScene& scene,
                                          const ShadeVariant& variant);

// The triangle setup pass (setup.comp). It takes the shade pass's bindings, so that one
// set (allocated with either layout: they are identically defined) serves both.
vulkan::ComputePipeline makeSetupPipeline(const vulkan::Context& ctx, const GpuScene& scene,
                                          bool resolve);

} // namespace weave::render::mask
