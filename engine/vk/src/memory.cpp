#include "weave/vk/memory.hpp"

#include <fmt/format.h>

#include <optional>
#include <string>

#include <vulkan/vulkan_format_traits.hpp>

#include "weave/vk/context.hpp"

namespace weave::vulkan {
namespace {

using Property = vk::MemoryPropertyFlagBits;

vk::raii::DeviceMemory allocate(const Context& ctx, const vk::MemoryRequirements& requirements,
                                vk::MemoryPropertyFlags required,
                                vk::MemoryPropertyFlags preferred) {
    const uint32_t type = findMemoryType(ctx, requirements.memoryTypeBits, required, preferred);
    return vk::raii::DeviceMemory(ctx.device(), vk::MemoryAllocateInfo(requirements.size, type));
}

} // namespace

uint32_t findMemoryType(const Context& ctx, uint32_t typeBits, vk::MemoryPropertyFlags required,
                        vk::MemoryPropertyFlags preferred) {
    const auto memory = ctx.physicalDevice().getMemoryProperties();
    std::optional<uint32_t> fallback;
    for (uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
        const auto flags = memory.memoryTypes[i].propertyFlags;
        if (!(typeBits & (1u << i)) || (flags & required) != required) continue;
        if ((flags & preferred) == preferred) return i;
        if (!fallback) fallback = i;
    }
    if (fallback) return *fallback;
    throw VulkanError(fmt::format("no memory type with {} among the types in mask {:#x}",
                                  vk::to_string(required), typeBits));
}

Buffer createBuffer(const Context& ctx, vk::DeviceSize size, vk::BufferUsageFlags usage,
                    MemoryUse use, std::string_view name) {
    if (size == 0) throw VulkanError("buffer '" + std::string(name) + "' of 0 bytes");
    Buffer result;
    result.size = size;
    result.buffer = vk::raii::Buffer(ctx.device(), vk::BufferCreateInfo({}, size, usage));
    ctx.name(result.buffer, name);

    vk::MemoryPropertyFlags required, preferred;
    switch (use) {
    case MemoryUse::DeviceLocal:
        preferred = Property::eDeviceLocal;
        break;
    case MemoryUse::Upload:
        required = Property::eHostVisible | Property::eHostCoherent;
        break;
    case MemoryUse::Readback:
        required = Property::eHostVisible | Property::eHostCoherent;
        preferred = Property::eHostCached;
        break;
    }
    result.memory = allocate(ctx, result.buffer.getMemoryRequirements(), required, preferred);
    ctx.name(result.memory, std::string(name) + " memory");
    result.buffer.bindMemory(*result.memory, 0);
    if (use != MemoryUse::DeviceLocal)
        result.mapped = static_cast<std::byte*>(result.memory.mapMemory(0, VK_WHOLE_SIZE));
    return result;
}

Image createImage(const Context& ctx, const ImageDesc& desc, std::string_view name) {
    const DeviceLimits& limits = ctx.info().limits;
    const std::string what = "image '" + std::string(name) + "'";
    if (desc.extent.width == 0 || desc.extent.height == 0 || desc.layers == 0 ||
        desc.mipLevels == 0)
        throw VulkanError(what + " with a zero size, layer or level count");
    if (desc.extent.width > limits.maxImageDimension2D ||
        desc.extent.height > limits.maxImageDimension2D)
        throw VulkanError(what + " of " + std::to_string(desc.extent.width) + "x" +
                          std::to_string(desc.extent.height) + " passes maxImageDimension2D " +
                          std::to_string(limits.maxImageDimension2D) + "; split it into bands");
    if (desc.layers > limits.maxImageArrayLayers)
        throw VulkanError(what + " with " + std::to_string(desc.layers) +
                          " layers passes maxImageArrayLayers " +
                          std::to_string(limits.maxImageArrayLayers));
    const auto formatFeatures = ctx.physicalDevice().getFormatProperties(desc.format);
    vk::ImageFormatProperties supported;
    try {
        supported = ctx.physicalDevice().getImageFormatProperties(
            desc.format, vk::ImageType::e2D, vk::ImageTiling::eOptimal, desc.usage, {});
    } catch (const vk::FormatNotSupportedError&) {
        throw VulkanError(what + ": format " + vk::to_string(desc.format) +
                          " does not support usage " + vk::to_string(desc.usage) +
                          " with optimal tiling (its features: " +
                          vk::to_string(formatFeatures.optimalTilingFeatures) + ")");
    }
    if (!(supported.sampleCounts & desc.samples))
        throw VulkanError(what + ": format " + vk::to_string(desc.format) + " offers " +
                          vk::to_string(supported.sampleCounts) + " samples, not " +
                          vk::to_string(desc.samples));

    Image result;
    result.format = desc.format;
    result.extent = desc.extent;
    result.layers = desc.layers;
    result.mipLevels = desc.mipLevels;
    result.samples = desc.samples;
    result.aspect = aspectOf(desc.format);
    const vk::ImageCreateInfo createInfo(
        {}, vk::ImageType::e2D, desc.format, vk::Extent3D(desc.extent, 1), desc.mipLevels,
        desc.layers, desc.samples, vk::ImageTiling::eOptimal, desc.usage,
        vk::SharingMode::eExclusive, {}, vk::ImageLayout::eUndefined);
    result.image = vk::raii::Image(ctx.device(), createInfo);
    ctx.name(result.image, name);
    result.memory = allocate(ctx, result.image.getMemoryRequirements(), {}, Property::eDeviceLocal);
    ctx.name(result.memory, std::string(name) + " memory");
    result.image.bindMemory(*result.memory, 0);

    // Only these usages may have a view (VUID-VkImageViewCreateInfo-image-04441).
    const auto viewable =
        vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eStorage |
        vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eDepthStencilAttachment |
        vk::ImageUsageFlagBits::eInputAttachment | vk::ImageUsageFlagBits::eTransientAttachment;
    if (!(desc.usage & viewable)) return result;
    const bool array = desc.layers > 1 || desc.arrayView;
    const vk::ImageViewCreateInfo viewInfo(
        {}, *result.image, array ? vk::ImageViewType::e2DArray : vk::ImageViewType::e2D,
        desc.format, {}, result.allSubresources());
    result.view = vk::raii::ImageView(ctx.device(), viewInfo);
    ctx.name(result.view, std::string(name) + " view");
    return result;
}

vk::ImageAspectFlags aspectOf(vk::Format format) {
    switch (format) {
    case vk::Format::eD16Unorm:
    case vk::Format::eD32Sfloat:
    case vk::Format::eX8D24UnormPack32:
        return vk::ImageAspectFlagBits::eDepth;
    case vk::Format::eS8Uint:
        return vk::ImageAspectFlagBits::eStencil;
    case vk::Format::eD16UnormS8Uint:
    case vk::Format::eD24UnormS8Uint:
    case vk::Format::eD32SfloatS8Uint:
        return vk::ImageAspectFlagBits::eDepth | vk::ImageAspectFlagBits::eStencil;
    default:
        return vk::ImageAspectFlagBits::eColor;
    }
}

uint32_t texelSize(vk::Format format) {
    if (vk::isCompressed(format) || vk::blockSize(format) == 0)
        throw VulkanError("no per-texel size for format " + vk::to_string(format));
    return vk::blockSize(format);
}

} // namespace weave::vulkan
