// Scene types: bounds, features for the frame plan, validation, render geometry layout.
#include <catch2/catch.hpp>

#include "scene_test_util.hpp"
#include "weave/scene/render_geometry.hpp"
#include "weave/scene/shapes.hpp"

using namespace weave::scene;
using weave::scene::test::checkMessage;
using weave::scene::test::sceneErrorOf;

namespace {

Scene twoQuads(double z0, double z1, glm::dvec2 offset) {
    Scene scene;
    scene.name = "two-quads";
    scene.materials.push_back(Material{});
    addObject(scene, makeQuad({0, 0}, {10, 10}, z0));
    addObject(scene, makeQuad(offset, offset + glm::dvec2(10, 10), z1));
    return scene;
}

} // namespace

TEST_CASE("bounds cover every transformed object") {
    Scene scene = twoQuads(0, 0, {20, 0});
    scene.objects[1].transform = translation({0, 0, 5});
    const Bounds b = scene.bounds();
    // Quad 0 spans [0,10]^2 at z 0; quad 1 spans [20,30]x[0,10] moved to z 5.
    CHECK(b.min == glm::dvec3(0, 0, 0));
    CHECK(b.max == glm::dvec3(30, 10, 5));
}

TEST_CASE("needsDepth is false exactly when submission order gives the same image") {
    // All geometry in one plane: equal depths everywhere, LESS_OR_EQUAL keeps the later draw.
    CHECK_FALSE(twoQuads(1, 1, {5, 5}).features().needsDepth);
    // Different z but disjoint screen rectangles: nothing overlaps.
    CHECK_FALSE(twoQuads(1, 2, {20, 0}).features().needsDepth);
    // Different z and overlapping: the depth order decides.
    CHECK(twoQuads(1, 2, {5, 5}).features().needsDepth);
    // A perspective view of one planar object needs none either; of two planes at an angle it does.
    Scene plane;
    plane.camera.type = CameraType::perspective;
    plane.materials.push_back(Material{});
    addObject(plane, makePlane({0, 0, 0}, {10, 10}, 4));
    CHECK_FALSE(plane.features().needsDepth);
    addObject(plane, makeQuad({0, 0}, {1, 1}, -3));
    CHECK(plane.features().needsDepth);
}

TEST_CASE("features summarise the materials that are drawn") {
    Scene scene = twoQuads(0, 0, {20, 0});
    Material checker;
    checker.kind = MaterialKind::checker;
    Material textured;
    textured.kind = MaterialKind::texture;
    textured.texture.alphaMode = AlphaMode::mask;
    scene.materials.push_back(checker);
    scene.materials.push_back(textured); // never referenced: must not count
    scene.meshes[1].material = 1;
    const SceneFeatures f = scene.features();
    CHECK(f.usesFlat);
    CHECK(f.usesChecker);
    CHECK_FALSE(f.usesTexture);
    CHECK_FALSE(f.usesAlphaMask);
    CHECK_FALSE(f.hasTextures);
    CHECK_FALSE(f.hasMotion); // nothing moves
    CHECK_FALSE(f.hasAperture);
    CHECK(f.triangleCount == 4); // two quads of two triangles
    CHECK(f.vertexCount == 8);
    CHECK(f.objectCount == 2);
}

TEST_CASE("validateScene names the broken part") {
    Scene scene = twoQuads(0, 0, {20, 0});
    validateScene(scene);
    Scene badIndex = scene;
    badIndex.meshes[0].indices[4] = 9;
    checkMessage(sceneErrorOf([&] { validateScene(badIndex); }),
                 {"two-quads: meshes[0].indices[4]", "9 out of range (4 positions)"});
    Scene badMaterial = scene;
    badMaterial.meshes[1].material = 3;
    checkMessage(sceneErrorOf([&] { validateScene(badMaterial); }), {"meshes[1].material"});
    Scene nan = scene;
    nan.objects[0].transform[0][0] = std::nan("");
    checkMessage(sceneErrorOf([&] { validateScene(nan); }), {"objects[0].transform", "not finite"});
    Scene empty;
    empty.name = "empty";
    checkMessage(sceneErrorOf([&] { validateScene(empty); }), {"empty: objects", "no objects"});
}

TEST_CASE("render geometry: one vertex and index array, one draw per object") {
    Scene scene = twoQuads(0, 1, {20, 0});
    scene.meshes[1].colors.assign(4, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
    const RenderGeometry g = buildRenderGeometry(scene, 64, 32);
    REQUIRE(g.draws.size() == 2);
    CHECK(g.vertices.size() == 8);
    CHECK(g.indices.size() == 12);
    // Draw 1 starts after draw 0's six indices and its indices point past draw 0's vertices.
    CHECK(g.draws[1].firstIndex == 6);
    CHECK(g.draws[1].indexCount == 6);
    CHECK(g.draws[1].object == 1);
    for (std::uint32_t i = 6; i < 12; ++i) CHECK(g.indices[i] >= 4);
    // Absent colours are white; given ones are kept; quads carry normals -z and uv = (x, y).
    CHECK(g.vertices[0].color == glm::vec4(1.0f));
    CHECK(g.vertices[5].color == glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
    CHECK(g.vertices[0].normal == glm::vec3(0, 0, -1));
    CHECK(g.vertices[6].uv ==
          glm::vec2(float(g.vertices[6].position.x), float(g.vertices[6].position.y)));
    CHECK(g.triangleCount() == 4);
}

TEST_CASE("render geometry generates unit normals where the mesh has none") {
    Scene scene;
    scene.materials.push_back(Material{});
    addObject(scene, makeTriangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}), scaling({2, 2, 2}));
    const RenderGeometry g = buildRenderGeometry(scene, 8, 8);
    // Counter-clockwise in the xy plane: +z by the right-hand rule, unit length after scaling.
    for (const auto& v : g.vertices) CHECK(v.normal == glm::vec3(0, 0, 1));
}

TEST_CASE(
    "render geometry: single-sided draws cull, mirrored objects keep counter-clockwise fronts") {
    Scene scene;
    scene.materials.push_back(Material{});
    Material single;
    single.doubleSided = false;
    scene.materials.push_back(single);
    Mesh triangle = makeTriangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    addObject(scene, triangle, glm::dmat4(1.0));
    triangle.material = 1;
    addObject(scene, triangle, scaling({-1, 1, 1})); // mirrored: clockwise unless rewound
    const RenderGeometry g = buildRenderGeometry(scene, 8, 8);
    REQUIRE(g.draws.size() == 2);
    CHECK_FALSE(g.draws[0].cullBackFaces);
    CHECK(g.draws[1].cullBackFaces);
    // The signed area of each triangle as rendered (xy of the camera-relative positions):
    // the plain and the mirrored copy wind the same way.
    const auto area = [&](std::size_t t) {
        const glm::vec3 a = g.vertices[g.indices[3 * t]].position,
                        b = g.vertices[g.indices[3 * t + 1]].position,
                        c = g.vertices[g.indices[3 * t + 2]].position;
        return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    };
    CHECK(area(0) > 0.0f);
    CHECK(area(1) > 0.0f);
}

TEST_CASE("render geometry rejects framebuffer sizes outside 1..65536") {
    Scene scene = twoQuads(0, 0, {20, 0});
    checkMessage(sceneErrorOf([&] { buildRenderGeometry(scene, 0, 5); }), {"two-quads", "0x5"});
    checkMessage(sceneErrorOf([&] { buildRenderGeometry(scene, 5, 70000); }), {"5x70000"});
}
