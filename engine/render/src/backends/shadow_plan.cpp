// The frame plan's shadow maps (shadow_pass.hpp): only for scenes with an area light.
#include <string>

#include "weave/render/backends/shadow_pass.hpp"

namespace weave::render {

namespace {

constexpr vk::Format kShadowFormat = vk::Format::eD32Sfloat;
// The most bytes the N maps may take together: the 256 maps of il-4x4-16-xyl at 512^2 take
// 256 MiB.
constexpr std::uint64_t kShadowMapBudget = std::uint64_t{1} << 30;

} // namespace

void planAreaLight(FramePlan& plan, const scene::SceneFeatures& features) {
    if (!features.hasAreaLight) return;
    if (features.hasMotion)
        throw RenderError("the scene has an area light and motion: soft shadows of moving objects "
                          "are not supported yet (close the shutter or remove the light)");
    plan.shadows = ShadowPlan{features.shadowMapSize};
}

void addShadowMaps(FramePlan& plan, const PlanLimits& limits, bool multipass) {
    if (!plan.shadows) return;
    const std::uint32_t size = plan.shadows->mapSize;
    const PlanAttachment maps{"shadow maps", kShadowFormat, size, size, plan.layers, 1};
    if (size > limits.maxImageDimension2D)
        throw RenderError("shadow_map " + std::to_string(size) + " passes maxImageDimension2D " +
                          std::to_string(limits.maxImageDimension2D));
    if (maps.bytes() > kShadowMapBudget)
        throw RenderError(
            "the " + std::to_string(plan.layers) + " shadow maps of " + std::to_string(size) +
            "^2 take " + std::to_string(maps.bytes()) + " bytes, more than the budget of " +
            std::to_string(kShadowMapBudget) +
            ": use a smaller shadow_map in the area light or a table with fewer samples");
    plan.attachments.push_back(maps);
    // The maps come first: every grid's fragments read its own.
    std::vector<PlanPass> passes;
    if (multipass) {
        for (std::uint32_t k = 0; k < plan.layers; ++k)
            passes.push_back({"shadow map " + std::to_string(k), "graphics"});
    } else {
        passes.push_back({"shadow maps", "graphics"});
    }
    plan.passes.insert(plan.passes.begin(), passes.begin(), passes.end());
    if (!plan.pipelines.empty()) plan.pipelines.front() += "+shadows";
    plan.pipelines.insert(plan.pipelines.begin(), multipass ? "multipass.shadow" : "grids.shadow");
}

nlohmann::json shadowPlanJson(const FramePlan& plan) {
    const PlanAttachment* maps = plan.attachment("shadow maps");
    return {{"map_size", plan.shadows->mapSize},
            {"layers", plan.layers},
            {"bytes", maps ? maps->bytes() : 0}};
}

} // namespace weave::render
