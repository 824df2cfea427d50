#include "weave/vk/pipelines.hpp"

#include <string>

#include "weave/shaders/registry.hpp"
#include "weave/vk/context.hpp"

namespace weave::vulkan {

vk::raii::ShaderModule makeShaderModule(const Context& ctx, std::span<const uint32_t> spirv,
                                        std::string_view name) {
    vk::raii::ShaderModule module(ctx.device(),
                                  vk::ShaderModuleCreateInfo({}, spirv.size_bytes(), spirv.data()));
    ctx.name(module, name);
    return module;
}

vk::raii::ShaderModule makeShaderModule(const Context& ctx, std::string_view shaderName) {
    return makeShaderModule(ctx, shaders::get(shaderName), shaderName);
}

vk::raii::PipelineLayout makePipelineLayout(const Context& ctx,
                                            std::span<const vk::DescriptorSetLayout> setLayouts,
                                            std::span<const vk::PushConstantRange> pushConstants,
                                            std::string_view name) {
    vk::raii::PipelineLayout layout(ctx.device(),
                                    vk::PipelineLayoutCreateInfo({}, setLayouts, pushConstants));
    ctx.name(layout, name);
    return layout;
}

void ComputePipeline::bind(const vk::raii::CommandBuffer& cmd, vk::DescriptorSet set) const {
    cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *layout, 0, set, {});
}

void ComputePipeline::pushBytes(const vk::raii::CommandBuffer& cmd, const void* data,
                                size_t size) const {
    if (size != pushConstantSize)
        throw VulkanError("push constants of " + std::to_string(size) +
                          " bytes into a pipeline made for " + std::to_string(pushConstantSize));
    cmd.pushConstants<std::byte>(
        *layout, vk::ShaderStageFlagBits::eCompute, 0,
        vk::ArrayProxy<const std::byte>(static_cast<uint32_t>(size),
                                        static_cast<const std::byte*>(data)));
}

ComputePipeline makeComputePipeline(const Context& ctx, const ComputePipelineDesc& desc,
                                    std::string_view name) {
    const std::string base(name);
    if (desc.pushConstantSize > ctx.info().limits.maxPushConstantsSize)
        throw VulkanError(base + ": " + std::to_string(desc.pushConstantSize) +
                          " bytes of push constants pass maxPushConstantsSize " +
                          std::to_string(ctx.info().limits.maxPushConstantsSize));
    ComputePipeline result;
    result.pushConstantSize = desc.pushConstantSize;
    result.setLayout = makeDescriptorSetLayout(ctx, desc.bindings, base + " set layout");
    const vk::DescriptorSetLayout setLayouts[] = {*result.setLayout};
    const vk::PushConstantRange range(vk::ShaderStageFlagBits::eCompute, 0, desc.pushConstantSize);
    result.layout = makePipelineLayout(
        ctx, setLayouts,
        desc.pushConstantSize ? std::span(&range, 1) : std::span<const vk::PushConstantRange>(),
        base + " layout");

    const vk::raii::ShaderModule module = makeShaderModule(ctx, desc.shader);
    const vk::PipelineShaderStageCreateInfo stage({}, vk::ShaderStageFlagBits::eCompute, *module,
                                                  "main", desc.specialization);
    result.pipeline = vk::raii::Pipeline(ctx.device(), ctx.pipelineCache(),
                                         vk::ComputePipelineCreateInfo({}, stage, *result.layout));
    ctx.name(result.pipeline, base);
    return result;
}

} // namespace weave::vulkan
