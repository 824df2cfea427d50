// grids and multipass: see forward_grids.hpp.
#include <algorithm>
#include <functional>
#include <string>

#include "weave/render/backends/forward_backends.hpp"
#include "weave/render/backends/forward_grids.hpp"
#include "weave/scene/animation.hpp"
#include "weave/scene/motion.hpp"
#include "weave/scene/render_geometry.hpp"
#include "weave/vk/barriers.hpp"
#include "weave/vk/commands.hpp"
#include "weave/vk/context.hpp"
#include "weave/vk/transfer.hpp"

namespace weave::render {

namespace {

using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;

bool planHas(const FramePlan& plan, const char* dim) {
    return std::find(plan.dims.begin(), plan.dims.end(), dim) != plan.dims.end();
}

// The camera of sample k: the pinhole's matrices, or (plan with a lens dimension) those of
// its lens point, the accumulation-buffer lens shear that keeps the focal plane fixed.
scene::CameraMatrices sampleCamera(const GpuScene& scene, const FramePlan& plan,
                                   const sp::Sample& sample) {
    if (!planHas(plan, "lens")) return scene.matrices;
    return scene::cameraMatrices(scene.camera, plan.width, plan.height,
                                 scene::lensSampleToDisk({sample.lens[0], sample.lens[1]}));
}

// Layer k of grid k; with `motion` (world-space motion from shutter open to a scene time),
// the draw's vertices (uploaded at the shutter-open pose) are first carried to their pose at
// sample k's moment, in camera-relative coordinates.
std::vector<gpu::ForwardLayerGpu> gridLayers(const sp::InterleavedTable& table,
                                             const GpuScene& scene, const FramePlan& plan,
                                             glm::uvec2 guard,
                                             const std::function<glm::dmat4(double)>& motion = {}) {
    const glm::dvec3 origin = scene.matrices.origin;
    std::vector<gpu::ForwardLayerGpu> layers;
    layers.reserve(table.sampleCount());
    for (const sp::Sample& sample : table.samples) {
        scene::CameraMatrices camera = sampleCamera(scene, plan, sample);
        glm::dmat3 normalMotion(1.0);
        if (motion) {
            glm::dmat4 toOrigin(1.0), fromOrigin(1.0);
            toOrigin[3] = glm::dvec4(-origin, 1.0);
            fromOrigin[3] = glm::dvec4(origin, 1.0);
            const glm::dmat4 moved = motion(scene::shutterTime(scene.shutter, sample.t));
            camera.viewProj = camera.viewProj * toOrigin * moved * fromOrigin;
            normalMotion = glm::transpose(glm::inverse(glm::dmat3(moved)));
        }
        layers.push_back(forwardLayer(camera, plan.width, plan.height,
                                      {sample.pos[0], sample.pos[1]},
                                      {double(table.tileWidth), double(table.tileHeight)},
                                      {plan.gridWidth, plan.gridHeight}, guard));
        layers.back().normalFromWorld = glm::mat4(glm::mat3(normalMotion));
    }
    return layers;
}

// The skinned draw d's vertices posed at every sample's moment (desc.posedVertices, one copy
// per layer, as ForwardPipelineDesc lays them out).
void addPosedCopies(ForwardPipelineDesc& desc, const sp::InterleavedTable& table,
                    const GpuScene& scene, std::size_t d) {
    if (desc.posedFirst.empty())
        desc.posedFirst.assign(scene.drawRecords.size(), ForwardPipelineDesc::kNotPosed);
    desc.posedFirst[d] = std::uint32_t(desc.posedVertices.size());
    for (const sp::Sample& sample : table.samples)
        scene::appendObjectVertices(*scene.animation, scene.drawRecords[d].object,
                                    scene::shutterTime(scene.shutter, sample.t),
                                    scene.matrices.origin, desc.posedVertices);
}

// The moving draws' layer tables (plan with a time dimension): desc.drawTable and
// desc.movingLayers for rigid motion (ObjectMotion, animated glTF nodes), posed vertex
// copies for skinned glTF objects whose joints move; static draws keep the shared table,
// exactly as without motion.
//
// Skinning is done on the CPU, one posed copy of the draw's vertices per layer, drawn one
// layer per draw: no vertex attribute or shader changes (static scenes are untouched), the
// rasteriser sees the same triangles as with the geometry shader's replication, and posing
// a glTF character is cheap next to the frame (the Fox, 1728 vertices and 24 joints, for 64
// layers: ~2.3 ms of CPU once per backend, measured here).
void addMotion(ForwardPipelineDesc& desc, const sp::InterleavedTable& table, const GpuScene& scene,
               const FramePlan& plan, glm::uvec2 guard) {
    if (!planHas(plan, "t")) return;
    desc.drawTable.assign(scene.drawRecords.size(), 0u);
    std::uint32_t moving = 0;
    const double open = scene.shutter.open;
    for (std::size_t d = 0; d < scene.drawRecords.size(); ++d) {
        std::function<glm::dmat4(double)> motion;
        if (scene.drawMotion[d].moves()) {
            motion = [&, d](double time) {
                return scene::motionBetween(scene.drawMotion[d], open, time);
            };
        } else if (scene.animation) {
            const scene::Object& object = scene.animation->objects[scene.drawRecords[d].object];
            if (!scene::objectMoves(*scene.animation, object)) continue;
            if (object.skin >= 0) {
                addPosedCopies(desc, table, scene, d);
                continue;
            }
            motion = [&](double time) {
                return scene::objectMotionBetween(*scene.animation, object, open, time);
            };
        } else {
            continue;
        }
        desc.drawTable[d] = ++moving;
        const auto layers = gridLayers(table, scene, plan, guard, motion);
        desc.movingLayers.insert(desc.movingLayers.end(), layers.begin(), layers.end());
    }
}

vk::ClearValue backgroundClear(const GpuScene& scene) {
    return vk::ClearColorValue(
        std::array<float, 4>{scene.background.r, scene.background.g, scene.background.b, 1.0f});
}

const sp::InterleavedTable& requireTable(const RenderSettings& settings, bool multipass) {
    if (!settings.table)
        throw RenderError(std::string(multipass ? "multipass" : "grids") +
                          ": the backend needs an interleaved table (--pattern)");
    return *settings.table;
}

} // namespace

GridsBackend::GridsBackend(const vulkan::Context& ctx, const FramePlan& plan, const GpuScene& scene,
                           const RenderSettings& settings, bool multipass)
    : ctx_(ctx), plan_(plan), scene_(scene), table_(requireTable(settings, multipass)),
      multipass_(multipass) {
    const std::string name = multipass ? "multipass" : "grids";
    const sp::InterleavedTable& table = table_;
    layers_ = static_cast<std::uint32_t>(table.sampleCount());
    gridWidth_ = plan.gridWidth;
    gridHeight_ = plan.gridHeight;
    if (plan.layers != layers_ || gridWidth_ == 0 || gridHeight_ == 0)
        throw RenderError(name + ": the frame plan does not match table " + table.name);
    if (!multipass && layers_ > ctx.info().limits.maxFramebufferLayers)
        throw RenderError(name + ": " + std::to_string(layers_) + " layers pass the device's " +
                          "maxFramebufferLayers " +
                          std::to_string(ctx.info().limits.maxFramebufferLayers) +
                          ": use --backend multipass");

    samples_ = vulkan::createImage(ctx,
                                   {.format = vk::Format::eR32G32B32A32Sfloat,
                                    .extent = {gridWidth_, gridHeight_},
                                    .layers = layers_,
                                    .usage = vk::ImageUsageFlagBits::eColorAttachment |
                                             vk::ImageUsageFlagBits::eStorage |
                                             vk::ImageUsageFlagBits::eTransferSrc,
                                    .arrayView = true},
                                   name + " sample buffer");
    if (plan.needsDepth)
        depth_.emplace(
            vulkan::createImage(ctx,
                                {.format = kForwardDepthFormat,
                                 .extent = {gridWidth_, gridHeight_},
                                 .layers = multipass ? 1u : layers_,
                                 .usage = vk::ImageUsageFlagBits::eDepthStencilAttachment,
                                 .arrayView = !multipass},
                                name + " depth"));
    if (multipass) {
        for (std::uint32_t k = 0; k < layers_; ++k) {
            layerViews_.emplace_back(
                ctx.device(), vk::ImageViewCreateInfo(
                                  {}, *samples_.image, vk::ImageViewType::e2D, samples_.format, {},
                                  {vk::ImageAspectFlagBits::eColor, 0, 1, k, 1}));
            ctx.name(layerViews_.back(), name + " layer " + std::to_string(k));
        }
    }
    // Guard band: every grid is clipped at a viewport well outside it (forwardLayer), not at
    // its own sub-pixel-shifted edge, so that clipping does not move edges differently per grid.
    const vk::PhysicalDeviceLimits limits = ctx.physicalDevice().getProperties().limits;
    guard_ = {guardBand(gridWidth_, limits.maxViewportDimensions[0]),
              guardBand(gridHeight_, limits.maxViewportDimensions[1])};
    ForwardPipelineDesc desc = pipelineDesc();
    if (plan.shadows) { // grid k lit from light point k, shadowed by its map
        shadows_.emplace(ctx, plan, scene, table, desc.layers, glm::uvec2(gridWidth_, gridHeight_),
                         guard_, !multipass);
        desc.shadows = &*shadows_;
    }
    pipeline_.emplace(ctx, plan, scene, std::move(desc));
    resolve_.emplace(ctx, table, plan.filter, plan.width, plan.height);
    output_ = vulkan::createImage(
        ctx,
        {.format = vk::Format::eR32G32B32A32Sfloat,
         .extent = {std::uint32_t(plan.width), std::uint32_t(plan.height)},
         .usage = vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferSrc},
        name + " output");
    readback_.emplace(ctx, output_, name + " output");
    if (ctx.has(vulkan::Feature::Timestamps)) timer_.emplace(ctx, 3, name + " timestamps");
}

ForwardPipelineDesc GridsBackend::pipelineDesc() const {
    ForwardPipelineDesc desc{.name = multipass_ ? "multipass" : "grids",
                             .depth = plan_.needsDepth,
                             .layered = !multipass_,
                             .layers = gridLayers(table_, scene_, plan_, guard_),
                             .pixelScale = glm::vec2(table_.tileWidth, table_.tileHeight),
                             .targetTexels = {gridWidth_, gridHeight_},
                             .guard = guard_,
                             .cullSampleMisses = !multipass_ && plan_.cullSampleMisses};
    addMotion(desc, table_, scene_, plan_, guard_);
    return desc;
}

void GridsBackend::updateView(const scene::Scene&) {
    ForwardPipelineDesc desc = pipelineDesc();
    if (shadows_) {
        shadows_->updateView(table_, desc.layers);
        desc.shadows = &*shadows_;
    }
    pipeline_->updateView(std::move(desc));
}

void GridsBackend::record(const vk::raii::CommandBuffer& cmd) {
    if (timer_) {
        timer_->reset(cmd);
        timer_->write(cmd, Stage::eTopOfPipe);
    }
    if (shadows_) shadows_->record(cmd); // counted in the raster time
    beginAttachmentWrites(cmd, samples_, depth_ ? &*depth_ : nullptr);
    const vk::Rect2D area({0, 0}, {gridWidth_, gridHeight_});
    const vk::RenderingAttachmentInfo depthClear(
        depth_ ? *depth_->view : vk::ImageView{}, vk::ImageLayout::eDepthAttachmentOptimal, {}, {},
        {}, vk::AttachmentLoadOp::eClear, vk::AttachmentStoreOp::eDontCare,
        vk::ClearDepthStencilValue(1.0f, 0));
    const auto pass = [&](vk::ImageView colorView, std::uint32_t layerCount) {
        const vk::RenderingAttachmentInfo color(
            colorView, vk::ImageLayout::eColorAttachmentOptimal, {}, {}, {},
            vk::AttachmentLoadOp::eClear, vk::AttachmentStoreOp::eStore, backgroundClear(scene_));
        vk::RenderingInfo info({}, area, layerCount, 0, color, depth_ ? &depthClear : nullptr);
        cmd.beginRendering(info);
        cmd.setViewport(0, forwardViewport({gridWidth_, gridHeight_}, guard_));
        cmd.setScissor(0, area);
    };
    if (!multipass_) {
        pass(*samples_.view, layers_);
        pipeline_->recordDraws(cmd, 0, layers_);
        cmd.endRendering();
    } else {
        for (std::uint32_t k = 0; k < layers_; ++k) {
            if (depth_ && k > 0) // the next pass clears the depth the previous one tested
                beginDepthWrites(cmd, *depth_);
            pass(*layerViews_[k], 1);
            pipeline_->recordDraws(cmd, k, 1);
            cmd.endRendering();
        }
    }
    if (timer_) timer_->write(cmd, Stage::eAllCommands);
    recordSamplesRendered(cmd, samples_);
    resolve_->record(cmd, samples_, output_);
    if (timer_) timer_->write(cmd, Stage::eAllCommands);
    readback_->record(cmd, vk::ImageLayout::eGeneral);
}

FrameResult GridsBackend::renderFrame() {
    vulkan::submitAndWait(ctx_, multipass_ ? "multipass frame" : "grids frame",
                          [&](const vk::raii::CommandBuffer& cmd) { record(cmd); });
    FrameResult result = resolvedFrameResult(*readback_, timer_ ? &*timer_ : nullptr, *resolve_);
    const std::uint64_t texels = std::uint64_t{gridWidth_} * gridHeight_ * layers_;
    result.cost.primitives =
        pipeline_->primitives(layers_) + (shadows_ ? shadows_->primitives() : 0);
    result.cost.candidatesTested = texels; // every grid texel is one coverage test
    // Estimated as one shading per grid texel (ignores overdraw and empty texels): lavapipe's
    // pipeline-statistics query counts fragment invocations in whole blocks (144 for 55
    // covered pixels, measured), so it cannot count the samples shaded either.
    result.cost.samplesShaded = texels;
    return result;
}

std::vector<float> GridsBackend::downloadSampleBuffer() const {
    return vulkan::fromBytes<float>(
        vulkan::downloadImage(ctx_, samples_, vk::ImageLayout::eGeneral));
}

std::unique_ptr<Backend> makeGridsBackend(const vulkan::Context& ctx, const FramePlan& plan,
                                          const GpuScene& scene, const RenderSettings& settings,
                                          bool multipass) {
    return std::make_unique<GridsBackend>(ctx, plan, scene, settings, multipass);
}

} // namespace weave::render
