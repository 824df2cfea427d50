// Scene JSON as `weave --scene FILE.json` reads it (parseSceneJson), with relative files
// (glTF, raw volumes) resolved in tests/fuzz/data. Bad input must be a SceneError; a scene
// that parses must give its camera matrices and its render geometry, as every frame does.
#include "fuzz_target.hpp"
#include "weave/scene/camera.hpp"
#include "weave/scene/render_geometry.hpp"
#include "weave/scene/scene_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace weave::scene;
    constexpr int kWidth = 64, kHeight = 48;
    Scene scene;
    try {
        scene = parseSceneJson(std::string(weave::fuzz::asText(data, size)), "fuzz.json",
                               WEAVE_FUZZ_DATA_DIR, kWidth, kHeight);
    } catch (const SceneError&) {
        return 0;
    }
    const RenderGeometry geometry = buildRenderGeometry(scene, kWidth, kHeight);
    (void)geometry;
    return 0;
}
