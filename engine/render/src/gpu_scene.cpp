#include "weave/render/gpu_scene.hpp"

#include <algorithm>
#include <cstring>
#include <map>
#include <span>
#include <string>

#include "weave/vk/barriers.hpp"
#include "weave/vk/commands.hpp"
#include "weave/vk/context.hpp"
#include "weave/vk/transfer.hpp"

namespace weave::render {

namespace {

using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;

gpu::vec4 rgb(const glm::vec3& c) {
    return {c.r, c.g, c.b, 1.0f};
}

// A device-local buffer holding `bytes` (at least 16 bytes, so an empty scene still binds).
template <class T>
vulkan::Buffer uploadArray(const vulkan::Context& ctx, const std::vector<T>& values,
                           vk::BufferUsageFlags usage, const std::string& name) {
    std::vector<std::byte> bytes(std::max<std::size_t>(values.size() * sizeof(T), 16));
    if (!values.empty()) std::memcpy(bytes.data(), values.data(), values.size() * sizeof(T));
    vulkan::Buffer buffer =
        vulkan::createBuffer(ctx, bytes.size(), usage | vk::BufferUsageFlagBits::eTransferDst,
                             vulkan::MemoryUse::DeviceLocal, name);
    vulkan::uploadBuffer(ctx, buffer, bytes);
    return buffer;
}

vk::SamplerAddressMode addressMode(scene::WrapMode mode) {
    switch (mode) {
    case scene::WrapMode::clampToEdge:
        return vk::SamplerAddressMode::eClampToEdge;
    case scene::WrapMode::mirroredRepeat:
        return vk::SamplerAddressMode::eMirroredRepeat;
    case scene::WrapMode::repeat:
        break;
    }
    return vk::SamplerAddressMode::eRepeat;
}

vk::Filter filterOf(scene::FilterMode mode) {
    return mode == scene::FilterMode::nearest ? vk::Filter::eNearest : vk::Filter::eLinear;
}

vk::raii::Sampler makeSampler(const vulkan::Context& ctx, const scene::Sampler& s,
                              const std::string& name) {
    vk::SamplerCreateInfo info;
    info.setMagFilter(filterOf(s.magFilter))
        .setMinFilter(filterOf(s.minFilter))
        .setMipmapMode(s.mipmapMode == scene::FilterMode::nearest ? vk::SamplerMipmapMode::eNearest
                                                                  : vk::SamplerMipmapMode::eLinear)
        .setAddressModeU(addressMode(s.wrapU))
        .setAddressModeV(addressMode(s.wrapV))
        .setAddressModeW(vk::SamplerAddressMode::eRepeat)
        .setMinLod(0.0f)
        .setMaxLod(s.mipmapped ? VK_LOD_CLAMP_NONE : 0.0f);
    vk::raii::Sampler sampler(ctx.device(), info);
    ctx.name(sampler, name);
    return sampler;
}

// Every level of the CPU chain, in one staging buffer and one submission; the image ends in
// SHADER_READ_ONLY_OPTIMAL for fragment and compute shaders.
vulkan::Image uploadTexture(const vulkan::Context& ctx, const scene::Texture& texture,
                            const std::string& name) {
    const auto levels = static_cast<std::uint32_t>(texture.levels.size());
    vulkan::Image image = vulkan::createImage(
        ctx,
        {.format = texture.srgb ? vk::Format::eR8G8B8A8Srgb : vk::Format::eR8G8B8A8Unorm,
         .extent = {static_cast<std::uint32_t>(texture.width()),
                    static_cast<std::uint32_t>(texture.height())},
         .mipLevels = levels,
         .usage = vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst},
        name);
    std::size_t total = 0;
    for (const auto& level : texture.levels) total += level.rgba.size();
    vulkan::Buffer staging = vulkan::createBuffer(ctx, total, vk::BufferUsageFlagBits::eTransferSrc,
                                                  vulkan::MemoryUse::Upload, name + " staging");
    std::vector<vk::BufferImageCopy> regions;
    std::size_t offset = 0;
    for (std::uint32_t i = 0; i < levels; ++i) {
        const auto& level = texture.levels[i];
        std::memcpy(staging.mapped + offset, level.rgba.data(), level.rgba.size());
        regions.push_back(vk::BufferImageCopy(offset, 0, 0,
                                              {vk::ImageAspectFlagBits::eColor, i, 0, 1}, {0, 0, 0},
                                              {static_cast<std::uint32_t>(level.width),
                                               static_cast<std::uint32_t>(level.height), 1}));
        offset += level.rgba.size();
    }
    vulkan::submitAndWait(ctx, "upload " + name, [&](const vk::raii::CommandBuffer& cmd) {
        vulkan::imageBarrier(cmd, image,
                             {.srcStage = Stage::eNone,
                              .srcAccess = {},
                              .oldLayout = vk::ImageLayout::eUndefined,
                              .dstStage = Stage::eCopy,
                              .dstAccess = Access::eTransferWrite,
                              .newLayout = vk::ImageLayout::eTransferDstOptimal});
        cmd.copyBufferToImage(*staging.buffer, *image.image, vk::ImageLayout::eTransferDstOptimal,
                              regions);
        vulkan::imageBarrier(cmd, image,
                             {.srcStage = Stage::eCopy,
                              .srcAccess = Access::eTransferWrite,
                              .oldLayout = vk::ImageLayout::eTransferDstOptimal,
                              .dstStage = Stage::eFragmentShader | Stage::eComputeShader,
                              .dstAccess = Access::eShaderSampledRead,
                              .newLayout = vk::ImageLayout::eShaderReadOnlyOptimal});
    });
    return image;
}

std::vector<gpu::DrawGpu> drawRecords(const std::vector<scene::DrawRecord>& draws) {
    std::vector<gpu::DrawGpu> out;
    out.reserve(draws.size());
    for (const auto& d : draws) out.push_back({d.firstIndex, d.indexCount, d.material, d.object});
    return out;
}

} // namespace

std::vector<gpu::MaterialGpu> materialRecords(const scene::Scene& scene,
                                              const std::vector<int>& textureSlots) {
    std::vector<gpu::MaterialGpu> out;
    const bool perspective = scene.camera.type == scene::CameraType::perspective;
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        const scene::Material& m = scene.materials[i];
        gpu::MaterialGpu g{};
        g.texture = gpu::kNoTexture;
        g.alphaMode = gpu::kAlphaOpaque;
        g.alphaCutoff = 0.5f;
        g.lighting = gpu::kLightingUnlit;
        g.colorA = rgb(m.color);
        g.colorB = rgb(m.color);
        switch (m.kind) {
        case scene::MaterialKind::flat:
            g.kind = gpu::kMaterialFlat;
            break;
        case scene::MaterialKind::vertexColor:
            g.kind = gpu::kMaterialVertexColor;
            break;
        case scene::MaterialKind::checker:
            g.kind = gpu::kMaterialChecker;
            g.colorA = rgb(m.checker.colors[0]);
            g.colorB = rgb(m.checker.colors[1]);
            g.params = {static_cast<float>(m.checker.scale), 0.0f, 0.0f, 0.0f};
            break;
        case scene::MaterialKind::zoneplate:
            g.kind = gpu::kMaterialZonePlate;
            g.colorA = rgb(m.zoneplate.dark);
            g.colorB = rgb(m.zoneplate.bright);
            g.params = {static_cast<float>(m.zoneplate.center.x),
                        static_cast<float>(m.zoneplate.center.y),
                        static_cast<float>(m.zoneplate.radius), 0.0f};
            break;
        case scene::MaterialKind::texture:
            g.kind = gpu::kMaterialTexture;
            g.colorA = m.texture.baseColorFactor;
            g.texture = i < textureSlots.size() ? textureSlots[i] : gpu::kNoTexture;
            if (m.texture.alphaMode != scene::AlphaMode::opaque) g.alphaMode = gpu::kAlphaMask;
            g.alphaCutoff =
                m.texture.alphaMode == scene::AlphaMode::blend ? 0.5f : m.texture.alphaCutoff;
            if (perspective) g.lighting = gpu::kLightingLambert;
            break;
        }
        if (scene.areaLight) g.lighting = gpu::kLightingArea;
        out.push_back(g);
    }
    return out;
}

GpuScene uploadScene(const vulkan::Context& ctx, const scene::Scene& scene,
                     const scene::RenderGeometry& geometry, const FramePlan& plan) {
    const std::string base = "scene " + scene.name;
    GpuScene out;
    using Usage = vk::BufferUsageFlagBits;
    out.vertices = uploadArray(ctx, geometry.vertices, Usage::eVertexBuffer | Usage::eStorageBuffer,
                               base + " vertices");
    out.indices = uploadArray(ctx, geometry.indices, Usage::eIndexBuffer | Usage::eStorageBuffer,
                              base + " indices");
    out.drawRecords = geometry.draws;
    out.draws =
        uploadArray(ctx, drawRecords(geometry.draws), Usage::eStorageBuffer, base + " draws");

    // Texture slots: one per material with a base colour image, only when the plan has them.
    std::vector<int> slotOfMaterial(scene.materials.size(), gpu::kNoTexture);
    if (plan.needsTextures) {
        std::map<int, std::uint32_t> imageOfTexture;
        for (std::size_t i = 0; i < scene.materials.size(); ++i) {
            const scene::Material& m = scene.materials[i];
            if (m.kind != scene::MaterialKind::texture || m.texture.baseColorTexture < 0) continue;
            if (out.slots.size() == gpu::kMaxSceneTextures)
                throw RenderError("scene " + scene.name + ": more than " +
                                  std::to_string(gpu::kMaxSceneTextures) +
                                  " textured materials (the fixed texture array of the shaders)");
            const int t = m.texture.baseColorTexture;
            if (!imageOfTexture.count(t)) {
                imageOfTexture[t] = static_cast<std::uint32_t>(out.textures.size());
                out.textures.push_back(uploadTexture(
                    ctx, scene.textures[static_cast<std::size_t>(t)],
                    base + " texture " + std::to_string(t) + " " + scene.textures[t].name));
            }
            slotOfMaterial[i] = static_cast<int>(out.slots.size());
            out.slots.push_back(
                {imageOfTexture[t], static_cast<std::uint32_t>(out.samplers.size())});
            out.samplers.push_back(
                makeSampler(ctx, m.texture.sampler, base + " sampler of material " + m.name));
        }
        if (out.slots.empty()) { // a textured shader still needs one valid element
            scene::Texture white = scene::makeTexture("white", 1, 1, {255, 255, 255, 255}, false);
            out.textures.push_back(uploadTexture(ctx, white, base + " dummy white texture"));
            out.samplers.push_back(makeSampler(ctx, {}, base + " dummy sampler"));
            out.slots.push_back({0, 0});
        }
    }
    out.materialRecords = materialRecords(scene, slotOfMaterial);
    out.materials =
        uploadArray(ctx, out.materialRecords, Usage::eStorageBuffer, base + " materials");
    out.matrices = geometry.matrices;
    out.camera = geometry.camera;
    out.shutter = scene.shutter;
    for (const scene::DrawRecord& d : geometry.draws)
        out.drawMotion.push_back(scene.objects[d.object].motion);
    if (scene::rigAnimationPlays(scene)) {
        auto posing = std::make_shared<scene::Scene>(scene);
        posing->textures.clear();
        out.animation = std::move(posing);
    }
    out.background = scene.background;
    out.areaLight = scene.areaLight;
    out.worldBounds = geometry.worldBounds;
    out.vertexCount = static_cast<std::uint32_t>(geometry.vertices.size());
    out.indexCount = static_cast<std::uint32_t>(geometry.indices.size());
    out.triangleCount = static_cast<std::uint32_t>(geometry.triangleCount());
    return out;
}

void updateSceneView(const vulkan::Context& ctx, GpuScene& gpuScene, const scene::Scene& scene,
                     const scene::RenderGeometry& geometry) {
    if (geometry.vertices.size() != gpuScene.vertexCount ||
        geometry.indices.size() != gpuScene.indexCount ||
        geometry.draws.size() != gpuScene.drawRecords.size())
        throw RenderError("scene " + scene.name +
                          ": a new camera or shutter changed the geometry's vertex, index or "
                          "draw counts");
    // An empty scene uploaded 16 bytes of padding: nothing to rewrite.
    if (!geometry.vertices.empty())
        vulkan::uploadBuffer(ctx, gpuScene.vertices, std::as_bytes(std::span(geometry.vertices)));
    gpuScene.matrices = geometry.matrices;
    gpuScene.camera = geometry.camera;
    gpuScene.shutter = scene.shutter;
    gpuScene.worldBounds = geometry.worldBounds;
}

std::vector<vulkan::DescriptorBinding> sceneBindings(vk::ShaderStageFlags stages,
                                                     std::uint32_t textureCount) {
    using Type = vk::DescriptorType;
    std::vector<vulkan::DescriptorBinding> out = {
        {gpu::kSceneVerticesBinding, Type::eStorageBuffer, stages},
        {gpu::kSceneIndicesBinding, Type::eStorageBuffer, stages},
        {gpu::kSceneMaterialsBinding, Type::eStorageBuffer, stages},
        {gpu::kSceneDrawsBinding, Type::eStorageBuffer, stages}};
    if (textureCount > 0)
        out.push_back(
            {gpu::kSceneTexturesBinding, Type::eCombinedImageSampler, stages, textureCount});
    return out;
}

namespace {

void writeSceneBuffers(vulkan::DescriptorWriter& writer, const GpuScene& scene) {
    writer.storageBuffer(gpu::kSceneVerticesBinding, scene.vertices)
        .storageBuffer(gpu::kSceneIndicesBinding, scene.indices)
        .storageBuffer(gpu::kSceneMaterialsBinding, scene.materials)
        .storageBuffer(gpu::kSceneDrawsBinding, scene.draws);
}

// DescriptorWriter writes array element 0 only: the texture array is written here at once.
void writeSceneTextures(const vulkan::Context& ctx, vk::DescriptorSet set, const GpuScene& scene) {
    if (scene.slots.empty()) return;
    std::vector<vk::DescriptorImageInfo> infos;
    for (std::uint32_t i = 0; i < gpu::kMaxSceneTextures; ++i) {
        const GpuTextureSlot& slot = scene.slots[i < scene.slots.size() ? i : 0];
        infos.emplace_back(*scene.samplers[slot.sampler], *scene.textures[slot.image].view,
                           vk::ImageLayout::eShaderReadOnlyOptimal);
    }
    const vk::WriteDescriptorSet write(set, gpu::kSceneTexturesBinding, 0,
                                       vk::DescriptorType::eCombinedImageSampler, infos);
    ctx.device().updateDescriptorSets(write, {});
}

} // namespace

void writeSceneDescriptors(const vulkan::Context& ctx, vk::DescriptorSet set,
                           const GpuScene& scene) {
    vulkan::DescriptorWriter writer(set);
    writeSceneBuffers(writer, scene);
    writer.update(ctx);
    writeSceneTextures(ctx, set, scene);
}

vk::SpecializationInfo sceneSpecialization(const GpuScene& scene,
                                           std::vector<vk::SpecializationMapEntry>& entries,
                                           std::uint32_t& storage) {
    storage = std::max<std::uint32_t>(1, scene.slotCount());
    entries = {vk::SpecializationMapEntry(gpu::kSceneTextureCountSpecId, 0, sizeof(std::uint32_t))};
    vk::SpecializationInfo info;
    info.setMapEntries(entries).setDataSize(sizeof(storage)).setPData(&storage);
    return info;
}

namespace {

void requireRgba32f(const vulkan::Image& image, const char* what) {
    if (image.format != vk::Format::eR32G32B32A32Sfloat)
        throw RenderError(std::string(what) + ": expected an R32G32B32A32_SFLOAT image, got " +
                          vk::to_string(image.format));
}

} // namespace

OutputReadback::OutputReadback(const vulkan::Context& ctx, const vulkan::Image& image,
                               const std::string& name)
    : image_(&image), route_(OutputRouteScope::bindCurrent()) {
    requireRgba32f(image, "OutputReadback");
    route_->image = image_;
    buffer_ = vulkan::createBuffer(
        ctx, vk::DeviceSize(image.extent.width) * image.extent.height * sizeof(io::Rgba),
        vk::BufferUsageFlagBits::eTransferDst, vulkan::MemoryUse::Readback, name + " readback");
}

void OutputReadback::record(const vk::raii::CommandBuffer& cmd, vk::ImageLayout layout) const {
    route_->layout = layout;
    if (route_->toHost) vulkan::recordImageDownload(cmd, *image_, layout, buffer_);
    if (route_->recorder) route_->recorder(cmd, *image_, layout);
}

io::Image OutputReadback::read() const {
    if (!route_->toHost) return {};
    io::Image out(static_cast<int>(image_->extent.width), static_cast<int>(image_->extent.height));
    std::memcpy(out.data(), buffer_.mapped, out.pixelCount() * sizeof(io::Rgba));
    return out;
}

io::Image downloadImageIn(const vulkan::Context& ctx, const vulkan::Image& image,
                          vk::ImageLayout currentLayout) {
    requireRgba32f(image, "downloadImage");
    const auto bytes = vulkan::downloadImage(ctx, image, currentLayout);
    io::Image out(static_cast<int>(image.extent.width), static_cast<int>(image.extent.height));
    const std::size_t layerBytes = out.pixelCount() * sizeof(io::Rgba);
    if (bytes.size() < layerBytes) throw RenderError("downloadImage: short read-back");
    std::memcpy(out.data(), bytes.data(), layerBytes);
    return out;
}

io::Image downloadImage(const vulkan::Context& ctx, const vulkan::Image& image) {
    return downloadImageIn(ctx, image, vk::ImageLayout::eGeneral);
}

} // namespace weave::render
