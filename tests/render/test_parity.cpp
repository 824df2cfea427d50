// Parity with the driver (DESIGN.md section 9): grids with the table msaa4-standard (Vulkan's
// standard 4x locations in a 1x1 tile) and the box filter must give the msaa backend's image,
// which lavapipe rasterises and shades at those very locations.
#include <cstdio>

#include <catch2/catch.hpp>

#include "forward_test_util.hpp"
#include "weave/samplepatterns/standard_tables.hpp"

using namespace weave;
using namespace weave::render;
using namespace weave::render::testing;

namespace {

// Every material made flat with a distinct colour: the image is then pure coverage. (The
// fence's checker plane reaches uv ~1e4 near the horizon, where fp32 rounding differences
// between the driver's per-sample interpolation and a single-sample pass flip checker cells
// at random: a precision property of the scene, not a sample-position error.)
scene::Scene flattened(scene::Scene s) {
    for (std::size_t i = 0; i < s.materials.size(); ++i) {
        scene::Material flat;
        flat.kind = scene::MaterialKind::flat;
        flat.color = glm::vec3(float((i * 37) % 11) / 10.0f, float((i * 17) % 7) / 6.0f,
                               float(i % 5) / 4.0f);
        s.materials[i] = flat;
    }
    return s;
}

void checkParity(const vulkan::Context& ctx, const std::string& sceneName, int width, int height,
                 BackendKind emulator, bool flatten = false, std::size_t expectedBadValues = 0) {
    scene::Scene s = scene::loadScene(sceneName, width, height);
    if (flatten) s = flattened(std::move(s));
    ForwardRun nativeRun(ctx, s, forwardSettings(BackendKind::Msaa, width, height, 4));
    const FrameResult native = nativeRun.render();
    ForwardRun emulatedRun(ctx, s,
                           forwardSettings(emulator, width, height, 4, sp::msaa4StandardTable()));
    const FrameResult emulated = emulatedRun.render();
    // Same coverage per sample and the same shading positions give the same four samples per
    // pixel; the only difference allowed is fp32 rounding of the averages (< 1/1000).
    const ImageDifference d =
        compareImages(emulated.image, native.image, 1e-3, 0.0,
                      "parity_" + sceneName + "_" + toString(emulator) + "_" +
                          std::to_string(width) + "x" + std::to_string(height));
    INFO(sceneName << " " << width << "x" << height << " " << toString(emulator) << ": "
                   << d.describe());
    CHECK(d.badValues == expectedBadValues);
    CHECK(emulated.nanSamples == 0);
    CHECK(emulated.emptyPixels == 0);
}

} // namespace

TEST_CASE_METHOD(ValidatedContext, "grids with msaa4-standard equal native 4x MSAA: triangles",
                 "[parity][grids]") {
    checkParity(ctx, "triangles", 128, 96, BackendKind::Grids);
    checkParity(ctx, "triangles", 256, 256, BackendKind::Grids);
}

TEST_CASE_METHOD(ValidatedContext, "grids with msaa4-standard equal native 4x MSAA: fence",
                 "[parity][grids]") {
    // Perspective, depth-tested wires of 0.11-0.29 px in front of the plane. Exact counts of
    // channel values one sample off: the msaa backend clips the wires at the screen edge
    // (lavapipe: xy clipping at the viewport, no guard band; the clipped vertices' rounding
    // tilts them), grids at its guard band; and posts and wires tie at view depth 1
    // (test_mask_parity.cpp separates the two).
    checkParity(ctx, "fence", 128, 96, BackendKind::Grids, true, 87);
    checkParity(ctx, "fence", 256, 256, BackendKind::Grids, true, 153);
}

TEST_CASE_METHOD(ValidatedContext, "multipass with msaa4-standard equals native 4x MSAA",
                 "[parity][multipass]") {
    checkParity(ctx, "triangles", 128, 96, BackendKind::Multipass);
    checkParity(ctx, "fence", 128, 96, BackendKind::Multipass, true, 87);
}

TEST_CASE_METHOD(ValidatedContext, "grids shade the zone plate where msaa does",
                 "[parity][grids]") {
    // The zone plate is evaluated at each sample's screen position: the same positions, the
    // same colours (fp32 cos of the same arguments).
    checkParity(ctx, "zoneplate", 128, 128, BackendKind::Grids);
}
