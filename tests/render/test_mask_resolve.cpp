// The mask shade pass resolving in place (MaskResolve::Auto with the box filter: every
// pixel's gather list is its own mask) against the sample buffer and the gather resolve
// (MaskResolve::SampleBuffer): the same image bit for bit with per-sample shading, the same
// samples shaded and the same NaN / empty counts; per-pixel shading the same to rounding.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>

#include "skip.hpp"
#include "test_mask_util.hpp"
#include "weave/render/renderer.hpp"

using namespace weave;
using namespace weave::render;
using namespace weave::render::testing;

namespace {

RenderReport renderMask(const std::string& scene, MaskResolve resolve, int spp = 4,
                        const std::string& filter = "box",
                        ShadingRate shading = ShadingRate::PerSample) {
    RenderRequest r;
    r.scene = scene;
    r.backendName = "mask";
    r.settings.width = 96;
    r.settings.height = 64;
    r.settings.spp = spp;
    r.settings.filter = resolve::parseFilter(filter);
    r.settings.shading = shading;
    r.settings.maskResolve = resolve;
    r.warmup = 0;
    r.context = vulkan::testing::validatedOptions();
    return renderScene(r);
}

bool sameBits(const io::Image& a, const io::Image& b) {
    return a.width() == b.width() && a.height() == b.height() &&
           std::memcmp(a.data(), b.data(), a.pixelCount() * sizeof(io::Rgba)) == 0;
}

float maxDifference(const io::Image& a, const io::Image& b) {
    float d = 0.0f;
    for (std::size_t i = 0; i < a.pixelCount(); ++i) {
        const io::Rgba p = a.data()[i], q = b.data()[i];
        d = std::max({d, std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b),
                      std::abs(p.a - q.a)});
    }
    return d;
}

void checkSame(const RenderReport& inShade, const RenderReport& gathered) {
    REQUIRE(inShade.plan.mask.value().resolveInShade);
    REQUIRE_FALSE(gathered.plan.mask.value().resolveInShade);
    CHECK(inShade.validationMessages == 0);
    CHECK(gathered.validationMessages == 0);
    CHECK(sameBits(inShade.frame.image, gathered.frame.image));
    CHECK(inShade.frame.cost.samplesShaded == gathered.frame.cost.samplesShaded);
    CHECK(inShade.frame.nanSamples == gathered.frame.nanSamples);
    CHECK(inShade.frame.emptyPixels == gathered.frame.emptyPixels);
    // No sample buffer to write or read back: the resolve reads the masks only.
    CHECK(inShade.frame.cost.resolveBytesRead < gathered.frame.cost.resolveBytesRead);
}

} // namespace

TEST_CASE("mask: resolving in the shade pass gives the gather resolve's image bit for bit",
          "[mask][resolve]") {
    for (const std::string scene : {"fence", "checker-horizon", "zoneplate", "triangles"}) {
        for (const int spp : {4, 16}) {
            INFO(scene << " at " << spp << " spp");
            checkSame(renderMask(scene, MaskResolve::Auto, spp),
                      renderMask(scene, MaskResolve::SampleBuffer, spp));
        }
    }
    INFO("fence, box-hdr");
    checkSame(renderMask("fence", MaskResolve::Auto, 4, "box-hdr"),
              renderMask("fence", MaskResolve::SampleBuffer, 4, "box-hdr"));
}

TEST_CASE("mask: a textured glTF resolved in the shade pass is the gather resolve's image",
          "[mask][resolve][texture]") {
    const std::string path =
        std::string(WEAVE_SHARED_DATA_DIR) + "/gltf/FlightHelmet_bevy512/FlightHelmet.gltf";
    if (!std::filesystem::exists(path)) {
        WEAVE_SKIP(path << " is absent");
    }
    const RenderReport inShade = renderMask(path, MaskResolve::Auto);
    REQUIRE(inShade.plan.needsTextures);
    checkSame(inShade, renderMask(path, MaskResolve::SampleBuffer));
}

TEST_CASE("mask: per-pixel shading resolved in the shade pass matches to rounding",
          "[mask][resolve]") {
    // Per-pixel shading adds a primitive's samples together, not in mask order: equal to a
    // few ulps of the colours (all within [0, 1] here).
    const RenderReport inShade =
        renderMask("fence", MaskResolve::Auto, 16, "box", ShadingRate::PerPixel);
    const RenderReport gathered =
        renderMask("fence", MaskResolve::SampleBuffer, 16, "box", ShadingRate::PerPixel);
    REQUIRE(inShade.plan.mask.value().resolveInShade);
    CHECK(inShade.validationMessages == 0);
    CHECK(maxDifference(inShade.frame.image, gathered.frame.image) < 1e-6f);
    CHECK(inShade.frame.cost.samplesShaded == gathered.frame.cost.samplesShaded);
}

TEST_CASE_METHOD(
    ValidatedContext,
    "mask: resolving in the shade pass drops and counts NaN samples as the gather does",
    "[mask][resolve]") {
    // A NaN-coloured triangle over a corner (whole pixels of NaN samples: empty pixels, and
    // partly covered ones), a 1e30 one across the middle, a grey background. Scenes refuse
    // NaN colours, so the colour is set after validation: what a shader producing NaN gives.
    scene::Scene s = flatScene({{{-1, -1}, {9.3, -1}, {-1, 7.7}, {}, {0.5f, 0.5f, 0.5f}},
                                {{4.2, 3.1}, {30, 9.6}, {6.5, 20}, {}, {1e30f, 1e30f, 1}}},
                               glm::vec3(0.2f));
    s.materials.at(0).color.r = std::numeric_limits<float>::quiet_NaN();
    const int w = 24, h = 16;
    for (const std::string filter : {"box", "box-hdr"}) {
        INFO(filter);
        BackendRun inShade(ctx, s, maskSettings(w, h, testTable(4, 4), filter));
        BackendRun gathered(ctx, s, maskSampleBufferSettings(w, h, testTable(4, 4), filter));
        REQUIRE(inShade.plan.mask.value().resolveInShade);
        REQUIRE_FALSE(gathered.plan.mask.value().resolveInShade);
        const FrameResult a = inShade.render();
        const FrameResult b = gathered.render();
        CHECK(a.nanSamples > 0);
        CHECK(a.emptyPixels > 0);
        CHECK(a.nanSamples == b.nanSamples);
        CHECK(a.emptyPixels == b.emptyPixels);
        CHECK(sameBits(a.image, b.image));
        CHECK_THROWS_AS(inShade.mask().downloadSampleBuffer(), RenderError);
    }
}
