// The slicing pass end to end (scene -> plan -> volume pass -> resolve) on the device at hand
// under the validation layer, against the CPU reference that casts the same rays.
#include <cstdio>
#include <string>

#include "../vk/vk_test_context.hpp"
#include "volume_test_util.hpp"
#include "weave/render/backends/volume_pass.hpp"
#include "weave/render/renderer.hpp"
#include "weave/samplepatterns/table_io.hpp"
#include "weave/scene/scene_loader.hpp"

using namespace weave;
using namespace weave::render;
using volume::test::rmse;

namespace {

constexpr int kSize = 48;

// Marschner-Lobb on a 24^3 grid, shells above 0.5 (the ridges that ring with few planes).
std::string marschnerLobbJson(const std::string& transfer) {
    return R"({"camera": )" + volume::test::cameraJson() + R"(, "background": [0.1, 0.1, 0.1],
      "objects": [{"type": "volume", "source": "marschner-lobb", "resolution": 24,
                   "transfer": )" +
           transfer + "}]}";
}
const char* kShells = R"({"unit_length": 0.1, "points": [
    {"value": 0.45, "color": [0.2, 0.3, 0.8], "opacity": 0.0},
    {"value": 0.6, "color": [1.0, 0.6, 0.2], "opacity": 0.6},
    {"value": 1.0, "color": [1.0, 1.0, 0.9], "opacity": 0.9}]})";

RenderRequest request(const std::string& scene, const std::string& table, int planes,
                      FramebufferFormat format = FramebufferFormat::Rgba32f) {
    RenderRequest r;
    r.scene = scene;
    r.table = render::requestTable(table);
    r.settings.width = kSize;
    r.settings.height = kSize;
    r.settings.planes = planes;
    r.settings.framebuffer = format;
    r.warmup = 0;
    r.context = vulkan::testing::validatedOptions();
    r.context.echoValidationMessages = true;
    return r;
}

RenderReport renderChecked(const RenderRequest& r) {
    RenderReport report = renderScene(r);
    REQUIRE(report.validationMessages == 0);
    REQUIRE(report.plan.volume.has_value());
    CHECK(report.frame.nanSamples == 0);
    CHECK(volume::test::allFinite(report.frame.image));
    return report;
}

// The reference at the rays the table's grids cast (one sample per pixel, box filter).
io::Image referenceFor(const std::string& scenePath, const std::string& tableName) {
    const scene::Scene scene = scene::loadScene(scenePath, kSize, kSize);
    const sp::InterleavedTable table = sp::loadTable(tableName);
    return volume::referenceImage(
        *scene.volume, volumeView(scene.camera, kSize, kSize), glm::dvec3(scene.background), 32.0,
        [&](int x, int y) { return volume::test::tableSamplePosition(table, x, y); });
}

std::string writeScene(const std::filesystem::path& dir, const std::string& name,
                       const std::string& json) {
    const std::filesystem::path file = dir / name;
    volume::test::writeText(file, json);
    return file.string();
}

} // namespace

TEST_CASE("slicing in rgba32f converges to the CPU reference as the planes grow", "[volume][gpu]") {
    const auto dir = volume::test::tempDir("converge");
    const std::string scene = writeScene(dir, "ml.json", marschnerLobbJson(kShells));
    for (const std::string table : {"accum-1x1-1-xys", "il-4x4-1-xys"}) {
        const io::Image reference = referenceFor(scene, table);
        double previous = 1e9;
        for (const int planes : {8, 32, 128, 512}) {
            const double error =
                rmse(renderChecked(request(scene, table, planes)).frame.image, reference);
            INFO(table << ", " << planes << " planes: rmse " << error);
            std::printf("volume converge %s planes %d rmse %.6f\n", table.c_str(), planes, error);
            CHECK(error < previous); // each 4x the planes shrinks the error
            previous = error;
        }
        CHECK(previous < 0.005); // 512 planes: the slicing sum is close to the integral
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("rgba8 with 1000 slices stays finite and its quantisation error is reported",
          "[volume][gpu]") {
    const auto dir = volume::test::tempDir("rgba8");
    const std::string scene = writeScene(dir, "ml.json", marschnerLobbJson(kShells));
    const io::Image exact = renderChecked(request(scene, "accum-1x1-1-xys", 1000)).frame.image;
    const io::Image rgba8 =
        renderChecked(request(scene, "accum-1x1-1-xys", 1000, FramebufferFormat::Rgba8))
            .frame.image;
    const io::Image rgba16f =
        renderChecked(request(scene, "accum-1x1-1-xys", 1000, FramebufferFormat::Rgba16f))
            .frame.image;
    const double error8 = rmse(rgba8, exact), error16 = rmse(rgba16f, exact);
    std::printf("volume 1000 slices quantisation rmse: rgba8 %.6f rgba16f %.6f (against rgba32f)\n",
                error8, error16);
    // 1000 blends each rounding to 1/255: a visible but bounded error, far above rgba16f's.
    CHECK(error8 > 1.0 / 255.0 / 4.0);
    CHECK(error8 < 0.25);
    CHECK(error16 < error8);
    std::filesystem::remove_all(dir);
}

TEST_CASE("one plane and a thousand planes both render", "[volume][gpu]") {
    const auto dir = volume::test::tempDir("planes");
    const std::string scene = writeScene(dir, "ml.json", marschnerLobbJson(kShells));
    const io::Image reference = referenceFor(scene, "accum-1x1-1-xys");
    const RenderReport one = renderChecked(request(scene, "accum-1x1-1-xys", 1));
    CHECK(one.frame.cost.primitives == 1);
    const RenderReport many = renderChecked(request(scene, "accum-1x1-1-xys", 1000));
    CHECK(many.frame.cost.primitives == 1000);
    // One plane samples a single depth: far from the integral; a thousand are close to it.
    CHECK(rmse(many.frame.image, reference) < 0.003);
    CHECK(rmse(one.frame.image, reference) > 10 * rmse(many.frame.image, reference));
    std::filesystem::remove_all(dir);
}

TEST_CASE("a 1x1x1 volume is a homogeneous box: slicing matches the closed-form reference",
          "[volume][gpu]") {
    const auto dir = volume::test::tempDir("tiny");
    volume::test::writeBytes(dir / "one.raw", {128});
    const std::string scene =
        writeScene(dir, "one.json", R"({"camera": )" + volume::test::cameraJson() + R"(,
        "objects": [{"type": "volume", "source": {"file": "one.raw", "dims": [1, 1, 1], "type": "uint8",
                     "spacing": [2, 2, 2]},
                     "transfer": {"unit_length": 0.5, "points": [{"value": 0.0, "color": [0.9, 0.5, 0.1], "opacity": 0.4}]}}]})");
    const io::Image reference = referenceFor(scene, "il-2x2-1-xys");
    // Constant along every ray, so even few planes integrate it exactly up to the box's ends.
    const double error =
        rmse(renderChecked(request(scene, "il-2x2-1-xys", 200)).frame.image, reference);
    CHECK(error < 0.01);
    std::filesystem::remove_all(dir);
}

TEST_CASE("opacity 1 saturates at the first sample inside (early saturation)", "[volume][gpu]") {
    const auto dir = volume::test::tempDir("opaque");
    volume::test::writeBytes(dir / "one.raw", {255});
    const std::string scene =
        writeScene(dir, "opaque.json", R"({"camera": )" + volume::test::cameraJson() + R"(,
        "background": [0, 0, 1],
        "objects": [{"type": "volume", "source": {"file": "one.raw", "dims": [1, 1, 1], "type": "uint8"},
                     "transfer": {"points": [{"value": 0.0, "color": [1, 0.5, 0], "opacity": 1.0}]}}]})");
    for (const FramebufferFormat format : {FramebufferFormat::Rgba8, FramebufferFormat::Rgba32f}) {
        const io::Image image =
            renderChecked(request(scene, "accum-1x1-1-xys", 64, format)).frame.image;
        // Every pixel is either the opaque colour or the background, never a mix (no NaN from
        // the infinite extinction), and the centre shows the box.
        std::size_t opaque = 0;
        for (std::size_t i = 0; i < image.pixelCount(); ++i) {
            const io::Rgba p = image.data()[i];
            const bool box =
                p.r == Approx(1.0f).margin(1e-3) && p.g == Approx(0.5f).margin(3e-3) && p.b == 0.0f;
            const bool bg = p.r == 0.0f && p.g == 0.0f && p.b == Approx(1.0f);
            CHECK((box || bg));
            opaque += box;
        }
        const io::Rgba centre = image.at(kSize / 2, kSize / 2);
        CHECK(centre.r == Approx(1.0f).margin(1e-3));
        CHECK(opaque > 0);
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("interleaved and classic slicing at equal planes: same cost, noise instead of rings",
          "[volume][gpu]") {
    const auto dir = volume::test::tempDir("interleave");
    const std::string scene = writeScene(dir, "ml.json", marschnerLobbJson(kShells));
    const RenderReport classic = renderChecked(request(scene, "accum-1x1-1-xys", 20));
    const RenderReport interleaved = renderChecked(request(scene, "il-4x4-1-xys", 20));
    // The same planes fill the same screen: within the 16 grids' scissor margins.
    const double fragments = double(classic.frame.cost.samplesShaded);
    CHECK(double(interleaved.frame.cost.samplesShaded) == Approx(fragments).epsilon(0.35));
    CHECK(interleaved.plan.layers == 16);
    CHECK(classic.plan.layers == 1);
    // Against the pixel-centre reference, both err; interleaving moves the error from the
    // depth-aliasing rings to fine noise: its low-pass error is the smaller one.
    const scene::Scene s = scene::loadScene(scene, kSize, kSize);
    const io::Image reference = volume::referenceImage(
        *s.volume, volumeView(s.camera, kSize, kSize), glm::dvec3(s.background), 32.0);
    const double lowClassic =
        rmse(volume::test::boxBlur(classic.frame.image), volume::test::boxBlur(reference));
    const double lowInterleaved =
        rmse(volume::test::boxBlur(interleaved.frame.image), volume::test::boxBlur(reference));
    std::printf("volume 20 planes low-pass rmse: classic %.5f interleaved %.5f\n", lowClassic,
                lowInterleaved);
    CHECK(lowInterleaved < lowClassic);
    std::filesystem::remove_all(dir);
}

TEST_CASE("the plan has the volume pass only with a volume", "[volume][plan]") {
    const auto dir = volume::test::tempDir("plan");
    const std::string scene = writeScene(dir, "ml.json", marschnerLobbJson(kShells));
    RenderRequest r = request(scene, "", 40, FramebufferFormat::Rgba8);
    const FramePlan plan = planScene(r);
    CHECK(plan.volume.has_value());
    CHECK(plan.pattern == kDefaultVolumeTable);
    CHECK(plan.backend == BackendKind::Grids);
    CHECK(plan.hasPipeline("volume.slices"));
    CHECK(plan.hasPass("volume grid 15"));
    CHECK(plan.hasPass("to samples")); // rgba8 is blitted into the RGBA32F sample buffer
    REQUIRE(plan.attachment("volume") != nullptr);
    CHECK(plan.attachment("volume")->layers == 24); // the 24^3 grid's depth
    CHECK(plan.attachment("framebuffer")->format == vk::Format::eR8G8B8A8Unorm);
    CHECK(toJson(plan)["volume"]["planes"] == 40);
    CHECK(toJson(plan)["dims"] == nlohmann::json::array({"x", "y", "slice"}));

    // A mesh scene: no 3D texture, no slicing pipeline, no slice dimension.
    for (const std::string table : {"il-4x4-4", "il-4x4-1-xys"}) {
        RenderRequest mesh = request("triangles", table, 40);
        const FramePlan p = planScene(mesh);
        CHECK_FALSE(p.volume.has_value());
        CHECK(p.attachment("volume") == nullptr);
        CHECK_FALSE(p.hasPipeline("volume.slices"));
        CHECK_FALSE(toJson(p).contains("volume"));
        CHECK(std::find(p.dims.begin(), p.dims.end(), "slice") == p.dims.end());
    }
    // A volume needs an xys table and one rasterisation per grid.
    r.table = render::requestTable("il-4x4-4");
    CHECK_THROWS_WITH(planScene(r), Catch::Contains("slice"));
    r.table = render::requestTable("il-4x4-1-xys");
    r.backendName = "mask";
    CHECK_THROWS_WITH(planScene(r), Catch::Contains("volume"));
    std::filesystem::remove_all(dir);
}
