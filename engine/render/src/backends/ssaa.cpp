// ssaa (DESIGN.md section 2): the scene rendered once into an sx W x sy H image (sx sy =
// spp, the plan's ssaaScaleX/Y), whose texel (i, j) is the point sample at screen position
// ((i + 0.5) / sx, (j + 0.5) / sy), then box-averaged by shaders/forward/downsample.comp.
#include <optional>
#include <string>

#include "weave/render/backend.hpp"
#include "weave/render/backends/forward_backends.hpp"
#include "weave/render/backends/forward_pipeline.hpp"
#include "weave/vk/barriers.hpp"
#include "weave/vk/commands.hpp"
#include "weave/vk/context.hpp"
#include "weave/vk/pipelines.hpp"
#include "weave/vk/timestamps.hpp"

namespace weave::render {

namespace {

using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;

class SsaaBackend final : public Backend {
public:
    SsaaBackend(const vulkan::Context& ctx, const FramePlan& plan, const GpuScene& scene)
        : ctx_(ctx), scene_(scene), scale_(plan.ssaa.value().scaleX, plan.ssaa.value().scaleY) {
        if (plan.filter != resolve::Filter{})
            throw RenderError("ssaa resolves with box only (filter " + plan.filter.name() + ")");
        if (scale_.x == 0 || scale_.y == 0 || int(scale_.x * scale_.y) != plan.spp)
            throw RenderError("ssaa: the frame plan has no supersampling factors for spp " +
                              std::to_string(plan.spp));
        size_ = {std::uint32_t(plan.width), std::uint32_t(plan.height)};
        extent_ = {size_.x * scale_.x, size_.y * scale_.y};
        color_ = vulkan::createImage(
            ctx,
            {.format = vk::Format::eR32G32B32A32Sfloat,
             .extent = {extent_.x, extent_.y},
             .usage = vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eStorage},
            "ssaa image");
        if (plan.needsDepth)
            depth_.emplace(
                vulkan::createImage(ctx,
                                    {.format = kForwardDepthFormat,
                                     .extent = {extent_.x, extent_.y},
                                     .usage = vk::ImageUsageFlagBits::eDepthStencilAttachment},
                                    "ssaa depth"));
        output_ = vulkan::createImage(
            ctx,
            {.format = vk::Format::eR32G32B32A32Sfloat,
             .extent = {size_.x, size_.y},
             .usage = vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferSrc},
            "ssaa output");
        readback_.emplace(ctx, output_, "ssaa output");
        pipeline_.emplace(ctx, plan, scene,
                          ForwardPipelineDesc{.name = "ssaa",
                                              .depth = plan.needsDepth,
                                              .layers = {layer()},
                                              .pixelScale = glm::vec2(texelSize())});
        const vulkan::DescriptorBinding bindings[] = {
            {gpu::kDownsampleSourceBinding, vk::DescriptorType::eStorageImage},
            {gpu::kDownsampleTargetBinding, vk::DescriptorType::eStorageImage}};
        downsample_ = vulkan::makeComputePipeline(ctx,
                                                  {.shader = "forward/downsample.comp",
                                                   .bindings = {bindings[0], bindings[1]},
                                                   .pushConstantSize = sizeof(gpu::DownsamplePush)},
                                                  "ssaa downsample");
        pool_.emplace(ctx, bindings, 1, "ssaa downsample sets");
        set_ = pool_->allocate(ctx, *downsample_.setLayout, "ssaa downsample set");
        vulkan::DescriptorWriter(set_)
            .storageImage(gpu::kDownsampleSourceBinding, color_)
            .storageImage(gpu::kDownsampleTargetBinding, output_)
            .update(ctx);
        if (ctx.has(vulkan::Feature::Timestamps)) timer_.emplace(ctx, 3, "ssaa timestamps");
    }

    BackendKind kind() const override { return BackendKind::Ssaa; }

    FrameResult renderFrame() override {
        vulkan::submitAndWait(ctx_, "ssaa frame",
                              [&](const vk::raii::CommandBuffer& cmd) { record(cmd); });
        FrameResult result;
        result.image = readback_->read();
        if (timer_) result.timings = threeStampTimings(timer_->readMilliseconds());
        const std::uint64_t texels = std::uint64_t{extent_.x} * extent_.y;
        result.cost.primitives = pipeline_->primitives(1);
        result.cost.candidatesTested = texels;
        // Estimated as one shading per texel (no pipeline statistics, see grids.cpp).
        result.cost.samplesShaded = texels;
        result.cost.resolveBytesRead = texels * 16;
        result.cost.resolveBytesWritten = std::uint64_t{size_.x} * size_.y * 16;
        return result;
    }

    void updateView(const scene::Scene&) override {
        ForwardPipelineDesc desc = pipeline_->desc();
        desc.layers = {layer()};
        pipeline_->updateView(std::move(desc));
    }

private:
    glm::dvec2 texelSize() const { return 1.0 / glm::dvec2(scale_); }
    // The supersampled image's layer transform for the GpuScene's current camera.
    gpu::ForwardLayerGpu layer() const {
        return forwardLayer(scene_.matrices, int(size_.x), int(size_.y), 0.5 * texelSize(),
                            texelSize(), extent_);
    }

    void record(const vk::raii::CommandBuffer& cmd) {
        if (timer_) {
            timer_->reset(cmd);
            timer_->write(cmd, Stage::eTopOfPipe);
        }
        pipeline_->recordClearedPass(cmd, color_, depth_ ? &*depth_ : nullptr,
                                     {extent_.x, extent_.y});
        if (timer_) timer_->write(cmd, Stage::eAllCommands);

        vulkan::imageBarrier(cmd, color_,
                             {.srcStage = Stage::eColorAttachmentOutput,
                              .srcAccess = Access::eColorAttachmentWrite,
                              .oldLayout = vk::ImageLayout::eColorAttachmentOptimal,
                              .dstStage = Stage::eComputeShader,
                              .dstAccess = Access::eShaderStorageRead,
                              .newLayout = vk::ImageLayout::eGeneral});
        vulkan::imageBarrier(cmd, output_,
                             {.srcStage = Stage::eAllCommands,
                              .srcAccess = Access::eMemoryRead,
                              .oldLayout = vk::ImageLayout::eUndefined,
                              .dstStage = Stage::eComputeShader,
                              .dstAccess = Access::eShaderStorageWrite,
                              .newLayout = vk::ImageLayout::eGeneral});
        downsample_.bind(cmd, set_);
        downsample_.push(cmd, gpu::DownsamplePush{{scale_.x, scale_.y}, {size_.x, size_.y}});
        cmd.dispatch(vulkan::groupCount(size_.x, gpu::kDownsampleGroupSize),
                     vulkan::groupCount(size_.y, gpu::kDownsampleGroupSize), 1);
        vulkan::imageBarrier(cmd, output_,
                             {.srcStage = Stage::eComputeShader,
                              .srcAccess = Access::eShaderStorageWrite,
                              .oldLayout = vk::ImageLayout::eGeneral,
                              .dstStage = Stage::eCopy,
                              .dstAccess = Access::eTransferRead,
                              .newLayout = vk::ImageLayout::eGeneral});
        if (timer_) timer_->write(cmd, Stage::eAllCommands);
        readback_->record(cmd, vk::ImageLayout::eGeneral);
    }

    const vulkan::Context& ctx_;
    const GpuScene& scene_;
    glm::uvec2 scale_;
    glm::uvec2 size_{};
    glm::uvec2 extent_{};
    vulkan::Image color_;
    std::optional<vulkan::Image> depth_;
    vulkan::Image output_;
    std::optional<OutputReadback> readback_;
    std::optional<ForwardPipeline> pipeline_;
    vulkan::ComputePipeline downsample_;
    std::optional<vulkan::DescriptorPool> pool_;
    vk::DescriptorSet set_;
    std::optional<vulkan::TimestampQueries> timer_;
};

} // namespace

std::unique_ptr<Backend> makeSsaaBackend(const vulkan::Context& ctx, const FramePlan& plan,
                                         const GpuScene& scene, const RenderSettings&) {
    return std::make_unique<SsaaBackend>(ctx, plan, scene);
}

} // namespace weave::render
