// The volume pass: see volume_pass.hpp.
#include "weave/render/backends/volume_pass.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <optional>
#include <span>
#include <vector>

#include "volume/volume_interop.h"
#include "weave/render/gpu_resolve.hpp"
#include "weave/render/gpu_scene.hpp"
#include "weave/vk/barriers.hpp"
#include "weave/vk/commands.hpp"
#include "weave/vk/context.hpp"
#include "weave/vk/descriptors.hpp"
#include "weave/vk/memory.hpp"
#include "weave/vk/pipelines.hpp"
#include "weave/vk/timestamps.hpp"
#include "weave/vk/transfer.hpp"

namespace weave::render {

namespace {

// The plan's volume part, or RenderError: the pass's members are made from it.
const VolumePlan& volumePart(const FramePlan& plan) {
    if (!plan.volume) throw RenderError("volume pass: the plan has no volume part");
    return *plan.volume;
}

using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;

static_assert(sizeof(gpu::VolumeFrameGpu) == 176);
static_assert(sizeof(gpu::TransferPointGpu) == 32);
static_assert(sizeof(gpu::VolumeGridPush) == 32);

constexpr vk::Format kVolumeTextureFormat = vk::Format::eR32Sfloat;

void requireFormat(const vulkan::Context& ctx, vk::Format format, vk::FormatFeatureFlags needed,
                   const std::string& what) {
    const vk::FormatProperties props = ctx.physicalDevice().getFormatProperties(format);
    if ((props.optimalTilingFeatures & needed) != needed)
        throw RenderError("volume pass: the device cannot " + what + " (" + formatName(format) +
                          ")");
}

// The grid's voxels as a 3D R32_SFLOAT texture in SHADER_READ_ONLY_OPTIMAL, through a staging
// buffer (vulkan::createImage makes 2D images only).
vulkan::Image uploadVolumeTexture(const vulkan::Context& ctx, const volume::VoxelGrid& grid) {
    requireFormat(ctx, kVolumeTextureFormat,
                  vk::FormatFeatureFlagBits::eSampledImage |
                      vk::FormatFeatureFlagBits::eSampledImageFilterLinear,
                  "filter R32_SFLOAT 3D textures linearly");
    const vk::Extent3D extent(std::uint32_t(grid.dims.x), std::uint32_t(grid.dims.y),
                              std::uint32_t(grid.dims.z));
    const vk::ImageUsageFlags usage =
        vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst;
    const vk::ImageFormatProperties limits = ctx.physicalDevice().getImageFormatProperties(
        kVolumeTextureFormat, vk::ImageType::e3D, vk::ImageTiling::eOptimal, usage);
    if (extent.width > limits.maxExtent.width || extent.height > limits.maxExtent.height ||
        extent.depth > limits.maxExtent.depth)
        throw RenderError("volume pass: the volume's " + std::to_string(extent.width) + "x" +
                          std::to_string(extent.height) + "x" + std::to_string(extent.depth) +
                          " voxels pass the device's 3D image limit");
    vulkan::Image image;
    image.format = kVolumeTextureFormat;
    image.extent = vk::Extent2D(extent.width, extent.height);
    image.aspect = vk::ImageAspectFlagBits::eColor;
    image.image = vk::raii::Image(ctx.device(),
                                  vk::ImageCreateInfo({}, vk::ImageType::e3D, kVolumeTextureFormat,
                                                      extent, 1, 1, vk::SampleCountFlagBits::e1,
                                                      vk::ImageTiling::eOptimal, usage));
    const vk::MemoryRequirements req = image.image.getMemoryRequirements();
    image.memory = vk::raii::DeviceMemory(
        ctx.device(),
        vk::MemoryAllocateInfo(
            req.size, vulkan::findMemoryType(ctx, req.memoryTypeBits,
                                             vk::MemoryPropertyFlagBits::eDeviceLocal, {})));
    image.image.bindMemory(*image.memory, 0);
    image.view = vk::raii::ImageView(
        ctx.device(), vk::ImageViewCreateInfo({}, *image.image, vk::ImageViewType::e3D,
                                              kVolumeTextureFormat, {}, image.allSubresources()));
    ctx.name(image.image, "volume texture");
    ctx.name(image.view, "volume texture view");

    const std::span<const std::byte> bytes = std::as_bytes(std::span(grid.values));
    const vulkan::Buffer staging =
        vulkan::createBuffer(ctx, bytes.size(), vk::BufferUsageFlagBits::eTransferSrc,
                             vulkan::MemoryUse::Upload, "volume staging");
    std::memcpy(staging.mapped, bytes.data(), bytes.size());
    vulkan::submitAndWait(ctx, "volume upload", [&](const vk::raii::CommandBuffer& cmd) {
        vulkan::imageBarrier(cmd, *image.image, image.allSubresources(),
                             {.srcStage = Stage::eNone,
                              .srcAccess = Access::eNone,
                              .oldLayout = vk::ImageLayout::eUndefined,
                              .dstStage = Stage::eCopy,
                              .dstAccess = Access::eTransferWrite,
                              .newLayout = vk::ImageLayout::eTransferDstOptimal});
        cmd.copyBufferToImage(*staging.buffer, *image.image, vk::ImageLayout::eTransferDstOptimal,
                              vk::BufferImageCopy(0, 0, 0,
                                                  {vk::ImageAspectFlagBits::eColor, 0, 0, 1},
                                                  {0, 0, 0}, extent));
        vulkan::imageBarrier(cmd, *image.image, image.allSubresources(),
                             {.srcStage = Stage::eCopy,
                              .srcAccess = Access::eTransferWrite,
                              .oldLayout = vk::ImageLayout::eTransferDstOptimal,
                              .dstStage = Stage::eFragmentShader,
                              .dstAccess = Access::eShaderSampledRead,
                              .newLayout = vk::ImageLayout::eShaderReadOnlyOptimal});
    });
    return image;
}

class VolumeBackend final : public Backend {
public:
    VolumeBackend(const vulkan::Context& ctx, const FramePlan& plan, const scene::Scene& scene,
                  const RenderSettings& settings);
    BackendKind kind() const override { return plan_.backend; }
    FrameResult renderFrame() override;
    // The frame uniform, grid push constants and scissors for the new camera.
    void updateView(const scene::Scene& scene) override { computeFrame(scene); }

private:
    void buildPipeline();
    void computeFrame(const scene::Scene& scene);
    void record(const vk::raii::CommandBuffer& cmd);

    const vulkan::Context& ctx_;
    FramePlan plan_;
    sp::InterleavedTable table_;
    glm::vec3 background_;
    vk::Format targetFormat_;
    bool converts_;      // the framebuffer is not the RGBA32F sample buffer: blit it there
    bool empty_ = false; // the box lies behind the camera: nothing is drawn
    std::vector<gpu::VolumeGridPush> gridPush_;
    std::vector<vk::Rect2D> scissors_; // per grid; extent 0 = the box misses the grid
    vulkan::Image texture_;
    vk::raii::Sampler sampler_ = nullptr;
    vulkan::Buffer frameBuffer_;
    vulkan::Buffer transferBuffer_;
    std::optional<vulkan::DescriptorPool> pool_;
    vk::raii::DescriptorSetLayout setLayout_ = nullptr;
    vk::raii::PipelineLayout layout_ = nullptr;
    vk::raii::Pipeline pipeline_ = nullptr;
    vk::DescriptorSet set_;
    std::optional<vulkan::Image> framebuffer_;
    vulkan::Image samples_;
    std::vector<vk::raii::ImageView> layerViews_;
    std::optional<GpuResolve> resolve_;
    vulkan::Image output_;
    std::optional<OutputReadback> readback_;
    std::optional<vulkan::TimestampQueries> timer_;
};

VolumeBackend::VolumeBackend(const vulkan::Context& ctx, const FramePlan& plan,
                             const scene::Scene& scene, const RenderSettings& settings)
    : ctx_(ctx), plan_(plan), background_(scene.background),
      targetFormat_(framebufferVkFormat(volumePart(plan).framebuffer)),
      converts_(volumePart(plan).framebuffer != FramebufferFormat::Rgba32f) {
    if (!scene.volume || !settings.table)
        throw RenderError("volume pass: the scene or the table has no volume part");
    table_ = *settings.table;
    const sp::InterleavedTable& table = table_;
    if (plan.layers != table.sampleCount())
        throw RenderError("volume pass: the frame plan does not match table " + table.name);
    requireFormat(ctx, targetFormat_,
                  vk::FormatFeatureFlagBits::eColorAttachment |
                      vk::FormatFeatureFlagBits::eColorAttachmentBlend,
                  "blend into " + toString(plan.volume->framebuffer) + " framebuffers");
    if (converts_) {
        requireFormat(ctx, targetFormat_, vk::FormatFeatureFlagBits::eBlitSrc,
                      "blit from the framebuffer");
        requireFormat(ctx, vk::Format::eR32G32B32A32Sfloat, vk::FormatFeatureFlagBits::eBlitDst,
                      "blit into the RGBA32F sample buffer");
    }
    texture_ = uploadVolumeTexture(ctx, scene.volume->grid);
    sampler_ = vk::raii::Sampler(ctx.device(),
                                 vk::SamplerCreateInfo({}, vk::Filter::eLinear, vk::Filter::eLinear,
                                                       vk::SamplerMipmapMode::eNearest,
                                                       vk::SamplerAddressMode::eClampToEdge,
                                                       vk::SamplerAddressMode::eClampToEdge,
                                                       vk::SamplerAddressMode::eClampToEdge));
    ctx.name(sampler_, "volume sampler");

    std::vector<gpu::TransferPointGpu> points;
    for (const volume::TransferPoint& p : scene.volume->transfer.points)
        points.push_back(
            {glm::vec4(glm::vec3(p.color), float(p.opacity)), glm::vec4(float(p.value), 0, 0, 0)});
    transferBuffer_ = vulkan::createBuffer(ctx, points.size() * sizeof(gpu::TransferPointGpu),
                                           vk::BufferUsageFlagBits::eStorageBuffer,
                                           vulkan::MemoryUse::Upload, "volume transfer function");
    std::memcpy(transferBuffer_.mapped, points.data(),
                points.size() * sizeof(gpu::TransferPointGpu));
    frameBuffer_ = vulkan::createBuffer(ctx, sizeof(gpu::VolumeFrameGpu),
                                        vk::BufferUsageFlagBits::eUniformBuffer,
                                        vulkan::MemoryUse::Upload, "volume frame");
    computeFrame(scene);
    buildPipeline();

    const vk::Extent2D grid(plan.gridWidth, plan.gridHeight);
    if (converts_)
        framebuffer_.emplace(
            vulkan::createImage(ctx,
                                {.format = targetFormat_,
                                 .extent = grid,
                                 .layers = plan.layers,
                                 .usage = vk::ImageUsageFlagBits::eColorAttachment |
                                          vk::ImageUsageFlagBits::eTransferSrc,
                                 .arrayView = true},
                                "volume framebuffer"));
    vk::ImageUsageFlags sampleUsage =
        vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferSrc;
    sampleUsage |= converts_ ? vk::ImageUsageFlags(vk::ImageUsageFlagBits::eTransferDst)
                             : vk::ImageUsageFlags(vk::ImageUsageFlagBits::eColorAttachment);
    samples_ = vulkan::createImage(ctx,
                                   {.format = vk::Format::eR32G32B32A32Sfloat,
                                    .extent = grid,
                                    .layers = plan.layers,
                                    .usage = sampleUsage,
                                    .arrayView = true},
                                   "volume sample buffer");
    const vulkan::Image& target = converts_ ? *framebuffer_ : samples_;
    for (std::uint32_t k = 0; k < plan.layers; ++k) {
        layerViews_.emplace_back(
            ctx.device(),
            vk::ImageViewCreateInfo({}, *target.image, vk::ImageViewType::e2D, target.format, {},
                                    {vk::ImageAspectFlagBits::eColor, 0, 1, k, 1}));
        ctx.name(layerViews_.back(), "volume grid " + std::to_string(k));
    }
    resolve_.emplace(ctx, table, plan.filter, plan.width, plan.height);
    output_ = vulkan::createImage(
        ctx,
        {.format = vk::Format::eR32G32B32A32Sfloat,
         .extent = {std::uint32_t(plan.width), std::uint32_t(plan.height)},
         .usage = vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferSrc},
        "volume output");
    readback_.emplace(ctx, output_, "volume output");
    if (ctx.has(vulkan::Feature::Timestamps)) timer_.emplace(ctx, 3, "volume timestamps");
}

// The frame uniform, and per grid its push constants and the scissor around the box.
void VolumeBackend::computeFrame(const scene::Scene& scene) {
    const sp::InterleavedTable& table = table_;
    const volume::Volume& v = *scene.volume;
    const scene::CameraMatrices m = scene::cameraMatrices(scene.camera, plan_.width, plan_.height);
    const volume::VolumeView view = volumeView(scene.camera, plan_.width, plan_.height);
    const volume::DepthRange range = volume::sliceDepthRange(v, view);
    empty_ = !(range.last > range.first);
    const double spacing = empty_ ? 1.0 : (range.last - range.first) / plan_.volume->planes;

    glm::dmat4 texFromRel(1.0); // (rel + origin - boxMin) / size
    const glm::dvec3 size = v.boxSize();
    for (int a = 0; a < 3; ++a) {
        texFromRel[a][a] = 1.0 / size[a];
        texFromRel[3][a] = (m.origin[a] - v.boxMin[a]) / size[a];
    }
    gpu::VolumeFrameGpu frame{};
    frame.relFromNdc = glm::mat4(glm::inverse(m.viewProj));
    frame.texFromRel = glm::mat4(texFromRel);
    frame.forward =
        glm::vec4(glm::vec3(view.forward), float(range.first - glm::dot(m.origin, view.forward)));
    frame.slicing = glm::vec4(float(spacing), float(v.transfer.unitLength), float(plan_.width),
                              float(plan_.height));
    frame.counts = glm::uvec4(std::uint32_t(plan_.volume->planes),
                              std::uint32_t(v.transfer.points.size()), 0, 0);
    std::memcpy(frameBuffer_.mapped, &frame, sizeof(frame));

    // The box's screen rectangle, when every corner lies in front of the near plane.
    const glm::dvec4 nearPoint = view.worldFromNdc * glm::dvec4(0.0, 0.0, 0.0, 1.0);
    const double nearDepth = view.depth(glm::dvec3(nearPoint) / nearPoint.w);
    glm::dvec2 lo(1e300), hi(-1e300);
    bool bounded = true;
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 corner((c & 1) ? v.boxMax.x : v.boxMin.x,
                                (c & 2) ? v.boxMax.y : v.boxMin.y,
                                (c & 4) ? v.boxMax.z : v.boxMin.z);
        bounded = bounded && view.depth(corner) > nearDepth;
        const glm::dvec3 f = m.toFramebuffer(corner);
        lo = glm::min(lo, glm::dvec2(f));
        hi = glm::max(hi, glm::dvec2(f));
    }
    const glm::dvec2 tile(table.tileWidth, table.tileHeight);
    const glm::ivec2 texels(int(plan_.gridWidth), int(plan_.gridHeight));
    gridPush_.clear();
    scissors_.clear();
    for (const sp::Sample& s : table.samples) {
        const glm::dvec2 pos(s.pos[0], s.pos[1]);
        gridPush_.push_back(
            {glm::vec4(glm::vec2(pos), glm::vec2(tile)), glm::vec4(float(s.slice), 0, 0, 0)});
        glm::ivec2 first(0), last = texels - 1;
        if (bounded) { // texels a with pos + a T in [lo, hi], one texel of margin
            first = glm::max(first, glm::ivec2(glm::floor((lo - pos) / tile)) - 1);
            last = glm::min(last, glm::ivec2(glm::ceil((hi - pos) / tile)) + 1);
        }
        const glm::ivec2 extent = glm::max(last - first + 1, glm::ivec2(0));
        scissors_.push_back(
            vk::Rect2D({first.x, first.y}, {std::uint32_t(extent.x), std::uint32_t(extent.y)}));
    }
}

void VolumeBackend::buildPipeline() {
    const vk::ShaderStageFlags graphics =
        vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eFragment;
    const vulkan::DescriptorBinding bindings[] = {
        {gpu::kVolumeFrameBinding, vk::DescriptorType::eUniformBuffer, graphics},
        {gpu::kVolumeTextureBinding, vk::DescriptorType::eCombinedImageSampler,
         vk::ShaderStageFlagBits::eFragment},
        {gpu::kVolumeTransferBinding, vk::DescriptorType::eStorageBuffer,
         vk::ShaderStageFlagBits::eFragment}};
    setLayout_ = vulkan::makeDescriptorSetLayout(ctx_, bindings, "volume set layout");
    pool_.emplace(ctx_, bindings, 1, "volume sets");
    set_ = pool_->allocate(ctx_, *setLayout_, "volume set");
    vulkan::DescriptorWriter(set_)
        .uniformBuffer(gpu::kVolumeFrameBinding, frameBuffer_)
        .sampledImage(gpu::kVolumeTextureBinding, texture_, *sampler_)
        .storageBuffer(gpu::kVolumeTransferBinding, transferBuffer_)
        .update(ctx_);
    const vk::DescriptorSetLayout setLayout = *setLayout_;
    const vk::PushConstantRange push(vk::ShaderStageFlagBits::eFragment, 0,
                                     sizeof(gpu::VolumeGridPush));
    layout_ = vulkan::makePipelineLayout(ctx_, std::span(&setLayout, 1), std::span(&push, 1),
                                         "volume layout");

    const vk::raii::ShaderModule vert = vulkan::makeShaderModule(ctx_, "volume/slices.vert");
    const vk::raii::ShaderModule frag = vulkan::makeShaderModule(ctx_, "volume/slices.frag");
    const vk::PipelineShaderStageCreateInfo stages[] = {
        {{}, vk::ShaderStageFlagBits::eVertex, *vert, "main"},
        {{}, vk::ShaderStageFlagBits::eFragment, *frag, "main"}};
    const vk::PipelineVertexInputStateCreateInfo vertexInput;
    const vk::PipelineInputAssemblyStateCreateInfo inputAssembly(
        {}, vk::PrimitiveTopology::eTriangleList);
    const vk::PipelineViewportStateCreateInfo viewport({}, 1, nullptr, 1, nullptr);
    vk::PipelineRasterizationStateCreateInfo rasterization;
    rasterization.setCullMode(vk::CullModeFlagBits::eNone).setLineWidth(1.0f);
    const vk::PipelineMultisampleStateCreateInfo multisample({}, vk::SampleCountFlagBits::e1);
    // Back to front "over" with premultiplied colour: dst = src + (1 - src.a) dst.
    vk::PipelineColorBlendAttachmentState blendAttachment(
        VK_TRUE, vk::BlendFactor::eOne, vk::BlendFactor::eOneMinusSrcAlpha, vk::BlendOp::eAdd,
        vk::BlendFactor::eOne, vk::BlendFactor::eOneMinusSrcAlpha, vk::BlendOp::eAdd,
        vk::FlagTraits<vk::ColorComponentFlagBits>::allFlags);
    const vk::PipelineColorBlendStateCreateInfo blend({}, false, {}, blendAttachment);
    const vk::DynamicState dynamic[] = {vk::DynamicState::eViewport, vk::DynamicState::eScissor};
    const vk::PipelineDynamicStateCreateInfo dynamicState({}, dynamic);
    const vk::PipelineRenderingCreateInfo rendering(0, targetFormat_);
    vk::GraphicsPipelineCreateInfo info({}, stages, &vertexInput, &inputAssembly, nullptr,
                                        &viewport, &rasterization, &multisample, nullptr, &blend,
                                        &dynamicState, *layout_);
    info.setPNext(&rendering);
    pipeline_ = vk::raii::Pipeline(ctx_.device(), ctx_.pipelineCache(), info);
    ctx_.name(pipeline_, "volume.slices pipeline");
}

void VolumeBackend::record(const vk::raii::CommandBuffer& cmd) {
    if (timer_) {
        timer_->reset(cmd);
        timer_->write(cmd, Stage::eTopOfPipe);
    }
    const vulkan::Image& target = converts_ ? *framebuffer_ : samples_;
    // Each frame clears the target: the previous frame's reads finished at its fence.
    vulkan::imageBarrier(cmd, target,
                         {.srcStage = Stage::eAllCommands,
                          .srcAccess = Access::eMemoryRead | Access::eMemoryWrite,
                          .oldLayout = vk::ImageLayout::eUndefined,
                          .dstStage = Stage::eColorAttachmentOutput,
                          .dstAccess = Access::eColorAttachmentWrite | Access::eColorAttachmentRead,
                          .newLayout = vk::ImageLayout::eColorAttachmentOptimal});
    const vk::Rect2D area({0, 0}, {plan_.gridWidth, plan_.gridHeight});
    const vk::ClearValue clear = vk::ClearColorValue(
        std::array<float, 4>{background_.r, background_.g, background_.b, 1.0f});
    for (std::uint32_t k = 0; k < plan_.layers; ++k) {
        const vk::RenderingAttachmentInfo color(
            *layerViews_[k], vk::ImageLayout::eColorAttachmentOptimal, {}, {}, {},
            vk::AttachmentLoadOp::eClear, vk::AttachmentStoreOp::eStore, clear);
        cmd.beginRendering(vk::RenderingInfo({}, area, 1, 0, color));
        if (!empty_ && scissors_[k].extent.width > 0 && scissors_[k].extent.height > 0) {
            cmd.setViewport(
                0, vk::Viewport(0, 0, float(plan_.gridWidth), float(plan_.gridHeight), 0, 1));
            cmd.setScissor(0, scissors_[k]);
            cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *pipeline_);
            cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *layout_, 0, set_, {});
            cmd.pushConstants<gpu::VolumeGridPush>(*layout_, vk::ShaderStageFlagBits::eFragment, 0,
                                                   gridPush_[k]);
            cmd.draw(3, std::uint32_t(plan_.volume->planes), 0, 0);
        }
        cmd.endRendering();
    }
    if (timer_) timer_->write(cmd, Stage::eAllCommands);
    if (converts_) {
        vulkan::imageBarrier(cmd, *framebuffer_,
                             {.srcStage = Stage::eColorAttachmentOutput,
                              .srcAccess = Access::eColorAttachmentWrite,
                              .oldLayout = vk::ImageLayout::eColorAttachmentOptimal,
                              .dstStage = Stage::eBlit,
                              .dstAccess = Access::eTransferRead,
                              .newLayout = vk::ImageLayout::eTransferSrcOptimal});
        vulkan::imageBarrier(cmd, samples_,
                             {.srcStage = Stage::eAllCommands,
                              .srcAccess = Access::eMemoryRead,
                              .oldLayout = vk::ImageLayout::eUndefined,
                              .dstStage = Stage::eBlit,
                              .dstAccess = Access::eTransferWrite,
                              .newLayout = vk::ImageLayout::eTransferDstOptimal});
        const vk::ImageSubresourceLayers layers(vk::ImageAspectFlagBits::eColor, 0, 0,
                                                plan_.layers);
        const std::array<vk::Offset3D, 2> box{
            vk::Offset3D(0, 0, 0), vk::Offset3D(int(plan_.gridWidth), int(plan_.gridHeight), 1)};
        cmd.blitImage(*framebuffer_->image, vk::ImageLayout::eTransferSrcOptimal, *samples_.image,
                      vk::ImageLayout::eTransferDstOptimal, vk::ImageBlit(layers, box, layers, box),
                      vk::Filter::eNearest);
        // The resolve reads every layer as a storage image (frame.hpp's contract).
        vulkan::imageBarrier(cmd, samples_,
                             {.srcStage = Stage::eBlit,
                              .srcAccess = Access::eTransferWrite,
                              .oldLayout = vk::ImageLayout::eTransferDstOptimal,
                              .dstStage = Stage::eComputeShader | Stage::eCopy,
                              .dstAccess = Access::eShaderStorageRead | Access::eTransferRead,
                              .newLayout = vk::ImageLayout::eGeneral});
    } else {
        recordSamplesRendered(cmd, samples_);
    }
    resolve_->record(cmd, samples_, output_);
    if (timer_) timer_->write(cmd, Stage::eAllCommands);
    readback_->record(cmd, vk::ImageLayout::eGeneral);
}

FrameResult VolumeBackend::renderFrame() {
    vulkan::submitAndWait(ctx_, "volume frame",
                          [&](const vk::raii::CommandBuffer& cmd) { record(cmd); });
    FrameResult result = resolvedFrameResult(*readback_, timer_ ? &*timer_ : nullptr, *resolve_);
    std::uint64_t fragments = 0;
    if (!empty_)
        for (const vk::Rect2D& s : scissors_)
            fragments += std::uint64_t{s.extent.width} * s.extent.height *
                         std::uint64_t(plan_.volume->planes);
    result.cost.primitives = empty_ ? 0 : std::uint64_t(plan_.volume->planes) * plan_.layers;
    result.cost.candidatesTested = fragments; // one plane fragment per grid texel in the scissor
    result.cost.samplesShaded = fragments;    // each a 3D texture fetch + classification
    return result;
}

} // namespace

std::unique_ptr<Backend> makeVolumeBackend(const vulkan::Context& ctx, const FramePlan& plan,
                                           const scene::Scene& scene,
                                           const RenderSettings& settings) {
    return std::make_unique<VolumeBackend>(ctx, plan, scene, settings);
}

} // namespace weave::render
