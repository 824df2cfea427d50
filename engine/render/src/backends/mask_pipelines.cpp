// The mask backend's coverage (graphics), setup and shade (compute) pipelines.
#include "mask_pipelines.hpp"

#include <algorithm>
#include <array>
#include <string>

#include "mask/mask_interop.h"
#include "weave/vk/context.hpp"

namespace weave::render::mask {

namespace {

// Specialization constants: the scene's real texture slots (slotCount), one pass-own bool, and for
// the shade pass of the random scheme its pattern (mask_interop.h's ids), and whatever add()
// appends. 32-bit values each.
struct Specialization {
    std::vector<vk::SpecializationMapEntry> entries;
    std::vector<std::uint32_t> values;
    vk::SpecializationInfo info;

    Specialization(const GpuScene& scene, std::uint32_t boolId, bool value,
                   const resolve::RandomPattern* random = nullptr) {
        add(gpu::kSceneTextureCountSpecId, std::max(1u, scene.slotCount()));
        add(boolId, value ? 1u : 0u);
        if (random) {
            add(gpu::kMaskRandomSpecId, 1u);
            add(gpu::kMaskRandomSppSpecId, static_cast<std::uint32_t>(random->spp));
            add(gpu::kMaskRandomStrataXSpecId, static_cast<std::uint32_t>(random->strataX));
            add(gpu::kMaskRandomStrataYSpecId, static_cast<std::uint32_t>(random->strataY));
            add(gpu::kMaskRandomSeedSpecId, random->seed);
        }
    }
    Specialization(const Specialization&) = delete; // info points into the vectors

    void add(std::uint32_t id, std::uint32_t value) {
        entries.emplace_back(id, static_cast<std::uint32_t>(values.size() * sizeof(std::uint32_t)),
                             sizeof(std::uint32_t));
        values.push_back(value);
        info = vk::SpecializationInfo(static_cast<std::uint32_t>(entries.size()), entries.data(),
                                      values.size() * sizeof(std::uint32_t), values.data());
    }
};

// Whether any material of the scene reads the vertex colour (vertex-colour and texture
// materials, common/materials.glsl) or the normal (Lambert lighting): the shade pass fetches
// those planes only then (mask_interop.h).
bool readsVertexColour(const GpuScene& scene) {
    return std::any_of(
        scene.materialRecords.begin(), scene.materialRecords.end(), [](const gpu::MaterialGpu& m) {
            return m.kind == gpu::kMaterialVertexColor || m.kind == gpu::kMaterialTexture;
        });
}

// The material kinds the scene has, bit k for kind k (kSceneMaterialKindsSpecId).
std::uint32_t materialKinds(const GpuScene& scene) {
    std::uint32_t kinds = 0;
    for (const gpu::MaterialGpu& m : scene.materialRecords) kinds |= 1u << m.kind;
    return kinds;
}

bool readsNormal(const GpuScene& scene) {
    return std::any_of(
        scene.materialRecords.begin(), scene.materialRecords.end(),
        [](const gpu::MaterialGpu& m) { return m.lighting == gpu::kLightingLambert; });
}

// One coverage pipeline: with `alphaTest` its fragment stage evaluates alpha masks.
vk::raii::Pipeline makeCoverageVariant(const vulkan::Context& ctx, const GpuScene& scene,
                                       vk::PipelineLayout layout, bool alphaTest,
                                       const resolve::RandomPattern* random) {
    using Stage = vk::ShaderStageFlagBits;
    const vk::raii::ShaderModule vert = vulkan::makeShaderModule(ctx, "mask/coverage.vert");
    const char* fragName = !alphaTest                 ? "mask/coverage.frag"
                           : scene.textureCount() > 0 ? "mask/coverage_alpha_textured.frag"
                                                      : "mask/coverage_alpha.frag";
    const vk::raii::ShaderModule frag = vulkan::makeShaderModule(ctx, fragName);
    const Specialization specialization(scene, gpu::kMaskAlphaTestSpecId, alphaTest, random);
    const vk::PipelineShaderStageCreateInfo stages[] = {
        {{}, Stage::eVertex, *vert, "main"},
        {{}, Stage::eFragment, *frag, "main", &specialization.info}};
    const vk::PipelineVertexInputStateCreateInfo vertexInput; // vertex pulling
    const vk::PipelineInputAssemblyStateCreateInfo inputAssembly(
        {}, vk::PrimitiveTopology::eTriangleList);
    const vk::PipelineViewportStateCreateInfo viewport({}, 1, nullptr, 1, nullptr);
    // The vertex stage culls (the draw's mode in the push constants) and places conservative
    // polygons of either winding: the rasteriser culls nothing.
    vk::PipelineRasterizationStateCreateInfo rasterization;
    rasterization.setCullMode(vk::CullModeFlagBits::eNone).setLineWidth(1.0f);
    const vk::PipelineMultisampleStateCreateInfo multisample; // one fragment per pixel
    const vk::PipelineDepthStencilStateCreateInfo depthState; // depth is the atomic min's
    const vk::PipelineColorBlendStateCreateInfo blend;        // no attachments
    const vk::DynamicState dynamic[] = {vk::DynamicState::eViewport, vk::DynamicState::eScissor};
    const vk::PipelineDynamicStateCreateInfo dynamicState({}, dynamic);
    const vk::PipelineRenderingCreateInfo rendering;

    vk::GraphicsPipelineCreateInfo info({}, stages, &vertexInput, &inputAssembly, nullptr,
                                        &viewport, &rasterization, &multisample, &depthState,
                                        &blend, &dynamicState, layout);
    info.setPNext(&rendering);
    vk::raii::Pipeline pipeline(ctx.device(), ctx.pipelineCache(), info);
    ctx.name(pipeline, alphaTest ? "mask.coverage (alpha test)" : "mask.coverage");
    return pipeline;
}

} // namespace

CoveragePipeline makeCoveragePipeline(const vulkan::Context& ctx, const GpuScene& scene,
                                      bool alphaTest, const resolve::RandomPattern* random) {
    using Stage = vk::ShaderStageFlagBits;
    using Type = vk::DescriptorType;
    CoveragePipeline result;
    result.bindings = sceneBindings(Stage::eVertex | Stage::eFragment, scene.textureCount());
    result.bindings.push_back({gpu::kMaskCoverageBinding, Type::eStorageBuffer, Stage::eFragment});
    result.bindings.push_back(
        {gpu::kMaskCellsBinding, Type::eUniformTexelBuffer, Stage::eFragment});
    result.bindings.push_back(
        {gpu::kMaskSamplesBinding, Type::eUniformTexelBuffer, Stage::eFragment});
    result.bindings.push_back({gpu::kMaskCountersBinding, Type::eStorageBuffer, Stage::eFragment});
    result.bindings.push_back({gpu::kMaskCoverageSetupBinding, Type::eUniformTexelBuffer,
                               Stage::eVertex | Stage::eFragment});
    result.setLayout = vulkan::makeDescriptorSetLayout(ctx, result.bindings, "mask.coverage set");
    const vk::PushConstantRange push(Stage::eVertex | Stage::eFragment, 0,
                                     sizeof(gpu::MaskCoveragePush));
    const vk::DescriptorSetLayout setLayouts[] = {*result.setLayout};
    result.layout = vulkan::makePipelineLayout(ctx, setLayouts, {&push, 1}, "mask.coverage layout");

    result.pipeline = makeCoverageVariant(ctx, scene, *result.layout, false, random);
    if (alphaTest)
        result.alphaPipeline = makeCoverageVariant(ctx, scene, *result.layout, true, random);
    return result;
}

std::vector<vulkan::DescriptorBinding> shadeBindings(const GpuScene& scene, bool resolve) {
    using Type = vk::DescriptorType;
    std::vector<vulkan::DescriptorBinding> bindings =
        sceneBindings(vk::ShaderStageFlagBits::eCompute, scene.textureCount());
    bindings.push_back({gpu::kMaskCoverageBinding, Type::eUniformTexelBuffer});
    bindings.push_back(
        {resolve ? gpu::kMaskOutputBinding : gpu::kMaskSampleBufferBinding, Type::eStorageImage});
    bindings.push_back({gpu::kMaskCellsBinding, Type::eUniformTexelBuffer});
    bindings.push_back({gpu::kMaskSamplesBinding, Type::eUniformTexelBuffer});
    bindings.push_back({gpu::kMaskCountersBinding, Type::eStorageBuffer});
    bindings.push_back({gpu::kMaskSetupStoreBinding, Type::eStorageImage});
    bindings.push_back({gpu::kMaskSetupBinding, Type::eCombinedImageSampler});
    bindings.push_back({gpu::kMaskCoverageSetupBinding, Type::eStorageTexelBuffer});
    return bindings;
}

vulkan::ComputePipeline makeShadePipeline(const vulkan::Context& ctx, const GpuScene& scene,
                                          const ShadeVariant& variant) {
    Specialization specialization(scene, gpu::kMaskPerPixelSpecId, variant.perPixel,
                                  variant.random);
    specialization.add(gpu::kMaskHdrRobustSpecId, variant.hdrRobust ? 1u : 0u);
    specialization.add(gpu::kMaskColourSpecId, readsVertexColour(scene) ? 1u : 0u);
    specialization.add(gpu::kMaskNormalSpecId, readsNormal(scene) ? 1u : 0u);
    specialization.add(gpu::kSceneMaterialKindsSpecId, materialKinds(scene));
    const bool textured = scene.textureCount() > 0;
    const char* shader =
        variant.resolve
            ? (textured ? "mask/shade_resolve_textured.comp" : "mask/shade_resolve.comp")
            : (textured ? "mask/shade_textured.comp" : "mask/shade.comp");
    return vulkan::makeComputePipeline(
        ctx,
        {.shader = shader,
         .bindings = shadeBindings(scene, variant.resolve),
         .pushConstantSize = sizeof(gpu::MaskShadePush),
         .specialization = &specialization.info},
        std::string(variant.perPixel ? "mask.shade (per pixel" : "mask.shade (per sample") +
            (variant.random ? ", random" : "") + (variant.resolve ? ", resolving)" : ")"));
}

vulkan::ComputePipeline makeSetupPipeline(const vulkan::Context& ctx, const GpuScene& scene,
                                          bool resolve) {
    const Specialization specialization(scene, gpu::kMaskPerPixelSpecId, false);
    return vulkan::makeComputePipeline(ctx,
                                       {.shader = "mask/setup.comp",
                                        .bindings = shadeBindings(scene, resolve),
                                        .pushConstantSize = sizeof(gpu::MaskSetupPush),
                                        .specialization = &specialization.info},
                                       "mask.setup");
}

} // namespace weave::render::mask
