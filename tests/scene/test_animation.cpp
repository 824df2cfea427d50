// glTF animation and skinning on the CPU (animation.hpp): interpolation against hand-computed
// values, the rig's hierarchy, skinning, the loader on small hand-made files and on the Fox,
// and bad input.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <numbers>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "scene_test_util.hpp"
#include "weave/scene/animation.hpp"
#include "weave/scene/gltf_loader.hpp"
#include "weave/scene/render_geometry.hpp"
#include "weave/scene/scene_loader.hpp"

using namespace weave::scene;
using weave::scene::test::checkMessage;
using weave::scene::test::sceneErrorOf;
using weave::scene::test::TempDir;
using Json = nlohmann::json;

namespace {

AnimationSampler sampler(Interpolation interpolation, std::vector<double> times, int components,
                         std::vector<double> values) {
    return {interpolation, std::move(times), components, std::move(values)};
}

bool near(const glm::dvec4& a, const glm::dvec4& b, double eps = 1e-12) {
    return glm::length(a - b) < eps;
}

// One skinned triangle under a two-joint skeleton, with an animation "Move" that translates
// joint 1 by (0, 2, 0) per second (LINEAR, keys at 0 and 1) and one "Hold" (STEP); the mesh
// node sits under a parent with a matrix. Written as name.gltf + name.bin.
struct SkinnedTriangle {
    Json gltf;
    std::vector<float> bin;

    SkinnedTriangle() {
        // positions (3 x vec3), joints (3 x u8vec4 = 3 floats of bytes), weights (3 x vec4),
        // inverse bind matrices (2 x mat4), times (2), translations (2 x vec3)
        const std::vector<float> positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        const std::vector<float> weights = {1, 0, 0, 0, 0.5f, 0.5f, 0, 0, 0, 1, 0, 0};
        std::vector<float> ibm(32, 0.0f);
        for (int m = 0; m < 2; ++m)
            for (int i = 0; i < 4; ++i) ibm[std::size_t(m * 16 + i * 5)] = 1.0f;
        const std::vector<float> times = {0, 1};
        const std::vector<float> moves = {0, 0, 0, 0, 2, 0};
        std::size_t offset = 0;
        auto view = [&](const std::vector<float>& data) {
            bin.insert(bin.end(), data.begin(), data.end());
            Json v = {{"buffer", 0}, {"byteOffset", offset * 4}, {"byteLength", data.size() * 4}};
            offset += data.size();
            gltf["bufferViews"].push_back(v);
            return int(gltf["bufferViews"].size()) - 1;
        };
        // Joint bytes (0,0,0,0), (0,1,0,0), (0,1,0,0) packed into 3 floats' worth of bytes:
        // with the weights, vertex 0 on joint 0, vertex 1 half on each, vertex 2 on joint 1.
        std::vector<float> jointWords(3, 0.0f);
        const std::uint8_t bytes[12] = {0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0};
        std::memcpy(jointWords.data(), bytes, 12);
        gltf = {{"asset", {{"version", "2.0"}}}, {"bufferViews", Json::array()}};
        const int vp = view(positions), vj = view(jointWords), vw = view(weights), vi = view(ibm),
                  vt = view(times), vm = view(moves);
        gltf["accessors"] = Json::array({
            {{"bufferView", vp}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
            {{"bufferView", vj}, {"componentType", 5121}, {"count", 3}, {"type", "VEC4"}},
            {{"bufferView", vw}, {"componentType", 5126}, {"count", 3}, {"type", "VEC4"}},
            {{"bufferView", vi}, {"componentType", 5126}, {"count", 2}, {"type", "MAT4"}},
            {{"bufferView", vt}, {"componentType", 5126}, {"count", 2}, {"type", "SCALAR"}},
            {{"bufferView", vm}, {"componentType", 5126}, {"count", 2}, {"type", "VEC3"}},
        });
        gltf["meshes"] = Json::array(
            {{{"primitives",
               Json::array(
                   {{{"attributes", {{"POSITION", 0}, {"JOINTS_0", 1}, {"WEIGHTS_0", 2}}}}})}}});
        gltf["nodes"] = Json::array({
            {{"name", "body"}, {"mesh", 0}, {"skin", 0}},
            {{"name", "root"}, {"children", {2}}},
            {{"name", "joint1"}},
        });
        gltf["skins"] = Json::array({{{"joints", {1, 2}}, {"inverseBindMatrices", 3}}});
        gltf["animations"] = Json::array({
            {{"name", "Move"},
             {"samplers", Json::array({{{"input", 4}, {"output", 5}}})},
             {"channels",
              Json::array({{{"sampler", 0}, {"target", {{"node", 2}, {"path", "translation"}}}}})}},
            {{"name", "Hold"},
             {"samplers", Json::array({{{"input", 4}, {"output", 5}, {"interpolation", "STEP"}}})},
             {"channels",
              Json::array({{{"sampler", 0}, {"target", {{"node", 2}, {"path", "translation"}}}}})}},
        });
        gltf["scenes"] = Json::array({{{"nodes", {0, 1}}}});
    }

    std::filesystem::path write(const TempDir& dir, const std::string& name) {
        gltf["buffers"] = Json::array({{{"uri", name + ".bin"}, {"byteLength", bin.size() * 4}}});
        dir.write(name + ".bin",
                  std::string(reinterpret_cast<const char*>(bin.data()), bin.size() * 4));
        return dir.write(name + ".gltf", gltf.dump());
    }
};

} // namespace

TEST_CASE("animation samplers interpolate as glTF says") {
    // Translation from (0,0,0) at t=0 to (4,2,0) at t=2: a quarter of the way at t=0.5.
    const AnimationSampler linear = sampler(Interpolation::linear, {0, 2}, 3, {0, 0, 0, 4, 2, 0});
    CHECK(near(sampleAnimation(linear, AnimatedPath::translation, 0.5), {1, 0.5, 0, 0}));
    // Outside the keys the end values hold.
    CHECK(near(sampleAnimation(linear, AnimatedPath::translation, -1), {0, 0, 0, 0}));
    CHECK(near(sampleAnimation(linear, AnimatedPath::translation, 9), {4, 2, 0, 0}));
    // STEP holds the earlier key up to the next key time.
    const AnimationSampler step = sampler(Interpolation::step, {0, 2}, 3, {0, 0, 0, 4, 2, 0});
    CHECK(near(sampleAnimation(step, AnimatedPath::translation, 1.999), {0, 0, 0, 0}));
    CHECK(near(sampleAnimation(step, AnimatedPath::translation, 2.0), {4, 2, 0, 0}));
    // CUBICSPLINE, keys (in, value, out): p0 = 0 with out-tangent 1/s, p1 = 1 with in-tangent
    // 0, interval 2 s. At u = 1/2 the Hermite basis is (1/2, 1/8, 1/2, -1/8) on
    // (p0, 2 m0, p1, 2 m1): 0 + 0.25 + 0.5 + 0 = 0.75.
    const AnimationSampler cubic = sampler(Interpolation::cubicSpline, {0, 2}, 3,
                                           {9, 9, 9, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 9, 9, 9});
    CHECK(near(sampleAnimation(cubic, AnimatedPath::translation, 1.0), {0.75, 0, 0, 0}));
    CHECK(near(sampleAnimation(cubic, AnimatedPath::translation, 2.0), {1, 0, 0, 0}));
    // Rotation: identity to 90 degrees about z; half way is 45 degrees (slerp, not nlerp:
    // at u = 1/4 the angle is exactly 22.5 degrees).
    const double h = std::sqrt(0.5);
    const AnimationSampler turn =
        sampler(Interpolation::linear, {0, 1}, 4, {0, 0, 0, 1, 0, 0, h, h});
    const double a = std::numbers::pi / 16; // half of 22.5 degrees
    CHECK(near(sampleAnimation(turn, AnimatedPath::rotation, 0.25),
               {0, 0, std::sin(a), std::cos(a)}));
    // The second key negated is the same rotation: slerp takes the short way all the same.
    const AnimationSampler flipped =
        sampler(Interpolation::linear, {0, 1}, 4, {0, 0, 0, 1, 0, 0, -h, -h});
    const glm::dvec4 q = sampleAnimation(flipped, AnimatedPath::rotation, 0.25);
    CHECK(near(q * (q.w < 0 ? -1.0 : 1.0), {0, 0, std::sin(a), std::cos(a)}));
    // A cubic rotation is normalised: the value keys 2 q halfway lerp to a length of 2.
    const AnimationSampler cubicTurn =
        sampler(Interpolation::cubicSpline, {0, 1}, 4,
                {0, 0, 0, 0, 0, 0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 0, 0, 0});
    CHECK(near(sampleAnimation(cubicTurn, AnimatedPath::rotation, 0.5), {0, 0, 0, 1}));
}

TEST_CASE("animation time wraps into the key range") {
    Animation a;
    a.start = 1.0;
    a.end = 3.0;
    CHECK(animationTime(a, 2.5) == 2.5);
    CHECK(animationTime(a, 3.0) == 3.0); // the last key itself, not the first
    CHECK(animationTime(a, 4.0) == Approx(2.0));
    CHECK(animationTime(a, 0.5) == Approx(2.5));
}

TEST_CASE("node world transforms compose the animated parent first") {
    Rig rig;
    rig.root[3] = glm::dvec4(0, 0, 10, 1); // the file placed 10 units along z
    rig.nodes.resize(2);
    rig.nodes[1].parent = 0;
    rig.nodes[1].translation = {1, 0, 0};
    Animation a;
    a.samplers.push_back(sampler(Interpolation::linear, {0, 1}, 3, {0, 0, 0, 0, 4, 0}));
    a.channels.push_back({0, AnimatedPath::translation, 0});
    a.end = 1.0;
    rig.animations.push_back(a);
    CHECK(glm::dvec3(nodeWorldTransforms(rig, 0.5)[1][3]) == glm::dvec3(1, 0, 10)); // rest pose
    rig.active = 0;
    CHECK(glm::dvec3(nodeWorldTransforms(rig, 0.5)[1][3]) == glm::dvec3(1, 2, 10));
    CHECK(nodeAnimated(rig, 1)); // through its parent
    // A rigid object on node 1 is carried between moments by one world-space transform.
    Scene scene;
    addMaterial(scene, Material{});
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh.indices = {0, 1, 2};
    const int o = addObject(scene, mesh, nodeWorldTransforms(rig, 0.0)[1]);
    scene.rigs.push_back(rig);
    scene.objects[std::size_t(o)].rig = 0;
    scene.objects[std::size_t(o)].node = 1;
    scene.shutter = {0.25, 0.75};
    validateScene(scene);
    CHECK(rigAnimationPlays(scene));
    const Object& object = scene.objects[0];
    const glm::dmat4 carried =
        objectMotionBetween(scene, object, 0.25, 0.75) * objectTransformAt(scene, object, 0.25);
    CHECK(glm::dvec3(carried[3]) == glm::dvec3(1, 3, 10)); // node 0 at y = 4 * 0.75
}

TEST_CASE("skinning: identity joints give the bind pose, a moved joint moves its weights") {
    Scene scene;
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    mesh.indices = {0, 1, 2};
    mesh.joints = {{0, 0, 0, 0}, {0, 1, 0, 0}, {1, 0, 0, 0}};
    mesh.weights = {{1, 0, 0, 0}, {0.5f, 0.5f, 0, 0}, {1, 0, 0, 0}};
    addMaterial(scene, Material{});
    const int o = addObject(scene, mesh);
    Rig rig;
    rig.nodes.resize(2);
    rig.skins.push_back({"skin", {0, 1}, {glm::dmat4(1.0), glm::dmat4(1.0)}});
    scene.rigs.push_back(rig);
    scene.objects[std::size_t(o)].rig = 0;
    scene.objects[std::size_t(o)].node = 0;
    scene.objects[std::size_t(o)].skin = 0;
    validateScene(scene);
    const SkinnedVertices rest = skinObject(scene, scene.objects[0], 0.0);
    CHECK(rest.positions == mesh.positions);
    CHECK(rest.normals[1] == glm::dvec3(0, 0, 1));
    // Joint 1 translated by (0, 0, 2): vertex 1 (half on it) moves by 1, vertex 2 by 2.
    scene.rigs[0].nodes[1].translation = {0, 0, 2};
    const SkinnedVertices moved = skinObject(scene, scene.objects[0], 0.0);
    CHECK(moved.positions[0] == glm::dvec3(0, 0, 0));
    CHECK(moved.positions[1] == glm::dvec3(1, 0, 1));
    CHECK(moved.positions[2] == glm::dvec3(0, 1, 2));
}

TEST_CASE("glTF skins and animations load, play by name or index, and pose at any time") {
    const TempDir dir("skin");
    SkinnedTriangle t;
    const auto file = t.write(dir, "tri");
    Scene scene;
    appendGltf(scene, file);
    REQUIRE(scene.rigs.size() == 1);
    const Rig& rig = scene.rigs[0];
    CHECK(rig.animations.size() == 2);
    CHECK(rig.active == -1); // nothing plays unless asked
    CHECK(animationNames(rig) == "Move, Hold");
    CHECK(findAnimation(rig, "Hold") == 1);
    CHECK(findAnimation(rig, "1") == 1);
    CHECK(findAnimation(rig, "Jump") == -1);
    REQUIRE(scene.objects.size() == 1);
    CHECK(scene.objects[0].skin == 0);
    CHECK(scene.meshes[0].joints[2] == glm::uvec4(0, 1, 0, 0));
    CHECK_FALSE(scene.features().hasMotion);

    // Through the scene JSON: "Move" over the shutter [0.25, 0.75] s.
    const auto json = dir.write("scene.json", R"({"camera": {"type": "pixel"},
        "shutter": [0.25, 0.75], "objects": [{"type": "gltf", "file": "tri.gltf", "animation": "Move"}]})");
    const Scene played = loadSceneFile(json, 8, 8);
    CHECK(played.rigs[0].active == 0);
    CHECK(played.features().hasMotion);
    CHECK(played.features().movingObjects == 1);
    // At t = 0.5 s joint 1 is at (0, 1, 0): vertex 2 (all on joint 1) at (0, 2, 0), vertex 1
    // (half) at (1, 0.5, 0).
    const SkinnedVertices pose = skinObject(played, played.objects[0], 0.5);
    CHECK(glm::length(pose.positions[2] - glm::dvec3(0, 2, 0)) < 1e-6);
    CHECK(glm::length(pose.positions[1] - glm::dvec3(1, 0.5, 0)) < 1e-6);
    // The render geometry is the pose at shutter open (0.25 s: joint 1 at y = 0.5).
    const RenderGeometry g = buildRenderGeometry(played, 8, 8);
    CHECK(g.vertices[2].position.y - g.vertices[0].position.y == Approx(1.5));
    // By index; a zero-length shutter does not move.
    const auto byIndex = dir.write("index.json", R"({"camera": {"type": "pixel"},
        "shutter": [0.5, 0.5], "objects": [{"type": "gltf", "file": "tri.gltf", "animation": 1}]})");
    const Scene held = loadSceneFile(byIndex, 8, 8);
    CHECK(held.rigs[0].active == 1);
    CHECK_FALSE(held.features().hasMotion);
    // Unknown names: one line listing what there is.
    const auto unknown = dir.write("unknown.json", R"({"camera": {"type": "pixel"},
        "objects": [{"type": "gltf", "file": "tri.gltf", "animation": "Jump"}]})");
    checkMessage(sceneErrorOf([&] { loadSceneFile(unknown, 8, 8); }),
                 {"unknown.json: objects[0].animation: no animation \"Jump\" in tri.gltf (it has: "
                  "Move, Hold)"});
}

TEST_CASE("malformed skins and animations are one-line SceneErrors naming the field") {
    const TempDir dir("badanim");
    auto errorOf = [&](const std::function<void(Json&)>& spoil) {
        SkinnedTriangle t;
        spoil(t.gltf);
        const auto file = t.write(dir, "bad");
        return sceneErrorOf([&] { loadSceneFile(file, 8, 8); });
    };
    checkMessage(
        errorOf([](Json& g) { g["animations"][0]["samplers"][0]["interpolation"] = "SMOOTH"; }),
        {"bad.gltf: animations[0].samplers[0].interpolation: unknown \"SMOOTH\""});
    checkMessage(errorOf([](Json& g) { g["animations"][0]["channels"][0]["target"]["node"] = 7; }),
                 {"bad.gltf: ", "node"});
    checkMessage(errorOf([](Json& g) { g["animations"][0]["channels"][0]["sampler"] = 3; }),
                 {"bad.gltf: ", "sampler"});
    checkMessage(errorOf([](Json& g) { g["accessors"][5]["count"] = 1; }),
                 {"bad.gltf: animations[0].samplers[0].output: 1 values for 2 keys (expected 2)"});
    checkMessage(errorOf([](Json& g) {
                     g["animations"][0]["samplers"][0]["interpolation"] = "CUBICSPLINE";
                 }),
                 {"bad.gltf: animations[0].samplers[0].output: 2 values for 2 keys (expected 6)"});
    checkMessage(errorOf([](Json& g) { g["skins"][0]["joints"] = {1}; }),
                 {"bad.gltf: nodes[0]: mesh ", "JOINTS_0 names joint 1 of a skin with 1 joints"});
    checkMessage(errorOf([](Json& g) {
                     g["skins"][0]["joints"] = {1, 9};
                 }),
                 {"bad.gltf: skins[0].joints: node 9 does not exist"});
    checkMessage(errorOf([](Json& g) { g["nodes"][0]["skin"] = 4; }),
                 {"bad.gltf: nodes[0].skin: 4 does not exist"});
    checkMessage(errorOf([](Json& g) {
                     g["nodes"][2]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
                 }),
                 {"bad.gltf: animations[0].channels[0].target.node: node 2 has a matrix"});
    checkMessage(
        errorOf([](Json& g) { g["meshes"][0]["primitives"][0]["attributes"].erase("WEIGHTS_0"); }),
        {"bad.gltf: meshes[0].primitives[0]: JOINTS_0 and WEIGHTS_0 come together"});
    // Morph weight channels are a warning, not an error.
    SkinnedTriangle t;
    t.gltf["animations"][1]["channels"][0]["target"]["path"] = "weights";
    Scene scene;
    appendGltf(scene, t.write(dir, "morph"));
    CHECK(std::any_of(scene.warnings.begin(), scene.warnings.end(), [](const std::string& w) {
        return w.find("morph target weight animation ignored") != std::string::npos;
    }));
}

TEST_CASE("the Fox plays animation 0 over the default shutter and moves its joints") {
    const auto file = test::sharedData("gltf/Fox/Fox.glb");
    if (file.empty()) return;
    const Scene fox = loadSceneFile(file, 64, 64);
    REQUIRE(fox.rigs.size() == 1);
    CHECK(animationNames(fox.rigs[0]) == "Survey, Walk, Run"); // PROVENANCE.md
    CHECK(fox.rigs[0].active == 0);
    CHECK(fox.shutter.close == kGltfDefaultShutter);
    CHECK(fox.rigs[0].skins[0].joints.size() == 24);
    CHECK(fox.features().hasMotion);
    const Object& object = fox.objects[0];
    REQUIRE(object.skin == 0);
    // Skinned in the rest pose, the Fox is its bind pose placed by its node (the file's
    // inverse bind matrices match its skeleton), up to float rounding of the file's numbers.
    Scene rest = fox;
    rest.rigs[0].active = -1;
    const SkinnedVertices restPose = skinObject(rest, rest.objects[0], 0.0);
    const Mesh& mesh = fox.meshes[std::size_t(object.mesh)];
    double worst = 0.0;
    for (std::size_t v = 0; v < mesh.positions.size(); ++v)
        worst = std::max(
            worst, glm::length(restPose.positions[v] -
                               glm::dvec3(object.transform * glm::dvec4(mesh.positions[v], 1))));
    CHECK(worst < 1e-3);
    // Poses a second apart differ (Survey turns the head).
    const SkinnedVertices a = skinObject(fox, object, 0.0), b = skinObject(fox, object, 1.0);
    double moved = 0.0;
    for (std::size_t v = 0; v < a.positions.size(); ++v)
        moved = std::max(moved, glm::length(a.positions[v] - b.positions[v]));
    CHECK(moved > 1.0);
}
