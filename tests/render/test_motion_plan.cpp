// The frame plan of moving and thin-lens scenes (DESIGN.md section 4): the time dimension
// only when something moves, lens only with an aperture, and clear errors for what a backend
// or table cannot do. CPU only (no device).
#include <catch2/catch.hpp>

#include "plan_test_util.hpp"
#include "weave/render/renderer.hpp"
#include "weave/samplepatterns/table_io.hpp"
#include "weave/scene/builtin_scenes.hpp"

using namespace weave;
using namespace weave::render;
using weave::render::testing::planError;
using weave::render::testing::planSettings;

namespace {

scene::SceneFeatures wheelFeatures() {
    return scene::makeBuiltinScene("wheel", 64, 64).features();
}

} // namespace

TEST_CASE("plan: a moving scene samples time, with one transform per moving draw and layer",
          "[motion][plan]") {
    const FramePlan plan =
        makeFramePlan(wheelFeatures(), planSettings(BackendKind::Grids, "il-2x2-16-xyt"));
    CHECK(plan.dims == std::vector<std::string>{"x", "y", "t"});
    CHECK(plan.layers == 64);
    CHECK(plan.motionTransforms == 64); // one wheel x 64 grids
    const nlohmann::json j = toJson(plan);
    CHECK(j["motion"]["moving_objects"] == 1);
    CHECK(j["motion"]["layer_transforms"] == 64);
}

TEST_CASE("plan: a static scene has no time dimension and no motion resources", "[motion][plan]") {
    const scene::SceneFeatures f = scene::makeBuiltinScene("triangles", 64, 64).features();
    for (const BackendKind backend : {BackendKind::Grids, BackendKind::Multipass}) {
        const FramePlan plan = makeFramePlan(f, planSettings(backend, "il-4x4-16-xyt"));
        CHECK(plan.dims == std::vector<std::string>{"x", "y"});
        CHECK(plan.motionTransforms == 0);
        CHECK_FALSE(toJson(plan).contains("motion"));
    }
}

TEST_CASE("plan: what cannot render motion or a lens says so", "[motion][plan][errors]") {
    const scene::SceneFeatures moving = wheelFeatures();
    CHECK_THAT(planError(moving, planSettings(BackendKind::Mask, "il-4x4-16-xyt")),
               Catch::Contains("backend mask cannot render it") && Catch::Contains("grids"));
    CHECK_THAT(planError(moving, planSettings(BackendKind::Ssaa, "")),
               Catch::Contains("backend ssaa cannot render it"));
    CHECK_THAT(planError(moving, planSettings(BackendKind::Msaa, "", 4)),
               Catch::Contains("backend msaa cannot render it"));
    CHECK_THAT(planError(moving, planSettings(BackendKind::Grids, "il-4x4-16")),
               Catch::Contains("table il-4x4-16 has no t dimension") &&
                   Catch::Contains("il-2x2-16-xyt"));
    scene::SceneFeatures lens = scene::makeBuiltinScene("checker-horizon", 64, 64).features();
    lens.hasAperture = true;
    CHECK_THAT(planError(lens, planSettings(BackendKind::Grids, "il-4x4-16")),
               Catch::Contains("no lens dimension") && Catch::Contains("il-4x4-16-xy-lens"));
}

TEST_CASE("plan: a moving scene's default table has a time dimension, a lens scene's a lens "
          "dimension",
          "[motion][dof][plan]") {
    struct Case {
        std::string scene, table, extra;
    };
    for (const Case& c : {Case{"wheel", "il-4x4-16-xyt", "t"},
                          Case{"depth-of-field", "il-4x4-16-xy-lens", "lens"}}) {
        INFO(c.scene);
        RenderRequest request;
        request.scene = c.scene;
        request.settings.width = request.settings.height = 64;
        request.settings.spp = 16;
        const FramePlan plan = planScene(request);
        CHECK(plan.pattern == c.table);
        CHECK(plan.backend == BackendKind::Grids); // the default backend follows the table
        CHECK(plan.dims == std::vector<std::string>{"x", "y", c.extra});
    }
    sp::DimSet time, lens;
    time.t = true;
    lens.lens = true;
    CHECK(defaultTableFor(4, time) == "il-4x4-4-xyt");
    CHECK(defaultTableFor(4, lens) == "il-4x4-4-xy-lens");
    CHECK_THROWS_AS(defaultTableFor(8, time), RenderError); // no il-*-8-xyt ships
    CHECK_THAT(
        [&] {
            try {
                (void)defaultTableFor(8, lens);
            } catch (const RenderError& e) {
                return std::string(e.what());
            }
            return std::string();
        }(),
        Catch::Contains("spp 8 with lens") && Catch::Contains("il-4x4-8-xy-lens"));
}
