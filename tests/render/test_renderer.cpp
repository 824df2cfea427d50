// The renderer facade: request -> plan -> backend -> report, end to end on the device at hand
// under the validation layer (its messages are counted in the report and must be 0).
#include <algorithm>
#include <string>

#include "render_test_util.hpp"
#include "weave/render/renderer.hpp"

using namespace weave;
using namespace weave::render;

namespace {

RenderRequest request(const std::string& scene, const std::string& backend,
                      const std::string& table, int w = 64, int h = 48) {
    RenderRequest r;
    r.scene = scene;
    r.backendName = backend;
    r.table = render::requestTable(table);
    r.settings.width = w;
    r.settings.height = h;
    r.context = vulkan::testing::validatedOptions();
    r.context.echoValidationMessages = true;
    return r;
}

double meanLuminance(const io::Image& image) {
    double sum = 0;
    for (std::size_t i = 0; i < image.pixelCount(); ++i)
        sum += double(io::luminance(image.data()[i]));
    return sum / double(image.pixelCount());
}

} // namespace

TEST_CASE("defaultTableFor picks the shipped interleaved table", "[renderer]") {
    CHECK(defaultTableFor(4) == "il-4x4-4");          // shipped in 4x4
    CHECK(defaultTableFor(16) == "il-4x4-16");        // shipped in 4x4
    CHECK_THROWS_AS(defaultTableFor(3), RenderError); // neither il-4x4-3 nor il-2x2-3 ships
}

TEST_CASE("planScene needs no device and resolves the default backend", "[renderer]") {
    // il-4x4-4 is an xy table: the default backend is mask (DESIGN.md section 2).
    const FramePlan plan = planScene(request("zoneplate", "", ""));
    CHECK(plan.backend == BackendKind::Mask);
    CHECK(plan.pattern == "il-4x4-4");
    CHECK(plan.spp == 4);
    CHECK_FALSE(plan.needsDepth); // one quad
    // An xyt table defaults to grids.
    CHECK(planScene(request("zoneplate", "", "il-4x4-4-xyt")).backend == BackendKind::Grids);
    CHECK_THROWS_WITH(planScene(request("zoneplate", "mask", "il-4x4-4-xyt")),
                      Catch::Contains("use --backend grids"));
    CHECK_THROWS_WITH(planScene(request("zoneplate", "nosuch", "")),
                      Catch::Contains("unknown backend"));
    CHECK_THROWS_WITH(planScene(request("zoneplate", "ssaa", "il-4x4-4")),
                      Catch::Contains("own pattern"));
}

TEST_CASE("renderScene renders every backend end to end with zero validation messages",
          "[renderer]") {
    // The same flat scene through every backend: the same mean brightness to within the
    // edge anti-aliasing differences of their patterns (< 2% of the mean), no NaN, no empty
    // pixels, zero validation messages.
    double reference = -1;
    for (const char* backend : {"mask", "grids", "multipass", "ssaa", "msaa"}) {
        RenderRequest r = request("triangles", backend, "");
        if (std::string(backend) == "mask" || std::string(backend) == "grids" ||
            std::string(backend) == "multipass")
            r.table = render::requestTable("il-2x2-4");
        r.repeat = 3;
        const RenderReport report = renderScene(r);
        INFO(backend);
        CHECK(report.validationMessages == 0);
        REQUIRE(report.frame.image.width() == 64);
        REQUIRE(report.frame.image.height() == 48);
        CHECK(report.frame.nanSamples == 0);
        CHECK(report.frame.emptyPixels == 0);
        const double mean = meanLuminance(report.frame.image);
        CHECK(mean > 0.01);
        if (reference < 0) reference = mean;
        CHECK(mean == Approx(reference).epsilon(0.02));
        // Medians lie between min and max; the JSON carries the contract's keys.
        CHECK(report.minTimings.totalMs <= report.frame.timings.totalMs);
        CHECK(report.frame.timings.totalMs <= report.maxTimings.totalMs);
        const nlohmann::json j = report.toJson();
        for (const char* key :
             {"device", "backend", "pattern", "spp", "filter", "width", "height", "raster_ms",
              "resolve_ms", "total_ms", "wall_ms", "modelled_cost", "nan_samples", "min", "max",
              "repeat", "scene", "shading", "validation_messages"})
            CHECK(j.contains(key));
        CHECK(j["backend"] == backend);
        CHECK(j["repeat"] == 3);
    }
}

TEST_CASE("renderScene rejects bad requests before touching the device", "[renderer]") {
    RenderRequest r = request("triangles", "mask", "il-4x4-4-xyt");
    CHECK_THROWS_AS(renderScene(r), RenderError);
    r = request("triangles", "mask", "il-4x4-4");
    r.repeat = 0;
    CHECK_THROWS_WITH(renderScene(r), Catch::Contains("repeat"));
}
