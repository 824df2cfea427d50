#include "weave/vk/descriptors.hpp"

#include <map>

#include "weave/vk/context.hpp"
#include "weave/vk/memory.hpp"

namespace weave::vulkan {

vk::raii::DescriptorSetLayout makeDescriptorSetLayout(const Context& ctx,
                                                      std::span<const DescriptorBinding> bindings,
                                                      std::string_view name) {
    std::vector<vk::DescriptorSetLayoutBinding> vkBindings;
    for (const DescriptorBinding& b : bindings)
        vkBindings.emplace_back(b.binding, b.type, b.count, b.stages);
    vk::raii::DescriptorSetLayout layout(ctx.device(),
                                         vk::DescriptorSetLayoutCreateInfo({}, vkBindings));
    ctx.name(layout, name);
    return layout;
}

DescriptorPool::DescriptorPool(const Context& ctx,
                               std::span<const DescriptorBinding> bindingsPerSet, uint32_t maxSets,
                               std::string_view name) {
    std::map<vk::DescriptorType, uint32_t> perType;
    for (const DescriptorBinding& b : bindingsPerSet) perType[b.type] += b.count * maxSets;
    std::vector<vk::DescriptorPoolSize> sizes;
    for (const auto& [type, count] : perType) sizes.emplace_back(type, count);
    // Sets are never freed one by one, so no eFreeDescriptorSet flag.
    pool_ =
        vk::raii::DescriptorPool(ctx.device(), vk::DescriptorPoolCreateInfo({}, maxSets, sizes));
    ctx.name(pool_, name);
}

vk::DescriptorSet DescriptorPool::allocate(const Context& ctx, vk::DescriptorSetLayout layout,
                                           std::string_view name) const {
    vk::raii::DescriptorSets sets(ctx.device(), vk::DescriptorSetAllocateInfo(*pool_, layout));
    const vk::DescriptorSet set = sets.front().release(); // the pool owns it
    ctx.name(set, name);
    return set;
}

DescriptorWriter& DescriptorWriter::buffer(uint32_t binding, vk::DescriptorType type,
                                           const Buffer& buffer) {
    buffers_.emplace_back(*buffer.buffer, 0, VK_WHOLE_SIZE);
    writes_.emplace_back(set_, binding, 0, 1, type, nullptr, &buffers_.back());
    return *this;
}

DescriptorWriter& DescriptorWriter::image(uint32_t binding, vk::DescriptorType type,
                                          vk::DescriptorImageInfo info) {
    images_.push_back(info);
    writes_.emplace_back(set_, binding, 0, 1, type, &images_.back());
    return *this;
}

DescriptorWriter& DescriptorWriter::storageBuffer(uint32_t binding, const Buffer& b) {
    return buffer(binding, vk::DescriptorType::eStorageBuffer, b);
}

DescriptorWriter& DescriptorWriter::uniformBuffer(uint32_t binding, const Buffer& b) {
    return buffer(binding, vk::DescriptorType::eUniformBuffer, b);
}

DescriptorWriter& DescriptorWriter::texelBuffer(uint32_t binding, vk::DescriptorType type,
                                                vk::BufferView view) {
    texelViews_.push_back(view);
    writes_.emplace_back(set_, binding, 0, 1, type, nullptr, nullptr, &texelViews_.back());
    return *this;
}

DescriptorWriter& DescriptorWriter::uniformTexelBuffer(uint32_t binding, vk::BufferView view) {
    return texelBuffer(binding, vk::DescriptorType::eUniformTexelBuffer, view);
}

DescriptorWriter& DescriptorWriter::storageTexelBuffer(uint32_t binding, vk::BufferView view) {
    return texelBuffer(binding, vk::DescriptorType::eStorageTexelBuffer, view);
}

DescriptorWriter& DescriptorWriter::storageImage(uint32_t binding, const Image& i,
                                                 vk::ImageLayout layout) {
    return image(binding, vk::DescriptorType::eStorageImage, {{}, *i.view, layout});
}

DescriptorWriter& DescriptorWriter::sampledImage(uint32_t binding, const Image& i,
                                                 vk::Sampler sampler, vk::ImageLayout layout) {
    return image(binding, vk::DescriptorType::eCombinedImageSampler, {sampler, *i.view, layout});
}

void DescriptorWriter::update(const Context& ctx) const {
    ctx.device().updateDescriptorSets(writes_, {});
}

} // namespace weave::vulkan
