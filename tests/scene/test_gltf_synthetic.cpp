// glTF reading on small hand-made files: accessor types and strides, hierarchy, modes, errors.
#include <algorithm>
#include <cstring>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "scene_test_util.hpp"
#include "weave/scene/gltf_loader.hpp"
#include "weave/scene/scene_loader.hpp"

using namespace weave::scene;
using weave::scene::test::checkMessage;
using weave::scene::test::sceneErrorOf;
using weave::scene::test::TempDir;
using Json = nlohmann::json;

namespace {

// Builds one binary buffer and the bufferViews/accessors that describe it.
struct GltfBuilder {
    Json gltf = {{"asset", {{"version", "2.0"}}},
                 {"bufferViews", Json::array()},
                 {"accessors", Json::array()}};
    std::vector<std::uint8_t> bin;

    template <typename T>
    int view(const std::vector<T>& data, int stride = 0) {
        while (bin.size() % 4) bin.push_back(0);
        Json v = {
            {"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", data.size() * sizeof(T)}};
        if (stride) v["byteStride"] = stride;
        const auto* p = reinterpret_cast<const std::uint8_t*>(data.data());
        bin.insert(bin.end(), p, p + data.size() * sizeof(T));
        gltf["bufferViews"].push_back(v);
        return int(gltf["bufferViews"].size()) - 1;
    }
    int accessor(int bufferView, int componentType, std::size_t count, const char* type,
                 bool normalized = false, std::size_t offset = 0) {
        Json a = {{"bufferView", bufferView},
                  {"componentType", componentType},
                  {"count", count},
                  {"type", type}};
        if (normalized) a["normalized"] = true;
        if (offset) a["byteOffset"] = offset;
        gltf["accessors"].push_back(a);
        return int(gltf["accessors"].size()) - 1;
    }
    // Writes name.gltf and name.bin into dir.
    std::filesystem::path write(const TempDir& dir, const std::string& name) {
        gltf["buffers"] = Json::array({{{"uri", name + ".bin"}, {"byteLength", bin.size()}}});
        dir.write(name + ".bin", std::string(bin.begin(), bin.end()));
        return dir.write(name + ".gltf", gltf.dump());
    }
};

// A 2x1 24-bit BMP (stb_image decodes it as tinygltf's default loader): red, then blue.
std::string bmp2x1() {
    std::string b = "BM";
    auto u32 = [&](std::uint32_t v) {
        for (int i = 0; i < 4; ++i) b += char((v >> (8 * i)) & 0xff);
    };
    auto u16 = [&](std::uint16_t v) {
        b += char(v & 0xff);
        b += char(v >> 8);
    };
    u32(62);
    u32(0);
    u32(54); // file size, reserved, pixel offset
    u32(40);
    u32(2);
    u32(1);
    u16(1);
    u16(24); // BITMAPINFOHEADER, 2x1, 24 bpp
    u32(0);
    u32(8);
    u32(2835);
    u32(2835);
    u32(0);
    u32(0);
    b += std::string("\x00\x00\xff\xff\x00\x00\x00\x00", 8); // BGR red, BGR blue, row padding
    return b;
}

bool hasWarning(const Scene& s, const std::string& fragment) {
    return std::any_of(s.warnings.begin(), s.warnings.end(),
                       [&](const std::string& w) { return w.find(fragment) != std::string::npos; });
}

} // namespace

TEST_CASE("glTF accessors of every allowed component type, stride and normalisation") {
    GltfBuilder b;
    // Interleaved positions: xyz + 4 bytes of padding (stride 16).
    const std::vector<float> interleaved = {0, 0, 0, 9, 1, 0, 0, 9, 0, 1, 0, 9};
    const int pos = b.accessor(b.view(interleaved, 16), 5126, 3, "VEC3");
    // TEXCOORD_0 as normalised unsigned bytes (stride 4, the spec's minimum alignment).
    const std::vector<std::uint8_t> uv8 = {0, 0, 0, 0, 255, 0, 0, 0, 0, 255, 0, 0};
    const int uv = b.accessor(b.view(uv8, 4), 5121, 3, "VEC2", true);
    // COLOR_0 as normalised unsigned shorts, VEC4.
    const std::vector<std::uint16_t> c16 = {65535, 0, 0, 65535, 0, 65535, 0, 32768, 0, 0, 65535, 0};
    const int color = b.accessor(b.view(c16), 5123, 3, "VEC4", true);
    const std::vector<std::uint8_t> i8 = {0, 1, 2, 0};
    const int idx = b.accessor(b.view(i8), 5121, 3, "SCALAR");
    // A non-indexed strip of 5 vertices (3 triangles) and a points primitive.
    const std::vector<float> strip = {0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 1, 0, 2, 0, 0};
    const int stripPos = b.accessor(b.view(strip), 5126, 5, "VEC3");
    b.gltf["meshes"] = Json::array(
        {{{"primitives",
           Json::array(
               {{{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uv}, {"COLOR_0", color}}},
                 {"indices", idx}},
                {{"attributes", {{"POSITION", stripPos}}}, {"mode", 5}},
                {{"attributes", {{"POSITION", stripPos}}}, {"mode", 0}}})}}});
    b.gltf["nodes"] = Json::array({{{"mesh", 0}}});
    b.gltf["scenes"] = Json::array({{{"nodes", {0}}}});
    const TempDir dir("types");
    Scene s;
    s.name = "t";
    CHECK(appendGltf(s, b.write(dir, "types")) == 2); // the points primitive is skipped
    validateScene(s);
    const Mesh& tri = s.meshes[std::size_t(s.objects[0].mesh)];
    CHECK(tri.positions[1] == glm::dvec3(1, 0, 0)); // stride 16 skips the padding
    CHECK(tri.uvs[1] == glm::vec2(1, 0));           // 255 / 255
    CHECK(tri.uvs[2] == glm::vec2(0, 1));
    CHECK(tri.colors[0] == glm::vec4(1, 0, 0, 1)); // 65535 / 65535
    CHECK(tri.colors[1].a == Approx(32768.0 / 65535.0));
    CHECK(tri.indices == std::vector<std::uint32_t>{0, 1, 2});
    const Mesh& s3 = s.meshes[std::size_t(s.objects[1].mesh)];
    // Strip triangles (0,1,2), (2,1,3) with odd ones reordered to keep the winding, (2,3,4).
    CHECK(s3.indices == std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3, 2, 3, 4});
    CHECK(hasWarning(s, "mode 0 (points or lines) skipped"));
    // The glTF default material (no "material"): base colour factor 1, texture kind, no image.
    const Material& m = s.materials[std::size_t(tri.material)];
    CHECK(m.kind == MaterialKind::texture);
    CHECK(m.texture.baseColorTexture == -1);
    CHECK(s.features().hasVertexColours);
}

TEST_CASE("glTF node hierarchy: TRS and matrix compose parent first") {
    GltfBuilder b;
    const std::vector<float> p = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    const int pos = b.accessor(b.view(p), 5126, 3, "VEC3");
    b.gltf["meshes"] =
        Json::array({{{"primitives", Json::array({{{"attributes", {{"POSITION", pos}}}}})}}});
    const double s = std::sqrt(0.5);
    // Root: translate (10,0,0) and rotate 90 degrees about z; child: scale 2 with the mesh;
    // a second root with a column-major matrix translating by (0,0,5) instancing the same mesh.
    b.gltf["nodes"] =
        Json::array({{{"translation", {10, 0, 0}}, {"rotation", {0, 0, s, s}}, {"children", {1}}},
                     {{"scale", {2, 2, 2}}, {"mesh", 0}, {"name", "child"}},
                     {{"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1}}, {"mesh", 0}}});
    b.gltf["scenes"] = Json::array({{{"nodes", {0, 2}}}});
    b.gltf["scene"] = 0;
    const TempDir dir("tree");
    Scene scene;
    appendGltf(scene, b.write(dir, "tree"));
    REQUIRE(scene.objects.size() == 2);
    CHECK(scene.meshes.size() == 1); // one mesh shared by both nodes
    const auto world = [&](std::size_t o, glm::dvec3 q) {
        return glm::dvec3(scene.objects[o].transform * glm::dvec4(q, 1));
    };
    // (1,0,0) -scale-> (2,0,0) -rotate z 90-> (0,2,0) -translate-> (10,2,0).
    CHECK(glm::length(world(0, {1, 0, 0}) - glm::dvec3(10, 2, 0)) < 1e-12);
    CHECK(world(1, {1, 0, 0}) == glm::dvec3(1, 0, 5));
    CHECK(scene.objects[0].name == "child");
    // A scene file names the glTF relative to itself; its transform applies on top of the nodes.
    const auto json = dir.write("scene.json", R"({"camera": {"type": "pixel"}, "objects": [
        {"type": "gltf", "file": "tree.gltf", "transform": {"translate": [0, 0, 1]}}]})");
    const Scene viaJson = loadSceneFile(json, 8, 8);
    REQUIRE(viaJson.objects.size() == 2);
    CHECK(glm::dvec3(viaJson.objects[1].transform * glm::dvec4(1, 0, 0, 1)) == glm::dvec3(1, 0, 6));
}

TEST_CASE("glTF sparse accessors override their base values") {
    GltfBuilder b;
    const std::vector<float> p = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const int pos = b.accessor(b.view(p), 5126, 3, "VEC3");
    const std::vector<std::uint16_t> which = {1, 0};
    const std::vector<float> values = {5, 6, 7};
    const int whichView = b.view(which), valuesView = b.view(values);
    b.gltf["accessors"][std::size_t(pos)]["sparse"] = {
        {"count", 1},
        {"indices", {{"bufferView", whichView}, {"componentType", 5123}}},
        {"values", {{"bufferView", valuesView}}}};
    b.gltf["meshes"] =
        Json::array({{{"primitives", Json::array({{{"attributes", {{"POSITION", pos}}}}})}}});
    b.gltf["nodes"] = Json::array({{{"mesh", 0}}});
    const TempDir dir("sparse");
    Scene s;
    appendGltf(s, b.write(dir, "sparse")); // no "scenes": every root node is drawn
    CHECK(s.meshes[0].positions[1] == glm::dvec3(5, 6, 7));
    CHECK(s.meshes[0].positions[2] == glm::dvec3(0, 1, 0));
}

TEST_CASE("glTF base colour texture, factor, alpha mask and sampler") {
    GltfBuilder b;
    const std::vector<float> p = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const std::vector<float> t = {0, 0, 1, 0, 0, 1};
    const int pos = b.accessor(b.view(p), 5126, 3, "VEC3");
    const int uv1 = b.accessor(b.view(t), 5126, 3, "VEC2");
    b.gltf["images"] = Json::array({{{"uri", "tex.bmp"}}});
    b.gltf["samplers"] =
        Json::array({{{"magFilter", 9728}, {"minFilter", 9729}, {"wrapS", 33071}}});
    b.gltf["textures"] = Json::array({{{"source", 0}, {"sampler", 0}}});
    b.gltf["materials"] =
        Json::array({{{"name", "cut"},
                      {"alphaMode", "MASK"},
                      {"alphaCutoff", 0.3},
                      {"normalTexture", {{"index", 0}}},
                      {"pbrMetallicRoughness",
                       {{"baseColorFactor", {0.5, 1, 1, 0.8}},
                        {"baseColorTexture", {{"index", 0}, {"texCoord", 1}}}}}}});
    b.gltf["meshes"] = Json::array(
        {{{"primitives", Json::array({{{"attributes", {{"POSITION", pos}, {"TEXCOORD_1", uv1}}},
                                       {"material", 0}}})}}});
    b.gltf["nodes"] = Json::array({{{"mesh", 0}}});
    b.gltf["extensionsUsed"] = {"KHR_materials_clearcoat"};
    b.gltf["cameras"] =
        Json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 1.0}, {"znear", 0.1}}}}});
    const TempDir dir("tex");
    dir.write("tex.bmp", bmp2x1());
    const Scene s = loadSceneFile(b.write(dir, "tex"), 32, 32);
    REQUIRE(s.textures.size() == 1);
    const Texture& tex = s.textures[0];
    CHECK(tex.width() == 2);
    CHECK(tex.levels.size() == 2);
    CHECK(std::vector<std::uint8_t>(tex.levels[0].rgba.begin(), tex.levels[0].rgba.end()) ==
          std::vector<std::uint8_t>{255, 0, 0, 255, 0, 0, 255, 255}); // red, blue; rows top-down
    const Material& m = s.materials[0];
    CHECK(m.texture.baseColorFactor == glm::vec4(0.5f, 1.0f, 1.0f, 0.8f));
    CHECK(m.texture.alphaMode == AlphaMode::mask);
    CHECK(m.texture.alphaCutoff == 0.3f);
    CHECK(m.texture.sampler.wrapU == WrapMode::clampToEdge);
    CHECK(m.texture.sampler.wrapV == WrapMode::repeat); // glTF default
    CHECK(m.texture.sampler.magFilter == FilterMode::nearest);
    CHECK_FALSE(m.texture.sampler.mipmapped);     // minFilter LINEAR: level 0 only
    CHECK(s.meshes[0].uvs[1] == glm::vec2(1, 0)); // TEXCOORD_1, as the texture asks
    CHECK(hasWarning(s, "normalTexture (1)"));
    CHECK(hasWarning(s, "extensions ignored: KHR_materials_clearcoat"));
    CHECK(hasWarning(s, "1 camera(s) ignored"));
    for (const auto& w : s.warnings) CHECK(w.rfind(s.name + ": ", 0) == 0); // each names the file
}

TEST_CASE("malformed glTF files are SceneErrors naming the file") {
    const TempDir dir("bad");
    SECTION("not JSON") {
        const auto f = dir.write("junk.gltf", "{\"asset\": ");
        checkMessage(sceneErrorOf([&] { loadSceneFile(f, 8, 8); }), {"junk.gltf: "});
    }
    SECTION("not a GLB") {
        const auto f = dir.write("junk.glb", "definitely not binary glTF");
        checkMessage(sceneErrorOf([&] { loadSceneFile(f, 8, 8); }), {"junk.glb: "});
    }
    SECTION("missing .bin") {
        GltfBuilder b;
        b.accessor(b.view(std::vector<float>{0, 0, 0}), 5126, 1, "VEC3");
        const auto f = b.write(dir, "nobin");
        std::filesystem::remove(dir.path() / "nobin.bin");
        checkMessage(sceneErrorOf([&] { loadSceneFile(f, 8, 8); }), {"nobin.gltf: "});
    }
    SECTION("accessor reaching outside its bufferView") {
        GltfBuilder b;
        const int pos =
            b.accessor(b.view(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}), 5126, 4, "VEC3");
        b.gltf["meshes"] =
            Json::array({{{"primitives", Json::array({{{"attributes", {{"POSITION", pos}}}}})}}});
        b.gltf["nodes"] = Json::array({{{"mesh", 0}}});
        const auto f = b.write(dir, "oob");
        const std::string message = sceneErrorOf([&] { loadSceneFile(f, 8, 8); });
        // tinygltf or weave may catch it first; either way the file is named.
        checkMessage(message, {"oob.gltf: "});
    }
    SECTION("a huge accessor count is checked before anything is allocated") {
        // Found by fuzz_gltf: count 2^31 over a 36-byte view allocated 48 GB first.
        GltfBuilder b;
        const int pos = b.accessor(b.view(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}), 5126,
                                   std::size_t(1) << 31, "VEC3");
        b.gltf["meshes"] =
            Json::array({{{"primitives", Json::array({{{"attributes", {{"POSITION", pos}}}}})}}});
        b.gltf["nodes"] = Json::array({{{"mesh", 0}}});
        const auto f = b.write(dir, "huge");
        checkMessage(sceneErrorOf([&] { loadSceneFile(f, 8, 8); }),
                     {"huge.gltf: ", "2147483648 elements reach outside bufferViews[0]"});
    }
    SECTION("index out of range") {
        GltfBuilder b;
        const int pos =
            b.accessor(b.view(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}), 5126, 3, "VEC3");
        const int idx =
            b.accessor(b.view(std::vector<std::uint16_t>{0, 1, 7, 0}), 5123, 3, "SCALAR");
        b.gltf["meshes"] = Json::array(
            {{{"primitives",
               Json::array({{{"attributes", {{"POSITION", pos}}}, {"indices", idx}}})}}});
        b.gltf["nodes"] = Json::array({{{"mesh", 0}}});
        const auto f = b.write(dir, "index");
        checkMessage(sceneErrorOf([&] { loadSceneFile(f, 8, 8); }),
                     {"index.gltf: meshes[0].primitives[0]: index 7 out of range (3 vertices)"});
    }
    SECTION("base colour image missing or undecodable; geometry compression required") {
        GltfBuilder b;
        const int pos =
            b.accessor(b.view(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}), 5126, 3, "VEC3");
        b.gltf["meshes"] = Json::array(
            {{{"primitives",
               Json::array({{{"attributes", {{"POSITION", pos}}}, {"material", 0}}})}}});
        b.gltf["nodes"] = Json::array({{{"mesh", 0}}});
        b.gltf["textures"] = Json::array({{{"source", 0}}});
        b.gltf["materials"] =
            Json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
        b.gltf["images"] = Json::array({{{"uri", "gone.png"}}});
        const auto missing = b.write(dir, "missing");
        checkMessage(sceneErrorOf([&] { loadSceneFile(missing, 8, 8); }),
                     {"missing.gltf: images[0] (gone.png): cannot be read"});
        dir.write("junk.png", "\x89PNG but not really");
        b.gltf["images"] = Json::array({{{"uri", "junk.png"}}});
        const auto junk = b.write(dir, "junk");
        checkMessage(sceneErrorOf([&] { loadSceneFile(junk, 8, 8); }),
                     {"junk.gltf: images[0] (junk.png): cannot be decoded"});
        b.gltf["extensionsUsed"] = {"KHR_draco_mesh_compression"};
        b.gltf["extensionsRequired"] = {"KHR_draco_mesh_compression"};
        b.gltf.erase("images");
        b.gltf.erase("textures");
        b.gltf.erase("materials");
        b.gltf["meshes"][0]["primitives"][0].erase("material");
        const auto draco = b.write(dir, "draco");
        checkMessage(sceneErrorOf([&] { loadSceneFile(draco, 8, 8); }),
                     {"draco.gltf: requires KHR_draco_mesh_compression"});
    }
    SECTION("a node that is its own ancestor") {
        GltfBuilder b;
        const int pos =
            b.accessor(b.view(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}), 5126, 3, "VEC3");
        b.gltf["meshes"] =
            Json::array({{{"primitives", Json::array({{{"attributes", {{"POSITION", pos}}}}})}}});
        b.gltf["nodes"] = Json::array({{{"mesh", 0}, {"children", {1}}}, {{"children", {0}}}});
        b.gltf["scenes"] = Json::array({{{"nodes", {0}}}});
        const auto f = b.write(dir, "cycle");
        checkMessage(sceneErrorOf([&] { loadSceneFile(f, 8, 8); }),
                     {"cycle.gltf: node 0 is its own ancestor"});
    }
    SECTION("no triangles at all") {
        GltfBuilder b;
        b.view(std::vector<float>{0}); // tinygltf refuses an empty .bin
        b.gltf["nodes"] = Json::array({{{"name", "empty"}}});
        const auto f = b.write(dir, "empty");
        checkMessage(sceneErrorOf([&] { loadSceneFile(f, 8, 8); }),
                     {"empty.gltf: no triangle geometry"});
    }
}
