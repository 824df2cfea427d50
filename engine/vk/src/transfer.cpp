#include "weave/vk/transfer.hpp"

#include <cstring>
#include <string>

#include "weave/vk/barriers.hpp"
#include "weave/vk/commands.hpp"
#include "weave/vk/context.hpp"

namespace weave::vulkan {
namespace {

using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;

// Everything earlier on the queue, before a transfer writes.
constexpr Dependency kEarlierWorkThenCopyWrite{Stage::eAllCommands, Access::eMemoryWrite,
                                               Stage::eCopy, Access::eTransferWrite};
// Everything earlier on the queue, before a transfer reads.
constexpr Dependency kEarlierWorkThenCopyRead{Stage::eAllCommands, Access::eMemoryWrite,
                                              Stage::eCopy, Access::eTransferRead};
// A transfer's writes, before everything later on the queue.
constexpr Dependency kCopyWriteThenLaterWork{Stage::eCopy, Access::eTransferWrite,
                                             Stage::eAllCommands,
                                             Access::eMemoryRead | Access::eMemoryWrite};
// A transfer's writes, before the host reads them after the fence.
constexpr Dependency kCopyWriteThenHost{Stage::eCopy, Access::eTransferWrite, Stage::eHost,
                                        Access::eHostRead};

vk::DeviceSize imageBytes(const Image& image) {
    return vk::DeviceSize(image.extent.width) * image.extent.height * image.layers *
           texelSize(image.format);
}

void checkCopyable(const Image& image, const char* what) {
    if (image.samples != vk::SampleCountFlagBits::e1)
        throw VulkanError(std::string(what) + " of a multisampled image: resolve it first");
    if (image.aspect != vk::ImageAspectFlagBits::eColor &&
        image.aspect != vk::ImageAspectFlagBits::eDepth)
        throw VulkanError(std::string(what) + " of a depth+stencil image is not supported");
}

vk::BufferImageCopy wholeLevelZero(const Image& image) {
    return vk::BufferImageCopy(0, 0, 0, {image.aspect, 0, 0, image.layers}, {0, 0, 0},
                               vk::Extent3D(image.extent, 1));
}

} // namespace

void uploadBuffer(const Context& ctx, const Buffer& dst, std::span<const std::byte> data,
                  vk::DeviceSize offset) {
    if (offset > dst.size || data.size() > dst.size - offset)
        throw VulkanError("upload of " + std::to_string(data.size()) + " bytes at " +
                          std::to_string(offset) + " into a buffer of " + std::to_string(dst.size));
    if (data.empty()) return;
    if (dst.mapped) {
        // Host writes before a submission are visible to it without a barrier.
        std::memcpy(dst.mapped + offset, data.data(), data.size());
        return;
    }
    Buffer staging = createBuffer(ctx, data.size(), vk::BufferUsageFlagBits::eTransferSrc,
                                  MemoryUse::Upload, "upload staging");
    std::memcpy(staging.mapped, data.data(), data.size());
    submitAndWait(ctx, "upload buffer", [&](const vk::raii::CommandBuffer& cmd) {
        bufferBarrier(cmd, dst, kEarlierWorkThenCopyWrite);
        cmd.copyBuffer(*staging.buffer, *dst.buffer, vk::BufferCopy(0, offset, data.size()));
        bufferBarrier(cmd, dst, kCopyWriteThenLaterWork);
    });
}

std::vector<std::byte> downloadBuffer(const Context& ctx, const Buffer& src) {
    std::vector<std::byte> result(src.size);
    if (src.mapped) {
        submitAndWait(ctx, "download mapped buffer", [&](const vk::raii::CommandBuffer& cmd) {
            bufferBarrier(
                cmd, src,
                {Stage::eAllCommands, Access::eMemoryWrite, Stage::eHost, Access::eHostRead});
        });
        std::memcpy(result.data(), src.mapped, result.size());
        return result;
    }
    Buffer staging = createBuffer(ctx, src.size, vk::BufferUsageFlagBits::eTransferDst,
                                  MemoryUse::Readback, "download staging");
    submitAndWait(ctx, "download buffer", [&](const vk::raii::CommandBuffer& cmd) {
        bufferBarrier(cmd, src, kEarlierWorkThenCopyRead);
        cmd.copyBuffer(*src.buffer, *staging.buffer, vk::BufferCopy(0, 0, src.size));
        bufferBarrier(cmd, staging, kCopyWriteThenHost);
    });
    std::memcpy(result.data(), staging.mapped, result.size());
    return result;
}

void uploadImage(const Context& ctx, const Image& dst, std::span<const std::byte> texels,
                 vk::ImageLayout finalLayout) {
    checkCopyable(dst, "upload");
    const vk::DeviceSize expected = imageBytes(dst);
    if (texels.size() != expected)
        throw VulkanError("image upload of " + std::to_string(texels.size()) +
                          " bytes, the image holds " + std::to_string(expected));
    Buffer staging = createBuffer(ctx, expected, vk::BufferUsageFlagBits::eTransferSrc,
                                  MemoryUse::Upload, "image upload staging");
    std::memcpy(staging.mapped, texels.data(), texels.size());
    submitAndWait(ctx, "upload image", [&](const vk::raii::CommandBuffer& cmd) {
        imageBarrier(cmd, dst,
                     {.srcStage = Stage::eAllCommands,
                      .srcAccess = Access::eMemoryWrite,
                      .oldLayout = vk::ImageLayout::eUndefined, // old contents are replaced
                      .dstStage = Stage::eCopy,
                      .dstAccess = Access::eTransferWrite,
                      .newLayout = vk::ImageLayout::eTransferDstOptimal});
        cmd.copyBufferToImage(*staging.buffer, *dst.image, vk::ImageLayout::eTransferDstOptimal,
                              wholeLevelZero(dst));
        imageBarrier(cmd, dst,
                     {.srcStage = Stage::eCopy,
                      .srcAccess = Access::eTransferWrite,
                      .oldLayout = vk::ImageLayout::eTransferDstOptimal,
                      .dstStage = Stage::eAllCommands,
                      .dstAccess = Access::eMemoryRead | Access::eMemoryWrite,
                      .newLayout = finalLayout});
    });
}

void recordImageDownload(const vk::raii::CommandBuffer& cmd, const Image& src,
                         vk::ImageLayout currentLayout, const Buffer& dst) {
    checkCopyable(src, "download");
    if (currentLayout == vk::ImageLayout::eUndefined)
        throw VulkanError("download of an image in layout Undefined: its contents are undefined");
    if (dst.size < imageBytes(src))
        throw VulkanError("download of " + std::to_string(imageBytes(src)) + " bytes into a " +
                          std::to_string(dst.size) + "-byte buffer");
    imageBarrier(cmd, src,
                 {.srcStage = Stage::eAllCommands,
                  .srcAccess = Access::eMemoryWrite,
                  .oldLayout = currentLayout,
                  .dstStage = Stage::eCopy,
                  .dstAccess = Access::eTransferRead,
                  .newLayout = vk::ImageLayout::eTransferSrcOptimal});
    cmd.copyImageToBuffer(*src.image, vk::ImageLayout::eTransferSrcOptimal, *dst.buffer,
                          wholeLevelZero(src));
    imageBarrier(cmd, src,
                 {.srcStage = Stage::eCopy,
                  .srcAccess = {}, // a read: later work need only wait, nothing to flush
                  .oldLayout = vk::ImageLayout::eTransferSrcOptimal,
                  .dstStage = Stage::eAllCommands,
                  .dstAccess = Access::eMemoryRead | Access::eMemoryWrite,
                  .newLayout = currentLayout});
    bufferBarrier(cmd, dst, kCopyWriteThenHost);
}

std::vector<std::byte> downloadImage(const Context& ctx, const Image& src,
                                     vk::ImageLayout currentLayout) {
    checkCopyable(src, "download");
    const vk::DeviceSize size = imageBytes(src);
    Buffer staging = createBuffer(ctx, size, vk::BufferUsageFlagBits::eTransferDst,
                                  MemoryUse::Readback, "image download staging");
    submitAndWait(ctx, "download image", [&](const vk::raii::CommandBuffer& cmd) {
        recordImageDownload(cmd, src, currentLayout, staging);
    });
    std::vector<std::byte> result(size);
    std::memcpy(result.data(), staging.mapped, result.size());
    return result;
}

} // namespace weave::vulkan
