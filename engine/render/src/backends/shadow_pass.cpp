#include "weave/render/backends/shadow_pass.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <optional>
#include <span>
#include <string>

#include "weave/vk/barriers.hpp"
#include "weave/vk/context.hpp"
#include "weave/vk/pipelines.hpp"
#include "weave/vk/transfer.hpp"

namespace weave::render {

namespace {

using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;

constexpr vk::Format kShadowFormat = vk::Format::eD32Sfloat;
constexpr double kMaxHalfAngleTan = 5.6712818196177; // tan(80 degrees)
constexpr double kNormalOffsetTexels = 1.5;
// Slope-scaled bias of the caster depth (in units of the depth slope): keeps lit faces at
// grazing angles from shadowing themselves where the normal offset alone does not.
constexpr float kDepthBiasSlope = 1.5f;
constexpr float kDepthBiasConstant = 1.0f;

// Camera-relative world -> clip of a square frustum from `eye` along `forward` (unit), with
// `right` (unit, orthogonal to forward) as the map's x; Vulkan depth [0, 1].
glm::dmat4 lightClip(glm::dvec3 eye, glm::dvec3 forward, glm::dvec3 right, double tanHalf,
                     double nearPlane, double farPlane) {
    const glm::dvec3 up = glm::cross(forward, right);
    const double a = farPlane / (farPlane - nearPlane),
                 b = -farPlane * nearPlane / (farPlane - nearPlane);
    glm::dmat4 m(0.0); // column-major: m[column][row]
    for (int c = 0; c < 3; ++c) {
        m[c][0] = right[c] / tanHalf;
        m[c][1] = up[c] / tanHalf;
        m[c][2] = a * forward[c];
        m[c][3] = forward[c];
    }
    m[3][0] = -glm::dot(right, eye) / tanHalf;
    m[3][1] = -glm::dot(up, eye) / tanHalf;
    m[3][2] = -a * glm::dot(forward, eye) + b;
    m[3][3] = -glm::dot(forward, eye);
    return m;
}

vk::ShaderStageFlags passStages(bool layered) {
    return layered ? vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eGeometry
                   : vk::ShaderStageFlags(vk::ShaderStageFlagBits::eVertex);
}

} // namespace

std::vector<gpu::ShadowLayerGpu>
shadowLayers(const GpuScene& scene, const sp::InterleavedTable& table,
             const std::vector<gpu::ForwardLayerGpu>& forwardLayers, glm::uvec2 grid,
             glm::uvec2 guard, std::uint32_t mapSize) {
    if (!scene.areaLight) throw RenderError("shadow maps: the scene has no area light");
    if (forwardLayers.size() != table.sampleCount())
        throw RenderError("shadow maps: " + std::to_string(forwardLayers.size()) +
                          " layers for a table of " + std::to_string(table.sampleCount()) +
                          " samples");
    const scene::AreaLight& light = *scene.areaLight;
    const glm::dvec3 origin = scene.matrices.origin;
    const glm::dvec3 forward = light.normal();
    const glm::dvec3 right = glm::normalize(light.edgeU - forward * glm::dot(light.edgeU, forward));
    const glm::dvec3 up = glm::cross(forward, right);
    std::vector<glm::dvec3> corners;
    if (!scene.worldBounds.empty())
        for (int i = 0; i < 8; ++i)
            corners.push_back(
                glm::dvec3(i & 1 ? scene.worldBounds.max.x : scene.worldBounds.min.x,
                           i & 2 ? scene.worldBounds.max.y : scene.worldBounds.min.y,
                           i & 4 ? scene.worldBounds.max.z : scene.worldBounds.min.z) -
                origin);
    // Fragment (x, y, z) -> NDC of the viewport the grids render with (origin -guard texels).
    const glm::dvec2 viewOrigin = -glm::dvec2(guard);
    const glm::dvec2 viewSize = glm::dvec2(grid) + 2.0 * glm::dvec2(guard);
    glm::dmat4 ndcFromFragment(1.0);
    ndcFromFragment[0][0] = 2.0 / viewSize.x;
    ndcFromFragment[1][1] = 2.0 / viewSize.y;
    ndcFromFragment[3][0] = -2.0 * viewOrigin.x / viewSize.x - 1.0;
    ndcFromFragment[3][1] = -2.0 * viewOrigin.y / viewSize.y - 1.0;

    std::vector<gpu::ShadowLayerGpu> out;
    out.reserve(table.sampleCount());
    for (std::size_t k = 0; k < table.sampleCount(); ++k) {
        const sp::Sample& sample = table.samples[k];
        const glm::dvec3 eye = light.point(sample.light[0], sample.light[1]) - origin;
        double tanHalf = 0.0, farPlane = 0.0;
        for (const glm::dvec3& c : corners) {
            const glm::dvec3 d = c - eye;
            const double z = glm::dot(d, forward);
            if (!(z > 0.0)) continue;
            farPlane = std::max(farPlane, z);
            tanHalf = std::max(
                {tanHalf, std::abs(glm::dot(d, right)) / z, std::abs(glm::dot(d, up)) / z});
        }
        if (!(farPlane > 0.0)) farPlane = 1.0; // nothing in front of the light: nothing is lit
        farPlane *= 1.01;
        tanHalf = std::clamp(tanHalf * 1.01, 1e-3, kMaxHalfAngleTan);
        gpu::ShadowLayerGpu layer{};
        layer.lightClipFromWorld =
            glm::mat4(lightClip(eye, forward, right, tanHalf, farPlane * 1e-3, farPlane));
        layer.worldFromFragment =
            glm::mat4(glm::inverse(glm::dmat4(forwardLayers[k].clipFromWorld)) * ndcFromFragment);
        layer.lightPosition =
            glm::vec4(glm::vec3(eye), float(kNormalOffsetTexels * 2.0 * tanHalf / double(mapSize)));
        layer.radiance = glm::vec4(light.color * float(light.intensity), float(light.ambient));
        layer.lightNormal = glm::vec4(glm::vec3(forward), 0.0f);
        out.push_back(layer);
    }
    return out;
}

ShadowPass::ShadowPass(const vulkan::Context& ctx, const FramePlan& plan, const GpuScene& scene,
                       const sp::InterleavedTable& table,
                       const std::vector<gpu::ForwardLayerGpu>& forwardLayers, glm::uvec2 grid,
                       glm::uvec2 guard, bool layered)
    : scene_(&scene), layered_(layered), size_(plan.shadows ? plan.shadows->mapSize : 0),
      grid_(grid), guard_(guard) {
    const std::string name = layered ? "grids shadow" : "multipass shadow";
    if (layered && !ctx.has(vulkan::Feature::GeometryShader))
        throw RenderError(name + ": the device has no geometry shaders (layered shadow maps); use "
                                 "--backend multipass");
    const std::vector<gpu::ShadowLayerGpu> layerTable =
        shadowLayers(scene, table, forwardLayers, grid, guard, size_);
    layers_ = static_cast<std::uint32_t>(layerTable.size());
    layerBuffer_ = vulkan::createBuffer(ctx, layerTable.size() * sizeof(gpu::ShadowLayerGpu),
                                        vk::BufferUsageFlagBits::eStorageBuffer,
                                        vulkan::MemoryUse::Upload, name + " layers");
    vulkan::uploadBuffer(ctx, layerBuffer_, std::as_bytes(std::span(layerTable)));

    maps_ = vulkan::createImage(ctx,
                                {.format = kShadowFormat,
                                 .extent = {size_, size_},
                                 .layers = layers_,
                                 .usage = vk::ImageUsageFlagBits::eDepthStencilAttachment |
                                          vk::ImageUsageFlagBits::eSampled,
                                 .arrayView = true},
                                name + " maps");
    if (!layered) {
        for (std::uint32_t k = 0; k < layers_; ++k) {
            layerViews_.emplace_back(
                ctx.device(),
                vk::ImageViewCreateInfo({}, *maps_.image, vk::ImageViewType::e2D, kShadowFormat, {},
                                        {vk::ImageAspectFlagBits::eDepth, 0, 1, k, 1}));
            ctx.name(layerViews_.back(), name + " map " + std::to_string(k));
        }
    }
    vk::SamplerCreateInfo samplerInfo;
    samplerInfo.setMagFilter(vk::Filter::eNearest)
        .setMinFilter(vk::Filter::eNearest)
        .setMipmapMode(vk::SamplerMipmapMode::eNearest)
        .setAddressModeU(vk::SamplerAddressMode::eClampToBorder)
        .setAddressModeV(vk::SamplerAddressMode::eClampToBorder)
        .setAddressModeW(vk::SamplerAddressMode::eClampToEdge)
        .setBorderColor(vk::BorderColor::eFloatOpaqueWhite)
        .setCompareEnable(VK_TRUE)
        .setCompareOp(vk::CompareOp::eLessOrEqual)
        .setMaxLod(0.0f);
    sampler_ = vk::raii::Sampler(ctx.device(), samplerInfo);
    ctx.name(sampler_, name + " compare sampler");

    // Sets: the pass reads the layer table; the forward passes read it and the maps.
    const vulkan::DescriptorBinding passBind{
        gpu::kShadowLayersBinding, vk::DescriptorType::eStorageBuffer, passStages(layered)};
    const std::array<vulkan::DescriptorBinding, 2> forwardBinds = {
        vulkan::DescriptorBinding{gpu::kShadowLayersBinding, vk::DescriptorType::eStorageBuffer,
                                  vk::ShaderStageFlagBits::eFragment},
        vulkan::DescriptorBinding{gpu::kShadowMapBinding, vk::DescriptorType::eCombinedImageSampler,
                                  vk::ShaderStageFlagBits::eFragment}};
    passSetLayout_ =
        vulkan::makeDescriptorSetLayout(ctx, std::span(&passBind, 1), name + " pass set layout");
    forwardSetLayout_ =
        vulkan::makeDescriptorSetLayout(ctx, forwardBinds, name + " forward set layout");
    pools_.emplace_back(ctx, std::span(&passBind, 1), 1, name + " pass sets");
    pools_.emplace_back(ctx, forwardBinds, 1, name + " forward sets");
    passSet_ = pools_[0].allocate(ctx, *passSetLayout_, name + " pass set");
    forwardSet_ = pools_[1].allocate(ctx, *forwardSetLayout_, name + " forward set");
    vulkan::DescriptorWriter(passSet_)
        .storageBuffer(gpu::kShadowLayersBinding, layerBuffer_)
        .update(ctx);
    vulkan::DescriptorWriter(forwardSet_)
        .storageBuffer(gpu::kShadowLayersBinding, layerBuffer_)
        .sampledImage(gpu::kShadowMapBinding, maps_, *sampler_)
        .update(ctx);

    const vk::DescriptorSetLayout setLayout = *passSetLayout_;
    const vk::PushConstantRange push(passStages(layered), 0, sizeof(gpu::ShadowPush));
    layout_ = vulkan::makePipelineLayout(ctx, std::span(&setLayout, 1), std::span(&push, 1),
                                         name + " layout");

    const vk::raii::ShaderModule vert = vulkan::makeShaderModule(ctx, "forward/shadow.vert");
    std::optional<vk::raii::ShaderModule> geom;
    if (layered) geom.emplace(vulkan::makeShaderModule(ctx, "forward/shadow.geom"));
    const vk::Bool32 layeredFlag = layered ? VK_TRUE : VK_FALSE;
    const vk::SpecializationMapEntry layeredEntry(gpu::kShadowLayeredSpecId, 0, sizeof(vk::Bool32));
    const vk::SpecializationInfo vertSpec(1, &layeredEntry, sizeof(layeredFlag), &layeredFlag);
    std::vector<vk::PipelineShaderStageCreateInfo> stages = {
        {{}, vk::ShaderStageFlagBits::eVertex, *vert, "main", &vertSpec}};
    if (geom) stages.push_back({{}, vk::ShaderStageFlagBits::eGeometry, **geom, "main"});

    const vk::VertexInputBindingDescription vertexBinding(0, sizeof(scene::RenderVertex),
                                                          vk::VertexInputRate::eVertex);
    const vk::VertexInputAttributeDescription position(0, 0, vk::Format::eR32G32B32Sfloat,
                                                       offsetof(scene::RenderVertex, position));
    const vk::PipelineVertexInputStateCreateInfo vertexInput({}, vertexBinding, position);
    const vk::PipelineInputAssemblyStateCreateInfo inputAssembly(
        {}, vk::PrimitiveTopology::eTriangleList);
    const vk::PipelineViewportStateCreateInfo viewport({}, 1, nullptr, 1, nullptr);
    vk::PipelineRasterizationStateCreateInfo rasterization;
    rasterization.setCullMode(vk::CullModeFlagBits::eNone)
        .setLineWidth(1.0f)
        .setDepthBiasEnable(VK_TRUE)
        .setDepthBiasConstantFactor(kDepthBiasConstant)
        .setDepthBiasSlopeFactor(kDepthBiasSlope);
    const vk::PipelineMultisampleStateCreateInfo multisample({}, vk::SampleCountFlagBits::e1);
    vk::PipelineDepthStencilStateCreateInfo depthStencil;
    depthStencil.setDepthTestEnable(VK_TRUE).setDepthWriteEnable(VK_TRUE).setDepthCompareOp(
        vk::CompareOp::eLessOrEqual);
    const vk::PipelineColorBlendStateCreateInfo blend; // no colour attachments
    const vk::DynamicState dynamic[] = {vk::DynamicState::eViewport, vk::DynamicState::eScissor};
    const vk::PipelineDynamicStateCreateInfo dynamicState({}, dynamic);
    vk::PipelineRenderingCreateInfo rendering; // depth only
    rendering.setDepthAttachmentFormat(kShadowFormat);
    vk::GraphicsPipelineCreateInfo info({}, stages, &vertexInput, &inputAssembly, nullptr,
                                        &viewport, &rasterization, &multisample, &depthStencil,
                                        &blend, &dynamicState, *layout_);
    info.setPNext(&rendering);
    pipeline_ = vk::raii::Pipeline(ctx.device(), ctx.pipelineCache(), info);
    ctx.name(pipeline_, name + " pipeline");
}

void ShadowPass::updateView(const sp::InterleavedTable& table,
                            const std::vector<gpu::ForwardLayerGpu>& forwardLayers) {
    const std::vector<gpu::ShadowLayerGpu> layerTable =
        shadowLayers(*scene_, table, forwardLayers, grid_, guard_, size_);
    if (layerTable.size() != layers_)
        throw RenderError("shadow maps: a new view cannot change the number of maps");
    std::memcpy(layerBuffer_.mapped, layerTable.data(),
                layerTable.size() * sizeof(gpu::ShadowLayerGpu));
}

void ShadowPass::record(const vk::raii::CommandBuffer& cmd) const {
    // The previous frame's fragment reads ended before this submission (frames wait for their
    // fence); the maps are rewritten from scratch.
    vulkan::imageBarrier(
        cmd, maps_,
        {.srcStage = Stage::eFragmentShader,
         .srcAccess = Access::eShaderSampledRead,
         .oldLayout = vk::ImageLayout::eUndefined,
         .dstStage = Stage::eEarlyFragmentTests | Stage::eLateFragmentTests,
         .dstAccess = Access::eDepthStencilAttachmentRead | Access::eDepthStencilAttachmentWrite,
         .newLayout = vk::ImageLayout::eDepthAttachmentOptimal});
    const vk::Rect2D area({0, 0}, {size_, size_});
    const auto pass = [&](vk::ImageView view, std::uint32_t layerCount) {
        const vk::RenderingAttachmentInfo depth(view, vk::ImageLayout::eDepthAttachmentOptimal, {},
                                                {}, {}, vk::AttachmentLoadOp::eClear,
                                                vk::AttachmentStoreOp::eStore,
                                                vk::ClearDepthStencilValue(1.0f, 0));
        vk::RenderingInfo info; // depth only
        info.setRenderArea(area).setLayerCount(layerCount).setPDepthAttachment(&depth);
        cmd.beginRendering(info);
        cmd.setViewport(0, vk::Viewport(0, 0, float(size_), float(size_), 0, 1));
        cmd.setScissor(0, area);
        cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *pipeline_);
        cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *layout_, 0, {passSet_}, {});
        cmd.bindVertexBuffers(0, {*scene_->vertices.buffer}, {vk::DeviceSize{0}});
        cmd.bindIndexBuffer(*scene_->indices.buffer, 0, vk::IndexType::eUint32);
    };
    const auto draws = [&](std::uint32_t layerBase, std::uint32_t layerCount) {
        const gpu::ShadowPush push{layerBase, layerCount, 0, 0};
        cmd.pushConstants<gpu::ShadowPush>(*layout_, passStages(layered_), 0, push);
        for (const scene::DrawRecord& draw : scene_->drawRecords)
            if (draw.indexCount > 0) cmd.drawIndexed(draw.indexCount, 1, draw.firstIndex, 0, 0);
    };
    if (layered_) {
        pass(*maps_.view, layers_);
        for (std::uint32_t base = 0; base < layers_; base += gpu::kForwardMaxLayersPerDraw)
            draws(base, std::min(gpu::kForwardMaxLayersPerDraw, layers_ - base));
        cmd.endRendering();
    } else {
        for (std::uint32_t k = 0; k < layers_; ++k) {
            pass(*layerViews_[k], 1);
            draws(k, 1);
            cmd.endRendering();
        }
    }
    vulkan::imageBarrier(cmd, maps_,
                         {.srcStage = Stage::eEarlyFragmentTests | Stage::eLateFragmentTests,
                          .srcAccess = Access::eDepthStencilAttachmentWrite,
                          .oldLayout = vk::ImageLayout::eDepthAttachmentOptimal,
                          .dstStage = Stage::eFragmentShader,
                          .dstAccess = Access::eShaderSampledRead,
                          .newLayout = vk::ImageLayout::eShaderReadOnlyOptimal});
}

std::uint64_t ShadowPass::primitives() const {
    return std::uint64_t{scene_->triangleCount} * layers_;
}

} // namespace weave::render
