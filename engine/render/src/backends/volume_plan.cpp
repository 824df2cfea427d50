// The volume pass's part of the frame plan and its formats: see volume_pass.hpp.
#include <string>

#include "weave/render/backends/volume_pass.hpp"

namespace weave::render {

std::string toString(FramebufferFormat format) {
    switch (format) {
    case FramebufferFormat::Rgba8:
        return "rgba8";
    case FramebufferFormat::Rgba16f:
        return "rgba16f";
    case FramebufferFormat::Rgba32f:
        return "rgba32f";
    }
    return "?";
}

FramebufferFormat parseFramebufferFormat(const std::string& name) {
    for (const FramebufferFormat f :
         {FramebufferFormat::Rgba8, FramebufferFormat::Rgba16f, FramebufferFormat::Rgba32f})
        if (toString(f) == name) return f;
    throw RenderError("unknown framebuffer format \"" + name +
                      "\" (known: rgba8, rgba16f, rgba32f)");
}

vk::Format framebufferVkFormat(FramebufferFormat format) {
    switch (format) {
    case FramebufferFormat::Rgba8:
        return vk::Format::eR8G8B8A8Unorm;
    case FramebufferFormat::Rgba16f:
        return vk::Format::eR16G16B16A16Sfloat;
    case FramebufferFormat::Rgba32f:
        return vk::Format::eR32G32B32A32Sfloat;
    }
    return vk::Format::eUndefined;
}

void planVolume(FramePlan& plan, const scene::SceneFeatures& features,
                const RenderSettings& settings, const PlanLimits& limits) {
    if (!settings.table) throw RenderError("a volume scene needs an xys table (--pattern)");
    const sp::InterleavedTable& table = *settings.table;
    if (settings.planes < 1 || settings.planes > kMaxVolumePlanes)
        throw RenderError("--planes " + std::to_string(settings.planes) + " must lie in [1, " +
                          std::to_string(kMaxVolumePlanes) + "]");
    for (int a = 0; a < 3; ++a)
        if (std::uint32_t(features.volumeDims[a]) > limits.maxImageDimension2D)
            throw RenderError("the volume's side of " + std::to_string(features.volumeDims[a]) +
                              " voxels passes the image limit " +
                              std::to_string(limits.maxImageDimension2D));
    plan.volume = VolumePlan{settings.planes, settings.framebuffer};
    plan.needsDepth = false; // blending in plane order needs no depth test
    plan.materials = {};
    plan.layers = static_cast<std::uint32_t>(table.sampleCount());
    plan.gridWidth =
        static_cast<std::uint32_t>((plan.width + table.tileWidth - 1) / table.tileWidth);
    plan.gridHeight =
        static_cast<std::uint32_t>((plan.height + table.tileHeight - 1) / table.tileHeight);
    if (plan.layers > limits.maxImageArrayLayers)
        throw RenderError("the table's " + std::to_string(plan.layers) +
                          " grids pass maxImageArrayLayers " +
                          std::to_string(limits.maxImageArrayLayers));
    const auto dims = glm::uvec3(features.volumeDims);
    plan.attachments.push_back({"volume", vk::Format::eR32Sfloat, dims.x, dims.y, dims.z, 1});
    if (settings.framebuffer != FramebufferFormat::Rgba32f)
        plan.attachments.push_back({"framebuffer", framebufferVkFormat(settings.framebuffer),
                                    plan.gridWidth, plan.gridHeight, plan.layers, 1});
    plan.attachments.push_back({"samples", vk::Format::eR32G32B32A32Sfloat, plan.gridWidth,
                                plan.gridHeight, plan.layers, 1});
    for (std::uint32_t k = 0; k < plan.layers; ++k)
        plan.passes.push_back({"volume grid " + std::to_string(k), "graphics"});
    if (settings.framebuffer != FramebufferFormat::Rgba32f)
        plan.passes.push_back({"to samples", "transfer"});
    plan.passes.push_back({"resolve", "compute"});
    plan.pipelines = {"volume.slices", "resolve.gather"};
}

nlohmann::json volumePlanJson(const FramePlan& plan) {
    return {{"planes", plan.volume->planes},
            {"framebuffer", toString(plan.volume->framebuffer)},
            {"grids", plan.layers}};
}

volume::VolumeView volumeView(const scene::Camera& camera, int width, int height) {
    const scene::CameraMatrices m = scene::cameraMatrices(camera, width, height);
    volume::VolumeView view;
    view.width = width;
    view.height = height;
    glm::dmat4 toWorld(1.0);
    toWorld[3] = glm::dvec4(m.origin, 1.0);
    view.worldFromNdc = toWorld * glm::inverse(m.viewProj);
    view.forward = glm::normalize(m.forward);
    return view;
}

} // namespace weave::render
