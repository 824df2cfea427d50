// Scene JSON bad input: every case is one SceneError line naming the file and the field.
#include <catch2/catch.hpp>

#include "scene_test_util.hpp"
#include "weave/scene/scene_json.hpp"
#include "weave/scene/scene_loader.hpp"

using namespace weave::scene;
using weave::scene::test::checkMessage;
using weave::scene::test::sceneErrorOf;

namespace {

std::string errorOf(const std::string& text) {
    return sceneErrorOf([&] { parseSceneJson(text, "scene.json", ".", 64, 64); });
}

// A valid scene with one object whose JSON is `object` and camera `camera`.
std::string withObject(const std::string& object,
                       const std::string& camera = R"({"type": "pixel"})") {
    return R"({"camera": )" + camera + R"(, "objects": [)" + object + "]}";
}

const std::string kFlat = R"("material": {"type": "flat", "color": [1,1,1]})";
const std::string kTri = R"("type": "mesh", "positions": [[0,0,0],[1,0,0],[0,1,0]])";

std::string tri(const std::string& extra) {
    return "{" + kTri + ", " + kFlat + extra + "}";
}

std::string perspective(const std::string& fields) {
    return withObject(tri(""), R"({"type": "perspective", "eye": [0,0,5], "target": [0,0,0])" +
                                   fields + "}");
}

struct BadCase {
    const char* why;
    std::string text;
    std::vector<const char*> fragments;
};

} // namespace

TEST_CASE("bad scene JSON gives one-line errors naming file and field") {
    const BadCase cases[] = {
        {"malformed JSON reports line and column",
         "{\n\"camera\": {\"type\": \"pixel\"},\n \"objects\": [,]}",
         {"scene.json: malformed JSON", "line 3, column"}},
        {"1e400 overflows a double (JSON cannot hold Inf)",
         withObject(tri(R"(, "transform": {"scale": 1e400})")),
         {"scene.json", "overflow", "1e400", "line 1"}},
        {"duplicate keys would silently override",
         withObject(R"({"type": "quad", "type": "mesh"})"),
         {"scene.json: objects[0].type: duplicate key"}},
        {"unknown top-level key",
         R"({"camera": {"type": "pixel"}, "objects": [], "lights": []})",
         {"scene.json: lights: unknown key", "allowed here"}},
        {"unknown object key",
         withObject(tri(R"(, "colour": [1,1,1])")),
         {"objects[0].colour: unknown key"}},
        {"unknown material key",
         withObject("{" + kTri +
                    R"(, "material": {"type": "flat", "color": [1,1,1], "gloss": 1}})"),
         {"objects[0].material.gloss: unknown key"}},
        {"unknown object type",
         withObject(R"({"type": "sphere"})"),
         {"objects[0].type", "unknown object type \"sphere\"", "mesh, quad"}},
        {"unknown material type",
         withObject("{" + kTri + R"(, "material": {"type": "phong"}})"),
         {"objects[0].material.type", "\"phong\"", "flat, vertex_color"}},
        {"unknown camera type",
         withObject(tri(""), R"({"type": "fisheye"})"),
         {"camera.type", "\"fisheye\""}},
        {"colour of two numbers",
         withObject("{" + kTri + R"(, "material": {"type": "flat", "color": [1,1]}})"),
         {"scene.json: objects[0].material.color: expected 3 numbers"}},
        {"negative colour",
         withObject("{" + kTri + R"(, "material": {"type": "flat", "color": [1,-1,0]}})"),
         {"objects[0].material.color[1]", ">= 0"}},
        {"string where a number belongs",
         withObject(tri(R"(, "transform": {"translate": [1,"2",3]})")),
         {"objects[0].transform.translate[1]: expected a number, got a string"}},
        {"missing objects", R"({"camera": {"type": "pixel"}})", {"scene.json: objects: missing"}},
        {"no camera and nothing to frame",
         R"({"objects": [{"type": "area_light", "corner": [0, 0, 0], "edge_u": [1, 0, 0],
            "edge_v": [0, 1, 0]}]})",
         {"scene.json: nothing to frame"}},
        {"empty objects",
         R"({"camera": {"type": "pixel"}, "objects": []})",
         {"scene.json: objects: empty"}},
        {"missing material", withObject("{" + kTri + "}"), {"objects[0].material: missing"}},
        {"index out of range",
         withObject("{" + kTri + R"(, "indices": [[0,1,3]], )" + kFlat + "}"),
         {"objects[0].indices[0][2]", "index 3 out of range (3 positions)"}},
        {"negative index",
         withObject("{" + kTri + R"(, "indices": [[0,-1,2]], )" + kFlat + "}"),
         {"objects[0].indices[0][1]", "non-negative integer"}},
        {"too few positions",
         withObject(R"({"type": "mesh", "positions": [[0,0,0]], )" + kFlat + "}"),
         {"objects[0].positions", "at least 3"}},
        {"attribute count mismatch",
         withObject(tri(R"(, "uvs": [[0,0]])")),
         {"objects[0].uvs", "1 entries for 3 positions"}},
        {"absurd coordinate",
         withObject(R"({"type": "mesh", "positions": [[0,0,0],[1e13,0,0],[0,1,0]], )" + kFlat +
                    "}"),
         {"objects[0].positions[1][0]", "beyond 1e12"}},
        {"NaN from a matrix product (1e200 * 1e200 overflows)",
         withObject(R"({"type": "mesh", "positions": [[0,0,0],[1e11,0,0],[0,1,0]], )" + kFlat +
                    R"(, "transform": {"scale": [1e200, 1e200, 1e200]}})"),
         {"objects[0].transform", "not finite"}},
        {"world position beyond range after transform",
         withObject(tri(R"(, "transform": {"translate": [2e12, 0, 0]})")),
         {"objects[0]", "beyond 1e12"}},
        {"zero scale is degenerate",
         withObject(tri(R"(, "transform": {"scale": [1, 0, 1]})")),
         {"objects[0].transform.scale", "non-zero"}},
        {"transposed matrix",
         withObject(tri(R"(, "matrix": [1,0,0,5, 0,1,0,0, 0,0,1,0, 0,0,0,1])")),
         {"objects[0].matrix", "last row must be 0 0 0 1"}},
        {"matrix of 15 numbers",
         withObject(tri(R"(, "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0])")),
         {"objects[0].matrix: expected 16 numbers"}},
        {"singular matrix",
         withObject(tri(R"(, "matrix": [1,0,0,0, 0,0,0,0, 0,0,1,0, 0,0,0,1])")),
         {"objects[0].matrix", "singular"}},
        {"transform and matrix together",
         withObject(tri(R"(, "transform": {}, "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1])")),
         {"objects[0].matrix", "not both"}},
        {"fov 180", perspective(R"(, "fov": 180)"), {"camera.fov", "(0, 180)"}},
        {"fov 0", perspective(R"(, "fov": 0)"), {"camera.fov"}},
        {"near <= 0", perspective(R"(, "near": 0, "far": 10)"), {"camera.near", "> 0"}},
        {"far <= near", perspective(R"(, "near": 1, "far": 1)"), {"camera.far", "> near"}},
        {"near without far",
         perspective(R"(, "near": 1)"),
         {"scene.json: camera", "both near and far"}},
        {"negative aperture", perspective(R"(, "aperture": -0.1)"), {"camera.aperture", ">= 0"}},
        {"zero focus distance",
         perspective(R"(, "focus_distance": 0)"),
         {"camera.focus_distance", "> 0"}},
        {"eye equals target",
         withObject(tri(""), R"({"type": "perspective", "eye": [1,1,1], "target": [1,1,1]})"),
         {"camera.target", "differ from eye"}},
        {"up parallel to the view", perspective(R"(, "up": [0,0,1])"), {"camera.up", "parallel"}},
        {"pixel depth range reversed",
         withObject(tri(""), R"({"type": "pixel", "depth_range": [1, 0]})"),
         {"camera.depth_range", "exceed"}},
        {"negative quad size",
         withObject(R"({"type": "quad", "min": [5,5], "max": [1,9], )" + kFlat + "}"),
         {"objects[0].max", "exceed min"}},
        {"negative plane size",
         withObject(R"({"type": "plane", "size": [10,-1], )" + kFlat + "}"),
         {"objects[0].size", "> 0"}},
        {"absurd plane divisions",
         withObject(R"({"type": "plane", "size": [1,1], "divisions": 100000, )" + kFlat + "}"),
         {"objects[0].divisions", "[1, 1024]"}},
        {"checker scale 0",
         withObject("{" + kTri + R"(, "material": {"type": "checker", "scale": 0}})"),
         {"objects[0].material.scale", "> 0"}},
        {"zoneplate radius negative",
         withObject("{" + kTri + R"(, "material": {"type": "zoneplate", "radius": -3}})"),
         {"objects[0].material.radius", "> 0"}},
        {"motion with a zero axis",
         withObject(tri(R"(, "motion": {"axis": [0,0,0], "turns": 1})")),
         {"objects[0].motion.axis", "non-zero"}},
        {"gltf file missing",
         withObject(R"({"type": "gltf", "file": "nowhere.glb"})"),
         {"objects[0].file", "no such file", "nowhere.glb"}},
        {"alpha above 1",
         withObject(
             R"({"type": "mesh", "positions": [[0,0,0],[1,0,0],[0,1,0]], "colors": [[1,1,1,2],[1,1,1],[1,1,1]]})"),
         {"objects[0].colors[0][3]", "[0, 1]"}},
        {"objects is not an array",
         R"({"camera": {"type": "pixel"}, "objects": {}})",
         {"scene.json: objects: expected an array, got an object"}},
    };
    for (const BadCase& c : cases) {
        INFO(c.why);
        const std::string message = errorOf(c.text);
        INFO("message: " << message);
        CHECK(message.rfind("scene.json: ", 0) == 0); // every message starts with the file
        CHECK(message.find('\n') == std::string::npos);
        for (const char* fragment : c.fragments) CHECK(message.find(fragment) != std::string::npos);
    }
}

TEST_CASE("missing and unknown files name the path") {
    checkMessage(sceneErrorOf([] { loadSceneFile("/nonexistent/scene.json", 8, 8); }),
                 {"/nonexistent/scene.json: no such file"});
    checkMessage(sceneErrorOf([] { loadSceneFile("/nonexistent/scene.obj", 8, 8); }),
                 {"scene.obj", "unknown scene file type", ".json, .gltf or .glb"});
    // A bare word that is neither a built-in nor a file lists the built-in names.
    checkMessage(
        sceneErrorOf([] { loadScene("zone-plate", 8, 8); }),
        {"unknown scene \"zone-plate\"", "zoneplate", "checker-horizon", "fence", "triangles"});
}

TEST_CASE("a glTF error inside a scene names both files") {
    const weave::scene::test::TempDir dir("bad-gltf");
    dir.write("broken.gltf", "{ this is not json");
    const auto scene =
        dir.write("scene.json", withObject(R"({"type": "gltf", "file": "broken.gltf"})"));
    checkMessage(sceneErrorOf([&] { loadSceneFile(scene, 8, 8); }),
                 {"scene.json: objects[0].file:", "broken.gltf"});
}
