// The paper's Figure 5 as numbers (hidden: run with `test_volume "[.figure5]"`): Marschner-Lobb
// and the walnut at 20, 40 and 128 planes, classic (accum-1x1-1-xys) and interleaved
// (il-4x4-1-xys), in rgba8 and rgba16f, against the pixel-centre CPU reference: rmse and
// low-pass rmse (5x5 box blur of both), GPU times side by side in one run (median of 5 after a
// warm-up). Writes every image as PNG to $WEAVE_FIGURE5_DIR (default /tmp/volume/figure5);
// $WEAVE_FIGURE5_SCENE picks one scene.
// Reports; asserts only what must hold for the numbers to mean anything (no validation
// message, finite images).
#include <cstdio>
#include <cstdlib>
#include <string>

#include "../vk/vk_test_context.hpp"
#include "volume_test_util.hpp"
#include "weave/io/image_io.hpp"
#include "weave/render/backends/volume_pass.hpp"
#include "weave/render/renderer.hpp"
#include "weave/scene/scene_loader.hpp"

using namespace weave;
using namespace weave::render;

TEST_CASE("figure 5: error and time of classic and interleaved slicing", "[.figure5]") {
    const char* env = std::getenv("WEAVE_FIGURE5_DIR");
    const std::filesystem::path dir = env && *env ? env : "/tmp/volume/figure5";
    std::filesystem::create_directories(dir);
    constexpr int size = 256;
    std::printf(
        "scene,pattern,framebuffer,planes,raster_ms,resolve_ms,total_ms,rmse,lowpass_rmse\n");
    // WEAVE_FIGURE5_SCENE=name measures one scene only.
    const char* only = std::getenv("WEAVE_FIGURE5_SCENE");
    for (const std::string sceneName : {"marschner-lobb", "walnut"}) {
        if (only && *only && sceneName != only) continue;
        const scene::Scene scene = scene::loadScene(sceneName, size, size);
        const io::Image reference =
            volume::referenceImage(*scene.volume, volumeView(scene.camera, size, size),
                                   glm::dvec3(scene.background), 16.0);
        io::writePng(reference, (dir / (sceneName + "_reference.png")).string());
        const io::Image referenceLow = volume::test::boxBlur(reference);
        for (const FramebufferFormat format :
             {FramebufferFormat::Rgba8, FramebufferFormat::Rgba16f})
            for (const int planes : {20, 40, 128})
                for (const std::string table : {"accum-1x1-1-xys", "il-4x4-1-xys"}) {
                    RenderRequest r;
                    r.scene = sceneName;
                    r.table = render::requestTable(table);
                    r.settings.width = size;
                    r.settings.height = size;
                    r.settings.planes = planes;
                    r.settings.framebuffer = format;
                    r.repeat = 5;
                    r.warmup = 1;
                    r.context = vulkan::testing::validatedOptions();
                    const RenderReport report = renderScene(r);
                    REQUIRE(report.validationMessages == 0);
                    REQUIRE(volume::test::allFinite(report.frame.image));
                    const io::Image& image = report.frame.image;
                    const PassTimings& t = report.frame.timings;
                    std::printf("%s,%s,%s,%d,%.3f,%.3f,%.3f,%.5f,%.5f\n", sceneName.c_str(),
                                table.c_str(), toString(format).c_str(), planes, t.rasterMs,
                                t.resolveMs, t.totalMs, volume::test::rmse(image, reference),
                                volume::test::rmse(volume::test::boxBlur(image), referenceLow));
                    std::fflush(stdout);
                    io::writePng(image, (dir / (sceneName + "_" + table + "_" + toString(format) +
                                                "_" + std::to_string(planes) + ".png"))
                                            .string());
                }
    }
}
