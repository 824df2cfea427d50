// Buffers and images with their own memory, as RAII owners (see context.hpp).
//
// Each resource gets its own allocation, from a memory type chosen for its use: fine for
// the few, large resources of a frame (well below maxMemoryAllocationCount). On lavapipe
// all memory is host memory; the types are still chosen as a GPU needs them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "weave/vk/vulkan.hpp"

namespace weave::vulkan {

class Context;

enum class MemoryUse {
    DeviceLocal, // GPU-only (prefers DEVICE_LOCAL); filled through uploadBuffer/uploadImage
    Upload,      // host-visible, coherent, persistently mapped: staging and per-frame data
    Readback,    // host-visible, coherent, preferably cached, persistently mapped
};

struct Buffer {
    vk::raii::Buffer buffer = nullptr;
    vk::raii::DeviceMemory memory = nullptr;
    vk::DeviceSize size = 0;     // bytes, as asked for
    std::byte* mapped = nullptr; // the whole buffer, for Upload and Readback; else null

    // The mapped bytes; precondition: mapped (Upload or Readback).
    std::span<std::byte> bytes() const { return {mapped, static_cast<size_t>(size)}; }
};

// Throws VulkanError for size 0 or no fitting memory type; vk::SystemError when out of memory.
Buffer createBuffer(const Context& ctx, vk::DeviceSize size, vk::BufferUsageFlags usage,
                    MemoryUse use, std::string_view name);

struct ImageDesc {
    vk::Format format = vk::Format::eR32G32B32A32Sfloat;
    vk::Extent2D extent;
    uint32_t layers = 1;
    uint32_t mipLevels = 1;
    vk::SampleCountFlagBits samples = vk::SampleCountFlagBits::e1;
    vk::ImageUsageFlags usage;
    // The view is a 2D array when layers > 1 or when this is set (shaders that declare
    // image2DArray also for one layer).
    bool arrayView = false;
};

// A 2D (array) image in device-local memory, optimal tiling, with a view of all its
// layers and levels (a null view when the usage allows none, e.g. transfer only).
// Created in VK_IMAGE_LAYOUT_UNDEFINED; layouts are the caller's to track (every
// transition is an explicit barrier, see barriers.hpp).
struct Image {
    vk::raii::Image image = nullptr;
    vk::raii::DeviceMemory memory = nullptr;
    vk::raii::ImageView view = nullptr;
    vk::Format format = vk::Format::eUndefined;
    vk::Extent2D extent;
    uint32_t layers = 1;
    uint32_t mipLevels = 1;
    vk::SampleCountFlagBits samples = vk::SampleCountFlagBits::e1;
    vk::ImageAspectFlags aspect;

    vk::ImageSubresourceRange allSubresources() const { return {aspect, 0, mipLevels, 0, layers}; }
};

// Throws VulkanError when the size or layer count passes the device's limits or the
// format does not support `usage` with optimal tiling.
Image createImage(const Context& ctx, const ImageDesc& desc, std::string_view name);

// Color, depth and/or stencil, as the format holds.
vk::ImageAspectFlags aspectOf(vk::Format format);

// Bytes per texel of an uncompressed format; throws VulkanError for block-compressed ones.
uint32_t texelSize(vk::Format format);

// The index of a memory type among `typeBits` with all `required` flags, preferring one
// that also has `preferred`; throws VulkanError when there is none.
uint32_t findMemoryType(const Context& ctx, uint32_t typeBits, vk::MemoryPropertyFlags required,
                        vk::MemoryPropertyFlags preferred);

} // namespace weave::vulkan
