#include "weave/vk/barriers.hpp"

#include "weave/vk/memory.hpp"

namespace weave::vulkan {

void memoryBarrier(const vk::raii::CommandBuffer& cmd, const Dependency& d) {
    const vk::MemoryBarrier2 barrier(d.srcStage, d.srcAccess, d.dstStage, d.dstAccess);
    cmd.pipelineBarrier2(vk::DependencyInfo().setMemoryBarriers(barrier));
}

void bufferBarrier(const vk::raii::CommandBuffer& cmd, const Buffer& buffer, const Dependency& d) {
    const vk::BufferMemoryBarrier2 barrier(d.srcStage, d.srcAccess, d.dstStage, d.dstAccess,
                                           VK_QUEUE_FAMILY_IGNORED, VK_QUEUE_FAMILY_IGNORED,
                                           *buffer.buffer, 0, VK_WHOLE_SIZE);
    cmd.pipelineBarrier2(vk::DependencyInfo().setBufferMemoryBarriers(barrier));
}

void imageBarrier(const vk::raii::CommandBuffer& cmd, const Image& image,
                  const ImageTransition& transition) {
    imageBarrier(cmd, *image.image, image.allSubresources(), transition);
}

void imageBarrier(const vk::raii::CommandBuffer& cmd, vk::Image image,
                  const vk::ImageSubresourceRange& range, const ImageTransition& t) {
    const vk::ImageMemoryBarrier2 barrier(t.srcStage, t.srcAccess, t.dstStage, t.dstAccess,
                                          t.oldLayout, t.newLayout, VK_QUEUE_FAMILY_IGNORED,
                                          VK_QUEUE_FAMILY_IGNORED, image, range);
    cmd.pipelineBarrier2(vk::DependencyInfo().setImageMemoryBarriers(barrier));
}

} // namespace weave::vulkan
