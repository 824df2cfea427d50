// Parity with the driver (DESIGN.md section 9): the mask backend with msaa4-standard (Vulkan's
// standard 4x locations, on the 1/16 px lattice) and the box filter must give the msaa
// backend's image: the coverage pass tests exactly the standard locations, vertices are
// snapped to the same sub-pixel grid and the top-left rule is the driver's own.
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "test_mask_util.hpp"
#include "weave/samplepatterns/standard_tables.hpp"
#include "weave/scene/scene_loader.hpp"

using namespace weave;
using namespace weave::render;
using namespace weave::render::testing;

namespace {

void checkMaskParity(const vulkan::Context& ctx, const std::string& sceneName, int width,
                     int height, ShadingRate shading = ShadingRate::PerSample) {
    BackendRun native(ctx, scene::loadScene(sceneName, width, height),
                      backendSettings(BackendKind::Msaa, width, height, std::nullopt));
    RenderSettings settings = maskSettings(width, height, sp::msaa4StandardTable());
    settings.shading = shading;
    BackendRun emulated(ctx, scene::loadScene(sceneName, width, height), settings);
    const FrameResult expected = native.render();
    const FrameResult actual = emulated.render();
    // One flipped sample changes a box-filtered pixel by 1/4 of the local contrast, far beyond
    // the 1/1000 allowed for fp32 rounding: within tolerance means identical coverage.
    const ImageDifference d = compareImages(
        actual.image, expected.image, 1e-3, 0.0,
        "mask_parity_" + sceneName + "_" + std::to_string(width) + "x" + std::to_string(height) +
            (shading == ShadingRate::PerPixel ? "_perpixel" : ""));
    INFO(sceneName << " " << width << "x" << height << ": " << d.describe());
    CHECK(d.ok());
    CHECK(actual.nanSamples == 0);
    CHECK(actual.emptyPixels == 0);
    // Every one of the 4 W H samples is enabled; shaded ones are the covered ones.
    CHECK(actual.cost.samplesShaded <= std::uint64_t(4) * width * height);
    // Each coverage fragment tests its pixel's 4 samples, so the tests come in fours, and
    // each shaded sample was covered in at least one test.
    CHECK(actual.cost.candidatesTested % 4 == 0);
    CHECK(actual.cost.candidatesTested >= actual.cost.samplesShaded);
}

} // namespace

TEST_CASE_METHOD(ValidatedContext, "mask with msaa4-standard equals native 4x MSAA: triangles",
                 "[mask][parity]") {
    checkMaskParity(ctx, "triangles", 128, 96);
    checkMaskParity(ctx, "triangles", 256, 256);
}

namespace {

// The fence with every material flat (distinct colours): pure coverage (the checker plane's
// uv ~1e4 flips cells between interpolation paths, see test_parity.cpp); wiresOnly keeps the
// wires alone (no depth test: one plane).
scene::Scene flatFence(int width, int height, bool wiresOnly) {
    scene::Scene s = scene::loadScene("fence", width, height);
    for (std::size_t i = 0; i < s.materials.size(); ++i) {
        scene::Material flat;
        flat.kind = scene::MaterialKind::flat;
        flat.color = glm::vec3(float((i * 37) % 11) / 10.0f, float((i * 17) % 7) / 6.0f,
                               float(i % 5) / 4.0f);
        s.materials[i] = flat;
    }
    if (wiresOnly)
        std::erase_if(s.objects, [](const scene::Object& o) { return o.name != "wire"; });
    return s;
}

struct FenceCounts {
    std::size_t maskVsGrids, maskVsMsaa;
};

// The counts below are what Debian 12's lavapipe (Mesa 22.3.6) gives; they depend on how the
// driver's rasteriser rounds clipped vertices and interpolated depth. Elsewhere the same few
// pixels may move: each count must stay within twice its value (ties on the posts' columns
// and the clipped wire ends, a small share of the frame, never the frame), and mask vs grids
// without depth stays 0 (both clip at a guard band: the same coverage by construction).
bool countsMeasuredOn(const vulkan::Context& ctx) {
    const std::string& driver = ctx.info().driverInfo;
    return ctx.info().driverName == "llvmpipe" && driver.starts_with("Mesa 22.3.6");
}

void checkCount(const vulkan::Context& ctx, std::size_t actual, std::size_t measured) {
    INFO(ctx.info().driverInfo);
    if (countsMeasuredOn(ctx)) {
        CHECK(actual == measured);
    } else {
        CHECK(actual <= 2 * measured);
    }
}

void checkFence(const vulkan::Context& ctx, int w, int h, bool wiresOnly, FenceCounts expected) {
    const scene::Scene s = flatFence(w, h, wiresOnly);
    BackendRun native(ctx, s, backendSettings(BackendKind::Msaa, w, h, std::nullopt));
    BackendRun mask(ctx, s, maskSettings(w, h, sp::msaa4StandardTable()));
    BackendRun grids(ctx, s, backendSettings(BackendKind::Grids, w, h, sp::msaa4StandardTable()));
    const FrameResult n = native.render(), m = mask.render(), g = grids.render();
    const std::string tag =
        std::to_string(w) + "x" + std::to_string(h) + (wiresOnly ? "_wires" : "");
    const ImageDifference mg = compareImages(m.image, g.image, 0.0, 0.0, "mask_grids_fence_" + tag);
    const ImageDifference mn = compareImages(m.image, n.image, 1e-3, 0.0, "mask_msaa_fence_" + tag);
    INFO(tag << " mask/grids: " << mg.describe() << "; mask/msaa: " << mn.describe());
    checkCount(ctx, mg.badValues, expected.maskVsGrids);
    checkCount(ctx, mn.badValues, expected.maskVsMsaa);
    CHECK(m.nanSamples == 0);
    CHECK(m.emptyPixels == 0);
}

} // namespace

TEST_CASE_METHOD(ValidatedContext, "mask with msaa4-standard and native 4x MSAA: fence",
                 "[mask][parity]") {
    // The wires cross the frame's edge. lavapipe clips xy at the viewport (no guard band) and
    // the clipped vertices' float rounding tilts the 0.1-0.3 px wires: mask and grids clip at
    // a guard band outside the frame and agree bit for bit; the msaa backend clips at the
    // screen edge, which moves one sample of four in these many channel values.
    checkFence(ctx, 128, 96, true, {0, 66});
    checkFence(ctx, 256, 256, true, {0, 132});
    // With the ground, depth is tested: posts and wires share view depth 1 (LESS_OR_EQUAL on
    // fp32 depth: mask interpolates the snapped corners' z with its integer edge functions'
    // weights, grids and msaa take the rasteriser's), so ties break differently where wires
    // cross posts (the 15 and 16 pixels of these counts lie on the posts' columns). Counts
    // from Mesa 22.3.6's lavapipe (countsMeasuredOn; bounds elsewhere).
    checkFence(ctx, 128, 96, false, {45, 114});
    checkFence(ctx, 256, 256, false, {48, 177});
}

TEST_CASE_METHOD(ValidatedContext, "mask shades the zone plate where msaa does", "[mask][parity]") {
    // The zone plate is evaluated at each sample's exact screen position in both.
    checkMaskParity(ctx, "zoneplate", 128, 128);
}

TEST_CASE_METHOD(ValidatedContext, "mask per-pixel shading of flat triangles equals 4x MSAA",
                 "[mask][parity]") {
    // Flat colours do not depend on where in the pixel a primitive is shaded.
    checkMaskParity(ctx, "triangles", 128, 96, ShadingRate::PerPixel);
}

TEST_CASE_METHOD(ValidatedContext, "mask per-pixel shading evaluates once per pixel and primitive",
                 "[mask][cost]") {
    // A full-screen quad (2 triangles) of one colour: per sample every one of the 4 W H
    // samples is shaded; per pixel one evaluation per pixel and triangle, W H plus the pixels
    // the diagonal crosses.
    const int w = 32, h = 32;
    const scene::Scene quad = flatScene(
        {{{0, 0}, {32, 0}, {32, 32}, {}, {1, 0, 0}}, {{0, 0}, {32, 32}, {0, 32}, {}, {1, 0, 0}}});
    RenderSettings perSample = maskSettings(w, h, sp::msaa4StandardTable());
    RenderSettings perPixel = perSample;
    perPixel.shading = ShadingRate::PerPixel;
    const FrameResult a = BackendRun(ctx, quad, perSample).render();
    const FrameResult b = BackendRun(ctx, quad, perPixel).render();
    CHECK(a.cost.samplesShaded == std::uint64_t(4) * w * h);
    CHECK(b.cost.samplesShaded >= std::uint64_t(w) * h);
    CHECK(b.cost.samplesShaded <= std::uint64_t(w) * h + 2 * w);
    CHECK(a.cost.primitives == 2);
    const ImageDifference d = compareImages(b.image, a.image, 1e-6, 0.0, "mask_perpixel_quad");
    INFO(d.describe());
    CHECK(d.ok());
}
