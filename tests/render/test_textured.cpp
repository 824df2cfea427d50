// Textured glTF scenes through every backend that shades materials: the texture array is
// bound (a missing descriptor crashed lavapipe once), zero validation messages, and the
// backends agree on the image to within the differences of their sample patterns.
#include <cmath>
#include <filesystem>
#include <string>

#include "render_test_util.hpp"
#include "skip.hpp"
#include "weave/render/renderer.hpp"

using namespace weave;
using namespace weave::render;

namespace {

RenderReport renderTextured(const std::string& scene, const std::string& backend, int size = 96) {
    RenderRequest r;
    r.scene = scene;
    r.backendName = backend;
    r.settings.width = size;
    r.settings.height = size;
    r.settings.spp = 4;
    r.warmup = 0;
    r.context = vulkan::testing::validatedOptions();
    return renderScene(r);
}

double meanAbsoluteDifference(const io::Image& a, const io::Image& b) {
    double sum = 0;
    for (std::size_t i = 0; i < a.pixelCount(); ++i) {
        const io::Rgba p = a.data()[i], q = b.data()[i];
        sum += double(std::abs(p.r - q.r) + std::abs(p.g - q.g) + std::abs(p.b - q.b));
    }
    return sum / (3.0 * double(a.pixelCount()));
}

} // namespace

TEST_CASE("single-sided glTF materials cull back faces in every backend", "[renderer][texture]") {
    // Khronos' TextureSettingsTest shows a red cross in its "single-sided" row where a
    // renderer draws the back face of a single-sided quad, a green tick where it culls it.
    const std::string path =
        std::string(WEAVE_SHARED_DATA_DIR) + "/gltf/TextureSettingsTest/TextureSettingsTest.glb";
    if (!std::filesystem::exists(path)) {
        WEAVE_SKIP(path << " is absent");
    }
    for (const char* backend : {"mask", "grids", "multipass", "ssaa", "msaa"}) {
        INFO(backend);
        const RenderReport report = renderTextured(path, backend, 256);
        CHECK(report.validationMessages == 0);
        // Linear values: sRGB (> 0.5, < 0.25, < 0.25) is the cross's red, the reverse the ticks'
        // green.
        int red = 0, green = 0;
        for (std::size_t i = 0; i < report.frame.image.pixelCount(); ++i) {
            const io::Rgba p = report.frame.image.data()[i];
            red += p.r > 0.21f && p.g < 0.05f && p.b < 0.05f;
            green += p.g > 0.21f && p.r < 0.05f && p.b < 0.05f;
        }
        CHECK(red == 0); // drawn back faces give 22-23 such pixels
        CHECK(green > 100);
    }
}

TEST_CASE("textured glTF renders alike through mask, grids and ssaa", "[renderer][texture]") {
    for (const char* asset : {"gltf/FlightHelmet_bevy512/FlightHelmet.gltf",
                              "gltf/TextureSettingsTest/TextureSettingsTest.glb"}) {
        const std::string path = std::string(WEAVE_SHARED_DATA_DIR) + "/" + asset;
        if (!std::filesystem::exists(path)) {
            weave::skips::markSkipped(path + " is absent");
            continue;
        }
        INFO(asset);
        const RenderReport ssaa = renderTextured(path, "ssaa");
        REQUIRE(ssaa.plan.needsTextures);
        CHECK(ssaa.validationMessages == 0);
        for (const char* backend : {"mask", "grids"}) {
            INFO(backend);
            const RenderReport other = renderTextured(path, backend);
            CHECK(other.validationMessages == 0);
            CHECK(other.frame.nanSamples == 0);
            // Same scene, same spp, different sample positions: only edges and texture
            // detail differ, a few percent of the mean at most (measured 0.5-1.5%).
            CHECK(meanAbsoluteDifference(other.frame.image, ssaa.frame.image) < 0.03);
        }
    }
}
