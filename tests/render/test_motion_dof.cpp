// Depth of field through grids (issue 5): each grid's lens point from the table's lens
// dimension, applied as the accumulation-buffer lens shear (focal plane fixed).
#include <cmath>

#include <catch2/catch.hpp>

#include "forward_test_util.hpp"
#include "weave/samplepatterns/generator.hpp"
#include "weave/scene/shapes.hpp"

using namespace weave;
using namespace weave::render;
using namespace weave::render::testing;

namespace {

constexpr int kSize = 64;

sp::InterleavedTable lensTable(int tile, int spp, std::uint64_t seed) {
    sp::GeneratorOptions options;
    options.tileWidth = options.tileHeight = tile;
    options.spp = spp;
    options.method = sp::Method::Jitter;
    options.dims.lens = true;
    options.seed = seed;
    return sp::generateTable(options);
}

int checker(scene::Scene& s, glm::vec3 a, glm::vec3 b, double scale) {
    scene::Material m;
    m.kind = scene::MaterialKind::checker;
    m.checker.colors[0] = a;
    m.checker.colors[1] = b;
    m.checker.scale = scale;
    return scene::addMaterial(s, m);
}

// A checkerboard in the focal plane (z = 0, 5 units from the eye) behind a nearer checker
// card at z = 2.5 over the left part of the view: the card blurs, the board stays sharp.
scene::Scene dofScene(double aperture) {
    scene::Scene s;
    s.name = "dof test";
    s.camera = perspectiveCamera({0.0, 0.0, 5.0}, {0.0, 0.0, 0.0});
    s.camera.aperture = aperture;
    s.camera.focusDistance = 5.0;
    scene::Mesh board = scene::makeQuad({-3.0, -3.0}, {3.0, 3.0}, 0.0);
    board.material = checker(s, glm::vec3(0.1f), glm::vec3(0.9f), 0.25);
    scene::addObject(s, board);
    scene::Mesh card = scene::makeQuad({-1.5, -1.0}, {-0.1, 1.0}, 2.5);
    card.material = checker(s, glm::vec3(1.0f, 0.2f, 0.1f), glm::vec3(0.1f, 0.3f, 1.0f), 0.2);
    scene::addObject(s, card);
    scene::validateScene(s);
    return s;
}

io::Image render(const vulkan::Context& ctx, const scene::Scene& s, const sp::InterleavedTable& t) {
    const int spp = int(std::lround(t.samplesPerPixel()));
    return ForwardRun(ctx, s, forwardSettings(BackendKind::Grids, kSize, kSize, spp, t))
        .render()
        .image;
}

double rmse(const io::Image& a, const io::Image& b, int x0 = 0, int x1 = kSize) {
    double sum = 0;
    std::size_t n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = x0; x < x1; ++x) {
            const io::Rgba &p = a.at(x, y), &q = b.at(x, y);
            const double dr = double(p.r) - double(q.r), dg = double(p.g) - double(q.g),
                         db = double(p.b) - double(q.b);
            sum += dr * dr + dg * dg + db * db;
            n += 3;
        }
    return std::sqrt(sum / double(n));
}

} // namespace

TEST_CASE_METHOD(ValidatedContext, "dof: error against a high-sample reference falls with spp",
                 "[motion][dof]") {
    const scene::Scene s = dofScene(0.6);
    // 256 stratified lens and position samples per pixel, another seed than the tables tested.
    const io::Image reference = render(ctx, s, lensTable(1, 256, 99));
    io::writePng(reference, (testOutputDir() / "dof_reference.png").string());
    double previous = 1e9;
    for (const int spp : {4, 16, 64}) {
        const io::Image image = render(ctx, s, lensTable(2, spp, 5));
        io::writePng(image,
                     (testOutputDir() / ("dof_il2x2_" + std::to_string(spp) + ".png")).string());
        const double error = rmse(image, reference);
        INFO("spp " << spp << ": rmse " << error << " (previous " << previous << ")");
        CHECK(error < previous); // ~1/sqrt(spp) for stratified samples: halves per 4x
        previous = error;
    }
}

TEST_CASE_METHOD(ValidatedContext, "dof: the focal plane stays sharp, the near card blurs",
                 "[motion][dof]") {
    const sp::InterleavedTable table = lensTable(2, 16, 3);
    sp::InterleavedTable pinholeTable = table;
    pinholeTable.dims.lens = false;
    const io::Image pinhole = render(ctx, dofScene(0.0), pinholeTable);
    const io::Image lens = render(ctx, dofScene(0.6), table);
    // The card's right edge projects to x ~ 28.5 px; its blur radius on screen is the lens
    // radius 0.3 x (5 / 2.5 - 1) = 0.3 units at the focal plane, x 32 px / (5 tan 20 deg)
    // ~ 5 px. Right of x = 40 only the board is seen, left of 32 the card.
    const double boardError = rmse(lens, pinhole, 40, kSize);
    const double cardError = rmse(lens, pinhole, 0, 32);
    INFO("board rmse " << boardError << ", card region rmse " << cardError);
    CHECK(boardError < 1e-3); // the lens shear keeps the focal plane's projection
    CHECK(cardError > 0.02);  // the card is blurred
}

TEST_CASE_METHOD(ValidatedContext, "dof: aperture 0 is the pinhole image exactly",
                 "[motion][dof]") {
    const sp::InterleavedTable table = lensTable(2, 16, 3);
    sp::InterleavedTable pinholeTable = table;
    pinholeTable.dims.lens = false;
    const scene::Scene s = dofScene(0.0);
    ForwardRun run(ctx, s, forwardSettings(BackendKind::Grids, kSize, kSize, 16, table));
    CHECK(run.plan.dims == std::vector<std::string>{"x", "y"}); // lens only with an aperture
    const io::Image withLens = run.render().image;
    CHECK(compareImages(withLens, render(ctx, s, pinholeTable), 0.0, 0.0, "dof_aperture0").ok());
    // And the thin-lens matrices at aperture 0 are the pinhole's, for any lens point.
    const scene::CameraMatrices a = scene::cameraMatrices(s.camera, kSize, kSize);
    const scene::CameraMatrices b = scene::cameraMatrices(s.camera, kSize, kSize, {0.7, -0.3});
    CHECK(a.viewProj == b.viewProj);
}
