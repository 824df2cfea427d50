// The area light of soft shadows (scene/light.hpp): its scene JSON object, strict bad-input
// messages naming file and field, its shading formula and the built-in soft-shadows scene.
#include <cmath>

#include <catch2/catch.hpp>

#include "scene_test_util.hpp"
#include "weave/scene/builtin_scenes.hpp"
#include "weave/scene/light.hpp"
#include "weave/scene/scene_json.hpp"

using namespace weave::scene;
using weave::scene::test::checkMessage;
using weave::scene::test::sceneErrorOf;

namespace {

const std::string kGround =
    R"({"type": "quad", "min": [0, 0], "max": [64, 64], "material": {"type": "flat", "color": [1, 1, 1]}})";

std::string withLight(const std::string& light) {
    return R"({"camera": {"type": "pixel"}, "objects": [)" + kGround + ", " + light + "]}";
}

std::string lightWith(const std::string& extra) {
    return R"({"type": "area_light", "corner": [10, 10, -50], "edge_u": [4, 0, 0], "edge_v": [0, 4, 0])" +
           extra + "}";
}

Scene parse(const std::string& text) {
    return parseSceneJson(text, "scene.json", ".", 64, 64);
}

std::string errorOf(const std::string& text) {
    return sceneErrorOf([&] { parse(text); });
}

} // namespace

TEST_CASE("an area_light object sets the scene's light, every field read") {
    const Scene s = parse(withLight(lightWith(
        R"(, "color": [1, 0.5, 0.25], "intensity": 2, "ambient": 0.3, "shadow_map": 256, "name": "key")")));
    REQUIRE(s.areaLight);
    const AreaLight& l = *s.areaLight;
    CHECK(l.corner == glm::dvec3(10, 10, -50));
    CHECK(l.edgeU == glm::dvec3(4, 0, 0));
    CHECK(l.edgeV == glm::dvec3(0, 4, 0));
    CHECK(l.color == glm::vec3(1.0f, 0.5f, 0.25f));
    CHECK(l.intensity == 2.0);
    CHECK(l.ambient == 0.3);
    CHECK(l.shadowMapSize == 256);
    CHECK(l.normal() == glm::dvec3(0, 0, 1)); // cross(u, v): towards +z, the ground
    CHECK(l.point(0.5, 0.25) == glm::dvec3(12, 11, -50));
    CHECK(s.objects.size() == 1); // the light adds no geometry
    const SceneFeatures f = s.features();
    CHECK(f.hasAreaLight);
    CHECK(f.shadowMapSize == 256);
    // Defaults.
    const AreaLight d = *parse(withLight(lightWith(""))).areaLight;
    CHECK(d.color == glm::vec3(1.0f));
    CHECK(d.intensity == 1.0);
    CHECK(d.ambient == 0.15);
    CHECK(d.shadowMapSize == 512);
    CHECK_FALSE(
        parse(
            withLight(
                R"({"type": "quad", "min": [1, 1], "max": [2, 2], "z": -1, "material": {"type": "flat", "color": [1, 0, 0]}})"))
            .features()
            .hasAreaLight);
}

TEST_CASE("bad area lights give one-line errors naming file and field") {
    struct Case {
        const char* why;
        std::string text;
        std::initializer_list<const char*> fragments;
    };
    const Case cases[] = {
        {"unknown key",
         withLight(lightWith(R"(, "radius": 2)")),
         {"scene.json", "objects[1]", "radius"}},
        {"missing corner",
         withLight(R"({"type": "area_light", "edge_u": [1, 0, 0], "edge_v": [0, 1, 0]})"),
         {"scene.json", "objects[1].corner", "missing"}},
        {"zero edge",
         withLight(
             R"({"type": "area_light", "corner": [0, 0, -5], "edge_u": [0, 0, 0], "edge_v": [0, 1, 0]})"),
         {"scene.json", "objects[1].edge_u", "non-zero"}},
        {"parallel edges",
         withLight(
             R"({"type": "area_light", "corner": [0, 0, -5], "edge_u": [1, 1, 0], "edge_v": [2, 2, 0]})"),
         {"scene.json", "objects[1].edge_v", "parallel", "degenerate"}},
        {"edge not a vector",
         withLight(
             R"({"type": "area_light", "corner": [0, 0, -5], "edge_u": "x", "edge_v": [0, 1, 0]})"),
         {"scene.json", "objects[1].edge_u", "3 numbers"}},
        {"number overflow (no NaN in JSON)",
         withLight(lightWith(R"(, "intensity": 1e400)")),
         {"scene.json", "1e400", "not a finite double"}},
        {"negative intensity",
         withLight(lightWith(R"(, "intensity": -1)")),
         {"objects[1].intensity"}},
        {"negative ambient", withLight(lightWith(R"(, "ambient": -0.1)")), {"objects[1].ambient"}},
        {"negative colour", withLight(lightWith(R"(, "color": [1, -1, 1])")), {"objects[1].color"}},
        {"shadow map too small",
         withLight(lightWith(R"(, "shadow_map": 8)")),
         {"objects[1].shadow_map"}},
        {"shadow map too large",
         withLight(lightWith(R"(, "shadow_map": 8192)")),
         {"objects[1].shadow_map"}},
        {"huge corner",
         withLight(
             R"({"type": "area_light", "corner": [1e13, 0, -5], "edge_u": [1, 0, 0], "edge_v": [0, 1, 0]})"),
         {"objects[1].corner", "1e12"}},
        {"two lights",
         withLight(lightWith("") + ", " + lightWith("")),
         {"objects[2]", "at most one area light"}},
    };
    for (const Case& c : cases) {
        INFO(c.why);
        checkMessage(errorOf(c.text), c.fragments);
    }
}

TEST_CASE("validateScene checks a light set in code") {
    Scene s = makeBuiltinScene("soft-shadows", 64, 64);
    s.areaLight->edgeV = glm::dvec3(std::nan(""), 0.0, 0.0);
    checkMessage(sceneErrorOf([&] { validateScene(s); }),
                 {"soft-shadows", "area_light.edge_v", "not finite"});
    s.areaLight->edgeV = s.areaLight->edgeU * -3.0;
    checkMessage(sceneErrorOf([&] { validateScene(s); }), {"area_light.edge_v", "parallel"});
}

TEST_CASE("lightShading: ambient plus the unshadowed Lambert term from the light point") {
    AreaLight light;
    light.corner = {-1, 2, -1};
    light.edgeU = {2, 0, 0};
    light.edgeV = {0, 0, 2}; // normal -y: shines down
    light.intensity = 0.5;
    light.ambient = 0.25;
    light.color = {1.0f, 0.5f, 1.0f};
    const glm::dvec3 albedo(0.8, 0.8, 0.4);
    // Straight below the point, facing it: cos = 1.
    const glm::dvec3 lit = lightShading(light, albedo, {0, 0, 0}, {0, 1, 0}, {0, 2, 0}, true);
    CHECK(lit.x == Approx(0.8 * (0.25 + 0.5)));
    CHECK(lit.y == Approx(0.8 * (0.25 + 0.25)));
    // At 45 degrees: cos = 1/sqrt(2); the normal need not be unit length.
    const glm::dvec3 slanted = lightShading(light, albedo, {2, 0, 0}, {0, 3, 0}, {0, 2, 0}, true);
    CHECK(slanted.z == Approx(0.4 * (0.25 + 0.5 / std::sqrt(2.0))));
    // Shadowed, facing away, or above the light's plane: only the ambient term.
    for (const glm::dvec3 v : {lightShading(light, albedo, {0, 0, 0}, {0, 1, 0}, {0, 2, 0}, false),
                               lightShading(light, albedo, {0, 0, 0}, {0, -1, 0}, {0, 2, 0}, true),
                               lightShading(light, albedo, {0, 3, 0}, {0, -1, 0}, {0, 2, 0}, true)})
        CHECK(v.x == Approx(0.8 * 0.25));
}

TEST_CASE("soft-shadows is a built-in scene with an area light over a ground and occluders") {
    const Scene s = makeBuiltinScene("soft-shadows", 128, 96);
    REQUIRE(s.areaLight);
    CHECK(areaLightProblem(*s.areaLight).empty());
    CHECK(s.areaLight->normal().y == Approx(-1.0)); // shines down onto the ground
    CHECK(s.camera.type == CameraType::perspective);
    CHECK(s.objects.size() == 5);
    const SceneFeatures f = s.features();
    CHECK(f.hasAreaLight);
    CHECK(f.needsDepth);
    CHECK_FALSE(f.hasMotion);
    // Every occluder lies below the light (y = 5) and above or on the ground (y = 0).
    const Bounds b = s.bounds();
    CHECK(b.min.y == 0.0);
    CHECK(b.max.y < s.areaLight->corner.y);
    for (const auto& name : {"fence", "wheel", "triangles"})
        CHECK_FALSE(makeBuiltinScene(name, 64, 64).features().hasAreaLight);
}
