// Shader modules from the embedded SPIR-V (weave::shaders), pipeline layouts, and compute
// pipelines with their descriptor set layout and push constants. Graphics pipelines are
// made by the backends (dynamic rendering: no render pass objects) from these parts.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <type_traits>
#include <vector>

#include "weave/vk/descriptors.hpp"
#include "weave/vk/vulkan.hpp"

namespace weave::vulkan {

class Context;

vk::raii::ShaderModule makeShaderModule(const Context& ctx, std::span<const uint32_t> spirv,
                                        std::string_view name);
// The embedded shader of that name ("test/fill.comp"), named after it. Throws
// weave::shaders::ShaderNotFound when it is not linked in.
vk::raii::ShaderModule makeShaderModule(const Context& ctx, std::string_view shaderName);

vk::raii::PipelineLayout makePipelineLayout(const Context& ctx,
                                            std::span<const vk::DescriptorSetLayout> setLayouts,
                                            std::span<const vk::PushConstantRange> pushConstants,
                                            std::string_view name);

struct ComputePipelineDesc {
    std::string_view shader;                 // embedded shader name, e.g. "test/fill.comp"
    std::vector<DescriptorBinding> bindings; // set 0
    uint32_t pushConstantSize = 0;           // bytes at offset 0; 0 = none
    const vk::SpecializationInfo* specialization = nullptr;
};

// A compute pipeline with its set-0 layout; everything it needs to bind and dispatch.
struct ComputePipeline {
    vk::raii::DescriptorSetLayout setLayout = nullptr;
    vk::raii::PipelineLayout layout = nullptr;
    vk::raii::Pipeline pipeline = nullptr;
    uint32_t pushConstantSize = 0;

    // Binds the pipeline and `set` as set 0.
    void bind(const vk::raii::CommandBuffer& cmd, vk::DescriptorSet set) const;
    // Pushes `constants`; sizeof(T) must equal the pushConstantSize it was made with.
    template <class T>
    void push(const vk::raii::CommandBuffer& cmd, const T& constants) const {
        static_assert(std::is_trivially_copyable_v<T>);
        pushBytes(cmd, &constants, sizeof(T));
    }

private:
    void pushBytes(const vk::raii::CommandBuffer& cmd, const void* data, size_t size) const;
};

// Throws VulkanError when the push constants pass the device's maxPushConstantsSize.
ComputePipeline makeComputePipeline(const Context& ctx, const ComputePipelineDesc& desc,
                                    std::string_view name);

// Workgroups needed to cover `size` items with groups of `groupSize`: ceil(size / groupSize).
constexpr uint32_t groupCount(uint32_t size, uint32_t groupSize) {
    return (size + groupSize - 1) / groupSize;
}

} // namespace weave::vulkan
