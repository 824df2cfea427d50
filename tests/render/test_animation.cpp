// glTF animation through the backends (issue 5): the Fox (skinned, 24 joints) posed at each
// grid's moment in grids and multipass, at shutter open in mask; a moving shutter blurs
// between the poses. Images go to the test output directory (animation_*.png).
#include <cmath>
#include <filesystem>

#include <catch2/catch.hpp>

#include "forward_test_util.hpp"
#include "skip.hpp"
#include "weave/io/image_io.hpp"
#include "weave/samplepatterns/table_io.hpp"
#include "weave/scene/gltf_loader.hpp"

using namespace weave;
using namespace weave::render;
using namespace weave::render::testing;

namespace {

constexpr int kSize = 64;

std::string foxPath() {
    return std::string(WEAVE_SHARED_DATA_DIR) + "/gltf/Fox/Fox.glb";
}

// The Fox playing "Run" (animation 2, the fastest) over [open, close] seconds.
scene::Scene runningFox(double open, double close) {
    scene::Scene fox = scene::loadGltfScene(foxPath(), kSize, kSize);
    fox.rigs[0].active = 2;
    fox.shutter = {open, close};
    return fox;
}

RenderSettings tableSettings(const std::string& table, BackendKind backend) {
    sp::InterleavedTable t = sp::loadTable(table);
    const int spp = int(std::lround(t.samplesPerPixel()));
    return forwardSettings(backend, kSize, kSize, spp, std::move(t));
}

double meanAbsoluteDifference(const io::Image& a, const io::Image& b) {
    double sum = 0.0;
    for (std::size_t i = 0; i < a.pixelCount(); ++i) {
        const io::Rgba p = a.data()[i], q = b.data()[i];
        sum += double(std::abs(p.r - q.r) + std::abs(p.g - q.g) + std::abs(p.b - q.b));
    }
    return sum / (3.0 * double(a.pixelCount()));
}

void save(const io::Image& image, const std::string& name) {
    io::writePng(image, (testOutputDir() / (name + ".png")).string());
}

} // namespace

TEST_CASE_METHOD(ValidatedContext,
                 "animation: a zero-length shutter is the pose at that moment in "
                 "every backend",
                 "[animation][motion]") {
    if (!std::filesystem::exists(foxPath())) {
        WEAVE_SKIP(foxPath() << " is absent");
    }
    // At a closed shutter nothing moves within the frame: grids (with an xyt table) and mask
    // both draw the pose at that moment, so they differ only by rasterisation at the same
    // 16 positions (measured ~0.002 mean absolute difference); a pose 0.3 s earlier differs
    // by far more.
    const io::Image grids =
        ForwardRun(ctx, runningFox(0.5, 0.5), tableSettings("il-4x4-16-xyt", BackendKind::Grids))
            .render()
            .image;
    ForwardRun maskRun(ctx, runningFox(0.5, 0.5), tableSettings("il-4x4-16", BackendKind::Mask));
    CHECK(maskRun.plan.dims == std::vector<std::string>{"x", "y"});
    const io::Image mask = maskRun.render().image;
    const io::Image earlier =
        ForwardRun(ctx, runningFox(0.2, 0.2), tableSettings("il-4x4-16", BackendKind::Mask))
            .render()
            .image;
    save(grids, "animation_fox_grids_t05");
    save(mask, "animation_fox_mask_t05");
    save(earlier, "animation_fox_mask_t02");
    const double same = meanAbsoluteDifference(grids, mask);
    const double posed = meanAbsoluteDifference(mask, earlier);
    INFO("grids vs mask at 0.5 s: " << same << "; mask 0.5 s vs 0.2 s: " << posed);
    CHECK(same < 0.01);
    CHECK(posed > 5.0 * same);
}

TEST_CASE_METHOD(ValidatedContext, "animation: an open shutter blurs the Fox between its poses",
                 "[animation][motion]") {
    if (!std::filesystem::exists(foxPath())) {
        WEAVE_SKIP(foxPath() << " is absent");
    }
    // Shutter [0.3, 0.4] s of "Run": every grid is posed at its own moment (skinned: posed
    // vertex copies per layer). The blurred image is a 16-moment estimate of the time average,
    // so it must be nearer the average of stills across the shutter than either end pose.
    const double open = 0.3, close = 0.4;
    ForwardRun blurRun(ctx, runningFox(open, close),
                       tableSettings("il-4x4-16-xyt", BackendKind::Grids));
    CHECK(blurRun.plan.dims == std::vector<std::string>{"x", "y", "t"});
    // The Fox is skinned: posed vertex copies, one per layer, and no layer transform.
    CHECK(blurRun.plan.motionTransforms == 0);
    CHECK(blurRun.plan.posedObjects == 1);
    CHECK(blurRun.plan.posedVertices == 1728u * blurRun.plan.layers);
    CHECK(toJson(blurRun.plan)["motion"]["posed_vertices"] == 1728u * blurRun.plan.layers);
    const io::Image blur = blurRun.render().image;
    CHECK(blurRun.render().nanSamples == 0);
    const RenderSettings still = tableSettings("il-4x4-16", BackendKind::Grids);
    const int moments = 8;
    io::Image average(kSize, kSize);
    io::Image first, last;
    for (int i = 0; i < moments; ++i) {
        const double t = open + (close - open) * (i + 0.5) / moments;
        const io::Image image = ForwardRun(ctx, runningFox(t, t), still).render().image;
        for (std::size_t p = 0; p < image.pixelCount(); ++p) {
            io::Rgba& a = average.data()[p];
            const io::Rgba& s = image.data()[p];
            a = {a.r + s.r / moments, a.g + s.g / moments, a.b + s.b / moments, 1.0f};
        }
    }
    first = ForwardRun(ctx, runningFox(open, open), still).render().image;
    last = ForwardRun(ctx, runningFox(close, close), still).render().image;
    save(blur, "animation_fox_blur");
    save(average, "animation_fox_average");
    save(first, "animation_fox_open");
    save(last, "animation_fox_close");
    const double toAverage = meanAbsoluteDifference(blur, average);
    const double openToAverage = meanAbsoluteDifference(first, average);
    const double closeToAverage = meanAbsoluteDifference(last, average);
    INFO("blur-average " << toAverage << ", open-average " << openToAverage << ", close-average "
                         << closeToAverage);
    CHECK(meanAbsoluteDifference(blur, first) > 0.0);
    CHECK(toAverage < 0.75 * openToAverage);
    CHECK(toAverage < 0.75 * closeToAverage);

    // multipass poses the same copies, one pass per layer: the same samples, up to float
    // rounding between the vertex and geometry shader paths (measured 1.3e-6 at 3 values).
    const io::Image multipass = ForwardRun(ctx, runningFox(open, close),
                                           tableSettings("il-4x4-16-xyt", BackendKind::Multipass))
                                    .render()
                                    .image;
    const ImageDifference d =
        compareImages(multipass, blur, 1e-5, 0.0, "animation_grids_multipass");
    INFO(d.describe());
    CHECK(d.ok());
}

TEST_CASE_METHOD(ValidatedContext, "animation: a glTF that plays nothing keeps the static path",
                 "[animation][plan]") {
    // Nothing plays: no time dimension, no posing scene on the GPU, whatever the table.
    if (!std::filesystem::exists(foxPath())) {
        WEAVE_SKIP(foxPath() << " is absent");
    }
    scene::Scene fox = runningFox(0.3, 0.4);
    fox.rigs[0].active = -1; // nothing plays
    ForwardRun run(ctx, fox, tableSettings("il-4x4-16-xyt", BackendKind::Grids));
    CHECK(run.plan.dims == std::vector<std::string>{"x", "y"});
    CHECK_FALSE(run.gpu->animation);
}
