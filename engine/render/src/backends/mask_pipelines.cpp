// The mask backend's visibility (graphics) and shade (compute) pipelines.
#include "mask_pipelines.hpp"

#include <algorithm>
#include <array>

#include "mask/mask_interop.h"
#include "weave/vk/context.hpp"

namespace weave::render::mask {

namespace {

// Specialization constants: the scene's texture array size and one pass-own bool.
struct Specialization {
    std::array<vk::SpecializationMapEntry, 2> entries;
    std::array<std::uint32_t, 2> values{};
    vk::SpecializationInfo info;

    Specialization(const GpuScene& scene, std::uint32_t boolId, bool value) {
        values = {std::max(1u, scene.textureCount()), value ? 1u : 0u};
        entries = {vk::SpecializationMapEntry(gpu::kSceneTextureCountSpecId, 0, 4),
                   vk::SpecializationMapEntry(boolId, 4, 4)};
        info = vk::SpecializationInfo(static_cast<std::uint32_t>(entries.size()), entries.data(),
                                      sizeof(values), values.data());
    }
};

} // namespace

VisibilityPipeline makeVisibilityPipeline(const vulkan::Context& ctx, const GpuScene& scene,
                                          bool alphaTest, bool depth) {
    VisibilityPipeline result;
    result.bindings = sceneBindings(vk::ShaderStageFlagBits::eVertex |
                                        vk::ShaderStageFlagBits::eFragment,
                                    scene.textureCount());
    result.setLayout = vulkan::makeDescriptorSetLayout(ctx, result.bindings, "mask.visibility set");
    const vk::PushConstantRange push(
        vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eFragment, 0,
        sizeof(gpu::MaskVisibilityPush));
    const vk::DescriptorSetLayout setLayouts[] = {*result.setLayout};
    result.layout = vulkan::makePipelineLayout(ctx, setLayouts, {&push, 1}, "mask.visibility layout");

    const vk::raii::ShaderModule vert = vulkan::makeShaderModule(ctx, "mask/visibility.vert");
    const char* fragName = !alphaTest                  ? "mask/visibility.frag"
                           : scene.textureCount() > 0 ? "mask/visibility_alpha_textured.frag"
                                                      : "mask/visibility_alpha.frag";
    const vk::raii::ShaderModule frag = vulkan::makeShaderModule(ctx, fragName);
    const Specialization specialization(scene, gpu::kMaskAlphaTestSpecId, alphaTest);
    const vk::PipelineShaderStageCreateInfo stages[] = {
        {{}, vk::ShaderStageFlagBits::eVertex, *vert, "main"},
        {{}, vk::ShaderStageFlagBits::eFragment, *frag, "main", &specialization.info}};
    const vk::PipelineVertexInputStateCreateInfo vertexInput; // vertex pulling
    const vk::PipelineInputAssemblyStateCreateInfo inputAssembly(
        {}, vk::PrimitiveTopology::eTriangleList);
    const vk::PipelineViewportStateCreateInfo viewport({}, 1, nullptr, 1, nullptr);
    vk::PipelineRasterizationStateCreateInfo rasterization;
    rasterization.setCullMode(vk::CullModeFlagBits::eNone).setLineWidth(1.0f);
    const vk::PipelineMultisampleStateCreateInfo multisample; // one sample per lattice texel
    vk::PipelineDepthStencilStateCreateInfo depthState;
    depthState.setDepthTestEnable(depth).setDepthWriteEnable(depth).setDepthCompareOp(
        vk::CompareOp::eLessOrEqual);
    vk::PipelineColorBlendAttachmentState blendAttachment;
    blendAttachment.setColorWriteMask(vk::ColorComponentFlagBits::eR |
                                      vk::ColorComponentFlagBits::eG);
    const vk::PipelineColorBlendStateCreateInfo blend({}, false, {}, blendAttachment);
    const vk::DynamicState dynamic[] = {vk::DynamicState::eViewport, vk::DynamicState::eScissor};
    const vk::PipelineDynamicStateCreateInfo dynamicState({}, dynamic);
    const vk::PipelineRenderingCreateInfo rendering(0, kVisibilityFormat,
                                                    depth ? kDepthFormat : vk::Format::eUndefined);

    vk::GraphicsPipelineCreateInfo info({}, stages, &vertexInput, &inputAssembly, nullptr,
                                        &viewport, &rasterization, &multisample, &depthState,
                                        &blend, &dynamicState, *result.layout);
    info.setPNext(&rendering);
    result.pipeline = vk::raii::Pipeline(ctx.device(), nullptr, info);
    ctx.name(result.pipeline, alphaTest ? "mask.visibility (alpha test)" : "mask.visibility");
    return result;
}

std::vector<vulkan::DescriptorBinding> shadeBindings(const GpuScene& scene) {
    using Type = vk::DescriptorType;
    std::vector<vulkan::DescriptorBinding> bindings =
        sceneBindings(vk::ShaderStageFlagBits::eCompute, scene.textureCount());
    bindings.push_back({gpu::kMaskVisibilityBinding, Type::eCombinedImageSampler});
    bindings.push_back({gpu::kMaskSampleBufferBinding, Type::eStorageImage});
    bindings.push_back({gpu::kMaskCellsBinding, Type::eStorageBuffer});
    bindings.push_back({gpu::kMaskSamplesBinding, Type::eStorageBuffer});
    bindings.push_back({gpu::kMaskCountersBinding, Type::eStorageBuffer});
    return bindings;
}

vulkan::ComputePipeline makeShadePipeline(const vulkan::Context& ctx, const GpuScene& scene,
                                          bool perPixel) {
    const Specialization specialization(scene, gpu::kMaskPerPixelSpecId, perPixel);
    const bool textured = scene.textureCount() > 0;
    return vulkan::makeComputePipeline(
        ctx,
        {.shader = textured ? "mask/shade_textured.comp" : "mask/shade.comp",
         .bindings = shadeBindings(scene),
         .pushConstantSize = sizeof(gpu::MaskShadePush),
         .specialization = &specialization.info},
        perPixel ? "mask.shade (per pixel)" : "mask.shade (per sample)");
}

} // namespace weave::render::mask
