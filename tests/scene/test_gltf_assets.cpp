// The shared glTF assets (../shared/data/gltf) load with their known contents.
#include <algorithm>

#include <catch2/catch.hpp>

#include "scene_test_util.hpp"
#include "weave/scene/camera.hpp"
#include "weave/scene/gltf_loader.hpp"
#include "weave/scene/render_geometry.hpp"
#include "weave/scene/scene_loader.hpp"

using namespace weave::scene;
using weave::scene::test::sharedData;

namespace {

bool hasWarning(const Scene& s, const std::string& fragment) {
    return std::any_of(s.warnings.begin(), s.warnings.end(),
                       [&](const std::string& w) { return w.find(fragment) != std::string::npos; });
}

// Every texture's chain halves to 1x1 and every material's texture index is valid.
void checkTextures(const Scene& s) {
    for (const Texture& t : s.textures) {
        INFO(t.name);
        CHECK(t.srgb); // base colour textures are sRGB by the glTF spec
        REQUIRE(int(t.levels.size()) == mipLevelCount(t.width(), t.height()));
        for (std::size_t i = 1; i < t.levels.size(); ++i) {
            CHECK(t.levels[i].width == std::max(1, t.levels[i - 1].width / 2));
            CHECK(t.levels[i].height == std::max(1, t.levels[i - 1].height / 2));
        }
        CHECK(t.levels.back().width * t.levels.back().height == 1);
    }
}

// The fitted camera shows every vertex inside the frame.
void checkFramed(const Scene& s, int w, int h) {
    const RenderGeometry g = buildRenderGeometry(s, w, h);
    for (const RenderVertex& v : g.vertices) {
        const glm::dvec3 fb = g.matrices.toFramebuffer(glm::dvec3(v.position) + g.matrices.origin);
        CHECK(fb.x >= -1e-6);
        CHECK(fb.x <= w + 1e-6);
        CHECK(fb.y >= -1e-6);
        CHECK(fb.y <= h + 1e-6);
        CHECK(fb.z > 0.0);
        CHECK(fb.z < 1.0);
    }
}

} // namespace

TEST_CASE("FlightHelmet loads with its textures") {
    const auto file = sharedData("gltf/FlightHelmet_bevy512/FlightHelmet.gltf");
    if (file.empty()) return;
    const Scene s = loadSceneFile(file, 640, 480);
    const SceneFeatures f = s.features();
    CHECK(f.triangleCount == 94722); // shared/data/README.md and PROVENANCE.md
    CHECK(s.objects.size() == 6);    // 6 nodes with one primitive each (the file's meshes)
    CHECK(s.materials.size() ==
          6);                      // HoseMat, RubberWood, GlassPlastic, MetalParts, Leather, Lenses
    CHECK(s.textures.size() == 5); // base colour images only; HoseMat shares RubberWood's
    CHECK(f.hasTextures);
    CHECK(f.usesAlphaMask); // LensesMat is BLEND -> mask
    CHECK(f.needsDepth);
    CHECK(s.camera.type == CameraType::perspective);
    for (const Texture& t : s.textures) CHECK(t.width() == 512); // bevy's downscaled copy
    checkTextures(s);
    CHECK(hasWarning(s, "normalTexture"));
    CHECK(hasWarning(s, "occlusionTexture"));
    CHECK(hasWarning(s, "alphaMode BLEND in 1 material"));
    checkFramed(s, 640, 480);
    for (const auto& w : s.warnings) WARN("FlightHelmet: " << w);
}

TEST_CASE("Fox loads with its skin and plays animation 0") {
    const auto file = sharedData("gltf/Fox/Fox.glb");
    if (file.empty()) return;
    const Scene s = loadSceneFile(file, 512, 512);
    CHECK(s.features().triangleCount == 576); // PROVENANCE.md: 576 triangles
    CHECK(s.textures.size() == 1);
    CHECK(s.textures[0].width() == 1024); // 1024^2 PNG
    CHECK(s.textures[0].levels.size() == 11);
    CHECK_FALSE(hasWarning(s, "skin"));
    CHECK_FALSE(hasWarning(s, "animation"));
    CHECK(s.features().hasMotion); // Survey plays over the default shutter (test_animation.cpp)
    checkTextures(s);
    checkFramed(s, 512, 512);
    for (const auto& w : s.warnings) WARN("Fox: " << w);
}

TEST_CASE("AlphaBlendModeTest keeps mask cutoffs and turns blend into mask") {
    const auto file = sharedData("gltf/AlphaBlendModeTest/AlphaBlendModeTest.glb");
    if (file.empty()) return;
    const Scene s = loadSceneFile(file, 512, 512);
    CHECK(s.features().triangleCount == 61); // PROVENANCE.md: 61 triangles (9 primitives)
    auto material = [&](const std::string& name) -> const Material& {
        const auto it = std::find_if(s.materials.begin(), s.materials.end(),
                                     [&](const Material& m) { return m.name == name; });
        REQUIRE(it != s.materials.end());
        return *it;
    };
    CHECK(material("MatCutoff25").texture.alphaMode == AlphaMode::mask);
    CHECK(material("MatCutoff25").texture.alphaCutoff == 0.25f);
    CHECK(material("MatCutoff75").texture.alphaCutoff == 0.75f);
    CHECK(material("MatCutoffDefault").texture.alphaCutoff == 0.5f); // the spec's default
    CHECK(material("MatBlend").texture.alphaMode == AlphaMode::blend);
    CHECK(material("MatBlend").texture.alphaCutoff == 0.5f);
    CHECK(material("MatOpaque").texture.alphaMode == AlphaMode::opaque);
    CHECK(hasWarning(s, "alphaMode BLEND"));
    CHECK(s.features().usesAlphaMask);
    checkTextures(s);
    for (const auto& w : s.warnings) WARN("AlphaBlendModeTest: " << w);
}

TEST_CASE("TextureSettingsTest carries its sampler wrap and filter modes") {
    const auto file = sharedData("gltf/TextureSettingsTest/TextureSettingsTest.glb");
    if (file.empty()) return;
    const Scene s = loadSceneFile(file, 512, 512);
    CHECK(s.features().triangleCount == 72); // PROVENANCE.md: 72 triangles
    CHECK(s.textures.size() == 3);           // 9 glTF textures share 3 images
    auto sampler = [&](const std::string& name) -> Sampler {
        for (const Material& m : s.materials)
            if (m.name == name) return m.texture.sampler;
        FAIL("no material " << name);
        return {};
    };
    // The file's samplers: minFilter NEAREST_MIPMAP_LINEAR, wrap per material name.
    CHECK(sampler("TextureClampMaterialS").wrapU == WrapMode::clampToEdge);
    CHECK(sampler("TextureClampMaterialS").wrapV == WrapMode::repeat);
    CHECK(sampler("TextureClampMaterialT").wrapV == WrapMode::clampToEdge);
    CHECK(sampler("TextureMirrorMaterialS").wrapU == WrapMode::mirroredRepeat);
    CHECK(sampler("TextureMirrorMaterialT").wrapV == WrapMode::mirroredRepeat);
    const Sampler repeat = sampler("TextureRepeatMaterialS");
    CHECK(repeat.minFilter == FilterMode::nearest);
    CHECK(repeat.mipmapped);
    CHECK(repeat.mipmapMode == FilterMode::linear);
    CHECK(repeat.magFilter == FilterMode::linear);
    bool single = false, both = false;
    for (const Material& m : s.materials) {
        if (m.name == "SingleSidedMaterial") single = !m.doubleSided;
        if (m.name == "DoubleSidedMaterial") both = m.doubleSided;
    }
    CHECK(single);
    CHECK(both);
    checkTextures(s);
    for (const auto& w : s.warnings) WARN("TextureSettingsTest: " << w);
}
