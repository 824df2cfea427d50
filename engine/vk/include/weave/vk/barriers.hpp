// Synchronization2 barriers, written out in full at every call site: which stages and
// accesses come before, which after, and the layout change. For example, before a
// compute shader reads an image that a copy wrote:
//
//   imageBarrier(cmd, image, {.srcStage = vk::PipelineStageFlagBits2::eCopy,
//                             .srcAccess = vk::AccessFlagBits2::eTransferWrite,
//                             .oldLayout = vk::ImageLayout::eTransferDstOptimal,
//                             .dstStage = vk::PipelineStageFlagBits2::eComputeShader,
//                             .dstAccess = vk::AccessFlagBits2::eShaderStorageRead,
//                             .newLayout = vk::ImageLayout::eGeneral});
#pragma once

#include "weave/vk/vulkan.hpp"

namespace weave::vulkan {

struct Buffer;
struct Image;

// An execution and memory dependency: srcAccess in srcStage happens-before and is visible
// to dstAccess in dstStage.
struct Dependency {
    vk::PipelineStageFlags2 srcStage;
    vk::AccessFlags2 srcAccess;
    vk::PipelineStageFlags2 dstStage;
    vk::AccessFlags2 dstAccess;
};

// A Dependency with a layout transition (oldLayout Undefined discards the contents).
struct ImageTransition {
    vk::PipelineStageFlags2 srcStage;
    vk::AccessFlags2 srcAccess;
    vk::ImageLayout oldLayout = vk::ImageLayout::eUndefined;
    vk::PipelineStageFlags2 dstStage;
    vk::AccessFlags2 dstAccess;
    vk::ImageLayout newLayout = vk::ImageLayout::eUndefined;
};

// Over all of memory: the simplest correct barrier between passes.
void memoryBarrier(const vk::raii::CommandBuffer& cmd, const Dependency& dependency);
// Over one whole buffer.
void bufferBarrier(const vk::raii::CommandBuffer& cmd, const Buffer& buffer,
                   const Dependency& dependency);
// Over every layer and level of `image`.
void imageBarrier(const vk::raii::CommandBuffer& cmd, const Image& image,
                  const ImageTransition& transition);
// Over `range` of any image (e.g. a swapchain image, or one layer).
void imageBarrier(const vk::raii::CommandBuffer& cmd, vk::Image image,
                  const vk::ImageSubresourceRange& range, const ImageTransition& transition);

} // namespace weave::vulkan
