#include "weave/render/gpu_resolve.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "resolve/resolve_interop.h"
#include "weave/render/frame.hpp"
#include "weave/render/gpu_scene.hpp"
#include "weave/vk/barriers.hpp"
#include "weave/vk/context.hpp"
#include "weave/vk/transfer.hpp"

namespace weave::render {

namespace {

using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;
using Type = vk::DescriptorType;

static_assert(sizeof(gpu::ResolvePush) == 32, "push constants: 8 x 4 bytes");
static_assert(sizeof(gpu::ResolveCountersGpu) == 16, "std430: one uvec4");

// The entries in a uniform buffer (gather_uniform.comp) or a storage buffer (gather.comp).
Type entriesType(bool uniformEntries) {
    return uniformEntries ? Type::eUniformBuffer : Type::eStorageBuffer;
}

std::vector<vulkan::DescriptorBinding> resolveBindings(bool uniformEntries) {
    return {{gpu::kResolveSamplesBinding, Type::eStorageImage},
            {gpu::kResolveOutputBinding, Type::eStorageImage},
            {gpu::kResolveOffsetsBinding, Type::eStorageBuffer},
            {gpu::kResolveEntriesBinding, entriesType(uniformEntries)},
            {gpu::kResolveCountersBinding, Type::eStorageBuffer}};
}

constexpr std::size_t kUniformEntriesBytes =
    gpu::kResolveUniformEntries * sizeof(resolve::GatherEntry);

// Whether the table's entries go to gather_uniform.comp's uniform buffer: they fit its
// declared array, and the device binds a uniform buffer that large.
bool fitsUniformEntries(const vulkan::Context& ctx, const resolve::GatherTable& gather) {
    return gather.entries.size() <= gpu::kResolveUniformEntries &&
           ctx.info().limits.maxUniformBufferRange >= kUniformEntriesBytes;
}

// a then b, as one buffer of at least minBytes (the rest zero) with the given descriptor use.
template <class T>
vulkan::Buffer uploadVector(const vulkan::Context& ctx, const std::vector<T>& a,
                            const std::vector<T>& b, Type use, const std::string& name,
                            std::size_t minBytes = 0) {
    std::vector<std::byte> bytes(std::max((a.size() + b.size()) * sizeof(T), minBytes));
    std::memcpy(bytes.data(), a.data(), a.size() * sizeof(T));
    if (!b.empty())
        std::memcpy(bytes.data() + a.size() * sizeof(T), b.data(), b.size() * sizeof(T));
    const vk::BufferUsageFlags usage = use == Type::eUniformBuffer
                                           ? vk::BufferUsageFlagBits::eUniformBuffer
                                           : vk::BufferUsageFlagBits::eStorageBuffer;
    vulkan::Buffer buffer =
        vulkan::createBuffer(ctx, bytes.size(), usage | vk::BufferUsageFlagBits::eTransferDst,
                             vulkan::MemoryUse::DeviceLocal, name);
    vulkan::uploadBuffer(ctx, buffer, bytes);
    return buffer;
}

// A grid's texels along one axis: ceil(size / tile).
std::uint32_t texelsAcross(int size, int tile) {
    return static_cast<std::uint32_t>((std::max(size, 1) + tile - 1) / tile);
}

// The workgroup's width in texels: the whole row of 64 where the grid is that wide, else the
// grid's width rounded up to a power of two, so that few invocations fall off the grid.
std::uint32_t groupWidthFor(std::uint32_t texelsX) {
    return std::min(gpu::kResolveGroupInvocations, std::bit_ceil(std::max(texelsX, 1u)));
}

vulkan::ComputePipeline makeGatherPipeline(const vulkan::Context& ctx, std::uint32_t groupWidth,
                                           bool ownPixel, bool hdrRobust, bool uniformEntries) {
    const std::array<std::uint32_t, 4> values = {groupWidth,
                                                 gpu::kResolveGroupInvocations / groupWidth,
                                                 ownPixel ? 1u : 0u, hdrRobust ? 1u : 0u};
    constexpr auto size = sizeof(std::uint32_t);
    const std::array<vk::SpecializationMapEntry, 4> entries = {
        vk::SpecializationMapEntry(gpu::kResolveGroupWidthSpecId, 0 * size, size),
        vk::SpecializationMapEntry(gpu::kResolveGroupHeightSpecId, 1 * size, size),
        vk::SpecializationMapEntry(gpu::kResolveOwnPixelSpecId, 2 * size, size),
        vk::SpecializationMapEntry(gpu::kResolveHdrRobustSpecId, 3 * size, size)};
    const vk::SpecializationInfo specialization(static_cast<std::uint32_t>(entries.size()),
                                                entries.data(), sizeof values, values.data());
    return vulkan::makeComputePipeline(
        ctx,
        {.shader = uniformEntries ? "resolve/gather_uniform.comp" : "resolve/gather.comp",
         .bindings = resolveBindings(uniformEntries),
         .pushConstantSize = sizeof(gpu::ResolvePush),
         .specialization = &specialization},
        ownPixel ? "resolve gather (own pixel)" : "resolve gather");
}

// Sample texels whose position lies on screen: what one frame reads at least once.
std::uint64_t onScreenSamples(const sp::InterleavedTable& table, int width, int height) {
    std::uint64_t total = 0;
    for (const auto& s : table.samples) {
        const auto count = [](double pos, int tile, int size) {
            const int first = static_cast<int>(std::floor(pos));
            return first >= size ? 0 : (size - 1 - first) / tile + 1;
        };
        total += std::uint64_t(count(s.pos[0], table.tileWidth, width)) *
                 std::uint64_t(count(s.pos[1], table.tileHeight, height));
    }
    return total;
}

} // namespace

GpuResolve::GpuResolve(const vulkan::Context& ctx, const sp::InterleavedTable& table,
                       const resolve::Filter& filter, int width, int height)
    : ctx_(&ctx), width_(width), height_(height),
      layers_(static_cast<std::uint32_t>(table.sampleCount())),
      gather_(resolve::buildGatherTable(table, filter)),
      uniformEntries_(fitsUniformEntries(ctx, gather_)),
      offsets_(uploadVector(ctx, gather_.offsets, gather_.cellFlags, Type::eStorageBuffer,
                            "resolve gather offsets")),
      entries_(uploadVector(ctx, gather_.entries, {}, entriesType(uniformEntries_),
                            "resolve gather entries", uniformEntries_ ? kUniformEntriesBytes : 0)),
      counters_(vulkan::createBuffer(ctx, sizeof(gpu::ResolveCountersGpu),
                                     vk::BufferUsageFlagBits::eStorageBuffer |
                                         vk::BufferUsageFlagBits::eTransferDst,
                                     vulkan::MemoryUse::Readback, "resolve counters")),
      groupWidth_(groupWidthFor(texelsAcross(width, gather_.tileWidth))),
      ownPixel_(gather_.ownPixelOnly()),
      pipeline_(makeGatherPipeline(ctx, groupWidth_, ownPixel_, gather_.filter.hdrRobust,
                                   uniformEntries_)),
      pool_(ctx, resolveBindings(uniformEntries_), 1, "resolve descriptors"),
      set_(pool_.allocate(ctx, *pipeline_.setLayout, "resolve set")) {
    if (width < 1 || height < 1)
        throw RenderError("GpuResolve: image size " + std::to_string(width) + "x" +
                          std::to_string(height) + " must be at least 1x1");
    const std::uint32_t maxCells = ctx.info().limits.maxComputeWorkGroupCount[2];
    if (static_cast<std::uint32_t>(gather_.cellCount()) > maxCells)
        throw RenderError("GpuResolve: a " + std::to_string(table.tileWidth) + "x" +
                          std::to_string(table.tileHeight) + " tile has more cells than the " +
                          std::to_string(maxCells) + " workgroups the device dispatches along z");
    bytesRead_ = onScreenSamples(table, width, height) * sizeof(float) * 4 + gather_.byteSize();
    bytesWritten_ = std::uint64_t(width) * std::uint64_t(height) * sizeof(float) * 4;
}

void GpuResolve::record(const vk::raii::CommandBuffer& cmd, const vulkan::Image& sampleBuffer,
                        const vulkan::Image& output) {
    const std::uint32_t texelsX = texelsAcross(width_, gather_.tileWidth);
    const std::uint32_t texelsY = texelsAcross(height_, gather_.tileHeight);
    if (sampleBuffer.format != vk::Format::eR32G32B32A32Sfloat || sampleBuffer.layers != layers_ ||
        sampleBuffer.extent != vk::Extent2D(texelsX, texelsY))
        throw RenderError("GpuResolve: the sample buffer is not " + std::to_string(layers_) +
                          " RGBA32F layers of " + std::to_string(texelsX) + "x" +
                          std::to_string(texelsY));
    if (output.format != vk::Format::eR32G32B32A32Sfloat ||
        output.extent !=
            vk::Extent2D(static_cast<std::uint32_t>(width_), static_cast<std::uint32_t>(height_)))
        throw RenderError("GpuResolve: the output is not RGBA32F " + std::to_string(width_) + "x" +
                          std::to_string(height_));
    vulkan::DescriptorWriter writer(set_);
    writer.storageImage(gpu::kResolveSamplesBinding, sampleBuffer)
        .storageImage(gpu::kResolveOutputBinding, output)
        .storageBuffer(gpu::kResolveOffsetsBinding, offsets_)
        .storageBuffer(gpu::kResolveCountersBinding, counters_);
    if (uniformEntries_)
        writer.uniformBuffer(gpu::kResolveEntriesBinding, entries_);
    else
        writer.storageBuffer(gpu::kResolveEntriesBinding, entries_);
    writer.update(*ctx_);

    recordResolveBegin(cmd, counters_, output);
    pipeline_.bind(cmd, set_);
    pipeline_.push(cmd, gpu::ResolvePush{{width_, height_},
                                         {gather_.tileWidth, gather_.tileHeight},
                                         {static_cast<int>(texelsX), static_cast<int>(texelsY)},
                                         0u,
                                         0u});
    // One workgroup layer per tile cell (see gather_main.glsl): a row of texels of one cell each.
    cmd.dispatch(vulkan::groupCount(texelsX, groupWidth_),
                 vulkan::groupCount(texelsY, groupHeight()),
                 static_cast<std::uint32_t>(gather_.cellCount()));
    recordResolveEnd(cmd, counters_, output);
}

std::uint32_t GpuResolve::groupHeight() const {
    return gpu::kResolveGroupInvocations / groupWidth_;
}

ResolveCounters GpuResolve::readCounters() const {
    return readResolveCounters(counters_);
}

void recordResolveBegin(const vk::raii::CommandBuffer& cmd, const vulkan::Buffer& counters,
                        const vulkan::Image& output) {
    // The host read of the previous frame's counters happened before this submit.
    cmd.fillBuffer(*counters.buffer, 0, VK_WHOLE_SIZE, 0);
    vulkan::bufferBarrier(
        cmd, counters,
        {.srcStage = Stage::eAllTransfer, // vkCmdFillBuffer: clear (the layer calls it copy)
         .srcAccess = Access::eTransferWrite,
         .dstStage = Stage::eComputeShader,
         .dstAccess = Access::eShaderStorageRead | Access::eShaderStorageWrite});
    vulkan::imageBarrier(cmd, output,
                         {.srcStage = Stage::eCopy | Stage::eComputeShader | Stage::eFragmentShader,
                          .srcAccess = {},
                          .oldLayout = vk::ImageLayout::eUndefined,
                          .dstStage = Stage::eComputeShader,
                          .dstAccess = Access::eShaderStorageWrite,
                          .newLayout = vk::ImageLayout::eGeneral});
}

void recordResolveEnd(const vk::raii::CommandBuffer& cmd, const vulkan::Buffer& counters,
                      const vulkan::Image& output) {
    vulkan::imageBarrier(cmd, output,
                         {.srcStage = Stage::eComputeShader,
                          .srcAccess = Access::eShaderStorageWrite,
                          .oldLayout = vk::ImageLayout::eGeneral,
                          .dstStage = Stage::eCopy | Stage::eComputeShader | Stage::eFragmentShader,
                          .dstAccess = Access::eTransferRead | Access::eShaderStorageRead |
                                       Access::eShaderSampledRead,
                          .newLayout = vk::ImageLayout::eGeneral});
    vulkan::bufferBarrier(cmd, counters,
                          {.srcStage = Stage::eComputeShader,
                           .srcAccess = Access::eShaderStorageWrite,
                           .dstStage = Stage::eHost,
                           .dstAccess = Access::eHostRead});
}

FrameResult resolvedFrameResult(const OutputReadback& output, const vulkan::TimestampQueries* timer,
                                const GpuResolve& resolve) {
    FrameResult result;
    result.image = output.read();
    if (timer) result.timings = threeStampTimings(timer->readMilliseconds());
    const ResolveCounters counters = resolve.readCounters();
    result.nanSamples = counters.nanSamples;
    result.emptyPixels = counters.emptyPixels;
    result.cost.resolveBytesRead = resolve.bytesRead();
    result.cost.resolveBytesWritten = resolve.bytesWritten();
    return result;
}

void recordSamplesRendered(const vk::raii::CommandBuffer& cmd, const vulkan::Image& samples) {
    vulkan::imageBarrier(cmd, samples,
                         {.srcStage = Stage::eColorAttachmentOutput,
                          .srcAccess = Access::eColorAttachmentWrite,
                          .oldLayout = vk::ImageLayout::eColorAttachmentOptimal,
                          .dstStage = Stage::eComputeShader | Stage::eCopy,
                          .dstAccess = Access::eShaderStorageRead | Access::eTransferRead,
                          .newLayout = vk::ImageLayout::eGeneral});
}

ResolveCounters readResolveCounters(const vulkan::Buffer& counters) {
    gpu::ResolveCountersGpu c{};
    std::memcpy(&c, counters.mapped, sizeof(c));
    return {c.nonFiniteSamples, c.emptyPixels};
}

} // namespace weave::render
