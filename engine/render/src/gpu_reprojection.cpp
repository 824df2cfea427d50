#include "weave/render/gpu_reprojection.hpp"

#include <cmath>
#include <cstring>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "temporal/reproject_interop.h"
#include "weave/render/frame.hpp"
#include "weave/render/gpu_scene.hpp"
#include "weave/vk/barriers.hpp"
#include "weave/vk/context.hpp"

namespace weave::render {

namespace {

using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;
using Type = vk::DescriptorType;
using Layout = vk::ImageLayout;

static_assert(sizeof(gpu::ReprojectUniforms) == 192, "std140: 2 mat4, 2 vec4, 8 scalars");
static_assert(sizeof(gpu::ReprojectCountersGpu) == 16, "std430: one uvec4");

std::vector<vulkan::DescriptorBinding> reprojectBindings() {
    return {{gpu::kReprojectFrameBinding, Type::eStorageImage},
            {gpu::kReprojectDepthBinding, Type::eCombinedImageSampler},
            {gpu::kReprojectHistoryBinding, Type::eStorageImage},
            {gpu::kReprojectHistoryStateBinding, Type::eStorageImage},
            {gpu::kReprojectOutputBinding, Type::eStorageImage},
            {gpu::kReprojectOutputStateBinding, Type::eStorageImage},
            {gpu::kReprojectUniformBinding, Type::eUniformBuffer},
            {gpu::kReprojectCounterBinding, Type::eStorageBuffer}};
}

const ReprojectionOptions& validated(const ReprojectionOptions& options) {
    if (!(options.alpha > 0.0f && options.alpha <= 1.0f))
        throw RenderError("reprojection: alpha " + std::to_string(options.alpha) +
                          " must be in (0, 1]");
    if (!(options.positionTolerance > 0.0f) || std::isinf(options.positionTolerance))
        throw RenderError("reprojection: position tolerance " +
                          std::to_string(options.positionTolerance) + " must be above 0");
    return options;
}

vulkan::Image historyImage(const vulkan::Context& ctx, vk::Extent2D extent, std::string_view name) {
    return vulkan::createImage(
        ctx,
        {.format = vk::Format::eR32G32B32A32Sfloat,
         .extent = extent,
         .usage = vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferSrc},
        name);
}

} // namespace

GpuReprojection::GpuReprojection(const vulkan::Context& ctx, const ReprojectionOptions& options)
    : ctx_(&ctx), options_(validated(options)),
      pipeline_(vulkan::makeComputePipeline(
          ctx, {.shader = "temporal/reproject.comp", .bindings = reprojectBindings()},
          "temporal reproject")),
      pool_(ctx, reprojectBindings(), 1, "reproject descriptors"),
      set_(pool_.allocate(ctx, *pipeline_.setLayout, "reproject set")),
      uniforms_(vulkan::createBuffer(ctx, sizeof(gpu::ReprojectUniforms),
                                     vk::BufferUsageFlagBits::eUniformBuffer,
                                     vulkan::MemoryUse::Upload, "reproject uniforms")),
      counters_(vulkan::createBuffer(ctx, sizeof(gpu::ReprojectCountersGpu),
                                     vk::BufferUsageFlagBits::eStorageBuffer |
                                         vk::BufferUsageFlagBits::eTransferDst,
                                     vulkan::MemoryUse::Readback, "reproject counters")) {
    sampler_ = vk::raii::Sampler(
        ctx.device(),
        vk::SamplerCreateInfo({}, vk::Filter::eNearest, vk::Filter::eNearest,
                              vk::SamplerMipmapMode::eNearest, vk::SamplerAddressMode::eClampToEdge,
                              vk::SamplerAddressMode::eClampToEdge,
                              vk::SamplerAddressMode::eClampToEdge));
    ctx.name(sampler_, "reproject depth sampler");
    std::memset(counters_.mapped, 0, sizeof(gpu::ReprojectCountersGpu));
}

void GpuReprojection::allocate(vk::Extent2D extent) {
    for (int i = 0; i < 2; ++i) {
        color_[i].reset();
        state_[i].reset();
        color_[i] = historyImage(*ctx_, extent, "reproject history " + std::to_string(i));
        state_[i] = historyImage(*ctx_, extent, "reproject state " + std::to_string(i));
    }
    extent_ = extent;
    fresh_ = true;
    frames_ = 0;
}

void GpuReprojection::record(const vk::raii::CommandBuffer& cmd, const vulkan::Image& frame,
                             vk::ImageLayout layout, const vulkan::Image& depth,
                             const scene::CameraMatrices& camera, vk::ImageLayout depthLayout) {
    if (frame.format != vk::Format::eR32G32B32A32Sfloat || !*frame.view)
        throw RenderError("reprojection: the frame is not an RGBA32F storage image");
    if (depth.format != vk::Format::eD32Sfloat || depth.extent != frame.extent)
        throw RenderError("reprojection: the depth is not D32_SFLOAT of the frame's size");
    if (camera.width != int(frame.extent.width) || camera.height != int(frame.extent.height))
        throw RenderError("reprojection: the camera's matrices are for " +
                          std::to_string(camera.width) + "x" + std::to_string(camera.height) +
                          ", the frame is " + std::to_string(frame.extent.width) + "x" +
                          std::to_string(frame.extent.height));
    if (!color_[0] || frame.extent != extent_) allocate(frame.extent);
    const int read = current_, write = 1 - current_;

    // The matrices in double, rounded once: this frame's NDC -> its camera-relative world,
    // and that world -> the previous frame's clip (its own origin moved by the difference).
    gpu::ReprojectUniforms u{};
    const glm::dmat4 worldFromNdc = glm::inverse(camera.viewProj);
    const glm::dvec3 shift = camera.origin - (frames_ > 0 ? previous_.origin : camera.origin);
    const glm::dmat4 previousClip = (frames_ > 0 ? previous_.viewProj : camera.viewProj) *
                                    glm::translate(glm::dmat4(1.0), shift);
    u.worldFromNdc = glm::mat4(worldFromNdc);
    u.previousClipFromWorld = glm::mat4(previousClip);
    u.previousOriginShift = glm::vec4(glm::vec3(-shift), 0.0f);
    u.eye = glm::vec4(glm::vec3(glm::inverse(camera.view) * glm::dvec4(0, 0, 0, 1)), 1.0f);
    u.size = {int(extent_.width), int(extent_.height)};
    u.alpha = options_.alpha;
    u.emaCap = std::ceil(1.0f / options_.alpha);
    u.reset = frames_ == 0 ? 1u : 0u;
    u.clampHistory = options_.clampHistory ? 1u : 0u;
    u.positionTolerance = options_.positionTolerance;
    std::memcpy(uniforms_.mapped, &u, sizeof(u));
    previous_ = camera;

    vulkan::DescriptorWriter(set_)
        .storageImage(gpu::kReprojectFrameBinding, frame)
        .sampledImage(gpu::kReprojectDepthBinding, depth, *sampler_, Layout::eDepthReadOnlyOptimal)
        .storageImage(gpu::kReprojectHistoryBinding, *color_[read])
        .storageImage(gpu::kReprojectHistoryStateBinding, *state_[read])
        .storageImage(gpu::kReprojectOutputBinding, *color_[write])
        .storageImage(gpu::kReprojectOutputStateBinding, *state_[write])
        .uniformBuffer(gpu::kReprojectUniformBinding, uniforms_)
        .storageBuffer(gpu::kReprojectCounterBinding, counters_)
        .update(*ctx_);

    // The frame after its last write; the depth after its pass's depth writes.
    vulkan::imageBarrier(cmd, frame,
                         {.srcStage = Stage::eAllCommands,
                          .srcAccess = Access::eMemoryWrite,
                          .oldLayout = layout,
                          .dstStage = Stage::eComputeShader,
                          .dstAccess = Access::eShaderStorageRead,
                          .newLayout = Layout::eGeneral});
    vulkan::imageBarrier(
        cmd, depth,
        {.srcStage = Stage::eEarlyFragmentTests | Stage::eLateFragmentTests | Stage::eComputeShader,
         .srcAccess = Access::eDepthStencilAttachmentWrite,
         .oldLayout = depthLayout,
         .dstStage = Stage::eComputeShader,
         .dstAccess = Access::eShaderSampledRead,
         .newLayout = Layout::eDepthReadOnlyOptimal});
    if (fresh_) { // the read pair is bound but not read on the reset frame
        for (int i = 0; i < 2; ++i)
            for (const vulkan::Image* image : {&*color_[i], &*state_[i]})
                vulkan::imageBarrier(
                    cmd, *image,
                    {.srcStage = Stage::eTopOfPipe,
                     .srcAccess = {},
                     .oldLayout = Layout::eUndefined,
                     .dstStage = Stage::eComputeShader,
                     .dstAccess = Access::eShaderStorageRead | Access::eShaderStorageWrite,
                     .newLayout = Layout::eGeneral});
        fresh_ = false;
    }
    // The previous frame wrote the read pair (and copies may have read the write pair):
    // its writes visible, the old readers done before this frame overwrites.
    vulkan::memoryBarrier(cmd,
                          {.srcStage = Stage::eComputeShader | Stage::eCopy,
                           .srcAccess = Access::eShaderStorageWrite,
                           .dstStage = Stage::eComputeShader,
                           .dstAccess = Access::eShaderStorageRead | Access::eShaderStorageWrite});
    // This frame's counters start at 0.
    cmd.fillBuffer(*counters_.buffer, 0, sizeof(gpu::ReprojectCountersGpu), 0);
    vulkan::bufferBarrier(
        cmd, counters_,
        {.srcStage = Stage::eAllTransfer, // fillBuffer: a copy-stage write to the layer
         .srcAccess = Access::eTransferWrite,
         .dstStage = Stage::eComputeShader,
         .dstAccess = Access::eShaderStorageRead | Access::eShaderStorageWrite});
    pipeline_.bind(cmd, set_);
    cmd.dispatch(vulkan::groupCount(extent_.width, gpu::kReprojectGroupSize),
                 vulkan::groupCount(extent_.height, gpu::kReprojectGroupSize), 1);
    vulkan::memoryBarrier(cmd, {.srcStage = Stage::eComputeShader,
                                .srcAccess = Access::eShaderStorageWrite,
                                .dstStage = Stage::eCopy | Stage::eComputeShader,
                                .dstAccess = Access::eTransferRead | Access::eShaderStorageRead});
    vulkan::imageBarrier(cmd, frame,
                         {.srcStage = Stage::eComputeShader,
                          .srcAccess = {},
                          .oldLayout = Layout::eGeneral,
                          .dstStage = Stage::eAllCommands,
                          .dstAccess = {},
                          .newLayout = layout});
    vulkan::bufferBarrier(cmd, counters_,
                          {.srcStage = Stage::eComputeShader,
                           .srcAccess = Access::eShaderStorageWrite,
                           .dstStage = Stage::eHost,
                           .dstAccess = Access::eHostRead});
    current_ = write;
    ++frames_;
}

const vulkan::Image* GpuReprojection::output() const {
    return color_[current_] && frames_ > 0 ? &*color_[current_] : nullptr;
}

io::Image GpuReprojection::downloadOutput() const {
    if (!output()) throw RenderError("reprojection: no frame has been accumulated yet");
    return downloadImageIn(*ctx_, *output(), Layout::eGeneral);
}

ReprojectionCounts GpuReprojection::counts() const {
    gpu::ReprojectCountersGpu c{};
    std::memcpy(&c, counters_.mapped, sizeof(c));
    return {c.offScreen, c.disoccluded, c.clamped, c.nonFinite};
}

} // namespace weave::render
