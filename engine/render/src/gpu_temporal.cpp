#include "weave/render/gpu_temporal.hpp"

#include <cmath>
#include <cstring>
#include <string>

#include "temporal/temporal_interop.h"
#include "weave/render/frame.hpp"
#include "weave/render/gpu_scene.hpp"
#include "weave/temporal/history.hpp"
#include "weave/vk/barriers.hpp"
#include "weave/vk/context.hpp"
#include "weave/vk/transfer.hpp"

namespace weave::render {

namespace {

using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;
using Type = vk::DescriptorType;

static_assert(sizeof(gpu::TemporalPush) == 48, "push constants: 12 x 4 bytes");
static_assert(sizeof(gpu::TemporalCountersGpu) == 16, "std430: one uvec4");

std::vector<vulkan::DescriptorBinding> temporalBindings() {
    return {{gpu::kTemporalInputBinding, Type::eStorageImage},
            {gpu::kTemporalOutputBinding, Type::eStorageImage},
            {gpu::kTemporalStateBinding, Type::eStorageImage},
            {gpu::kTemporalRingBinding, Type::eStorageImage},
            {gpu::kTemporalCounterBinding, Type::eStorageBuffer}};
}

gpu::uint modeOf(temporal::TemporalMode mode) {
    switch (mode) {
    case temporal::TemporalMode::None:
        return gpu::kTemporalModeNone;
    case temporal::TemporalMode::Mean:
        return gpu::kTemporalModeMean;
    case temporal::TemporalMode::Ema:
        return gpu::kTemporalModeEma;
    }
    return gpu::kTemporalModeNone;
}

constexpr vk::DeviceSize kPixelBytes = 16; // RGBA32F
// The most memory one history may take (its state and ring), so that an absurd window x size
// is a clear error before the driver is asked for it.
constexpr vk::DeviceSize kMaxHistoryBytes = vk::DeviceSize(4) << 30;

vulkan::Image layeredImage(const vulkan::Context& ctx, vk::Extent2D extent, std::uint32_t layers,
                           std::string_view name) {
    return vulkan::createImage(ctx,
                               {.format = vk::Format::eR32G32B32A32Sfloat,
                                .extent = extent,
                                .layers = layers,
                                .usage = vk::ImageUsageFlagBits::eStorage,
                                .arrayView = true},
                               name);
}

} // namespace

GpuTemporal::GpuTemporal(const vulkan::Context& ctx, const temporal::TemporalOptions& options)
    : ctx_(&ctx), options_((temporal::validate(options), options)),
      pipeline_(vulkan::makeComputePipeline(ctx,
                                            {.shader = "temporal/accumulate.comp",
                                             .bindings = temporalBindings(),
                                             .pushConstantSize = sizeof(gpu::TemporalPush)},
                                            "temporal accumulate")),
      pool_(ctx, temporalBindings(), 1, "temporal descriptors"),
      set_(pool_.allocate(ctx, *pipeline_.setLayout, "temporal set")),
      counters_(vulkan::createBuffer(ctx, sizeof(gpu::TemporalCountersGpu),
                                     vk::BufferUsageFlagBits::eStorageBuffer,
                                     vulkan::MemoryUse::Readback, "temporal counters")) {
    std::memset(counters_.mapped, 0, sizeof(gpu::TemporalCountersGpu));
}

void GpuTemporal::allocate(vk::Extent2D extent) {
    const vk::DeviceSize pixels = vk::DeviceSize(extent.width) * extent.height;
    const bool mean = options_.mode == temporal::TemporalMode::Mean;
    const std::uint32_t ringLayers = mean ? std::uint32_t(options_.window) : 1u;
    const vk::DeviceSize bytes =
        pixels * kPixelBytes * (gpu::kTemporalStateLayers + (mean ? ringLayers : 0));
    if (bytes > kMaxHistoryBytes || ringLayers > ctx_->info().limits.maxImageArrayLayers)
        throw RenderError("temporal " + options_.label() + ": the history of " +
                          std::to_string(extent.width) + "x" + std::to_string(extent.height) +
                          " needs " + std::to_string(bytes) + " bytes in " +
                          std::to_string(ringLayers) + " ring layers; at most " +
                          std::to_string(kMaxHistoryBytes) + " bytes and " +
                          std::to_string(ctx_->info().limits.maxImageArrayLayers) + " layers");
    output_.reset();
    state_.reset();
    ring_.reset();
    const vk::Extent2D unused{1, 1}; // bound but never read by the mode
    const bool history = options_.mode != temporal::TemporalMode::None;
    state_ =
        layeredImage(*ctx_, history ? extent : unused, gpu::kTemporalStateLayers, "temporal state");
    ring_ = layeredImage(*ctx_, mean ? extent : unused, ringLayers, "temporal ring");
    output_ = vulkan::createImage(*ctx_,
                                  {.format = vk::Format::eR32G32B32A32Sfloat,
                                   .extent = extent,
                                   .usage = vk::ImageUsageFlagBits::eStorage |
                                            vk::ImageUsageFlagBits::eTransferSrc |
                                            vk::ImageUsageFlagBits::eSampled},
                                  "temporal output");
    extent_ = extent;
    fresh_ = true;
}

void GpuTemporal::record(const vk::raii::CommandBuffer& cmd, const vulkan::Image& frame,
                         vk::ImageLayout layout) {
    if (frame.format != vk::Format::eR32G32B32A32Sfloat)
        throw RenderError("temporal: the frame is not RGBA32F");
    if (!output_ || frame.extent != extent_) {
        if (output_) frames_ = 0;
        allocate(frame.extent);
    }
    if (frames_ == 0 && recorded_) ++resets_;
    recorded_ = true;
    // A frame without a view (msaa's resolved image: transfer only) is copied in first.
    const bool copyIn = !*frame.view;
    if (copyIn && (!input_ || input_->extent != frame.extent))
        input_ = vulkan::createImage(
            *ctx_,
            {.format = vk::Format::eR32G32B32A32Sfloat,
             .extent = frame.extent,
             .usage = vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferDst},
            "temporal input copy");
    const vulkan::Image& source = copyIn ? *input_ : frame;
    vulkan::DescriptorWriter(set_)
        .storageImage(gpu::kTemporalInputBinding, source)
        .storageImage(gpu::kTemporalOutputBinding, *output_)
        .storageImage(gpu::kTemporalStateBinding, *state_)
        .storageImage(gpu::kTemporalRingBinding, *ring_)
        .storageBuffer(gpu::kTemporalCounterBinding, counters_)
        .update(*ctx_);

    if (copyIn) recordCopyIn(cmd, frame, layout);
    // The frame's last write (any stage) before the pass reads it; GENERAL for a storage read.
    else
        vulkan::imageBarrier(cmd, frame,
                             {.srcStage = Stage::eAllCommands,
                              .srcAccess = Access::eMemoryWrite,
                              .oldLayout = layout,
                              .dstStage = Stage::eComputeShader,
                              .dstAccess = Access::eShaderStorageRead,
                              .newLayout = vk::ImageLayout::eGeneral});
    // The previous frame's readers of the output (copies, compute, fragment) before it is
    // overwritten; its old contents are not needed.
    vulkan::imageBarrier(cmd, *output_,
                         {.srcStage = Stage::eCopy | Stage::eComputeShader | Stage::eFragmentShader,
                          .srcAccess = {},
                          .oldLayout = vk::ImageLayout::eUndefined,
                          .dstStage = Stage::eComputeShader,
                          .dstAccess = Access::eShaderStorageWrite,
                          .newLayout = vk::ImageLayout::eGeneral});
    // New history images: into GENERAL once (the reset frame writes them before it reads).
    if (fresh_) {
        for (const vulkan::Image* image : {&*state_, &*ring_})
            vulkan::imageBarrier(
                cmd, *image,
                {.srcStage = Stage::eTopOfPipe,
                 .srcAccess = {},
                 .oldLayout = vk::ImageLayout::eUndefined,
                 .dstStage = Stage::eComputeShader,
                 .dstAccess = Access::eShaderStorageRead | Access::eShaderStorageWrite,
                 .newLayout = vk::ImageLayout::eGeneral});
        fresh_ = false;
    }
    // The previous frame's pass wrote the state and the ring that this one reads.
    vulkan::memoryBarrier(cmd,
                          {.srcStage = Stage::eComputeShader,
                           .srcAccess = Access::eShaderStorageWrite,
                           .dstStage = Stage::eComputeShader,
                           .dstAccess = Access::eShaderStorageRead | Access::eShaderStorageWrite});
    pipeline_.bind(cmd, set_);
    gpu::TemporalPush push{};
    push.size = {int(extent_.width), int(extent_.height)};
    push.mode = modeOf(options_.mode);
    push.window = gpu::uint(options_.window);
    push.alpha = options_.alpha;
    push.slot = temporal::TemporalHistory::slotOf(options_, frames_);
    push.reset = frames_ == 0 ? 1u : 0u;
    push.renormalise = temporal::TemporalHistory::renormalisesAfter(options_, frames_) ? 1u : 0u;
    push.invWindow = 1.0f / float(options_.window);
    push.emaCap = std::ceil(1.0f / options_.alpha);
    pipeline_.push(cmd, push);
    cmd.dispatch(vulkan::groupCount(extent_.width, gpu::kTemporalGroupSize),
                 vulkan::groupCount(extent_.height, gpu::kTemporalGroupSize), 1);
    vulkan::imageBarrier(cmd, *output_,
                         {.srcStage = Stage::eComputeShader,
                          .srcAccess = Access::eShaderStorageWrite,
                          .oldLayout = vk::ImageLayout::eGeneral,
                          .dstStage = Stage::eCopy | Stage::eComputeShader | Stage::eFragmentShader,
                          .dstAccess = Access::eTransferRead | Access::eShaderStorageRead |
                                       Access::eShaderSampledRead,
                          .newLayout = vk::ImageLayout::eGeneral});
    if (!copyIn) // the frame back in the layout its owner left it in
        vulkan::imageBarrier(cmd, frame,
                             {.srcStage = Stage::eComputeShader,
                              .srcAccess = {},
                              .oldLayout = vk::ImageLayout::eGeneral,
                              .dstStage = Stage::eAllCommands,
                              .dstAccess = {},
                              .newLayout = layout});
    vulkan::bufferBarrier(cmd, counters_,
                          {.srcStage = Stage::eComputeShader,
                           .srcAccess = Access::eShaderStorageWrite,
                           .dstStage = Stage::eHost,
                           .dstAccess = Access::eHostRead});
    ++frames_;
}

void GpuTemporal::recordCopyIn(const vk::raii::CommandBuffer& cmd, const vulkan::Image& frame,
                               vk::ImageLayout layout) {
    // The frame after its last write, as a copy source; the copy's target after this pass's
    // previous read of it, its old contents discarded.
    vulkan::imageBarrier(cmd, frame,
                         {.srcStage = Stage::eAllCommands,
                          .srcAccess = Access::eMemoryWrite,
                          .oldLayout = layout,
                          .dstStage = Stage::eCopy,
                          .dstAccess = Access::eTransferRead,
                          .newLayout = vk::ImageLayout::eTransferSrcOptimal});
    vulkan::imageBarrier(cmd, *input_,
                         {.srcStage = Stage::eComputeShader,
                          .srcAccess = {},
                          .oldLayout = vk::ImageLayout::eUndefined,
                          .dstStage = Stage::eCopy,
                          .dstAccess = Access::eTransferWrite,
                          .newLayout = vk::ImageLayout::eTransferDstOptimal});
    const vk::ImageSubresourceLayers layer(vk::ImageAspectFlagBits::eColor, 0, 0, 1);
    cmd.copyImage(*frame.image, vk::ImageLayout::eTransferSrcOptimal, *input_->image,
                  vk::ImageLayout::eTransferDstOptimal,
                  vk::ImageCopy(layer, {0, 0, 0}, layer, {0, 0, 0},
                                {frame.extent.width, frame.extent.height, 1}));
    vulkan::imageBarrier(cmd, *input_,
                         {.srcStage = Stage::eCopy,
                          .srcAccess = Access::eTransferWrite,
                          .oldLayout = vk::ImageLayout::eTransferDstOptimal,
                          .dstStage = Stage::eComputeShader,
                          .dstAccess = Access::eShaderStorageRead,
                          .newLayout = vk::ImageLayout::eGeneral});
    vulkan::imageBarrier(cmd, frame,
                         {.srcStage = Stage::eCopy,
                          .srcAccess = {},
                          .oldLayout = vk::ImageLayout::eTransferSrcOptimal,
                          .dstStage = Stage::eAllCommands,
                          .dstAccess = {},
                          .newLayout = layout});
}

io::Image GpuTemporal::downloadOutput() const {
    if (!output_) throw RenderError("temporal: no frame has been accumulated yet");
    return downloadImageIn(*ctx_, *output_, vk::ImageLayout::eGeneral);
}

std::uint64_t GpuTemporal::rejectedPixels() const {
    gpu::TemporalCountersGpu c{};
    std::memcpy(&c, counters_.mapped, sizeof(c));
    return c.rejectedPixels;
}

std::uint64_t GpuTemporal::bytesPerFrame() const {
    const std::uint64_t pixels = std::uint64_t(extent_.width) * extent_.height;
    if (options_.mode == temporal::TemporalMode::None) return pixels * 2 * kPixelBytes;
    const std::uint64_t ring = options_.mode == temporal::TemporalMode::Mean ? 2 * kPixelBytes : 0;
    return pixels * (2 * kPixelBytes + 2 * gpu::kTemporalStateLayers * kPixelBytes + ring);
}

} // namespace weave::render
