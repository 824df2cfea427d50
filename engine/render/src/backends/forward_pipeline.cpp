#include "weave/render/backends/forward_pipeline.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <span>

#include "weave/render/backends/shadow_pass.hpp"
#include "weave/vk/barriers.hpp"
#include "weave/vk/context.hpp"
#include "weave/vk/pipelines.hpp"
#include "weave/vk/transfer.hpp"

namespace weave::render {

namespace {

using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;

vk::ShaderStageFlags drawStages(bool layered) {
    vk::ShaderStageFlags stages =
        vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eFragment;
    if (layered) stages |= vk::ShaderStageFlagBits::eGeometry;
    return stages;
}

const char* fragmentShaderName(bool perSample, bool textured) {
    if (perSample)
        return textured ? "forward/forward_msaa_textured.frag" : "forward/forward_msaa.frag";
    return textured ? "forward/forward_textured.frag" : "forward/forward.frag";
}

const char* shadowedShaderName(bool textured) {
    return textured ? "forward/forward_shadowed_textured.frag" : "forward/forward_shadowed.frag";
}

} // namespace

gpu::ForwardLayerGpu forwardLayer(const scene::CameraMatrices& matrices, int width, int height,
                                  glm::dvec2 origin, glm::dvec2 texelSize, glm::uvec2 texels,
                                  glm::uvec2 guard) {
    // Screen x_s = (ndc + 1) W / 2; target x_t = (x_s - origin) / T + 0.5 (texel centre at the
    // sample); ndc_t = 2 x_t / G - 1 = s ndc + o with s = W / (G T),
    // o = (W - 2 origin + T) / (G T) - 1. In clip space: x' = s x + o w.
    // With a guard band: the viewport's texel (0, 0) is texel -guard of the target.
    const glm::dvec2 screen(width, height);
    const glm::dvec2 grid = glm::dvec2(texels) + 2.0 * glm::dvec2(guard);
    const glm::dvec2 viewOrigin = origin - glm::dvec2(guard) * texelSize;
    const glm::dvec2 scale = screen / (grid * texelSize);
    const glm::dvec2 offset = (screen - 2.0 * viewOrigin + texelSize) / (grid * texelSize) - 1.0;
    glm::dmat4 affine(1.0); // column-major: column 3 holds the translation (times w)
    affine[0][0] = scale.x;
    affine[1][1] = scale.y;
    affine[3][0] = offset.x;
    affine[3][1] = offset.y;
    gpu::ForwardLayerGpu layer{};
    layer.clipFromWorld = glm::mat4(affine * matrices.viewProj);
    layer.screenOrigin = glm::vec4(glm::vec2(origin), 0.0f, 0.0f);
    layer.normalFromWorld = glm::mat4(1.0f);
    return layer;
}

std::uint32_t guardBand(std::uint32_t texels, std::uint32_t maxViewportDimension) {
    return texels >= maxViewportDimension ? 0u
                                          : std::min(texels, (maxViewportDimension - texels) / 2);
}

vk::Viewport forwardViewport(glm::uvec2 texels, glm::uvec2 guard) {
    return vk::Viewport(-float(guard.x), -float(guard.y), float(texels.x + 2 * guard.x),
                        float(texels.y + 2 * guard.y), 0.0f, 1.0f);
}

ForwardPipeline::ForwardPipeline(const vulkan::Context& ctx, const FramePlan& plan,
                                 const GpuScene& scene, ForwardPipelineDesc desc)
    : ctx_(&ctx), scene_(&scene), desc_(std::move(desc)) {
    const std::string& name = desc_.name;
    if (desc_.layers.empty())
        throw RenderError(name + ": a forward pipeline needs at least one layer");
    if (desc_.layered && !ctx.has(vulkan::Feature::GeometryShader))
        throw RenderError(name + ": the device has no geometry shaders (layered grids); use "
                                 "--backend multipass");
    if (desc_.perSampleShading && !ctx.has(vulkan::Feature::SampleRateShading))
        throw RenderError(name + ": the device has no sample-rate shading (msaa)");
    if (desc_.cullSampleMisses &&
        (!desc_.layered || desc_.targetTexels.x == 0 || desc_.targetTexels.y == 0))
        throw RenderError(name + ": culling sample misses needs a layered pipeline and its "
                                 "target's size");

    const vk::ShaderStageFlags stages = drawStages(desc_.layered);
    const bool textured = scene.textureCount() > 0;

    // Set 0: the scene; set 1: the layer table.
    const std::vector<vulkan::DescriptorBinding> sceneBinds =
        sceneBindings(stages, scene.textureCount());
    const vulkan::DescriptorBinding layerBind{gpu::kForwardLayersBinding,
                                              vk::DescriptorType::eStorageBuffer, stages};
    sceneSetLayout_ = vulkan::makeDescriptorSetLayout(ctx, sceneBinds, name + " scene set layout");
    layerSetLayout_ =
        vulkan::makeDescriptorSetLayout(ctx, std::span(&layerBind, 1), name + " layer set layout");
    pools_.emplace_back(ctx, sceneBinds, 1, name + " scene sets");
    pools_.emplace_back(ctx, std::span(&layerBind, 1), 1, name + " layer sets");
    sceneSet_ = pools_[0].allocate(ctx, *sceneSetLayout_, name + " scene set");
    layerSet_ = pools_[1].allocate(ctx, *layerSetLayout_, name + " layer set");

    const std::size_t layerCount = desc_.layers.size();
    if (desc_.movingLayers.size() % layerCount != 0 ||
        (!desc_.drawTable.empty() && desc_.drawTable.size() != scene.drawRecords.size()))
        throw RenderError(name + ": moving layer tables do not match the layers and draws");
    for (const std::uint32_t table : desc_.drawTable)
        if (table > desc_.movingLayers.size() / layerCount)
            throw RenderError(name + ": a draw's layer table is beyond the moving layer tables");
    layerBuffer_ = vulkan::createBuffer(
        ctx, (layerCount + desc_.movingLayers.size()) * sizeof(gpu::ForwardLayerGpu),
        vk::BufferUsageFlagBits::eStorageBuffer, vulkan::MemoryUse::Upload, name + " layers");
    if (!desc_.posedVertices.empty()) {
        if (desc_.posedFirst.size() != scene.drawRecords.size())
            throw RenderError(name + ": posed vertices do not match the draws");
        posedBuffer_.emplace(
            vulkan::createBuffer(ctx, desc_.posedVertices.size() * sizeof(scene::RenderVertex),
                                 vk::BufferUsageFlagBits::eVertexBuffer, vulkan::MemoryUse::Upload,
                                 name + " posed vertices"));
    }
    writeLayerTables();

    writeSceneDescriptors(ctx, sceneSet_, scene);
    vulkan::DescriptorWriter(layerSet_)
        .storageBuffer(gpu::kForwardLayersBinding, layerBuffer_)
        .update(ctx);

    std::vector<vk::DescriptorSetLayout> setLayouts = {*sceneSetLayout_, *layerSetLayout_};
    if (desc_.shadows) setLayouts.push_back(desc_.shadows->forwardSetLayout()); // kShadowSet
    const vk::PushConstantRange push(stages, 0, sizeof(gpu::DrawPush));
    layout_ = vulkan::makePipelineLayout(ctx, setLayouts, std::span(&push, 1), name + " layout");

    // Shaders and their specialization.
    const vk::raii::ShaderModule vert = vulkan::makeShaderModule(ctx, "forward/forward.vert");
    const vk::raii::ShaderModule frag = vulkan::makeShaderModule(
        ctx, desc_.shadows ? shadowedShaderName(textured)
                           : fragmentShaderName(desc_.perSampleShading, textured));
    std::optional<vk::raii::ShaderModule> geom;
    if (desc_.layered) geom.emplace(vulkan::makeShaderModule(ctx, "forward/forward.geom"));
    const vk::Bool32 layered = desc_.layered ? VK_TRUE : VK_FALSE;
    const vk::SpecializationMapEntry layeredEntry(gpu::kForwardLayeredSpecId, 0,
                                                  sizeof(vk::Bool32));
    const vk::SpecializationInfo vertSpec(1, &layeredEntry, sizeof(layered), &layered);
    std::vector<vk::SpecializationMapEntry> sceneEntries;
    std::uint32_t sceneStorage = 0;
    const vk::SpecializationInfo fragSpec = sceneSpecialization(scene, sceneEntries, sceneStorage);

    std::vector<vk::PipelineShaderStageCreateInfo> shaderStages = {
        {{}, vk::ShaderStageFlagBits::eVertex, *vert, "main", &vertSpec},
        {{}, vk::ShaderStageFlagBits::eFragment, *frag, "main", &fragSpec}};
    if (geom) shaderStages.push_back({{}, vk::ShaderStageFlagBits::eGeometry, **geom, "main"});

    const vk::VertexInputBindingDescription vertexBinding(0, sizeof(scene::RenderVertex),
                                                          vk::VertexInputRate::eVertex);
    const vk::VertexInputAttributeDescription attributes[] = {
        {0, 0, vk::Format::eR32G32B32Sfloat, offsetof(scene::RenderVertex, position)},
        {1, 0, vk::Format::eR32G32B32Sfloat, offsetof(scene::RenderVertex, normal)},
        {2, 0, vk::Format::eR32G32Sfloat, offsetof(scene::RenderVertex, uv)},
        {3, 0, vk::Format::eR32G32B32A32Sfloat, offsetof(scene::RenderVertex, color)}};
    const vk::PipelineVertexInputStateCreateInfo vertexInput({}, vertexBinding, attributes);
    const vk::PipelineInputAssemblyStateCreateInfo inputAssembly(
        {}, vk::PrimitiveTopology::eTriangleList);
    const vk::PipelineViewportStateCreateInfo viewport({}, 1, nullptr, 1, nullptr);
    vk::PipelineRasterizationStateCreateInfo rasterization;
    // The cull mode is set per draw (single-sided materials cull back faces); counter-
    // clockwise is the front as in glTF (render_geometry.hpp winds mirrored objects so).
    rasterization.setFrontFace(vk::FrontFace::eCounterClockwise).setLineWidth(1.0f);
    vk::PipelineMultisampleStateCreateInfo multisample({}, desc_.samples);
    if (desc_.perSampleShading)
        multisample.setSampleShadingEnable(VK_TRUE).setMinSampleShading(1.0f);
    vk::PipelineDepthStencilStateCreateInfo depthStencil;
    if (desc_.depth)
        depthStencil.setDepthTestEnable(VK_TRUE).setDepthWriteEnable(VK_TRUE).setDepthCompareOp(
            vk::CompareOp::eLessOrEqual);
    vk::PipelineColorBlendAttachmentState blendAttachment;
    blendAttachment.setColorWriteMask(vk::FlagTraits<vk::ColorComponentFlagBits>::allFlags);
    const vk::PipelineColorBlendStateCreateInfo blend({}, false, {}, blendAttachment);
    const vk::DynamicState dynamic[] = {vk::DynamicState::eViewport, vk::DynamicState::eScissor,
                                        vk::DynamicState::eCullMode};
    const vk::PipelineDynamicStateCreateInfo dynamicState({}, dynamic);
    const vk::PipelineRenderingCreateInfo rendering(
        0, desc_.colorFormat, desc_.depth ? kForwardDepthFormat : vk::Format::eUndefined);

    vk::GraphicsPipelineCreateInfo info(
        {}, shaderStages, &vertexInput, &inputAssembly, nullptr, &viewport, &rasterization,
        &multisample, desc_.depth ? &depthStencil : nullptr, &blend, &dynamicState, *layout_);
    info.setPNext(&rendering);
    pipeline_ = vk::raii::Pipeline(ctx.device(), ctx.pipelineCache(), info);
    ctx.name(pipeline_, name + " pipeline");

    pushTemplate_.shadingIterations =
        plan.shadingCost == ShadingCost::Expensive ? kExpensiveShadingIterations : 0u;
    pushTemplate_.pixelScale = desc_.pixelScale;
    // forwardViewport's map from NDC to target texels: x_t = (ndc + 1) (T + 2 g) / 2 - g.
    const glm::vec2 texels(desc_.targetTexels);
    pushTemplate_.texelFromNdc = glm::vec4(texels / 2.0f + glm::vec2(desc_.guard), texels / 2.0f);
    pushTemplate_.cullExtent = desc_.cullSampleMisses ? texels : glm::vec2(0.0f);
}

void ForwardPipeline::writeLayerTables() const {
    std::vector<gpu::ForwardLayerGpu> table = desc_.layers;
    table.insert(table.end(), desc_.movingLayers.begin(), desc_.movingLayers.end());
    vulkan::uploadBuffer(*ctx_, layerBuffer_, std::as_bytes(std::span(table)));
    if (posedBuffer_)
        vulkan::uploadBuffer(*ctx_, *posedBuffer_, std::as_bytes(std::span(desc_.posedVertices)));
}

void ForwardPipeline::updateView(ForwardPipelineDesc desc) {
    const ForwardPipelineDesc& d = desc_;
    const bool same =
        desc.name == d.name && desc.colorFormat == d.colorFormat && desc.samples == d.samples &&
        desc.depth == d.depth && desc.layered == d.layered &&
        desc.perSampleShading == d.perSampleShading && desc.layers.size() == d.layers.size() &&
        desc.movingLayers.size() == d.movingLayers.size() && desc.drawTable == d.drawTable &&
        desc.posedVertices.size() == d.posedVertices.size() && desc.posedFirst == d.posedFirst &&
        desc.pixelScale == d.pixelScale && desc.shadows == d.shadows &&
        desc.targetTexels == d.targetTexels && desc.guard == d.guard &&
        desc.cullSampleMisses == d.cullSampleMisses;
    if (!same)
        throw RenderError(d.name + ": a new view may change the layer transforms and posed "
                                   "vertices only, not the pipeline's layout");
    desc_ = std::move(desc);
    writeLayerTables();
}

void ForwardPipeline::recordDraws(const vk::raii::CommandBuffer& cmd, std::uint32_t layerBase,
                                  std::uint32_t layerCount) const {
    if (!desc_.layered && layerCount != 1)
        throw RenderError(desc_.name + ": an unlayered pipeline draws one layer at a time");
    if (layerBase + layerCount > desc_.layers.size())
        throw RenderError(desc_.name + ": layers beyond the layer table");
    cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *pipeline_);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *layout_, 0, {sceneSet_, layerSet_},
                           {});
    if (desc_.shadows)
        cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *layout_, gpu::kShadowSet,
                               {desc_.shadows->forwardSet()}, {});
    cmd.bindVertexBuffers(0, {*scene_->vertices.buffer}, {vk::DeviceSize{0}});
    cmd.bindIndexBuffer(*scene_->indices.buffer, 0, vk::IndexType::eUint32);
    const vk::ShaderStageFlags stages = drawStages(desc_.layered);
    gpu::DrawPush push = pushTemplate_;
    for (std::uint32_t chunk = 0; chunk < layerCount; chunk += gpu::kForwardMaxLayersPerDraw) {
        push.layerBase = layerBase + chunk;
        push.layerCount = std::min(gpu::kForwardMaxLayersPerDraw, layerCount - chunk);
        for (std::uint32_t d = 0; d < scene_->drawRecords.size(); ++d) {
            const scene::DrawRecord& draw = scene_->drawRecords[d];
            if (draw.indexCount == 0) continue;
            push.draw = d;
            cmd.setCullMode(cullModeOf(draw));
            push.layerTable = desc_.drawTable.empty()
                                  ? 0u
                                  : desc_.drawTable[d] * std::uint32_t(desc_.layers.size());
            if (posedBuffer_ && desc_.posedFirst[d] != ForwardPipelineDesc::kNotPosed) {
                recordPosedDraw(cmd, stages, push, draw, desc_.posedFirst[d]);
                continue;
            }
            cmd.pushConstants<gpu::DrawPush>(*layout_, stages, 0, push);
            cmd.drawIndexed(draw.indexCount, 1, draw.firstIndex, 0, 0);
        }
    }
}

void ForwardPipeline::recordPosedDraw(const vk::raii::CommandBuffer& cmd,
                                      vk::ShaderStageFlags stages, gpu::DrawPush push,
                                      const scene::DrawRecord& draw, std::uint32_t first) const {
    // One draw per layer, each from its own posed copy: the indices stay those of the scene
    // (absolute), the vertex offset moves them onto copy `layer`.
    cmd.bindVertexBuffers(0, {*posedBuffer_->buffer}, {vk::DeviceSize{0}});
    const std::uint32_t base = push.layerBase, count = push.layerCount;
    for (std::uint32_t layer = base; layer < base + count; ++layer) {
        push.layerBase = layer;
        push.layerCount = 1;
        cmd.pushConstants<gpu::DrawPush>(*layout_, stages, 0, push);
        const auto offset = std::int64_t{first} + std::int64_t{layer} * draw.vertexCount -
                            std::int64_t{draw.firstVertex};
        cmd.drawIndexed(draw.indexCount, 1, draw.firstIndex, std::int32_t(offset), 0);
    }
    cmd.bindVertexBuffers(0, {*scene_->vertices.buffer}, {vk::DeviceSize{0}});
}

std::uint64_t ForwardPipeline::primitives(std::uint32_t layerCount) const {
    return std::uint64_t{scene_->triangleCount} * layerCount;
}

void ForwardPipeline::recordClearedPass(const vk::raii::CommandBuffer& cmd,
                                        const vulkan::Image& color, const vulkan::Image* depth,
                                        vk::Extent2D extent, bool keepDepth) const {
    beginAttachmentWrites(cmd, color, depth);
    const glm::vec3 bg = scene_->background;
    const vk::ClearValue clear = vk::ClearColorValue(std::array<float, 4>{bg.r, bg.g, bg.b, 1.0f});
    const vk::RenderingAttachmentInfo colorInfo(
        *color.view, vk::ImageLayout::eColorAttachmentOptimal, {}, {}, {},
        vk::AttachmentLoadOp::eClear, vk::AttachmentStoreOp::eStore, clear);
    const vk::RenderingAttachmentInfo depthInfo(
        depth ? *depth->view : vk::ImageView{}, vk::ImageLayout::eDepthAttachmentOptimal, {}, {},
        {}, vk::AttachmentLoadOp::eClear,
        keepDepth ? vk::AttachmentStoreOp::eStore : vk::AttachmentStoreOp::eDontCare,
        vk::ClearDepthStencilValue(1.0f, 0));
    const vk::Rect2D area({0, 0}, extent);
    cmd.beginRendering(vk::RenderingInfo({}, area, 1, 0, colorInfo, depth ? &depthInfo : nullptr));
    cmd.setViewport(0, vk::Viewport(0, 0, float(extent.width), float(extent.height), 0, 1));
    cmd.setScissor(0, area);
    recordDraws(cmd, 0, 1);
    cmd.endRendering();
}

void beginAttachmentWrites(const vk::raii::CommandBuffer& cmd, const vulkan::Image& color,
                           const vulkan::Image* depth) {
    // The previous frame's reads (resolve, copies) finished before this frame's submission
    // (each frame waits for its fence), but the layer is still made explicit: contents are
    // discarded (Undefined) and the pass clears them.
    vulkan::imageBarrier(cmd, color,
                         {.srcStage = Stage::eAllCommands,
                          .srcAccess = Access::eMemoryRead | Access::eMemoryWrite,
                          .oldLayout = vk::ImageLayout::eUndefined,
                          .dstStage = Stage::eColorAttachmentOutput,
                          .dstAccess = Access::eColorAttachmentWrite | Access::eColorAttachmentRead,
                          .newLayout = vk::ImageLayout::eColorAttachmentOptimal});
    if (depth) beginDepthWrites(cmd, *depth);
}

void beginDepthWrites(const vk::raii::CommandBuffer& cmd, const vulkan::Image& depth) {
    vulkan::imageBarrier(
        cmd, depth,
        {.srcStage = Stage::eEarlyFragmentTests | Stage::eLateFragmentTests,
         .srcAccess = Access::eDepthStencilAttachmentWrite,
         .oldLayout = vk::ImageLayout::eUndefined,
         .dstStage = Stage::eEarlyFragmentTests | Stage::eLateFragmentTests,
         .dstAccess = Access::eDepthStencilAttachmentRead | Access::eDepthStencilAttachmentWrite,
         .newLayout = vk::ImageLayout::eDepthAttachmentOptimal});
}

} // namespace weave::render
