// compare on the paper's Figure 4 (a spinning wheel, xyt tables, the exact time integral as
// reference) and Figure 5 (volume slicing, xys tables, planes and framebuffer as sweep axes,
// the CPU ray integral as reference), small enough for CI.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <catch2/catch.hpp>

#include "compare_test_util.hpp"
#include "weave/compare/exact_reference.hpp"
#include "weave/scene/scene_loader.hpp"
#include "weave/scene/wheel.hpp"

using namespace weave;
using namespace weave::compare;
using namespace weave::compare::testing;

namespace {

// Inside a spoke at scene time t, by turning the point back instead of using the closed form:
// the brute-force check of wheelCoverage.
bool insideSpokeAt(const scene::WheelShape& wheel, glm::dvec2 point, double t) {
    const glm::dvec2 d = point - wheel.center;
    const double r = glm::length(d);
    if (r < wheel.radiusIn || r > wheel.radiusOut) return false;
    const double period = 2 * std::numbers::pi / wheel.spokes;
    const double angle = std::atan2(d.y, d.x) - 2 * std::numbers::pi * wheel.turnsPerTime * t;
    const double within = angle - period * std::floor(angle / period);
    return within < wheel.duty * period;
}

// The filtered pixel by brute force: a regular m x m grid of points over the filter's support
// (on screen), each averaged over `times` midpoints of the shutter, weighted by the filter.
glm::dvec3 bruteForcePixel(const scene::Scene& s, const resolve::Filter& filter, int x, int y,
                           int m, int times) {
    const scene::WheelShape& wheel = s.wheels.front();
    const double radius = filter.radius();
    glm::dvec3 sum(0.0);
    double weights = 0;
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < m; ++i) {
            const double dx = -radius + 2 * radius * (i + 0.5) / m,
                         dy = -radius + 2 * radius * (j + 0.5) / m;
            const glm::dvec2 p(x + 0.5 + dx, y + 0.5 + dy);
            const double w = filter.profile(dx) * filter.profile(dy);
            if (w == 0) continue;
            int inside = 0;
            for (int k = 0; k < times; ++k)
                inside += insideSpokeAt(wheel, p,
                                        s.shutter.open +
                                            (s.shutter.close - s.shutter.open) * (k + 0.5) / times);
            const glm::dvec3 bg(s.background);
            sum += w * (bg + (double(inside) / times) * (glm::dvec3(wheel.color) - bg));
            weights += w;
        }
    return sum / weights;
}

std::string writeWheelScene(const std::filesystem::path& dir, double turns) {
    const std::filesystem::path file = dir / "wheel.json";
    std::ofstream(file) << R"({"camera": {"type": "pixel"}, "background": [0.1, 0.1, 0.1],
        "objects": [{"type": "wheel", "center": [32, 32], "radius_in": 6, "radius_out": 28,
                     "spokes": 8, "duty": 0.5, "turns_per_shutter": )"
                        << turns << R"(, "color": [0.9, 0.8, 0.6]}]})";
    return file.string();
}

} // namespace

TEST_CASE("the exact wheel reference matches a brute-force integral over space and time",
          "[figures]") {
    const std::filesystem::path dir = freshOutDir("wheel-brute");
    for (const double turns : {0.04, 10.0}) {
        const std::string file = writeWheelScene(dir, turns);
        const scene::Scene s = scene::loadScene(file, 64, 64);
        REQUIRE(exactWheelProblem(s).empty());
        for (const std::string name : {"box", "tent"}) {
            const resolve::Filter filter = resolve::parseFilter(name);
            ReferenceOptions options;
            const Reference ref = makeWheelReference(file, 64, 64, filter, options);
            CHECK(ref.method == "wheel-exact");
            CHECK(ref.rmseEstimate < 2e-3);
            // A pixel on the outer rim, one on the inner rim, and two among the spokes.
            for (const glm::ivec2 p :
                 {glm::ivec2(51, 51), glm::ivec2(36, 36), glm::ivec2(45, 40), glm::ivec2(20, 22)}) {
                INFO(name << " filter, " << turns << " turns, pixel " << p.x << "," << p.y);
                // 521 times (a prime: against ten turns of 8 spokes, 521 distinct phases).
                const glm::dvec3 brute = bruteForcePixel(s, filter, p.x, p.y, 96, 521);
                const io::Rgba c = ref.image.at(p.x, p.y);
                // Brute force: spatial midpoints and 521 times each give ~2e-3; the lattice's
                // own error at an edge pixel is about that again.
                CHECK(std::abs(double(c.r) - brute.r) < 0.01);
                CHECK(std::abs(double(c.b) - brute.b) < 0.01);
            }
        }
    }
    // Ten turns per shutter: every spoke passes every point twenty times, so the annulus is a
    // uniform grey of duty x colour over the background, within the brute force's bound.
    const std::string file = writeWheelScene(dir, 10.0);
    const Reference ref = makeWheelReference(file, 64, 64, resolve::Filter{}, ReferenceOptions{});
    for (const glm::ivec2 p : {glm::ivec2(32, 12), glm::ivec2(48, 32), glm::ivec2(20, 44)})
        CHECK(ref.image.at(p.x, p.y).r == Approx(0.1 + 0.5 * (0.9 - 0.1)).margin(1e-3));
    std::filesystem::remove_all(dir);
}

TEST_CASE("a moving scene sweeps xyt tables through grids and multipass against the exact "
          "integral",
          "[figures][sweep]") {
    SweepRequest r = smallRequest("wheel", 64);
    r.spp = {16};
    const std::filesystem::path a = freshOutDir("wheel-a"), b = freshOutDir("wheel-b");
    const SweepResult first = runSweep(r, a);
    CHECK(first.kind == SceneKind::Moving);
    CHECK(first.validationMessages == 0);
    for (const char* backend : {"grids", "multipass"}) {
        INFO(backend);
        const SweepRow* accum = findRow(first, "accum", backend, 16);
        const SweepRow* interleaved = findRow(first, "interleaved", backend, 16);
        REQUIRE(accum);
        REQUIRE(interleaved);
        CHECK(accum->pattern == "accum-1x1-16-xyt");
        CHECK(interleaved->pattern == "il-2x2-16-xyt");
        for (const SweepRow* row : {accum, interleaved}) {
            CHECK(row->metrics.rmse > 0);
            CHECK(row->metrics.rmse < 0.2);
            CHECK(std::filesystem::exists(a / row->image));
        }
    }
    // grids and multipass render the same samples: the same image.
    CHECK(findRow(first, "accum", "grids", 16)->metrics.rmse ==
          Approx(findRow(first, "accum", "multipass", 16)->metrics.rmse).epsilon(1e-4));
    // random: a fresh 8x8 tile of independent jittered xyt patterns per seed, kept under
    // tables/; two seeds, two different images; no structure left for the low-pass to see
    // beyond accum's.
    for (const char* backend : {"grids", "multipass"}) {
        INFO(backend);
        const SweepRow* random = findRow(first, "random", backend, 16);
        REQUIRE(random);
        CHECK(random->pattern == "random-8x8-16-xyt");
        CHECK(random->seeds == 2);
        CHECK(random->rmseStd > 0);
        CHECK(random->metrics.rmse < 0.2);
        CHECK(random->metrics.lowpassRmse <
              findRow(first, "accum", backend, 16)->metrics.lowpassRmse);
    }
    CHECK(std::filesystem::exists(a / "tables" / "random-8x8-16-xyt-seed2.json"));
    CHECK(first.skipped.empty());
    REQUIRE(first.references.size() == 1);
    CHECK(first.references[0].method == "wheel-exact");
    REQUIRE(first.referenceChecks.size() == 1);
    CHECK(first.referenceChecks[0].estimate > 0);
    CHECK(first.referenceChecks[0].converged);

    // Again: the reference from the cache, the same table apart from the timings.
    r.reference.cacheDir = a / ".cache";
    const SweepResult cachedOnce = runSweep(r, a);
    const SweepResult cachedTwice = runSweep(r, b);
    CHECK(cachedTwice.references[0].fromCache);
    CHECK(csvWithoutTimings(cachedOnce) == csvWithoutTimings(cachedTwice));
    CHECK(csvWithoutTimings(first) == csvWithoutTimings(cachedTwice));
    std::filesystem::remove_all(a);
    std::filesystem::remove_all(b);
}

TEST_CASE("a volume scene sweeps planes and framebuffers against the ray integral",
          "[figures][sweep]") {
    SweepRequest r = smallRequest("marschner-lobb", 32);
    r.planes = {8, 32};
    r.framebuffers = {render::FramebufferFormat::Rgba8, render::FramebufferFormat::Rgba16f};
    const std::filesystem::path dir = freshOutDir("volume");
    const SweepResult result = runSweep(r, dir);
    CHECK(result.kind == SceneKind::Volume);
    CHECK(result.validationMessages == 0);
    // accum and interleaved through grids, for each of 2 plane counts x 2 formats; random is
    // skipped (no per-pixel slice offset).
    REQUIRE(result.rows.size() == 8);
    const auto rowOf = [&](const std::string& scheme, int planes, const std::string& format) {
        for (const SweepRow& row : result.rows)
            if (row.scheme == scheme && row.planes == planes && row.framebuffer == format)
                return &row;
        return static_cast<const SweepRow*>(nullptr);
    };
    for (const std::string scheme : {"accum", "interleaved"})
        for (const int planes : {8, 32})
            for (const std::string format : {"rgba8", "rgba16f"}) {
                INFO(scheme << " " << planes << " " << format);
                const SweepRow* row = rowOf(scheme, planes, format);
                REQUIRE(row);
                CHECK(row->pattern == (scheme == "accum" ? "accum-1x1-1-xys" : "il-4x4-1-xys"));
                CHECK(row->nanSamples == 0);
                CHECK(std::filesystem::exists(dir / row->image));
            }
    // Four times the planes samples depth four times as finely.
    for (const std::string scheme : {"accum", "interleaved"})
        CHECK(rowOf(scheme, 32, "rgba16f")->metrics.rmse <
              rowOf(scheme, 8, "rgba16f")->metrics.rmse);
    REQUIRE(result.references.size() == 2);
    CHECK(result.references[0].method == "volume-rays");
    CHECK(result.references[0].pattern == "accum-1x1-1-xys");
    CHECK(result.references[1].pattern == "il-4x4-1-xys");
    for (const SweepResult::ReferenceCheck& check : result.referenceChecks) CHECK(check.converged);
    CHECK(
        std::filesystem::exists(dir / "images" / "marschner-lobb_reference_box_il-4x4-1-xys.exr"));

    std::ostringstream csv;
    writeResultsCsv(result, csv);
    const std::string header = csv.str().substr(0, csv.str().find('\n'));
    // The volume columns follow the image; the columns over frames come after them.
    CHECK_THAT(header, Catch::Contains(",image,planes,framebuffer,frames,"));
    CHECK_THAT(csv.str(), Catch::Contains(",32,rgba16f,1,none,"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("tables follow the scene: xyt for motion, xys for volumes, a clear error otherwise",
          "[figures]") {
    CHECK(tableForScheme(Scheme::Accum, 16, SceneKind::Moving) == "accum-1x1-16-xyt");
    CHECK(tableForScheme(Scheme::Interleaved, 16, SceneKind::Moving) == "il-2x2-16-xyt");
    CHECK(tableForScheme(Scheme::Interleaved, 4, SceneKind::Moving) == "il-4x4-4-xyt");
    CHECK(tableForScheme(Scheme::Accum, 4, SceneKind::Moving) == "accum-1x1-4-xyt");
    CHECK_THROWS_WITH(tableForScheme(Scheme::Accum, 8, SceneKind::Moving),
                      Catch::Contains("accum-1x1-8-xyt"));
    CHECK(tableForScheme(Scheme::Accum, 1, SceneKind::Volume) == "accum-1x1-1-xys");
    CHECK(tableForScheme(Scheme::Interleaved, 1, SceneKind::Volume) == "il-4x4-1-xys");
    CHECK_THROWS_WITH(tableForScheme(Scheme::Interleaved, 4, SceneKind::Volume),
                      Catch::Contains("must be 1"));
    CHECK(tableForScheme(Scheme::Accum, 4) == "accum-1x1-4");

    SweepRequest r = smallRequest("fence", 32);
    r.planes = {20};
    CHECK_THROWS_WITH(validate(withSceneDefaults(r)),
                      Catch::Contains("--planes") && Catch::Contains("no volume"));
    SweepRequest v = smallRequest("marschner-lobb", 32);
    v.planes = {0};
    CHECK_THROWS_WITH(validate(withSceneDefaults(v)), Catch::Contains("--planes: 0"));
}
