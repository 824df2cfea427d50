// msaa (DESIGN.md section 2): the driver's native 4x MSAA at Vulkan's standard sample
// locations, shaded per sample (sampleShadingEnable, minSampleShading 1: the material is
// evaluated at each sample), resolved by vkCmdResolveImage: for a float format the average
// of the 4 samples, i.e. the box filter. The ground truth for the emulators' parity tests.
#include <optional>
#include <string>

#include "weave/render/backend.hpp"
#include "weave/render/backends/forward_backends.hpp"
#include "weave/render/backends/forward_pipeline.hpp"
#include "weave/vk/barriers.hpp"
#include "weave/vk/commands.hpp"
#include "weave/vk/context.hpp"
#include "weave/vk/timestamps.hpp"

namespace weave::render {

namespace {

using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;

constexpr vk::Format kColorFormat = vk::Format::eR32G32B32A32Sfloat;
constexpr vk::SampleCountFlagBits kSamples = vk::SampleCountFlagBits::e4;

void requireFourSamples(const vulkan::Context& ctx, vk::Format format, vk::ImageUsageFlags usage,
                        const char* what) {
    const vk::ImageFormatProperties properties = ctx.physicalDevice().getImageFormatProperties(
        format, vk::ImageType::e2D, vk::ImageTiling::eOptimal, usage);
    if (!(properties.sampleCounts & kSamples))
        throw RenderError(std::string("msaa: the device has no 4x multisampled ") + what + " " +
                          vk::to_string(format));
}

class MsaaBackend final : public Backend {
public:
    MsaaBackend(const vulkan::Context& ctx, const FramePlan& plan, const GpuScene& scene)
        : ctx_(ctx), scene_(scene), size_(std::uint32_t(plan.width), std::uint32_t(plan.height)) {
        if (plan.spp != 4)
            throw RenderError("msaa: the native multisampling has 4 samples per pixel, not " +
                              std::to_string(plan.spp));
        if (plan.filter != resolve::Filter{})
            throw RenderError("msaa resolves with box only (filter " + plan.filter.name() + ")");
        const vk::ImageUsageFlags colorUsage =
            vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eTransferSrc;
        requireFourSamples(ctx, kColorFormat, colorUsage, "colour format");
        color_ = vulkan::createImage(ctx,
                                     {.format = kColorFormat,
                                      .extent = {size_.x, size_.y},
                                      .samples = kSamples,
                                      .usage = colorUsage},
                                     "msaa colour");
        if (plan.needsDepth) {
            requireFourSamples(ctx, kForwardDepthFormat,
                               vk::ImageUsageFlagBits::eDepthStencilAttachment, "depth format");
            depth_.emplace(
                vulkan::createImage(ctx,
                                    {.format = kForwardDepthFormat,
                                     .extent = {size_.x, size_.y},
                                     .samples = kSamples,
                                     .usage = vk::ImageUsageFlagBits::eDepthStencilAttachment},
                                    "msaa depth"));
        }
        resolved_ = vulkan::createImage(
            ctx,
            {.format = kColorFormat,
             .extent = {size_.x, size_.y},
             .usage = vk::ImageUsageFlagBits::eTransferDst | vk::ImageUsageFlagBits::eTransferSrc},
            "msaa resolved");
        readback_.emplace(ctx, resolved_, "msaa resolved");
        pipeline_.emplace(ctx, plan, scene,
                          ForwardPipelineDesc{.name = "msaa",
                                              .samples = kSamples,
                                              .depth = plan.needsDepth,
                                              .perSampleShading = true,
                                              .layers = {layer()}});
        if (ctx.has(vulkan::Feature::Timestamps)) timer_.emplace(ctx, 3, "msaa timestamps");
    }

    BackendKind kind() const override { return BackendKind::Msaa; }

    FrameResult renderFrame() override {
        vulkan::submitAndWait(ctx_, "msaa frame",
                              [&](const vk::raii::CommandBuffer& cmd) { record(cmd); });
        FrameResult result;
        result.image = readback_->read();
        if (timer_) result.timings = threeStampTimings(timer_->readMilliseconds());
        const std::uint64_t pixels = std::uint64_t{size_.x} * size_.y;
        result.cost.primitives = pipeline_->primitives(1);
        result.cost.candidatesTested = pixels * 4;
        // Estimated as one shading per sample (no pipeline statistics, see grids.cpp).
        result.cost.samplesShaded = pixels * 4;
        result.cost.resolveBytesRead = pixels * 4 * 16;
        result.cost.resolveBytesWritten = pixels * 16;
        return result;
    }

    void updateView(const scene::Scene&) override {
        ForwardPipelineDesc desc = pipeline_->desc();
        desc.layers = {layer()};
        pipeline_->updateView(std::move(desc));
    }

private:
    // The screen's layer transform for the GpuScene's current camera.
    gpu::ForwardLayerGpu layer() const {
        return forwardLayer(scene_.matrices, int(size_.x), int(size_.y), {0.5, 0.5}, {1.0, 1.0},
                            size_);
    }

    void record(const vk::raii::CommandBuffer& cmd) {
        if (timer_) {
            timer_->reset(cmd);
            timer_->write(cmd, Stage::eTopOfPipe);
        }
        pipeline_->recordClearedPass(cmd, color_, depth_ ? &*depth_ : nullptr, {size_.x, size_.y});
        if (timer_) timer_->write(cmd, Stage::eAllCommands);

        vulkan::imageBarrier(cmd, color_,
                             {.srcStage = Stage::eColorAttachmentOutput,
                              .srcAccess = Access::eColorAttachmentWrite,
                              .oldLayout = vk::ImageLayout::eColorAttachmentOptimal,
                              .dstStage = Stage::eResolve,
                              .dstAccess = Access::eTransferRead,
                              .newLayout = vk::ImageLayout::eTransferSrcOptimal});
        vulkan::imageBarrier(cmd, resolved_,
                             {.srcStage = Stage::eAllCommands,
                              .srcAccess = Access::eMemoryRead,
                              .oldLayout = vk::ImageLayout::eUndefined,
                              .dstStage = Stage::eResolve,
                              .dstAccess = Access::eTransferWrite,
                              .newLayout = vk::ImageLayout::eTransferDstOptimal});
        const vk::ImageSubresourceLayers layer(vk::ImageAspectFlagBits::eColor, 0, 0, 1);
        cmd.resolveImage(
            *color_.image, vk::ImageLayout::eTransferSrcOptimal, *resolved_.image,
            vk::ImageLayout::eTransferDstOptimal,
            vk::ImageResolve(layer, {0, 0, 0}, layer, {0, 0, 0}, {size_.x, size_.y, 1}));
        vulkan::imageBarrier(cmd, resolved_,
                             {.srcStage = Stage::eResolve,
                              .srcAccess = Access::eTransferWrite,
                              .oldLayout = vk::ImageLayout::eTransferDstOptimal,
                              .dstStage = Stage::eCopy,
                              .dstAccess = Access::eTransferRead,
                              .newLayout = vk::ImageLayout::eTransferDstOptimal});
        if (timer_) timer_->write(cmd, Stage::eAllCommands);
        readback_->record(cmd, vk::ImageLayout::eTransferDstOptimal);
    }

    const vulkan::Context& ctx_;
    const GpuScene& scene_;
    glm::uvec2 size_;
    vulkan::Image color_;
    std::optional<vulkan::Image> depth_;
    vulkan::Image resolved_;
    std::optional<OutputReadback> readback_;
    std::optional<ForwardPipeline> pipeline_;
    std::optional<vulkan::TimestampQueries> timer_;
};

} // namespace

std::unique_ptr<Backend> makeMsaaBackend(const vulkan::Context& ctx, const FramePlan& plan,
                                         const GpuScene& scene, const RenderSettings&) {
    return std::make_unique<MsaaBackend>(ctx, plan, scene);
}

} // namespace weave::render
