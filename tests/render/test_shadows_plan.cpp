// The frame plan of scenes with an area light (DESIGN.md section 4): shadow maps only with a
// light, one layered pass (grids) or one pass per light point (multipass) before the grids,
// and clear errors for what a backend or table cannot do. CPU only (no device).
#include <catch2/catch.hpp>

#include "plan_test_util.hpp"
#include "weave/render/renderer.hpp"
#include "weave/samplepatterns/table_io.hpp"
#include "weave/scene/builtin_scenes.hpp"

using namespace weave;
using namespace weave::render;
using weave::render::testing::planError;

namespace {

// The size of softShadows() below.
RenderSettings settingsFor(BackendKind backend, const std::string& table, int spp = 16) {
    return render::testing::planSettings(backend, table, spp, 64, 48);
}

scene::SceneFeatures softShadows() {
    return scene::makeBuiltinScene("soft-shadows", 64, 48).features();
}

} // namespace

TEST_CASE("plan: an area light adds N shadow maps, rendered in one layered pass before the grids",
          "[shadows][plan]") {
    const scene::SceneFeatures f = softShadows();
    REQUIRE(f.hasAreaLight);
    const FramePlan plan = makeFramePlan(f, settingsFor(BackendKind::Grids, "il-4x4-16-xyl"));
    CHECK(plan.dims == std::vector<std::string>{"x", "y", "light"});
    CHECK(plan.shadows.has_value());
    REQUIRE(plan.passes.size() >= 2);
    CHECK(plan.passes[0].name == "shadow maps"); // every grid reads its own map
    CHECK(plan.passes[1].name == "grids");
    const PlanAttachment* maps = plan.attachment("shadow maps");
    REQUIRE(maps != nullptr);
    CHECK(maps->format == vk::Format::eD32Sfloat);
    CHECK(maps->width == 512); // soft-shadows' shadow_map
    CHECK(maps->height == 512);
    CHECK(maps->layers == 256); // one per grid: 4x4 tile x 16 spp
    CHECK(plan.hasPipeline("grids.shadow"));
    CHECK(plan.hasPipeline("grids.raster+shadows"));
    const nlohmann::json j = toJson(plan);
    CHECK(j.at("shadows").at("layers") == 256);
    CHECK(j.at("shadows").at("map_size") == 512);
}

TEST_CASE("plan: multipass renders one shadow map pass per light point", "[shadows][plan]") {
    const FramePlan plan =
        makeFramePlan(softShadows(), settingsFor(BackendKind::Multipass, "il-4x4-4-xyl", 4));
    CHECK(plan.hasPass("shadow map 0"));
    CHECK(plan.hasPass("shadow map 63"));
    CHECK_FALSE(plan.hasPass("shadow map 64"));
    CHECK(plan.passes[64].name == "grid 0");
    CHECK(plan.hasPipeline("multipass.shadow"));
    CHECK(plan.attachment("shadow maps")->layers == 64);
}

TEST_CASE("plan: a scene without an area light has no shadow pass, attachment or pipeline",
          "[shadows][plan]") {
    for (const char* name : {"fence", "triangles", "checker-horizon"}) {
        const scene::SceneFeatures f = scene::makeBuiltinScene(name, 64, 48).features();
        CHECK_FALSE(f.hasAreaLight);
        for (const BackendKind backend : {BackendKind::Grids, BackendKind::Multipass}) {
            // Even with an xyl table: the light dimension is dropped, nothing else changes.
            const FramePlan withLightTable =
                makeFramePlan(f, settingsFor(backend, "il-4x4-16-xyl"));
            const FramePlan plain = makeFramePlan(f, settingsFor(backend, "il-4x4-16"));
            INFO(name << " " << toString(backend));
            CHECK_FALSE(withLightTable.shadows.has_value());
            CHECK(withLightTable.attachment("shadow maps") == nullptr);
            CHECK(toJson(withLightTable).count("shadows") == 0);
            CHECK(withLightTable.dims == std::vector<std::string>{"x", "y"});
            for (const PlanPass& pass : withLightTable.passes)
                CHECK(pass.name.find("shadow") == std::string::npos);
            for (const std::string& p : withLightTable.pipelines)
                CHECK(p.find("shadow") == std::string::npos);
            nlohmann::json a = toJson(withLightTable), b = toJson(plain);
            a.erase("pattern");
            b.erase("pattern");
            CHECK(a == b);
        }
    }
}

TEST_CASE("plan: what cannot render an area light says so", "[shadows][plan]") {
    const scene::SceneFeatures f = softShadows();
    // One rasterisation per light point: mask, ssaa and msaa cannot.
    CHECK_THAT(planError(f, settingsFor(BackendKind::Mask, "il-4x4-16-xyl")),
               Catch::Contains("area light") && Catch::Contains("grids or multipass"));
    CHECK_THAT(planError(f, settingsFor(BackendKind::Ssaa, "", 16)), Catch::Contains("area light"));
    CHECK_THAT(planError(f, settingsFor(BackendKind::Msaa, "", 4)), Catch::Contains("area light"));
    // A table without the light dimension names the ones that have it.
    CHECK_THAT(planError(f, settingsFor(BackendKind::Grids, "il-4x4-16")),
               Catch::Contains("no light dimension") && Catch::Contains("il-4x4-16-xyl"));
    // mask serves xy tables only, with or without a light in the scene.
    const scene::SceneFeatures fence = scene::makeBuiltinScene("fence", 64, 48).features();
    CHECK_THAT(planError(fence, settingsFor(BackendKind::Mask, "il-4x4-16-xyl")),
               Catch::Contains("mask serves xy tables only"));
    // Motion and an area light together are not supported yet.
    scene::SceneFeatures moving = f;
    moving.hasMotion = true;
    moving.movingObjects = 1;
    sp::InterleavedTable both = sp::loadTable("il-4x4-16-xyl");
    both.dims.t = true;
    RenderSettings s = settingsFor(BackendKind::Grids, "");
    s.table = both;
    CHECK_THAT(planError(moving, s), Catch::Contains("area light and motion"));
    // Too many maps for the budget: 256 maps of 4096^2 D32 are 16 GiB.
    scene::SceneFeatures huge = f;
    huge.shadowMapSize = 4096;
    CHECK_THAT(planError(huge, settingsFor(BackendKind::Grids, "il-4x4-16-xyl")),
               Catch::Contains("shadow maps") && Catch::Contains("smaller shadow_map"));
}

TEST_CASE("the default table of an area-light scene has the light dimension", "[shadows][plan]") {
    sp::DimSet light;
    light.light = true;
    CHECK(defaultTableFor(16, light) == "il-4x4-16-xyl");
    CHECK(defaultTableFor(4, light) == "il-4x4-4-xyl");
    CHECK_THROWS_AS(defaultTableFor(8, light), RenderError); // no il-*-8-xyl ships
    RenderRequest request;
    request.scene = "soft-shadows";
    request.settings.width = 64;
    request.settings.height = 48;
    request.settings.spp = 4;
    const scene::SceneFeatures f = softShadows();
    const RenderSettings s = resolveSettings(request, &f);
    CHECK(s.backend == BackendKind::Grids);
    CHECK(s.table->name == "il-4x4-4-xyl");
    CHECK(planScene(request).hasPass("shadow maps"));
}
