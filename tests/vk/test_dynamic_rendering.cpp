#include <vector>

#include <catch2/catch.hpp>

#include "vk_test_context.hpp"
#include "weave/vk/barriers.hpp"
#include "weave/vk/commands.hpp"
#include "weave/vk/memory.hpp"
#include "weave/vk/pipelines.hpp"
#include "weave/vk/transfer.hpp"

using namespace weave::vulkan;
using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;

namespace {

constexpr vk::Format kFormat = vk::Format::eR32G32B32A32Sfloat;

// The smallest graphics pipeline for dynamic rendering: no vertex input, one colour target,
// viewport and scissor dynamic. The backends build theirs the same way.
vk::raii::Pipeline makeFragCoordPipeline(const Context& ctx,
                                         const vk::raii::PipelineLayout& layout) {
    const vk::raii::ShaderModule vert = makeShaderModule(ctx, "test/fullscreen.vert");
    const vk::raii::ShaderModule frag = makeShaderModule(ctx, "test/fragcoord.frag");
    const vk::PipelineShaderStageCreateInfo stages[] = {
        {{}, vk::ShaderStageFlagBits::eVertex, *vert, "main"},
        {{}, vk::ShaderStageFlagBits::eFragment, *frag, "main"}};
    const vk::PipelineVertexInputStateCreateInfo vertexInput;
    const vk::PipelineInputAssemblyStateCreateInfo inputAssembly(
        {}, vk::PrimitiveTopology::eTriangleList);
    const vk::PipelineViewportStateCreateInfo viewport({}, 1, nullptr, 1, nullptr);
    vk::PipelineRasterizationStateCreateInfo rasterization;
    rasterization.setLineWidth(1.0f);
    const vk::PipelineMultisampleStateCreateInfo multisample;
    vk::PipelineColorBlendAttachmentState blendAttachment;
    blendAttachment.setColorWriteMask(vk::FlagTraits<vk::ColorComponentFlagBits>::allFlags);
    const vk::PipelineColorBlendStateCreateInfo blend({}, false, {}, blendAttachment);
    const vk::DynamicState dynamic[] = {vk::DynamicState::eViewport, vk::DynamicState::eScissor};
    const vk::PipelineDynamicStateCreateInfo dynamicState({}, dynamic);
    const vk::PipelineRenderingCreateInfo rendering(0, kFormat);

    vk::GraphicsPipelineCreateInfo info({}, stages, &vertexInput, &inputAssembly, nullptr,
                                        &viewport, &rasterization, &multisample, nullptr, &blend,
                                        &dynamicState, *layout);
    info.setPNext(&rendering);
    vk::raii::Pipeline pipeline(ctx.device(), nullptr, info);
    ctx.name(pipeline, "fragcoord pipeline");
    return pipeline;
}

} // namespace

TEST_CASE_METHOD(weave::vulkan::testing::ValidatedContext,
                 "Dynamic rendering shades each pixel at its centre, x + 0.5, y + 0.5") {
    // Vulkan evaluates a single-sampled fragment at the pixel centre, gl_FragCoord =
    // (x + 0.5, y + 0.5), with z the depth 0.5 given by the vertex shader; these halves are
    // exact in fp32, so the comparison is exact.
    const uint32_t width = 13, height = 7;
    Image target = createImage(
        ctx,
        {.format = kFormat,
         .extent = {width, height},
         .usage = vk::ImageUsageFlagBits::eColorAttachment | vk::ImageUsageFlagBits::eTransferSrc},
        "fragcoord target");
    const vk::raii::PipelineLayout layout = makePipelineLayout(ctx, {}, {}, "fragcoord layout");
    const vk::raii::Pipeline pipeline = makeFragCoordPipeline(ctx, layout);

    submitAndWait(ctx, "fragcoord", [&](const vk::raii::CommandBuffer& cmd) {
        imageBarrier(cmd, target,
                     {.srcStage = Stage::eNone,
                      .srcAccess = {},
                      .oldLayout = vk::ImageLayout::eUndefined,
                      .dstStage = Stage::eColorAttachmentOutput,
                      .dstAccess = Access::eColorAttachmentWrite,
                      .newLayout = vk::ImageLayout::eColorAttachmentOptimal});
        const vk::RenderingAttachmentInfo color(
            *target.view, vk::ImageLayout::eColorAttachmentOptimal, {}, {}, {},
            vk::AttachmentLoadOp::eClear, vk::AttachmentStoreOp::eStore,
            vk::ClearColorValue(std::array<float, 4>{-1.0f, -1.0f, -1.0f, -1.0f}));
        const vk::Rect2D area({0, 0}, target.extent);
        cmd.beginRendering(vk::RenderingInfo({}, area, 1, 0, color));
        cmd.setViewport(0, vk::Viewport(0, 0, float(width), float(height), 0, 1));
        cmd.setScissor(0, area);
        cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *pipeline);
        cmd.draw(3, 1, 0, 0);
        cmd.endRendering();
    });

    const auto texels =
        fromBytes<float>(downloadImage(ctx, target, vk::ImageLayout::eColorAttachmentOptimal));
    REQUIRE(texels.size() == size_t(width) * height * 4);
    size_t wrong = 0;
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            const float* t = &texels[(size_t(y) * width + x) * 4];
            const bool ok =
                t[0] == float(x) + 0.5f && t[1] == float(y) + 0.5f && t[2] == 0.5f && t[3] == 1.0f;
            if (!ok && wrong++ < 5)
                UNSCOPED_INFO("pixel " << x << "," << y << ": " << t[0] << " " << t[1] << " "
                                       << t[2] << " " << t[3]);
        }
    }
    CHECK(wrong == 0);
}
