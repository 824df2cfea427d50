// The Vulkan CTS sample-location checks ported to the grids emulator (DESIGN.md section 9),
// read from the sample buffer before the resolve: texel (a, b) of layer k is the sample at
// pos_k + (a Tw, b Th).
#include <cmath>

#include <catch2/catch.hpp>

#include "forward_test_util.hpp"
#include "weave/render/backends/forward_grids.hpp"
#include "weave/samplepatterns/generator.hpp"
#include "weave/samplepatterns/standard_tables.hpp"
#include "weave/samplepatterns/table_io.hpp"
#include "weave/scene/builtin_scenes.hpp"

using namespace weave;
using namespace weave::render;
using namespace weave::render::testing;

namespace {

sp::InterleavedTable jitterTable(int tile, int spp) {
    sp::GeneratorOptions options;
    options.tileWidth = options.tileHeight = tile;
    options.spp = spp;
    options.method = sp::Method::Jitter;
    options.seed = 7;
    return sp::generateTable(options);
}

scene::Mesh triangleMesh(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, int material) {
    scene::Mesh mesh;
    mesh.positions = {{a, 0.0}, {b, 0.0}, {c, 0.0}};
    mesh.indices = {0, 1, 2};
    mesh.material = material;
    return mesh;
}

scene::Scene pixelScene(const std::string& name) {
    scene::Scene s;
    s.name = name;
    s.camera.type = scene::CameraType::pixel;
    s.background = glm::vec3(0.0f);
    return s;
}

const float* texel(const std::vector<float>& buffer, const GridsBackend& grids, std::uint32_t k,
                   std::uint32_t a, std::uint32_t b) {
    return &buffer[((std::size_t(k) * grids.gridHeight() + b) * grids.gridWidth() + a) * 4];
}

// Sample k of the table gets a 1/16-pixel triangle around its position in tile instance
// (k mod tilesX, k / tilesX), coloured k + 1; every other sample must stay background.
void tinyTriangleTest(const vulkan::Context& ctx, const sp::InterleavedTable& table) {
    const int tilesX = 8;
    const int tilesY = int((table.sampleCount() + tilesX - 1) / tilesX);
    const int width = tilesX * table.tileWidth, height = std::max(2, tilesY) * table.tileHeight;
    scene::Scene s = pixelScene("tiny triangles " + table.name);
    for (std::size_t k = 0; k < table.sampleCount(); ++k) {
        scene::Material m;
        m.kind = scene::MaterialKind::flat;
        m.color = glm::vec3(float(k + 1), 0.0f, 0.0f);
        const int material = scene::addMaterial(s, m);
        const glm::dvec2 p(table.samples[k].pos[0] + double(k % tilesX) * table.tileWidth,
                           table.samples[k].pos[1] + double(k / tilesX) * table.tileHeight);
        const double d = 1.0 / 32.0; // inside 1/8 px of the sample: no other lattice point
        scene::addObject(s, triangleMesh(p + glm::dvec2(-d, -d), p + glm::dvec2(d, -d),
                                         p + glm::dvec2(0.0, d), material));
    }
    ForwardRun run(ctx, s, forwardSettings(BackendKind::Grids, width, height, 1, table));
    run.render();
    auto& grids = dynamic_cast<GridsBackend&>(*run.backend);
    const std::vector<float> buffer = grids.downloadSampleBuffer();
    std::size_t wrong = 0;
    for (std::uint32_t k = 0; k < grids.layers(); ++k)
        for (std::uint32_t b = 0; b < grids.gridHeight(); ++b)
            for (std::uint32_t a = 0; a < grids.gridWidth(); ++a) {
                const bool mine = a == k % tilesX && b == k / tilesX;
                const float expected = mine ? float(k + 1) : 0.0f;
                const float got = texel(buffer, grids, k, a, b)[0];
                if (got != expected && wrong++ < 8)
                    UNSCOPED_INFO("layer " << k << " texel " << a << "," << b << ": " << got
                                           << " expected " << expected);
            }
    INFO("table " << table.name << ", " << table.sampleCount() << " samples");
    CHECK(wrong == 0);
}

// A full-screen quad with vertex colour (x / W, y / H): each sample must read its own
// screen position (pixel camera: affine interpolation, exact up to fp32).
void interpolationTest(const vulkan::Context& ctx, const sp::InterleavedTable& table, int width,
                       int height) {
    scene::Scene s = pixelScene("interpolation " + table.name);
    scene::Material m;
    m.kind = scene::MaterialKind::vertexColor;
    m.color = glm::vec3(1.0f);
    const int material = scene::addMaterial(s, m);
    scene::Mesh quad;
    quad.positions = {{0, 0, 0}, {width, 0, 0}, {0, height, 0}, {width, height, 0}};
    quad.colors = {{0, 0, 0, 1}, {1, 0, 0, 1}, {0, 1, 0, 1}, {1, 1, 0, 1}};
    quad.indices = {0, 1, 2, 2, 1, 3};
    quad.material = material;
    scene::addObject(s, quad);
    ForwardRun run(ctx, s, forwardSettings(BackendKind::Grids, width, height, 1, table));
    run.render();
    auto& grids = dynamic_cast<GridsBackend&>(*run.backend);
    const std::vector<float> buffer = grids.downloadSampleBuffer();
    double maxError = 0;
    std::size_t checked = 0;
    for (std::uint32_t k = 0; k < grids.layers(); ++k) {
        const sp::RegularGrid grid = sp::gridFor(table, k, width, height);
        for (std::uint32_t b = 0; b < grids.gridHeight(); ++b)
            for (std::uint32_t a = 0; a < grids.gridWidth(); ++a) {
                const auto pos = grid.screenPosition(int(a), int(b));
                if (pos[0] >= width || pos[1] >= height) continue; // off screen: no pixel reads it
                const float* t = texel(buffer, grids, k, a, b);
                maxError = std::max({maxError, std::abs(double(t[0]) - pos[0] / width),
                                     std::abs(double(t[1]) - pos[1] / height)});
                ++checked;
            }
    }
    INFO("table " << table.name << ": " << checked << " samples, max error " << maxError);
    CHECK(checked > 0);
    CHECK(maxError < 2e-3);
}

// The sample buffer of one grids frame, with the geometry shader's culling of triangles that
// cover no sample of a layer on or off (FramePlan::cullSampleMisses).
std::vector<float> gridsSamples(const vulkan::Context& ctx, const scene::Scene& s,
                                const RenderSettings& settings, bool cull) {
    ForwardRun run(ctx, s, settings, [cull](FramePlan& plan) {
        REQUIRE(plan.cullSampleMisses); // grids culls unless told not to
        plan.cullSampleMisses = cull;
    });
    run.render();
    return dynamic_cast<GridsBackend&>(*run.backend).downloadSampleBuffer();
}

// Culling drops only what could not have covered a sample: every sample stays bit for bit.
void cullChangesNothing(const vulkan::Context& ctx, const scene::Scene& s, const std::string& table,
                        int size) {
    sp::InterleavedTable t = sp::loadTable(table);
    const int spp = int(std::lround(t.samplesPerPixel()));
    const RenderSettings settings =
        forwardSettings(BackendKind::Grids, size, size, spp, std::move(t));
    const std::vector<float> culled = gridsSamples(ctx, s, settings, true);
    const std::vector<float> full = gridsSamples(ctx, s, settings, false);
    REQUIRE(culled.size() == full.size());
    std::size_t differ = 0, lit = 0;
    for (std::size_t i = 0; i < full.size(); i += 4) {
        if (!std::equal(&culled[i], &culled[i] + 4, &full[i]) && differ++ < 4)
            UNSCOPED_INFO("texel " << i / 4 << ": " << culled[i] << " culled, " << full[i]
                                   << " not");
        lit += full[i] != full[0] || full[i + 1] != full[1] || full[i + 2] != full[2];
    }
    INFO(s.name << ", " << table << " at " << size << "^2");
    CHECK(lit > full.size() / 4 / 20); // the scene is in view: some samples differ from texel 0
    CHECK(differ == 0);
}

} // namespace

TEST_CASE_METHOD(ValidatedContext,
                 "grids: dropping triangles that cover no sample changes no sample",
                 "[grids][cull]") {
    SECTION("FlightHelmet: most of its triangles are smaller than a grid texel") {
        const std::string path =
            std::string(WEAVE_SHARED_DATA_DIR) + "/gltf/FlightHelmet_bevy512/FlightHelmet.gltf";
        cullChangesNothing(ctx, scene::loadScene(path, 128, 128), "il-4x4-16", 128);
    }
    SECTION("the wheel in motion: each layer has its own moment's transform") {
        cullChangesNothing(ctx, scene::makeBuiltinScene("wheel", 64, 64), "il-4x4-16-xyt", 64);
    }
    SECTION("depth-of-field: each layer has its own lens point") {
        cullChangesNothing(ctx, scene::makeBuiltinScene("depth-of-field", 64, 64),
                           "il-4x4-16-xy-lens", 64);
    }
    SECTION("checker-horizon: a ground plane from behind the eye to the horizon") {
        cullChangesNothing(ctx, scene::makeBuiltinScene("checker-horizon", 64, 64), "il-4x4-16",
                           64);
    }
}

TEST_CASE_METHOD(ValidatedContext, "grids: a tiny triangle at a sample lights exactly that sample",
                 "[grids][cts]") {
    tinyTriangleTest(ctx, sp::msaa4StandardTable());
    tinyTriangleTest(ctx, jitterTable(2, 4));
    tinyTriangleTest(ctx, jitterTable(4, 2));
}

TEST_CASE_METHOD(ValidatedContext, "grids: varyings are interpolated at each sample position",
                 "[grids][cts]") {
    interpolationTest(ctx, sp::msaa4StandardTable(), 16, 12);
    interpolationTest(ctx, jitterTable(2, 4), 17, 9); // not a multiple of the tile
    interpolationTest(ctx, jitterTable(4, 2), 32, 30);
}

TEST_CASE_METHOD(ValidatedContext, "grids: same table, same image, and another table another image",
                 "[grids][determinism]") {
    const sp::InterleavedTable a = jitterTable(4, 4);
    sp::GeneratorOptions other;
    other.tileWidth = other.tileHeight = 4;
    other.spp = 4;
    other.method = sp::Method::Jitter;
    other.seed = 8;
    const sp::InterleavedTable b = sp::generateTable(other);
    const auto settings = [](const sp::InterleavedTable& t) {
        return forwardSettings(BackendKind::Grids, 96, 64, 4, t);
    };
    const io::Image first = renderBuiltin(ctx, "triangles", settings(a)).image;
    const io::Image again = renderBuiltin(ctx, "triangles", settings(a)).image;
    const io::Image different = renderBuiltin(ctx, "triangles", settings(b)).image;
    // Rasterisation and the resolve are deterministic: bit-identical.
    CHECK(compareImages(again, first, 0.0, 0.0, "grids_same_table").ok());
    // Other sample positions move edge coverage: some pixel must change.
    std::size_t changed = 0;
    for (int y = 0; y < first.height(); ++y)
        for (int x = 0; x < first.width(); ++x)
            changed += different.at(x, y).r != first.at(x, y).r ||
                       different.at(x, y).g != first.at(x, y).g ||
                       different.at(x, y).b != first.at(x, y).b;
    CHECK(changed > 0);
}
