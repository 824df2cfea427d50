// Soft shadows through grids and multipass (issue 5): grid k is lit from light point k of the
// table's light dimension and shadowed by its own shadow map; the resolve's average is the
// soft shadow. The test scene uses the pixel camera (world units are pixels, z is depth,
// smaller nearer) so that shadow geometry is exact: a light at z = -100, an occluder card at
// z = -50 and the ground at z = 0, so the card's edge at x casts onto 2 x - x_light and a
// light of width s casts a penumbra of width s.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "forward_test_util.hpp"
#include "weave/io/image_io.hpp"
#include "weave/render/renderer.hpp"
#include "weave/samplepatterns/generator.hpp"
#include "weave/samplepatterns/table_io.hpp"
#include "weave/scene/light.hpp"
#include "weave/scene/shapes.hpp"

using namespace weave;
using namespace weave::render;
using namespace weave::render::testing;

namespace {

constexpr int kWidth = 96, kHeight = 48;
constexpr double kLightZ = -100.0, kCardZ = -50.0;
constexpr double kLightX = 23.5, kLightY = 24.0; // the light's centre
constexpr double kCardRight = 40.0;              // shadow edge on the ground: 2 x 40 - 23.5
constexpr double kShadowEdge = 2.0 * kCardRight - kLightX;
const glm::vec3 kGround{0.8f, 0.7f, 0.6f};

// A square light of side `size` centred on (kLightX, kLightY) emitting towards +z (the ground).
scene::AreaLight squareLight(double size, std::uint32_t mapSize) {
    scene::AreaLight light;
    light.corner = {kLightX - size / 2, kLightY - size / 2, kLightZ};
    light.edgeU = {size, 0.0, 0.0};
    light.edgeV = {0.0, size, 0.0}; // cross(u, v) = +z: towards the ground
    light.intensity = 0.8;
    light.ambient = 0.2;
    light.shadowMapSize = mapSize;
    return light;
}

scene::Scene shadowScene(std::optional<scene::AreaLight> light) {
    scene::Scene s;
    s.name = "shadow test";
    s.background = glm::vec3(0.05f);
    const auto add = [&](scene::Mesh mesh, glm::vec3 colour) {
        scene::Material m;
        m.kind = scene::MaterialKind::flat;
        m.color = colour;
        mesh.material = scene::addMaterial(s, m);
        scene::addObject(s, std::move(mesh));
    };
    add(scene::makeQuad({0.0, 0.0}, {double(kWidth), double(kHeight)}, 0.0), kGround);
    // The card spans the whole height's shadow (its shadow covers y in [-24, 72]).
    add(scene::makeQuad({20.0, 0.0}, {kCardRight, double(kHeight)}, kCardZ), {0.2f, 0.4f, 0.9f});
    s.areaLight = light;
    scene::validateScene(s);
    return s;
}

sp::InterleavedTable lightTable(int tile, int spp, std::uint64_t seed) {
    sp::GeneratorOptions options;
    options.tileWidth = options.tileHeight = tile;
    options.spp = spp;
    options.method = sp::Method::Jitter;
    options.dims.light = true;
    options.seed = seed;
    return sp::generateTable(options);
}

io::Image render(const vulkan::Context& ctx, const scene::Scene& s, const sp::InterleavedTable& t,
                 BackendKind backend = BackendKind::Grids) {
    const int spp = int(std::lround(t.samplesPerPixel()));
    return ForwardRun(ctx, s, forwardSettings(backend, kWidth, kHeight, spp, t)).render().image;
}

void save(const io::Image& image, const std::string& name) {
    io::writePng(image, (testOutputDir() / (name + ".png")).string());
}

// The ground's lit fraction along row y: (v - umbra) / (lit - umbra) in the red channel,
// with the lit value of a point light at the light's centre (the cosine changes by < 1e-3
// over the few pixels of a penumbra).
double litFraction(const io::Image& image, const scene::AreaLight& light, int x, int y) {
    const glm::dvec3 p(x + 0.5, y + 0.5, 0.0), n(0.0, 0.0, -1.0);
    const double lit =
        scene::lightShading(light, glm::dvec3(kGround), p, n, light.center(), true).r;
    const double umbra = double(kGround.r) * light.ambient;
    return (double(image.at(x, y).r) - umbra) / (lit - umbra);
}

// The lit fraction of each column right of the card (x >= kProfileStart, deep in the umbra),
// averaged over all rows: the shadow does not change along y, the sampling noise does.
constexpr int kProfileStart = 44;
std::vector<double> litProfile(const io::Image& image, const scene::AreaLight& light) {
    std::vector<double> profile;
    for (int x = kProfileStart; x < kWidth; ++x) {
        double sum = 0.0;
        for (int y = 0; y < kHeight; ++y)
            sum += std::clamp(litFraction(image, light, x, y), 0.0, 1.0);
        profile.push_back(sum / kHeight);
    }
    return profile;
}

// Where the shadow ends: kProfileStart plus the shadowed fraction of every column from there.
double shadowEdge(const std::vector<double>& profile) {
    double edge = kProfileStart;
    for (const double f : profile) edge += 1.0 - f;
    return edge;
}

// Where the profile first reaches `level` (column centres, linearly interpolated).
double crossing(const std::vector<double>& profile, double level) {
    for (std::size_t i = 1; i < profile.size(); ++i)
        if (profile[i] >= level)
            return kProfileStart + 0.5 + double(i - 1) +
                   (level - profile[i - 1]) / std::max(profile[i] - profile[i - 1], 1e-9);
    return kWidth;
}

double rmse(const io::Image& a, const io::Image& b) {
    double sum = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const double d = double(a.at(x, y).r) - double(b.at(x, y).r);
            sum += d * d;
        }
    return std::sqrt(sum / double(a.width() * a.height()));
}

} // namespace

TEST_CASE_METHOD(ValidatedContext,
                 "shadows: lit ground and card match the analytic value, the "
                 "umbra is the ambient term",
                 "[shadows]") {
    const scene::AreaLight light = squareLight(4.0, 512);
    const sp::InterleavedTable table = sp::loadTable("accum-1x1-16-xyl");
    const io::Image image = render(ctx, shadowScene(light), table);
    save(image, "shadows_analytic");
    // Lit by every light point: the mean over the table's points of the Lambert term.
    const auto expected = [&](glm::vec3 albedo, glm::dvec3 p) {
        glm::dvec3 sum(0.0);
        for (const sp::Sample& s : table.samples)
            sum += scene::lightShading(light, glm::dvec3(albedo), p, {0, 0, -1},
                                       light.point(s.light[0], s.light[1]), true);
        return sum / double(table.sampleCount());
    };
    for (const int y : {5, 24, 40}) {
        for (const int x : {70, 80, 94}) { // ground right of the penumbra (it ends at 58.5)
            INFO("ground (" << x << ", " << y << ")");
            const glm::dvec3 e = expected(kGround, {x + 0.5, y + 0.5, 0.0});
            CHECK(image.at(x, y).r == Approx(e.r).margin(1e-3));
            CHECK(image.at(x, y).b == Approx(e.b).margin(1e-3));
        }
        for (const int x : {44, 48, 52}) { // umbra: the card hides the whole light
            INFO("umbra (" << x << ", " << y << ")");
            CHECK(image.at(x, y).r == Approx(double(kGround.r) * light.ambient).margin(1e-5));
        }
        INFO("card at (30, " << y << ")");
        const glm::dvec3 card = expected({0.2f, 0.4f, 0.9f}, {30.5, y + 0.5, kCardZ});
        CHECK(image.at(30, y).b == Approx(card.b).margin(1e-3));
    }
}

TEST_CASE_METHOD(ValidatedContext,
                 "shadows: a point-like light casts a hard shadow whose edge "
                 "sits where geometry puts it",
                 "[shadows]") {
    const scene::AreaLight light = squareLight(0.01, 1024);
    const io::Image image = render(ctx, shadowScene(light), sp::loadTable("accum-1x1-16-xyl"));
    save(image, "shadows_hard");
    // The edge at 56.5 cuts pixel 56 in half; 16 samples resolve it to 1/16 pixel, the
    // 1024^2 map (0.14 px per texel at the card) and its normal offset to ~0.3 px.
    const double edge = shadowEdge(litProfile(image, light));
    INFO("edge at " << edge << ", geometry " << kShadowEdge);
    CHECK(std::abs(edge - kShadowEdge) < 0.35);
    for (const int y : {3, 20, 44}) { // hard: one pixel from umbra to full light
        CHECK(litFraction(image, light, 55, y) < 0.02);
        CHECK(litFraction(image, light, 57, y) > 0.98);
    }
}

TEST_CASE_METHOD(ValidatedContext, "shadows: the penumbra widens with the light's size",
                 "[shadows]") {
    const sp::InterleavedTable table = sp::loadTable("il-2x2-16-xyl");
    double previous = 0.0;
    for (const double size : {2.0, 8.0, 16.0}) {
        const scene::AreaLight light = squareLight(size, 512);
        const io::Image image = render(ctx, shadowScene(light), table);
        save(image, "shadows_penumbra_" + std::to_string(int(size)));
        // A square light of side s over a straight edge: the lit fraction ramps linearly over s
        // pixels (card halfway between light and ground), so 10%-90% spans 0.8 s.
        const std::vector<double> profile = litProfile(image, light);
        const double width = crossing(profile, 0.9) - crossing(profile, 0.1);
        const double edge = shadowEdge(profile);
        INFO("light " << size << ": penumbra 10-90% " << width << " px, edge at " << edge);
        CHECK(width == Approx(0.8 * size).margin(0.1 * size + 0.5));
        CHECK(width > previous);
        CHECK(std::abs(edge - kShadowEdge) < 0.6); // the middle stays where the geometry puts it
        previous = width;
    }
}

TEST_CASE_METHOD(ValidatedContext,
                 "shadows: error against a high-sample reference falls with "
                 "spp",
                 "[shadows]") {
    const scene::Scene s = shadowScene(squareLight(12.0, 256));
    // 256 stratified light and position samples per pixel, another seed than the tables.
    const io::Image reference = render(ctx, s, lightTable(1, 256, 99));
    save(reference, "shadows_reference");
    double previous = 1e9;
    for (const int spp : {1, 4, 16, 64}) {
        const io::Image image = render(ctx, s, lightTable(2, spp, 5));
        save(image, "shadows_il2x2_" + std::to_string(spp));
        const double error = rmse(image, reference);
        INFO("spp " << spp << ": rmse " << error << " (previous " << previous << ")");
        CHECK(error < previous);
        previous = error;
    }
}

TEST_CASE_METHOD(ValidatedContext, "shadows: grids and multipass render the same image",
                 "[shadows]") {
    const scene::Scene s = shadowScene(squareLight(6.0, 256));
    const sp::InterleavedTable table = sp::loadTable("il-4x4-4-xyl");
    const io::Image grids = render(ctx, s, table, BackendKind::Grids);
    const io::Image multipass = render(ctx, s, table, BackendKind::Multipass);
    save(grids, "shadows_grids");
    // The same transforms, once in the geometry shader and once in the vertex shader.
    const ImageDifference d = compareImages(multipass, grids, 1e-5, 1e-5, "shadows_multipass");
    INFO(d.describe());
    CHECK(d.ok());
}

TEST_CASE_METHOD(ValidatedContext,
                 "shadows: a scene without an area light ignores the light "
                 "dimension and renders as before",
                 "[shadows]") {
    const sp::InterleavedTable table = sp::loadTable("il-4x4-4-xyl");
    sp::InterleavedTable xy = table; // the same positions, no light dimension
    xy.dims = {};
    const scene::Scene unlit = shadowScene(std::nullopt);
    ForwardRun run(ctx, unlit, forwardSettings(BackendKind::Grids, kWidth, kHeight, 4, table));
    CHECK(run.plan.dims == std::vector<std::string>{"x", "y"});
    CHECK_FALSE(run.plan.hasPass("shadow maps"));
    CHECK(run.plan.attachment("shadow maps") == nullptr);
    const io::Image withTable = run.render().image;
    const ImageDifference same =
        compareImages(withTable, render(ctx, unlit, xy), 0.0, 0.0, "shadows_no_light");
    INFO(same.describe());
    CHECK(same.ok());
    // And the lit path with no direct light and ambient 1 is the unlit colour exactly.
    scene::AreaLight dark = squareLight(4.0, 64);
    dark.intensity = 0.0;
    dark.ambient = 1.0;
    const ImageDifference lit = compareImages(render(ctx, shadowScene(dark), table), withTable, 0.0,
                                              0.0, "shadows_dark_light");
    INFO(lit.describe());
    CHECK(lit.ok());
}

TEST_CASE_METHOD(ValidatedContext,
                 "shadows: the built-in soft-shadows scene renders with its "
                 "default table",
                 "[shadows]") {
    RenderRequest request;
    request.scene = "soft-shadows";
    request.settings.width = 128;
    request.settings.height = 96;
    request.settings.spp = 16;
    const scene::Scene s = scene::loadScene("soft-shadows", 128, 96);
    const scene::SceneFeatures f = s.features();
    const RenderSettings settings = resolveSettings(request, &f);
    CHECK(settings.backend == BackendKind::Grids); // the default follows the table
    CHECK(settings.table->name == "il-4x4-16-xyl");
    ForwardRun run(ctx, s, settings);
    const FrameResult frame = run.render();
    save(frame.image, "soft_shadows_il4x4_16");
    CHECK(frame.nanSamples == 0);
    // The ground (albedo 0.8, 0.8, 0.78) shows an umbra (the ambient term 0.8 x 0.15, under
    // the slab) and penumbrae between it and the lit ground (> 0.45).
    int umbra = 0, penumbra = 0, lit = 0;
    for (int y = 0; y < 96; ++y)
        for (int x = 0; x < 128; ++x) {
            const io::Rgba& p = frame.image.at(x, y);
            if (std::abs(p.r - p.g) > 1e-4f || std::abs(p.b - p.r * 0.975f) > 1e-3f) continue;
            umbra += std::abs(p.r - 0.12f) < 2e-3f;
            penumbra += p.r > 0.15f && p.r < 0.4f;
            lit += p.r > 0.45f;
        }
    INFO("ground pixels: umbra " << umbra << ", penumbra " << penumbra << ", lit " << lit);
    CHECK(umbra > 30);
    CHECK(penumbra > 30);
    CHECK(lit > 5000);
}
