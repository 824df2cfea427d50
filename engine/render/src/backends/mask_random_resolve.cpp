#include "weave/render/backends/mask_random_resolve.hpp"

#include <string>
#include <vector>

#include "resolve/random_interop.h"
#include "resolve/resolve_interop.h"
#include "weave/render/frame.hpp"
#include "weave/vk/context.hpp"

namespace weave::render {

namespace {

using Type = vk::DescriptorType;

const std::vector<vulkan::DescriptorBinding>& randomResolveBindings() {
    static const std::vector<vulkan::DescriptorBinding> bindings = {
        {gpu::kRandomSamplesBinding, Type::eStorageImage},
        {gpu::kRandomOutputBinding, Type::eStorageImage},
        {gpu::kRandomCountersBinding, Type::eStorageBuffer}};
    return bindings;
}

constexpr std::uint64_t kTexelBytes = 4 * sizeof(float);

// gather_random.comp switches on these values (random_interop.h).
static_assert(static_cast<int>(resolve::FilterKind::Box) == 0 &&
              static_cast<int>(resolve::FilterKind::Tent) == 1 &&
              static_cast<int>(resolve::FilterKind::Gaussian) == 2 &&
              static_cast<int>(resolve::FilterKind::Mitchell) == 3 &&
              static_cast<int>(resolve::FilterKind::Lanczos3) == 4);

} // namespace

RandomResolve::RandomResolve(const vulkan::Context& ctx, const resolve::RandomPattern& pattern,
                             const resolve::Filter& filter, int width, int height)
    : ctx_(&ctx), pattern_(pattern), filter_(filter), width_(width), height_(height),
      counters_(vulkan::createBuffer(ctx, sizeof(gpu::ResolveCountersGpu),
                                     vk::BufferUsageFlagBits::eStorageBuffer |
                                         vk::BufferUsageFlagBits::eTransferDst,
                                     vulkan::MemoryUse::Readback, "resolve.random counters")),
      pipeline_(vulkan::makeComputePipeline(ctx,
                                            {.shader = "resolve/gather_random.comp",
                                             .bindings = randomResolveBindings(),
                                             .pushConstantSize = sizeof(gpu::RandomResolvePush)},
                                            "resolve.random")),
      pool_(ctx, randomResolveBindings(), 1, "resolve.random descriptors"),
      set_(pool_.allocate(ctx, *pipeline_.setLayout, "resolve.random set")) {
    if (width < 1 || height < 1)
        throw RenderError("RandomResolve: image size " + std::to_string(width) + "x" +
                          std::to_string(height) + " must be at least 1x1");
}

void RandomResolve::record(const vk::raii::CommandBuffer& cmd, const vulkan::Image& sampleBuffer,
                           const vulkan::Image& output) {
    const vk::Extent2D extent(static_cast<std::uint32_t>(width_),
                              static_cast<std::uint32_t>(height_));
    if (sampleBuffer.format != vk::Format::eR32G32B32A32Sfloat ||
        sampleBuffer.layers != static_cast<std::uint32_t>(pattern_.spp) ||
        sampleBuffer.extent != extent)
        throw RenderError("RandomResolve: the sample buffer is not " +
                          std::to_string(pattern_.spp) + " RGBA32F layers of " +
                          std::to_string(width_) + "x" + std::to_string(height_));
    if (output.format != vk::Format::eR32G32B32A32Sfloat || output.extent != extent)
        throw RenderError("RandomResolve: the output is not RGBA32F " + std::to_string(width_) +
                          "x" + std::to_string(height_));
    vulkan::DescriptorWriter(set_)
        .storageImage(gpu::kRandomSamplesBinding, sampleBuffer)
        .storageImage(gpu::kRandomOutputBinding, output)
        .storageBuffer(gpu::kRandomCountersBinding, counters_)
        .update(*ctx_);

    recordResolveBegin(cmd, counters_, output);
    pipeline_.bind(cmd, set_);
    gpu::RandomResolvePush push{};
    push.size = {width_, height_};
    push.reach = static_cast<std::uint32_t>(resolve::randomResolveReach(filter_));
    push.filterKind = static_cast<std::uint32_t>(filter_.kind);
    push.pattern = {static_cast<std::uint32_t>(pattern_.spp),
                    static_cast<std::uint32_t>(pattern_.strataX),
                    static_cast<std::uint32_t>(pattern_.strataY),
                    static_cast<std::uint32_t>(pattern_.lattice())};
    push.seed = pattern_.seed;
    push.hdrRobust = filter_.hdrRobust ? 1u : 0u;
    pipeline_.push(cmd, push);
    cmd.dispatch(vulkan::groupCount(extent.width, gpu::kRandomGroupSize),
                 vulkan::groupCount(extent.height, gpu::kRandomGroupSize), 1);
    recordResolveEnd(cmd, counters_, output);
}

ResolveCounters RandomResolve::readCounters() const {
    return readResolveCounters(counters_);
}

std::uint64_t RandomResolve::bytesRead() const {
    return std::uint64_t(width_) * std::uint64_t(height_) * std::uint64_t(pattern_.spp) *
           kTexelBytes;
}

std::uint64_t RandomResolve::bytesWritten() const {
    return std::uint64_t(width_) * std::uint64_t(height_) * kTexelBytes;
}

} // namespace weave::render
