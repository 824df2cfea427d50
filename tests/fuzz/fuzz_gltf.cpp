// glTF as `weave --scene FILE.gltf|.glb` loads it (loadGltfScene: tinygltf, then weave's
// accessors, materials, node hierarchy, skins and animation, and the fitted camera). The
// input is written to a scratch file named .glb when it starts with the binary magic "glTF",
// else .gltf. Bad input must be a SceneError; a scene that loads must give its render geometry.
#include "fuzz_target.hpp"
#include "weave/scene/gltf_loader.hpp"
#include "weave/scene/render_geometry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace weave::scene;
    constexpr int kWidth = 64, kHeight = 48;
    const std::string_view bytes = weave::fuzz::asText(data, size);
    const auto file =
        weave::fuzz::writeScratchFile(bytes.starts_with("glTF") ? "fuzz.glb" : "fuzz.gltf", bytes);
    Scene scene;
    try {
        scene = loadGltfScene(file, kWidth, kHeight);
    } catch (const SceneError&) {
        return 0;
    }
    const RenderGeometry geometry = buildRenderGeometry(scene, kWidth, kHeight);
    (void)geometry;
    return 0;
}
