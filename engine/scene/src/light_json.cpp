#include "light_json.hpp"

namespace weave::scene::detail {

AreaLight parseAreaLight(const JsonField& field) {
    field.allowOnly({"type", "name", "corner", "edge_u", "edge_v", "color", "intensity", "ambient",
                     "shadow_map"});
    AreaLight light;
    light.corner = field.at("corner").vec3();
    light.edgeU = field.at("edge_u").vec3();
    light.edgeV = field.at("edge_v").vec3();
    if (const auto f = field.find("color")) light.color = f->colour();
    if (const auto f = field.find("intensity")) light.intensity = f->nonNegative();
    if (const auto f = field.find("ambient")) light.ambient = f->nonNegative();
    if (const auto f = field.find("shadow_map"))
        light.shadowMapSize =
            static_cast<std::uint32_t>(f->integer(int(kMinShadowMapSize), int(kMaxShadowMapSize)));
    if (const std::string problem = areaLightProblem(light); !problem.empty())
        field.failKey(problem.substr(0, problem.find(':')).c_str(),
                      problem.substr(problem.find(':') + 2));
    return light;
}

} // namespace weave::scene::detail
