// The mask backend: the triangle setup, then the coverage pass and the shade pass, band by
// band, into the sample buffer and the gather resolve, or resolving in
// the shade pass (see mask_backend.hpp).
#include "weave/render/backends/mask_backend.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include "mask/mask_interop.h"
#include "mask_pipelines.hpp"
#include "weave/render/backends/mask_random_resolve.hpp"
#include "weave/render/gpu_resolve.hpp"
#include "weave/vk/barriers.hpp"
#include "weave/vk/commands.hpp"
#include "weave/vk/context.hpp"
#include "weave/vk/timestamps.hpp"
#include "weave/vk/transfer.hpp"

namespace weave::render {

using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;
using Layout = vk::ImageLayout;

namespace {

// The table, or nothing for the random scheme. The coverage pass needs 64-bit integers and
// 64-bit buffer atomics in fragment shaders, and both passes count with subgroup sums (every
// Vulkan 1.2+ desktop GPU and lavapipe offer all of it).
std::optional<sp::InterleavedTable> requireTable(const vulkan::Context& ctx,
                                                 const RenderSettings& settings) {
    for (const vulkan::Feature needed :
         {vulkan::Feature::ShaderInt64, vulkan::Feature::BufferInt64Atomics,
          vulkan::Feature::FragmentStoresAndAtomics, vulkan::Feature::ComputeSubgroupArithmetic,
          vulkan::Feature::FragmentSubgroupArithmetic})
        if (!ctx.has(needed))
            throw RenderError("backend mask needs " + std::string(vulkan::featureName(needed)) +
                              ", which " + ctx.info().name + " lacks: use --backend grids");
    if (settings.random) return std::nullopt;
    if (!settings.table)
        throw RenderError(
            "backend mask needs an interleaved table (--pattern) or the random pattern");
    if (!settings.table->dims.onlyXY())
        throw RenderError("backend mask serves xy tables only; table " + settings.table->name +
                          " has dims " + settings.table->dims.shortName() +
                          ": use --backend grids");
    return settings.table;
}

// Cell offsets and the samples in mask order, with their lattice point in the pixel.
struct MaskTables {
    std::vector<std::uint32_t> offsets;
    std::vector<gpu::MaskSampleGpu> samples;
};

// The random scheme reads no table: its one 1x1 cell owns spp samples, taken from the hash;
// the samples buffer (declared by the shared layout) holds one unused entry.
MaskTables randomMaskTables(const resolve::RandomPattern& random) {
    return {{0u, static_cast<std::uint32_t>(random.spp)}, {gpu::MaskSampleGpu{0, 0, 0, 0.0f}}};
}

// resolveWith: the shade pass resolves with this filter (the plan's resolveInShade), so each
// sample carries its weight from the gather table, whose lists must then be the masks.
MaskTables buildMaskTables(const sp::InterleavedTable& table,
                           const std::optional<resolve::Filter>& resolveWith) {
    const sp::CellMasks masks = sp::buildCellMasks(table);
    const double k = table.lattice();
    MaskTables tables{masks.offsets, {}};
    for (const std::uint32_t index : masks.indices) {
        const auto& pos = table.samples[index].pos;
        const auto candidate = [&](double p) {
            return static_cast<std::uint32_t>(std::lround((p - std::floor(p)) * k));
        };
        tables.samples.push_back({candidate(pos[0]), candidate(pos[1]), index, 0.0f});
    }
    if (!resolveWith) return tables;
    const resolve::GatherTable gather = resolve::buildGatherTable(table, *resolveWith);
    if (gather.offsets != masks.offsets)
        throw RenderError("backend mask: the gather lists of " + table.name + " with filter " +
                          resolveWith->name() + " are not the masks; cannot resolve in shade");
    for (std::size_t i = 0; i < gather.entries.size(); ++i) {
        const resolve::GatherEntry& e = gather.entries[i];
        if (e.layer != masks.indices[i] || e.pixelDx != 0 || e.pixelDy != 0 || e.texelDx != 0 ||
            e.texelDy != 0)
            throw RenderError("backend mask: the gather list of " + table.name + " with filter " +
                              resolveWith->name() +
                              " reaches beyond its pixel; cannot resolve "
                              "in shade");
        tables.samples[i].weight = e.weight;
    }
    return tables;
}

std::vector<MaskBand> chooseBands(const vulkan::Context& ctx, const FramePlan& plan,
                                  const RenderSettings& settings, std::uint32_t slots,
                                  const MaskBackend::Options& options) {
    if (options.bandBudgetBytes == 0 && options.maxBandDimension == 0 && plan.mask &&
        !plan.mask->bands.empty())
        return plan.mask->bands;
    return planMaskBands(
        settings.width, settings.height,
        options.maxBandDimension ? options.maxBandDimension : ctx.info().limits.maxImageDimension2D,
        options.bandBudgetBytes ? options.bandBudgetBytes : PlanLimits{}.bandMemoryBudget,
        maskCoverageBytesPerPixel(slots));
}

// The whole of `buffer` as a texel buffer of `format` (the shaders' usamplerBuffer).
vk::raii::BufferView texelView(const vulkan::Context& ctx, const vulkan::Buffer& buffer,
                               vk::Format format, std::string_view name) {
    vk::raii::BufferView view(
        ctx.device(), vk::BufferViewCreateInfo({}, *buffer.buffer, format, 0, VK_WHOLE_SIZE));
    ctx.name(view, name);
    return view;
}

// Enough descriptors for both sets, the coverage pass's and the shade pass's (a pool sized
// per set: both, twice).
std::vector<vulkan::DescriptorBinding> poolBindings(const mask::CoveragePipeline& coverage,
                                                    const GpuScene& scene, bool resolve) {
    std::vector<vulkan::DescriptorBinding> bindings = mask::shadeBindings(scene, resolve);
    bindings.insert(bindings.end(), coverage.bindings.begin(), coverage.bindings.end());
    return bindings;
}

// The shade pass's row order of each band (8 pixel rows per row of workgroups).
std::vector<std::uint32_t> shadeRowStrides(const std::vector<MaskBand>& bands) {
    std::vector<std::uint32_t> strides;
    for (const MaskBand& band : bands)
        strides.push_back(
            shadeRowStride(vulkan::groupCount(static_cast<std::uint32_t>(band.height), 8)));
    return strides;
}

} // namespace

struct MaskBackend::Impl {
    const vulkan::Context& ctx;
    const GpuScene& scene;
    RenderSettings settings;
    std::optional<sp::InterleavedTable> table; // or settings.random
    bool resolveInShade;                       // the plan's: no sample buffer, no gather resolve
    bool needsDepth;                           // the plan's: else the last drawn triangle wins
    int lattice;
    std::uint32_t slots;     // coverage slots per pixel: the largest mask
    std::uint32_t tileWidth; // 1x1 for random: sample s of pixel p in layer s, texel p
    std::uint32_t tileHeight;
    std::vector<MaskBand> bands;
    std::vector<std::uint32_t> rowStrides; // each band's shadeRowStride (shade pass order)
    float snap;                            // 2^subPixelPrecisionBits

    vulkan::Image setupTable;                    // setup.comp's planes (maskSetupExtent)
    std::uint32_t setupWidth;                    // triangles per row
    vulkan::Buffer coverage;                     // the largest band's slots (mask_interop.h)
    vk::raii::BufferView coverageView = nullptr; // the shade pass's R32G32_UINT view of it
    vulkan::Buffer coverageSetup;                // setup.comp's coverage set-up (mask_interop.h)
    vk::raii::BufferView coverageSetupView = nullptr; // R32G32B32A32_UINT
    std::optional<vulkan::Image> sampleBuffer;        // unless resolveInShade
    vulkan::Image output;
    std::optional<OutputReadback> readback;
    vulkan::Buffer cells;
    vulkan::Buffer samples;
    vk::raii::BufferView cellsView = nullptr;   // R32_UINT
    vk::raii::BufferView samplesView = nullptr; // R32G32B32A32_UINT
    vulkan::Buffer counters;
    vk::raii::Sampler setupSampler = nullptr;
    mask::CoveragePipeline coveragePipeline;
    vulkan::ComputePipeline setupPipeline;
    vulkan::ComputePipeline shadePipeline;
    vulkan::DescriptorPool pool;
    vk::DescriptorSet coverageSet;
    vk::DescriptorSet shadeSet;
    std::optional<GpuResolve> gatherResolve; // tables
    std::optional<RandomResolve> randomResolve;
    std::optional<vulkan::TimestampQueries> timer;

    Impl(const vulkan::Context& c, const FramePlan& plan, const GpuScene& s,
         const RenderSettings& rs, const Options& options);
    void upload(const MaskTables& tables);
    void writeSets();
    void recordFrame(const vk::raii::CommandBuffer& cmd);
    void recordSetup(const vk::raii::CommandBuffer& cmd);
    void recordBand(const vk::raii::CommandBuffer& cmd, const MaskBand& band,
                    std::uint32_t rowStride);
    // Whether the draw's material has an alpha mask (common/materials.glsl's alphaMasked).
    bool alphaMasked(const scene::DrawRecord& draw) const {
        const gpu::MaterialGpu& m = scene.materialRecords.at(draw.material);
        return m.kind == gpu::kMaterialTexture && m.alphaMode == gpu::kAlphaMask;
    }
};

MaskBackend::Impl::Impl(const vulkan::Context& c, const FramePlan& plan, const GpuScene& s,
                        const RenderSettings& rs, const Options& options)
    : ctx(c), scene(s), settings(rs), table(requireTable(c, rs)),
      resolveInShade(plan.mask && plan.mask->resolveInShade && table), needsDepth(plan.needsDepth),
      lattice(table ? table->lattice() : rs.random->lattice()),
      slots(table ? maskSlots(*table) : static_cast<std::uint32_t>(rs.random->spp)),
      tileWidth(table ? static_cast<std::uint32_t>(table->tileWidth) : 1u),
      tileHeight(table ? static_cast<std::uint32_t>(table->tileHeight) : 1u),
      bands(chooseBands(c, plan, rs, slots, options)), rowStrides(shadeRowStrides(bands)),
      snap(std::ldexp(
          1.0f, static_cast<int>(c.physicalDevice().getProperties().limits.subPixelPrecisionBits))),
      setupWidth(maskSetupExtent(s.triangleCount, c.info().limits.maxImageDimension2D).width),
      coveragePipeline(mask::makeCoveragePipeline(c, s, plan.materials.alphaMask,
                                                  rs.random ? &*rs.random : nullptr)),
      setupPipeline(mask::makeSetupPipeline(c, s, resolveInShade)),
      shadePipeline(mask::makeShadePipeline(c, s,
                                            {.perPixel = rs.shading == ShadingRate::PerPixel,
                                             .random = rs.random ? &*rs.random : nullptr,
                                             .resolve = resolveInShade,
                                             .hdrRobust = rs.filter.hdrRobust})),
      pool(c, poolBindings(coveragePipeline, s, resolveInShade), 2, "mask sets") {
    if (!table)
        randomResolve.emplace(c, *rs.random, rs.filter, rs.width, rs.height);
    else if (!resolveInShade)
        gatherResolve.emplace(c, *table, rs.filter, rs.width, rs.height);
    if (float(lattice) > snap)
        throw RenderError("backend mask: the table's 1/" + std::to_string(lattice) +
                          " px lattice is finer than " + ctx.info().name + "'s 1/" +
                          std::to_string(int(snap)) + " px vertex grid (subPixelPrecisionBits)");
    std::uint64_t bandPixels = 0;
    for (const MaskBand& band : bands)
        bandPixels = std::max<std::uint64_t>(bandPixels, std::uint64_t(band.width) * band.height);
    coverage = vulkan::createBuffer(ctx, bandPixels * maskCoverageBytesPerPixel(slots),
                                    vk::BufferUsageFlagBits::eStorageBuffer |
                                        vk::BufferUsageFlagBits::eUniformTexelBuffer |
                                        vk::BufferUsageFlagBits::eTransferDst,
                                    vulkan::MemoryUse::DeviceLocal, "mask.coverage");
    coverageView = texelView(ctx, coverage, vk::Format::eR32G32Uint, "mask.coverage view");
    coverageSetup = vulkan::createBuffer(
        ctx,
        std::uint64_t{gpu::kMaskCoverageSetupTexels} * std::max<std::size_t>(s.triangleCount, 1) *
            4 * sizeof(std::uint32_t),
        vk::BufferUsageFlagBits::eStorageTexelBuffer | vk::BufferUsageFlagBits::eUniformTexelBuffer,
        vulkan::MemoryUse::DeviceLocal, "mask.coverage setup");
    coverageSetupView =
        texelView(ctx, coverageSetup, vk::Format::eR32G32B32A32Uint, "mask.coverage setup view");
    using Usage = vk::ImageUsageFlagBits;
    setupTable = vulkan::createImage(
        ctx,
        {.format = vk::Format::eR32G32B32A32Sfloat,
         .extent = maskSetupExtent(s.triangleCount, ctx.info().limits.maxImageDimension2D),
         .usage = Usage::eStorage | Usage::eSampled},
        "mask.setup table");
    const auto gridW = (static_cast<std::uint32_t>(rs.width) + tileWidth - 1) / tileWidth;
    const auto gridH = (static_cast<std::uint32_t>(rs.height) + tileHeight - 1) / tileHeight;
    if (!resolveInShade)
        sampleBuffer = vulkan::createImage(
            ctx,
            {.format = vk::Format::eR32G32B32A32Sfloat,
             .extent = {gridW, gridH},
             .layers = static_cast<std::uint32_t>(table ? table->sampleCount() : rs.random->spp),
             .usage = Usage::eStorage | Usage::eTransferSrc,
             .arrayView = true},
            "mask.samples");
    output = vulkan::createImage(
        ctx,
        {.format = vk::Format::eR32G32B32A32Sfloat,
         .extent = {static_cast<std::uint32_t>(rs.width), static_cast<std::uint32_t>(rs.height)},
         .usage = Usage::eStorage | Usage::eTransferSrc},
        "mask.output");
    readback.emplace(ctx, output, "mask.output");
    setupSampler = vk::raii::Sampler(
        ctx.device(),
        vk::SamplerCreateInfo({}, vk::Filter::eNearest, vk::Filter::eNearest,
                              vk::SamplerMipmapMode::eNearest, vk::SamplerAddressMode::eClampToEdge,
                              vk::SamplerAddressMode::eClampToEdge,
                              vk::SamplerAddressMode::eClampToEdge));
    ctx.name(setupSampler, "mask.setup sampler");
    upload(table ? buildMaskTables(*table, resolveInShade ? std::optional(rs.filter) : std::nullopt)
                 : randomMaskTables(*rs.random));
    writeSets();
    if (ctx.has(vulkan::Feature::Timestamps))
        timer.emplace(ctx, static_cast<std::uint32_t>(2 * bands.size() + 2), "mask timer");
}

void MaskBackend::Impl::upload(const MaskTables& tables) {
    using Usage = vk::BufferUsageFlagBits;
    const auto offsetBytes = std::as_bytes(std::span(tables.offsets));
    cells = vulkan::createBuffer(ctx, offsetBytes.size(),
                                 Usage::eUniformTexelBuffer | Usage::eTransferDst,
                                 vulkan::MemoryUse::DeviceLocal, "mask.cells");
    vulkan::uploadBuffer(ctx, cells, offsetBytes);
    cellsView = texelView(ctx, cells, vk::Format::eR32Uint, "mask.cells view");
    const auto sampleBytes = std::as_bytes(std::span(tables.samples));
    samples = vulkan::createBuffer(ctx, sampleBytes.size(),
                                   Usage::eUniformTexelBuffer | Usage::eTransferDst,
                                   vulkan::MemoryUse::DeviceLocal, "mask.samples table");
    vulkan::uploadBuffer(ctx, samples, sampleBytes);
    samplesView = texelView(ctx, samples, vk::Format::eR32G32B32A32Uint, "mask.samples view");
    counters = vulkan::createBuffer(ctx, gpu::kMaskCounterWords * sizeof(std::uint32_t),
                                    Usage::eStorageBuffer | Usage::eTransferDst,
                                    vulkan::MemoryUse::Readback, "mask.counters");
}

void MaskBackend::Impl::writeSets() {
    coverageSet = pool.allocate(ctx, *coveragePipeline.setLayout, "mask.coverage set");
    writeSceneDescriptors(ctx, coverageSet, scene);
    vulkan::DescriptorWriter(coverageSet)
        .storageBuffer(gpu::kMaskCoverageBinding, coverage)
        .uniformTexelBuffer(gpu::kMaskCellsBinding, *cellsView)
        .uniformTexelBuffer(gpu::kMaskSamplesBinding, *samplesView)
        .storageBuffer(gpu::kMaskCountersBinding, counters)
        .uniformTexelBuffer(gpu::kMaskCoverageSetupBinding, *coverageSetupView)
        .update(ctx);

    shadeSet = pool.allocate(ctx, *shadePipeline.setLayout, "mask.shade set");
    writeSceneDescriptors(ctx, shadeSet, scene);
    vulkan::DescriptorWriter writer(shadeSet);
    if (sampleBuffer)
        writer.storageImage(gpu::kMaskSampleBufferBinding, *sampleBuffer);
    else
        writer.storageImage(gpu::kMaskOutputBinding, output);
    writer.uniformTexelBuffer(gpu::kMaskCoverageBinding, *coverageView)
        .uniformTexelBuffer(gpu::kMaskCellsBinding, *cellsView)
        .uniformTexelBuffer(gpu::kMaskSamplesBinding, *samplesView)
        .storageBuffer(gpu::kMaskCountersBinding, counters)
        .storageImage(gpu::kMaskSetupStoreBinding, setupTable)
        .sampledImage(gpu::kMaskSetupBinding, setupTable, *setupSampler, Layout::eGeneral)
        .storageTexelBuffer(gpu::kMaskCoverageSetupBinding, *coverageSetupView)
        .update(ctx);
}

// Every triangle's planes and coverage set-up for this frame's view; the bands' coverage and
// shade passes read them.
void MaskBackend::Impl::recordSetup(const vk::raii::CommandBuffer& cmd) {
    // The last frame's coverage passes read the set-up, its shade passes the table: wait for
    // them, then discard both.
    vulkan::bufferBarrier(cmd, coverageSetup,
                          {.srcStage = Stage::eVertexShader | Stage::eFragmentShader,
                           .srcAccess = {},
                           .dstStage = Stage::eComputeShader,
                           .dstAccess = Access::eShaderStorageWrite});
    vulkan::imageBarrier(cmd, setupTable,
                         {.srcStage = Stage::eComputeShader,
                          .srcAccess = {},
                          .oldLayout = Layout::eUndefined,
                          .dstStage = Stage::eComputeShader,
                          .dstAccess = Access::eShaderStorageWrite,
                          .newLayout = Layout::eGeneral});
    if (scene.triangleCount > 0) {
        setupPipeline.bind(cmd, shadeSet);
        setupPipeline.push(
            cmd, gpu::MaskSetupPush{scene.matrices.viewProjF(),
                                    {scene.triangleCount,
                                     static_cast<std::uint32_t>(scene.drawRecords.size()),
                                     setupWidth, 0u},
                                    {float(settings.width), float(settings.height), snap, 0.0f}});
        cmd.dispatch(vulkan::groupCount(scene.triangleCount, gpu::kMaskSetupGroupSize), 1, 1);
    }
    vulkan::imageBarrier(cmd, setupTable,
                         {.srcStage = Stage::eComputeShader,
                          .srcAccess = Access::eShaderStorageWrite,
                          .oldLayout = Layout::eGeneral,
                          .dstStage = Stage::eComputeShader,
                          .dstAccess = Access::eShaderSampledRead,
                          .newLayout = Layout::eGeneral});
    vulkan::bufferBarrier(cmd, coverageSetup,
                          {.srcStage = Stage::eComputeShader,
                           .srcAccess = Access::eShaderStorageWrite,
                           .dstStage = Stage::eVertexShader | Stage::eFragmentShader,
                           .dstAccess = Access::eShaderSampledRead});
}

void MaskBackend::Impl::recordBand(const vk::raii::CommandBuffer& cmd, const MaskBand& band,
                                   std::uint32_t rowStride) {
    // The previous band's (or frame's) shade pass read the slots: wait for it, then clear
    // them to "no triangle" (all ones).
    vulkan::bufferBarrier(cmd, coverage,
                          {.srcStage = Stage::eComputeShader,
                           .srcAccess = Access::eShaderStorageRead,
                           .dstStage = Stage::eTransfer,
                           .dstAccess = Access::eTransferWrite});
    cmd.fillBuffer(*coverage.buffer, 0, VK_WHOLE_SIZE, 0xffffffffu);
    vulkan::bufferBarrier(cmd, coverage,
                          {.srcStage = Stage::eTransfer,
                           .srcAccess = Access::eTransferWrite,
                           .dstStage = Stage::eFragmentShader,
                           .dstAccess = Access::eShaderStorageRead | Access::eShaderStorageWrite});
    if (timer) timer->write(cmd, Stage::eAllCommands);

    // No attachments: the fragments only test samples and write the coverage slots. The
    // viewport is the screen for every band (the band is the render area and scissor), so
    // every band sees the same snapped triangles.
    const vk::Rect2D area({band.x, band.y}, {static_cast<std::uint32_t>(band.width),
                                             static_cast<std::uint32_t>(band.height)});
    cmd.beginRendering(vk::RenderingInfo({}, area, 1, 0, {}, nullptr));
    cmd.setViewport(0, vk::Viewport(0, 0, float(settings.width), float(settings.height), 0, 1));
    cmd.setScissor(0, area);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *coveragePipeline.layout, 0,
                           coverageSet, {});
    gpu::MaskCoveragePush push{};
    push.screen = {float(settings.width), float(settings.height), snap, float(lattice)};
    push.band = {static_cast<std::uint32_t>(band.x), static_cast<std::uint32_t>(band.y),
                 static_cast<std::uint32_t>(band.width), slots};
    // The draws without an alpha mask, then (in their own pipeline, which samples textures)
    // those with one: the atomic min's keys make the order of draws irrelevant.
    for (const bool alpha : {false, true}) {
        if (alpha && !*coveragePipeline.alphaPipeline) break;
        cmd.bindPipeline(vk::PipelineBindPoint::eGraphics,
                         alpha ? *coveragePipeline.alphaPipeline : *coveragePipeline.pipeline);
        for (const scene::DrawRecord& draw : scene.drawRecords) {
            if (draw.indexCount == 0 ||
                (*coveragePipeline.alphaPipeline && alphaMasked(draw) != alpha))
                continue;
            push.draw = {draw.material, static_cast<std::uint32_t>(cullModeOf(draw)),
                         needsDepth ? 1u : 0u, tileWidth | (tileHeight << 16u)};
            cmd.pushConstants<gpu::MaskCoveragePush>(
                *coveragePipeline.layout,
                vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eFragment, 0, push);
            // The draw's triangles' polygons, kMaskCoverageVertices each (coverage.vert).
            cmd.draw(draw.indexCount / 3 * gpu::kMaskCoverageVertices, 1,
                     draw.firstIndex / 3 * gpu::kMaskCoverageVertices, 0);
        }
    }
    cmd.endRendering();
    if (timer) timer->write(cmd, Stage::eAllCommands);

    vulkan::bufferBarrier(cmd, coverage,
                          {.srcStage = Stage::eFragmentShader,
                           .srcAccess = Access::eShaderStorageWrite,
                           .dstStage = Stage::eComputeShader,
                           .dstAccess = Access::eShaderStorageRead});
    shadePipeline.bind(cmd, shadeSet);
    const std::uint32_t groupsX = vulkan::groupCount(static_cast<std::uint32_t>(band.width), 8);
    const std::uint32_t groupsY = vulkan::groupCount(static_cast<std::uint32_t>(band.height), 8);
    gpu::MaskShadePush shade{};
    shade.slots = {slots, 0u, 0u, 0u};
    shade.order = {rowStride, 0u, 0u, 0u};
    shade.background = glm::vec4(scene.background, 1.0f);
    shade.screen = {float(settings.width), float(settings.height), float(lattice),
                    float(1.0 / lattice)};
    shade.band = {static_cast<std::uint32_t>(band.x), static_cast<std::uint32_t>(band.y),
                  static_cast<std::uint32_t>(band.width), static_cast<std::uint32_t>(band.height)};
    shade.tile = {tileWidth, tileHeight, setupWidth,
                  settings.shadingCost == ShadingCost::Expensive ? kExpensiveShadingIterations
                                                                 : 0u};
    shadePipeline.push(cmd, shade);
    cmd.dispatch(groupsX, groupsY, 1);
}

void MaskBackend::Impl::recordFrame(const vk::raii::CommandBuffer& cmd) {
    if (timer) {
        timer->reset(cmd);
        timer->write(cmd, Stage::eTopOfPipe);
    }
    cmd.fillBuffer(*counters.buffer, 0, VK_WHOLE_SIZE, 0);
    vulkan::bufferBarrier(cmd, counters,
                          {.srcStage = Stage::eTransfer,
                           .srcAccess = Access::eTransferWrite,
                           .dstStage = Stage::eFragmentShader | Stage::eComputeShader,
                           .dstAccess = Access::eShaderStorageRead | Access::eShaderStorageWrite});
    // The last frame's resolve read the sample buffer (or its readback the output, which the
    // shade passes write when they resolve): wait for it, then discard it.
    vulkan::imageBarrier(cmd, sampleBuffer ? *sampleBuffer : output,
                         {.srcStage = Stage::eComputeShader | Stage::eCopy,
                          .srcAccess = {},
                          .oldLayout = Layout::eUndefined,
                          .dstStage = Stage::eComputeShader,
                          .dstAccess = Access::eShaderStorageWrite,
                          .newLayout = Layout::eGeneral});
    recordSetup(cmd);
    for (std::size_t i = 0; i < bands.size(); ++i) {
        if (i > 0) // bands write disjoint texels of the sample buffer; order them anyway
            vulkan::memoryBarrier(
                cmd, {.srcStage = Stage::eComputeShader,
                      .srcAccess = Access::eShaderStorageWrite | Access::eShaderStorageRead,
                      .dstStage = Stage::eComputeShader,
                      .dstAccess = Access::eShaderStorageWrite | Access::eShaderStorageRead});
        recordBand(cmd, bands[i], rowStrides[i]);
    }
    if (sampleBuffer)
        vulkan::imageBarrier(cmd, *sampleBuffer,
                             {.srcStage = Stage::eComputeShader,
                              .srcAccess = Access::eShaderStorageWrite,
                              .oldLayout = Layout::eGeneral,
                              .dstStage = Stage::eComputeShader,
                              .dstAccess = Access::eShaderStorageRead,
                              .newLayout = Layout::eGeneral});
    vulkan::bufferBarrier(cmd, counters,
                          {.srcStage = Stage::eFragmentShader | Stage::eComputeShader,
                           .srcAccess = Access::eShaderStorageWrite,
                           .dstStage = Stage::eHost,
                           .dstAccess = Access::eHostRead});
    if (gatherResolve)
        gatherResolve->record(cmd, *sampleBuffer, output);
    else if (randomResolve)
        randomResolve->record(cmd, *sampleBuffer, output);
    if (timer) timer->write(cmd, Stage::eAllCommands);
    readback->record(cmd, Layout::eGeneral);
}

MaskBackend::MaskBackend(const vulkan::Context& ctx, const FramePlan& plan, const GpuScene& scene,
                         const RenderSettings& settings)
    : MaskBackend(ctx, plan, scene, settings, Options{}) {}

MaskBackend::MaskBackend(const vulkan::Context& ctx, const FramePlan& plan, const GpuScene& scene,
                         const RenderSettings& settings, const Options& options)
    : impl_(std::make_unique<Impl>(ctx, plan, scene, settings, options)) {}

MaskBackend::~MaskBackend() = default;

FrameResult MaskBackend::renderFrame() {
    Impl& m = *impl_;
    vulkan::submitAndWait(m.ctx, "mask frame",
                          [&](const vk::raii::CommandBuffer& cmd) { m.recordFrame(cmd); });
    FrameResult result;
    result.image = m.readback->read();
    if (m.timer) {
        const std::vector<double> ms = m.timer->readMilliseconds();
        for (std::size_t i = 0; i < m.bands.size(); ++i)
            result.timings.rasterMs += ms[2 + 2 * i] - ms[1 + 2 * i];
        result.timings.totalMs = ms.back();
        result.timings.resolveMs = result.timings.totalMs - result.timings.rasterMs;
    }
    result.cost.primitives = m.scene.triangleCount;
    const std::vector<std::uint32_t> maskCounters =
        vulkan::fromBytes<std::uint32_t>(m.counters.bytes());
    // Every coverage fragment tests its pixel's whole mask (words 4 and 5: one uint64).
    result.cost.candidatesTested =
        std::uint64_t(maskCounters[4]) | (std::uint64_t(maskCounters[5]) << 32);
    result.cost.samplesShaded = maskCounters[0];
    if (m.resolveInShade) {
        // The samples stay in the shade pass; it reads the masks with their weights and
        // writes the image.
        result.cost.resolveBytesRead = m.cells.size + m.samples.size;
        result.cost.resolveBytesWritten =
            std::uint64_t(m.settings.width) * std::uint64_t(m.settings.height) * 4 * sizeof(float);
        result.nanSamples = maskCounters[1];
        result.emptyPixels = maskCounters[2];
        return result;
    }
    result.cost.resolveBytesRead =
        m.gatherResolve ? m.gatherResolve->bytesRead() : m.randomResolve->bytesRead();
    result.cost.resolveBytesWritten =
        m.gatherResolve ? m.gatherResolve->bytesWritten() : m.randomResolve->bytesWritten();
    const ResolveCounters counters =
        m.gatherResolve ? m.gatherResolve->readCounters() : m.randomResolve->readCounters();
    result.nanSamples = counters.nanSamples;
    result.emptyPixels = counters.emptyPixels;
    return result;
}

resolve::SampleBuffer MaskBackend::downloadSampleBuffer() const {
    const Impl& m = *impl_;
    if (!m.sampleBuffer)
        throw RenderError("backend mask: this frame resolved in the shade pass and kept no "
                          "sample buffer (MaskResolve::SampleBuffer keeps one)");
    resolve::SampleBuffer buffer =
        m.table
            ? resolve::SampleBuffer::zeros(*m.table, m.settings.width, m.settings.height)
            : resolve::randomSampleBuffer(*m.settings.random, m.settings.width, m.settings.height);
    buffer.rgba =
        vulkan::fromBytes<float>(vulkan::downloadImage(m.ctx, *m.sampleBuffer, Layout::eGeneral));
    return buffer;
}

void MaskBackend::setTable(const sp::InterleavedTable& next) {
    Impl& m = *impl_;
    if (!m.table)
        throw RenderError("backend mask: the random scheme has no table to replace with " +
                          next.name);
    const sp::InterleavedTable& current = *m.table;
    const auto refuse = [&](const std::string& what) {
        throw RenderError("backend mask: cannot replace table " + current.name + " by " +
                          next.name + " in place: " + what);
    };
    if (next.tileWidth != current.tileWidth || next.tileHeight != current.tileHeight)
        refuse("its tile differs");
    if (next.subPixelBits != current.subPixelBits) refuse("its sub-pixel bits differ");
    if (!(next.dims == current.dims)) refuse("its dims differ");
    sp::validate(next, next.name);
    const MaskTables tables =
        buildMaskTables(next, m.resolveInShade ? std::optional(m.settings.filter) : std::nullopt);
    if (tables.offsets != sp::buildCellMasks(current).offsets)
        refuse("its cells' sample counts differ");
    if (!m.resolveInShade) // the gather lists' weights follow the positions
        m.gatherResolve.emplace(m.ctx, next, m.settings.filter, m.settings.width,
                                m.settings.height);
    vulkan::uploadBuffer(m.ctx, m.samples, std::as_bytes(std::span(tables.samples)));
    m.table = next;
    m.settings.table = next;
}

const std::vector<MaskBand>& MaskBackend::bands() const {
    return impl_->bands;
}

std::unique_ptr<Backend> makeMaskBackend(const vulkan::Context& ctx, const FramePlan& plan,
                                         const GpuScene& scene, const RenderSettings& settings) {
    return std::make_unique<MaskBackend>(ctx, plan, scene, settings);
}

} // namespace weave::render
