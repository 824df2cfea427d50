// The scene on the GPU: uploaded once from (scene::Scene, scene::RenderGeometry) and then
// read by every pass of a frame through descriptor set 0 (shaders/common/scene_interop.h).
//
// What is uploaded follows the frame plan: textures (and the descriptor array that holds
// them) only when plan.needsTextures, and then a 1x1 white dummy when the scene has no
// texture image, so that a textured shader always has a valid array. Buffers are usable by
// the vertex input (VERTEX / INDEX) and by compute (STORAGE), so the mask backend fetches
// the same vertices the forward backends draw.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "common/scene_interop.h"
#include "weave/io/image.hpp"
#include "weave/render/frame_plan.hpp"
#include "weave/render/output_route.hpp"
#include "weave/scene/render_geometry.hpp"
#include "weave/scene/scene.hpp"
#include "weave/vk/descriptors.hpp"
#include "weave/vk/memory.hpp"

namespace weave::vulkan {
class Context;
}

namespace weave::render {

// One element of the texture descriptor array: an image with the sampler of a material.
struct GpuTextureSlot {
    std::uint32_t image = 0;   // index into GpuScene::textures
    std::uint32_t sampler = 0; // index into GpuScene::samplers
};

struct GpuScene {
    vulkan::Buffer vertices;  // scene::RenderVertex[], VERTEX | STORAGE
    vulkan::Buffer indices;   // uint32[], INDEX | STORAGE
    vulkan::Buffer materials; // gpu::MaterialGpu[], STORAGE
    vulkan::Buffer draws;     // gpu::DrawGpu[], STORAGE

    // Only with plan.needsTextures: sampled images (R8G8B8A8_SRGB where the texture is sRGB,
    // else _UNORM) with every level of the CPU mip chain, in SHADER_READ_ONLY_OPTIMAL;
    // samplers as the materials ask; slots = the descriptor array, one per textured material
    // (MaterialGpu::texture indexes it), or one white dummy slot.
    std::vector<vulkan::Image> textures;
    std::vector<vk::raii::Sampler> samplers;
    std::vector<GpuTextureSlot> slots;

    // CPU copies of what was uploaded, for recording draws and for the modelled cost.
    std::vector<scene::DrawRecord> drawRecords;
    std::vector<gpu::MaterialGpu> materialRecords;
    scene::CameraMatrices matrices;
    // What per-sample moments and lens points need (grids, multipass): the camera (depth range
    // resolved, for cameraMatrices with a lens point), the shutter, and per draw its object's
    // motion (vertices are uploaded at the shutter-open pose, render_geometry.hpp).
    scene::Camera camera;
    scene::Shutter shutter;
    std::vector<scene::ObjectMotion> drawMotion;
    // With glTF animation playing over an open shutter: the scene (textures dropped) that
    // poses the animated draws at other moments (animation.hpp); null otherwise. Only its
    // objects and rigs are read: its camera and shutter stay those of the first upload.
    std::shared_ptr<const scene::Scene> animation;
    glm::vec3 background{0.0f}; // linear RGB of the clear colour
    // Soft shadows (backends/shadow_pass.hpp): the scene's area light (world space) and the
    // world bounds its shadow frusta are fitted to.
    std::optional<scene::AreaLight> areaLight;
    scene::Bounds worldBounds;
    std::uint32_t vertexCount = 0;
    std::uint32_t indexCount = 0;
    std::uint32_t triangleCount = 0;

    // The texture array's descriptor count for sceneBindings: 0 when the plan has no
    // textures, else gpu::kMaxSceneTextures (scene_interop.h: a fixed-size array).
    std::uint32_t textureCount() const { return slots.empty() ? 0u : gpu::kMaxSceneTextures; }
    // The real slots (>= 1 when textured): the specialization constant's value.
    std::uint32_t slotCount() const { return static_cast<std::uint32_t>(slots.size()); }
};

// Uploads the scene as `plan` needs it (see above); every object is named after the scene.
// Throws RenderError for more than gpu::kMaxSceneTextures textured materials.
// A scene without triangles gets one-element buffers (nothing is drawn from them).
GpuScene uploadScene(const vulkan::Context& ctx, const scene::Scene& scene,
                     const scene::RenderGeometry& geometry, const FramePlan& plan);

// Rewrites the view-dependent part of `gpuScene` in place for `scene`, which differs from
// the uploaded one only in camera and shutter, and its `geometry`: the camera-relative
// vertices (into the same buffer), matrices, camera, shutter and world bounds. Indices, draws,
// materials, textures and samplers stay, and so do the descriptor sets that refer to them.
// Precondition: no GPU work reads the scene. Throws RenderError when the geometry's vertex,
// index or draw counts are not those uploaded (then nothing has changed), VulkanError from
// the upload.
void updateSceneView(const vulkan::Context& ctx, GpuScene& gpuScene, const scene::Scene& scene,
                     const scene::RenderGeometry& geometry);

// The material records for the GPU (what uploadScene uploads), also for CPU tests:
// lighting is the area light's for every material of a scene with one (kLightingArea), else
// Lambert for texture materials under a perspective camera, else unlit.
std::vector<gpu::MaterialGpu> materialRecords(const scene::Scene& scene,
                                              const std::vector<int>& textureSlots);

// The cull mode of a draw (dynamic state in every pass that draws the scene's faces, so that
// all backends see the same ones): back faces for single-sided materials, else none. Shadow
// maps draw both faces.
inline vk::CullModeFlags cullModeOf(const scene::DrawRecord& draw) {
    return draw.cullBackFaces ? vk::CullModeFlagBits::eBack : vk::CullModeFlagBits::eNone;
}

// The set-0 bindings of the scene for shaders of `stages`: vertices, indices, materials,
// draws, and, when textureCount > 0, the texture array of that size (pass
// scene.textureCount(); a shader compiled with WEAVE_SCENE_TEXTURES needs it).
std::vector<vulkan::DescriptorBinding> sceneBindings(vk::ShaderStageFlags stages,
                                                     std::uint32_t textureCount = 0);

// Writes every scene binding of `set` now: the four buffers (bindings 0-3) and, when
// scene.textureCount() > 0, every element of the texture array (binding 4). The caller
// writes its own bindings of the same set with a DescriptorWriter afterwards. One call, so
// that no backend can forget the textures.
void writeSceneDescriptors(const vulkan::Context& ctx, vk::DescriptorSet set,
                           const GpuScene& scene);

// The specialization info that sets kSceneTextureCountSpecId to max(1, scene.slotCount());
// `storage` keeps the value alive as long as the returned info is used.
vk::SpecializationInfo sceneSpecialization(const GpuScene& scene,
                                           std::vector<vk::SpecializationMapEntry>& entries,
                                           std::uint32_t& storage);

// A backend's RGBA32F output image read back through a buffer that lives as long as the
// backend: record() copies the image at the end of the frame's own command buffer, read()
// makes the io::Image once that submission has finished. What downloadImage does, without
// its staging allocation (whose fresh pages the host then faults in) and second submission
// on every frame. Where the output goes is its OutputRoute (output_route.hpp): the one of
// the OutputRouteScope open when it is constructed (a RenderSession's), else to the host.
class OutputReadback {
public:
    // For `image` (RGBA32F, level 0, layer 0; RenderError for another format), which must
    // outlive this object.
    OutputReadback(const vulkan::Context& ctx, const vulkan::Image& image, const std::string& name);
    // Copies the image, in `layout` (not Undefined) before and after, into the buffer and
    // makes the copy visible to the host, unless the route says otherwise; then records the
    // route's recorder, if any. After every write of the image in the recording.
    void record(const vk::raii::CommandBuffer& cmd, vk::ImageLayout layout) const;
    // The image as the last finished recording copied it; empty when the route does not go
    // to the host.
    io::Image read() const;

private:
    const vulkan::Image* image_;
    std::shared_ptr<OutputRoute> route_;
    vulkan::Buffer buffer_; // always: the route may turn to the host later
};

// An RGBA32F image (level 0, layer 0) read back into an io::Image. The image must be in
// VK_IMAGE_LAYOUT_GENERAL (the resolve leaves its output there) and stays there; no GPU
// work may still use it. Throws RenderError for another format.
io::Image downloadImage(const vulkan::Context& ctx, const vulkan::Image& image);
// The same from any layout (not Undefined), e.g. TRANSFER_DST_OPTIMAL after a resolve.
io::Image downloadImageIn(const vulkan::Context& ctx, const vulkan::Image& image,
                          vk::ImageLayout currentLayout);

} // namespace weave::render
