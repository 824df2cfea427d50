// Scene JSON: every object kind, material kind, camera and transform form parses as documented.
#include <cmath>

#include <catch2/catch.hpp>

#include "scene_test_util.hpp"
#include "weave/scene/scene_json.hpp"
#include "weave/scene/scene_loader.hpp"

using namespace weave::scene;

namespace {

Scene parse(const std::string& text, int w = 64, int h = 32) {
    return parseSceneJson(text, "scene.json", ".", w, h);
}

const char* kTriangle = R"("positions": [[0,0,0],[4,0,0],[0,4,0]], "indices": [[0,1,2]])";

std::string meshWith(const std::string& material) {
    return std::string(R"({"camera": {"type": "pixel"}, "objects": [{"type": "mesh", )") +
           kTriangle + R"(, "material": )" + material + "}]}";
}

} // namespace

TEST_CASE("the DESIGN.md example scene parses") {
    const Scene s = parse(R"({"camera": {"type": "pixel"}, "background": [0.1, 0.2, 0.3],
        "objects": [{"type": "mesh", "positions": [[0,0,0],[10,0,0],[0,10,0]],
                     "indices": [[0,1,2]], "material": {"type": "flat", "color": [1,0,0]}}]})");
    CHECK(s.camera.type == CameraType::pixel);
    CHECK(s.background == glm::vec3(0.1f, 0.2f, 0.3f));
    REQUIRE(s.objects.size() == 1);
    const Mesh& mesh = s.meshes[std::size_t(s.objects[0].mesh)];
    CHECK(mesh.positions[1] == glm::dvec3(10, 0, 0));
    CHECK(mesh.indices == std::vector<std::uint32_t>{0, 1, 2});
    // No uvs given: uv = object (x, y), so a checker's scale is in object units.
    CHECK(mesh.uvs[1] == glm::vec2(10, 0));
    const Material& m = s.materials[std::size_t(mesh.material)];
    CHECK(m.kind == MaterialKind::flat);
    CHECK(m.color == glm::vec3(1, 0, 0));
    CHECK(s.warnings.empty());
}

TEST_CASE("each material kind parses with its parameters and defaults") {
    SECTION("flat") {
        const Scene s = parse(meshWith(R"({"type": "flat", "color": [0.5, 2.0, 0]})"));
        CHECK(s.materials[0].color == glm::vec3(0.5f, 2.0f, 0.0f)); // HDR > 1 is allowed
    }
    SECTION("vertex_color, explicit and implied by colors") {
        const Scene a = parse(meshWith(R"({"type": "vertex_color", "color": [0.5, 0.5, 0.5]})"));
        CHECK(a.materials[0].kind == MaterialKind::vertexColor);
        const Scene b = parse(R"({"camera": {"type": "pixel"}, "objects": [{"type": "mesh",
            "positions": [[0,0,0],[4,0,0],[0,4,0]], "colors": [[1,0,0],[0,1,0],[0,0,1,0.5]]}]})");
        CHECK(b.materials[0].kind == MaterialKind::vertexColor); // no material + colors
        CHECK(b.materials[0].color == glm::vec3(1.0f));
        CHECK(b.meshes[0].colors[2] == glm::vec4(0, 0, 1, 0.5f));
        CHECK(b.meshes[0].indices.size() == 3); // no indices: consecutive triples
    }
    SECTION("checker") {
        const Scene s =
            parse(meshWith(R"({"type": "checker", "colors": [[1,1,1],[0,0,0]], "scale": 0.25})"));
        CHECK(s.materials[0].kind == MaterialKind::checker);
        CHECK(s.materials[0].checker.colors[0] == glm::vec3(1.0f));
        CHECK(s.materials[0].checker.scale == 0.25);
    }
    SECTION("zoneplate defaults follow the framebuffer") {
        const Scene s = parse(meshWith(R"({"type": "zoneplate"})"), 100, 40);
        const ZonePlateParams& z = s.materials[0].zoneplate;
        CHECK(z.center == glm::dvec2(50, 20)); // the framebuffer centre
        CHECK(z.radius == 50.0);               // max(W, H) / 2
        const Scene t = parse(meshWith(R"({"type": "zoneplate", "center": [3, 4], "radius": 9,
                                           "colors": [[0.1,0.1,0.1],[0.9,0.9,0.9]]})"));
        CHECK(t.materials[0].zoneplate.center == glm::dvec2(3, 4));
        CHECK(t.materials[0].zoneplate.radius == 9.0);
        CHECK(t.materials[0].zoneplate.bright == glm::vec3(0.9f));
    }
}

TEST_CASE("colors ignored by a non-vertex material are reported") {
    const Scene s = parse(R"({"camera": {"type": "pixel"}, "objects": [{"type": "mesh",
        "positions": [[0,0,0],[4,0,0],[0,4,0]], "colors": [[1,0,0],[0,1,0],[0,0,1]],
        "material": {"type": "flat", "color": [1,1,1]}}]})");
    REQUIRE(s.warnings.size() == 1);
    CHECK(s.warnings[0].find("objects[0].colors: ignored by the flat material") !=
          std::string::npos);
}

TEST_CASE("quad, plane and mesh attributes") {
    const Scene s = parse(R"({"camera": {"type": "pixel"}, "objects": [
        {"type": "quad", "min": [1, 2], "max": [5, 8], "z": 3, "material": {"type": "flat", "color": [1,1,1]}},
        {"type": "plane", "center": [0, -1, 0], "size": [10, 20], "divisions": 2,
         "material": {"type": "checker"}},
        {"type": "mesh", "positions": [[0,0,0],[1,0,0],[0,1,0]], "normals": [[0,0,1],[0,0,1],[0,0,1]],
         "uvs": [[0,0],[1,0],[0,1]], "material": {"type": "flat", "color": [0,0,0]}, "name": "tri"}]})");
    REQUIRE(s.objects.size() == 3);
    const Bounds quad = [&] {
        Bounds b;
        for (const auto& p : s.meshes[0].positions) b.add(p);
        return b;
    }();
    CHECK(quad.min == glm::dvec3(1, 2, 3));
    CHECK(quad.max == glm::dvec3(5, 8, 3));
    CHECK(s.meshes[1].triangleCount() == 8); // 2 x 2 cells of 2 triangles
    CHECK(s.meshes[1].positions[0] == glm::dvec3(-5, -1, -10));
    CHECK(s.meshes[2].uvs[1] == glm::vec2(1, 0));
    CHECK(s.objects[2].name == "tri");
}

TEST_CASE("transforms: translate, Euler and axis-angle rotation, scale, matrix") {
    auto transformOf = [](const std::string& t) {
        return parse(std::string(R"({"camera": {"type": "pixel"}, "objects": [{"type": "mesh", )") +
                     kTriangle + R"(, "material": {"type": "flat", "color": [1,1,1]}, )" + t +
                     "}]}")
            .objects[0]
            .transform;
    };
    const auto apply = [](const glm::dmat4& m, glm::dvec3 p) {
        return glm::dvec3(m * glm::dvec4(p, 1));
    };
    auto near = [](glm::dvec3 a, glm::dvec3 b) { return glm::length(a - b) < 1e-12; };
    // T * R * S: scale 2, then +90 degrees about z (x -> y), then translate.
    const glm::dmat4 a =
        transformOf(R"("transform": {"translate": [1,2,3], "rotate_deg": [0,0,90], "scale": 2})");
    CHECK(near(apply(a, {1, 0, 0}), {1, 4, 3}));
    const glm::dmat4 b =
        transformOf(R"("transform": {"rotate_deg": {"axis": [0,0,2], "angle": 90}})");
    CHECK(near(apply(b, {1, 0, 0}), {0, 1, 0})); // the axis need not be unit length
    // Euler order: about x first, then y: (0,1,0) -x90-> (0,0,1) -y90-> (1,0,0).
    const glm::dmat4 c = transformOf(R"("transform": {"rotate_deg": [90, 90, 0]})");
    CHECK(near(apply(c, {0, 1, 0}), {1, 0, 0}));
    // Column-major like glTF: the translation is in entries 12..14.
    const glm::dmat4 d = transformOf(R"("matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 7,8,9,1])");
    CHECK(near(apply(d, {0, 0, 0}), {7, 8, 9}));
    const glm::dmat4 e = transformOf(R"("transform": {"scale": [1, -1, 1]})");
    CHECK(near(apply(e, {0, 3, 0}), {0, -3, 0})); // a mirror is allowed
}

TEST_CASE("perspective camera fields and fitted near/far") {
    const Scene s = parse(R"({"camera": {"type": "perspective", "eye": [0,0,10], "target": [0,0,0],
        "up": [0,1,0], "fov": 30, "near": 0.5, "far": 50, "aperture": 0.1, "focus_distance": 8},
        "objects": [{"type": "quad", "min": [-1,-1], "max": [1,1], "material": {"type": "flat", "color": [1,1,1]}}]})");
    CHECK(s.camera.type == CameraType::perspective);
    CHECK(s.camera.fovYDegrees == 30.0);
    CHECK(s.camera.nearPlane == 0.5);
    CHECK(s.camera.farPlane == 50.0);
    CHECK(s.camera.aperture == 0.1);
    CHECK(s.camera.focusDistance == 8.0);
    CHECK(s.features().hasAperture);
    const Scene f = parse(R"({"camera": {"type": "perspective", "eye": [0,0,10], "target": [0,0,0]},
        "objects": [{"type": "quad", "min": [-1,-1], "max": [1,1], "material": {"type": "flat", "color": [1,1,1]}}]})");
    // The quad lies at distance 10 to sqrt(102): near/far bracket it; focus defaults to |target -
    // eye|.
    CHECK(f.camera.nearPlane < 10.0);
    CHECK(f.camera.farPlane > std::sqrt(102.0));
    CHECK(f.camera.focusDistance == 10.0);
    CHECK(f.camera.aperture == 0.0);
    CHECK(f.camera.fovYDegrees == 45.0);
}

TEST_CASE("pixel camera depth_range") {
    const Scene s = parse(
        R"({"camera": {"type": "pixel", "depth_range": [-5, 5]}, "objects": [)"
        R"({"type": "quad", "min": [0,0], "max": [1,1], "material": {"type": "flat", "color": [1,1,1]}}]})");
    CHECK_FALSE(s.camera.autoDepthRange);
    CHECK(s.camera.depthNear == -5.0);
    CHECK(s.camera.depthFar == 5.0);
}

TEST_CASE("loadSceneFile reads JSON files and glTF objects relative to them") {
    const weave::scene::test::TempDir dir("json");
    const auto file = dir.write("scene.json", meshWith(R"({"type": "flat", "color": [1,1,1]})"));
    const Scene s = loadSceneFile(file, 16, 16);
    CHECK(s.name == file.string());
    CHECK(s.objects.size() == 1);
    const auto helmet =
        weave::scene::test::sharedData("gltf/FlightHelmet_bevy512/FlightHelmet.gltf");
    if (helmet.empty()) return;
    const auto withGltf = dir.write(
        "helmet.json", R"({"camera": {"type": "perspective", "eye": [0,0.3,1.5],
        "target": [0,0.3,0]}, "objects": [{"type": "gltf", "file": ")" +
                           helmet.string() +
                           R"(", "transform": {"translate": [100, 0, 0]}, "name": "helmet"}]})");
    const Scene h = loadSceneFile(withGltf, 16, 16);
    CHECK(h.features().triangleCount == 94722); // the asset's count (shared/data README)
    CHECK(h.bounds().min.x > 99.0);             // the object transform applies on top of the nodes
    CHECK(h.objects[0].name.rfind("helmet", 0) == 0);
}

TEST_CASE("a scene without a camera is framed as a glTF file is, and without near and far they "
          "are fitted") {
    // fitCamera: a perspective camera aimed at the bounds' centre whose near and far bracket
    // the bounding sphere; near > 0 (the old rule asked for both in the file).
    const std::string mesh =
        R"({"type": "mesh", "positions": [[0,0,0],[2,0,0],[0,2,0]], "material": {"type": "flat", "color": [1,1,1]}})";
    const Scene framed = parseSceneJson(R"({"objects": [)" + mesh + "]}", "s.json", ".", 64, 48);
    CHECK(framed.camera.type == CameraType::perspective);
    CHECK(framed.camera.target.x == Approx(1.0));
    CHECK(framed.camera.target.y == Approx(1.0));
    const double distance = glm::length(framed.camera.eye - framed.camera.target);
    const double radius = std::sqrt(2.0); // half the diagonal of the 2 x 2 x 0 box
    CHECK(framed.camera.nearPlane > 0.0);
    CHECK(framed.camera.nearPlane < distance - radius);
    CHECK(framed.camera.farPlane > distance + radius);
    // An explicit eye without near and far: near 0.9 x the distance to the nearest point of
    // the bounds (the eye is 3 above the triangle's plane), far past the farthest corner.
    const Scene fitted = parseSceneJson(
        R"({"camera": {"type": "perspective", "eye": [0, 0, 3], "target": [0, 0, 0]}, "objects": [)" +
            mesh + "]}",
        "s.json", ".", 64, 48);
    CHECK(fitted.camera.nearPlane == Approx(2.7));
    CHECK(fitted.camera.farPlane == Approx(std::sqrt(4.0 + 4.0 + 9.0) * 1.01));
}
