// Host <-> device copies for buffers and images, one submitAndWait each. Simple and
// synchronous: for set-up, read-back and tests, not for per-frame streaming.
//
// Precondition for all: no GPU work that uses the resource is still in flight (weave's
// own submissions have all finished when their helper returns). Each helper orders itself
// after all earlier work on the queue, and later work after itself, with full barriers.
#pragma once

#include <cstddef>
#include <cstring>
#include <span>
#include <vector>

#include "weave/vk/memory.hpp"
#include "weave/vk/vulkan.hpp"

namespace weave::vulkan {

class Context;

// Writes `data` at `offset` of `dst`: a memcpy for a mapped buffer, else through a staging
// buffer and a copy. Throws VulkanError when it does not fit.
void uploadBuffer(const Context& ctx, const Buffer& dst, std::span<const std::byte> data,
                  vk::DeviceSize offset = 0);

// All of `src`'s bytes, after all earlier work on the queue.
std::vector<std::byte> downloadBuffer(const Context& ctx, const Buffer& src);

// Replaces level 0 of every layer of `dst` with `texels` (layer after layer, rows tightly
// packed, texelSize(format) bytes each; other levels become undefined) and leaves the
// whole image in `finalLayout`. Throws VulkanError if the size is wrong or the image is
// multisampled or depth+stencil.
void uploadImage(const Context& ctx, const Image& dst, std::span<const std::byte> texels,
                 vk::ImageLayout finalLayout);

// Level 0 of every layer of `src`, packed as uploadImage takes it; the image is in
// `currentLayout` (not Undefined) before and after.
std::vector<std::byte> downloadImage(const Context& ctx, const Image& src,
                                     vk::ImageLayout currentLayout);

// Records what downloadImage submits, into `cmd`: level 0 of every layer of `src` (in
// `currentLayout`, not Undefined, before and after) copied packed into `dst` (at least that
// many bytes, host-readable once the submission completes), for readbacks that ride on a
// frame's own command buffer. Throws VulkanError as downloadImage does, or for a short dst.
void recordImageDownload(const vk::raii::CommandBuffer& cmd, const Image& src,
                         vk::ImageLayout currentLayout, const Buffer& dst);

// Typed data goes in as std::as_bytes(std::span(values)) and comes out with fromBytes:
// the bytes of `bytes` reinterpreted as Ts (a trailing partial T is dropped).
template <class T>
std::vector<T> fromBytes(std::span<const std::byte> bytes) {
    std::vector<T> values(bytes.size() / sizeof(T));
    std::memcpy(values.data(), bytes.data(), values.size() * sizeof(T));
    return values;
}

} // namespace weave::vulkan
