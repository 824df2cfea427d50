// Descriptor set layouts, a pool, and writing sets, for the handful of bindings a pass
// has. Binding numbers come from the header the shader shares with C++ (shaders/shared/).
//
//   const DescriptorBinding bindings[] = {
//       {gpu::kFillBufferBinding, vk::DescriptorType::eStorageBuffer},
//       {gpu::kFillImageBinding, vk::DescriptorType::eStorageImage}};
//   DescriptorPool pool(ctx, bindings, 1, "fill sets");
//   vk::DescriptorSet set = pool.allocate(ctx, *pipeline.setLayout, "fill set");
//   DescriptorWriter(set).storageBuffer(gpu::kFillBufferBinding, buffer)
//                        .storageImage(gpu::kFillImageBinding, image).update(ctx);
#pragma once

#include <cstdint>
#include <deque>
#include <span>
#include <string_view>
#include <vector>

#include "weave/vk/vulkan.hpp"

namespace weave::vulkan {

class Context;
struct Buffer;
struct Image;

struct DescriptorBinding {
    uint32_t binding = 0;
    vk::DescriptorType type = vk::DescriptorType::eStorageBuffer;
    vk::ShaderStageFlags stages = vk::ShaderStageFlagBits::eCompute;
    uint32_t count = 1; // array size
};

vk::raii::DescriptorSetLayout makeDescriptorSetLayout(const Context& ctx,
                                                      std::span<const DescriptorBinding> bindings,
                                                      std::string_view name);

// A pool with room for `maxSets` sets of the given bindings. The pool owns its sets: they
// are freed with it, or all at once by reset(); none is freed alone.
class DescriptorPool {
public:
    DescriptorPool(const Context& ctx, std::span<const DescriptorBinding> bindingsPerSet,
                   uint32_t maxSets, std::string_view name);

    // Throws vk::OutOfPoolMemoryError when the pool is full.
    vk::DescriptorSet allocate(const Context& ctx, vk::DescriptorSetLayout layout,
                               std::string_view name) const;
    void reset() const { pool_.reset(); }

    const vk::raii::DescriptorPool& pool() const { return pool_; }

private:
    vk::raii::DescriptorPool pool_ = nullptr;
};

// Collects writes for one set and applies them in one vkUpdateDescriptorSets.
class DescriptorWriter {
public:
    explicit DescriptorWriter(vk::DescriptorSet set) : set_(set) {}

    DescriptorWriter& storageBuffer(uint32_t binding, const Buffer& buffer);
    DescriptorWriter& uniformBuffer(uint32_t binding, const Buffer& buffer);
    // A uniform texel buffer (GLSL samplerBuffer / usamplerBuffer) through `view`.
    DescriptorWriter& uniformTexelBuffer(uint32_t binding, vk::BufferView view);
    // A storage texel buffer (GLSL imageBuffer / uimageBuffer) through `view`.
    DescriptorWriter& storageTexelBuffer(uint32_t binding, vk::BufferView view);
    // The image's whole view, in `layout` when the shader runs (General for storage).
    DescriptorWriter& storageImage(uint32_t binding, const Image& image,
                                   vk::ImageLayout layout = vk::ImageLayout::eGeneral);
    // A combined image sampler (GLSL sampler2D / sampler2DArray).
    DescriptorWriter&
    sampledImage(uint32_t binding, const Image& image, vk::Sampler sampler,
                 vk::ImageLayout layout = vk::ImageLayout::eShaderReadOnlyOptimal);
    void update(const Context& ctx) const;

private:
    DescriptorWriter& texelBuffer(uint32_t binding, vk::DescriptorType type, vk::BufferView view);
    DescriptorWriter& buffer(uint32_t binding, vk::DescriptorType type, const Buffer& buffer);
    DescriptorWriter& image(uint32_t binding, vk::DescriptorType type,
                            vk::DescriptorImageInfo info);

    vk::DescriptorSet set_;
    std::deque<vk::DescriptorBufferInfo> buffers_; // deque: stable addresses for writes_
    std::deque<vk::DescriptorImageInfo> images_;
    std::deque<vk::BufferView> texelViews_;
    std::vector<vk::WriteDescriptorSet> writes_;
};

} // namespace weave::vulkan
