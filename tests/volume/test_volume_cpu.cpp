// The volume library on the CPU: the Marschner-Lobb signal, raw files, trilinear
// reconstruction, transfer functions and the reference integral, with exact expectations.
#include <cmath>
#include <numbers>

#include "skip.hpp"
#include "volume_test_util.hpp"
#include "weave/volume/marschner_lobb.hpp"
#include "weave/volume/raw_volume.hpp"
#include "weave/volume/reference.hpp"

using namespace weave;
using namespace weave::volume;
using Catch::Matchers::Contains;

TEST_CASE("Marschner-Lobb takes its known values", "[volume]") {
    // Centre: rho_r(0) = cos(12 pi) = 1, sin(0) = 0 -> (1 + 0.25 * 2) / 2.5.
    CHECK(marschnerLobb(0, 0, 0) == Approx(0.6));
    // Top face: 1 - sin(pi/2) = 0 -> 0.5 / 2.5; bottom face: (2 + 0.5) / 2.5 = 1 (the maximum).
    CHECK(marschnerLobb(0, 0, 1) == Approx(0.2));
    CHECK(marschnerLobb(0, 0, -1) == Approx(1.0));
    // rho_r takes the xy radius only: r = 1 at (1, 0) and (0.6, 0.8): cos(2 pi 6 cos(pi/2)) = 1.
    CHECK(marschnerLobb(1, 0, 0) == Approx(0.6));
    CHECK(marschnerLobb(0.6, 0.8, 0) == Approx(0.6));
    // A trough: cos(pi r / 2) = 1/12 gives rho_r = cos(pi) = -1 -> (1 + 0) / 2.5.
    const double r = 2.0 / std::numbers::pi * std::acos(1.0 / 12.0);
    CHECK(marschnerLobb(r, 0, 0) == Approx(0.4));
    CHECK(marschnerLobb(0, r, 0) == Approx(0.4));
}

TEST_CASE("sampleMarschnerLobb puts voxel i at -1 + (i + 0.5) 2 / n", "[volume]") {
    const VoxelGrid grid = sampleMarschnerLobb(4);
    REQUIRE(grid.dims == glm::ivec3(4));
    REQUIRE(grid.values.size() == 64);
    CHECK(grid.at(1, 2, 3) == Approx(marschnerLobb(-0.25, 0.25, 0.75)));
    CHECK(grid.at(0, 0, 0) == Approx(marschnerLobb(-0.75, -0.75, -0.75)));
    CHECK_NOTHROW(validateGrid(grid, "ml"));
    CHECK_THROWS_WITH(sampleMarschnerLobb(0), Contains("resolution 0"));
}

TEST_CASE("trilinear reconstruction has texel centres at (i + 0.5) / n and clamps to the edge",
          "[volume]") {
    VoxelGrid grid;
    grid.dims = {2, 1, 1};
    grid.values = {0.0f, 1.0f};
    CHECK(sampleTrilinear(grid, {0.25, 0.5, 0.5}) == Approx(0.0)); // centre of voxel 0
    CHECK(sampleTrilinear(grid, {0.75, 0.5, 0.5}) == Approx(1.0)); // centre of voxel 1
    CHECK(sampleTrilinear(grid, {0.5, 0.5, 0.5}) == Approx(0.5));
    CHECK(sampleTrilinear(grid, {0.0, 0.0, 1.0}) == Approx(0.0)); // clamped
    CHECK(sampleTrilinear(grid, {1.0, 0.5, 0.5}) == Approx(1.0));
    VoxelGrid one;
    one.dims = {1, 1, 1};
    one.values = {0.3f};
    CHECK(sampleTrilinear(one, {0.9, 0.1, 0.5}) == Approx(0.3)); // a 1x1x1 volume is constant
}

TEST_CASE("raw volumes: x fastest, uint8 / 255, uint16 little endian / the file's maximum",
          "[volume]") {
    const auto dir = test::tempDir("raw");
    test::writeBytes(dir / "a.raw", {0, 51, 102, 255, 0, 0, 0, 0});
    const VoxelGrid a = loadRawVolume(dir / "a.raw", {2, 2, 2}, VoxelType::Uint8);
    CHECK(a.at(1, 0, 0) == Approx(0.2));
    CHECK(a.at(0, 1, 0) == Approx(0.4));
    CHECK(a.at(1, 1, 0) == Approx(1.0));
    test::writeBytes(dir / "b.raw", {0x10, 0x00, 0x00, 0x01, 0x40, 0x00}); // 16, 256, 64
    const VoxelGrid b = loadRawVolume(dir / "b.raw", {3, 1, 1}, VoxelType::Uint16);
    CHECK(b.at(0, 0, 0) == Approx(16.0 / 256.0));
    CHECK(b.at(1, 0, 0) == Approx(1.0));
    CHECK(b.at(2, 0, 0) == Approx(0.25));
    // The size check names the file, the dims, the type and both sizes.
    CHECK_THROWS_WITH(loadRawVolume(dir / "b.raw", {2, 2, 2}, VoxelType::Uint16),
                      Contains("b.raw") &&
                          Contains("2x2x2 of uint16 need 16 bytes, the file has 6"));
    CHECK_THROWS_WITH(loadRawVolume(dir / "none.raw", {1, 1, 1}, VoxelType::Uint8),
                      Contains("none.raw: no such file"));
    CHECK_THROWS_WITH(loadRawVolume(dir / "a.raw", {0, 2, 2}, VoxelType::Uint8),
                      Contains("dims 0x2x2"));
    CHECK_THROWS_WITH(parseVoxelType("float"), Contains("uint8, int8, uint16, int16, float32"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("the shared walnut loads as 128x96x114 normalised to its maximum", "[volume]") {
    const auto file = sharedDataDir() / "volume/walnut/walnut_128x96x114_uint16.raw";
    if (!std::filesystem::exists(file)) {
        WEAVE_SKIP("shared asset " << file.string() << " is absent");
    }
    const VoxelGrid walnut = loadRawVolume(file, {128, 96, 114}, VoxelType::Uint16);
    float maximum = 0.0f;
    for (const float v : walnut.values) maximum = std::max(maximum, v);
    CHECK(maximum == 1.0f); // 22526 / 22526 (PROVENANCE.md: not 65535)
    CHECK_NOTHROW(validateGrid(walnut, "walnut"));
}

TEST_CASE("transfer functions: piecewise linear, opacity per unit length, validated", "[volume]") {
    TransferFunction tf;
    tf.unitLength = 0.5;
    tf.points = {{0.2, {1, 0, 0}, 0.0}, {0.6, {0, 0, 1}, 0.8}};
    REQUIRE_NOTHROW(validateTransferFunction(tf, "tf"));
    CHECK(tf.evaluate(0.0).opacity == 0.0); // constant before the first point
    CHECK(tf.evaluate(0.4).opacity == Approx(0.4));
    CHECK(tf.evaluate(0.4).color.r == Approx(0.5));
    CHECK(tf.evaluate(0.9).opacity == Approx(0.8)); // and after the last
    // Opacity correction: a slab of one unit length has the point's opacity; two slabs of half
    // a unit compose to it; opacity 1 saturates any slab (early saturation).
    CHECK(TransferFunction::segmentOpacity(0.8, 0.5, 0.5) == Approx(0.8));
    const double half = TransferFunction::segmentOpacity(0.8, 0.25, 0.5);
    CHECK(1.0 - (1.0 - half) * (1.0 - half) == Approx(0.8));
    CHECK(TransferFunction::segmentOpacity(1.0, 1e-6, 0.5) == 1.0);

    TransferFunction bad = tf;
    bad.points[1].value = 0.1;
    CHECK_THROWS_WITH(validateTransferFunction(bad, "tf"), Contains("tf.points[1].value"));
    bad = tf;
    bad.points[0].opacity = 1.5;
    CHECK_THROWS_WITH(validateTransferFunction(bad, "tf"), Contains("tf.points[0].opacity"));
    bad = tf;
    bad.unitLength = 0.0;
    CHECK_THROWS_WITH(validateTransferFunction(bad, "tf"), Contains("unit_length"));
    bad.points.clear();
    CHECK_THROWS_WITH(validateTransferFunction(bad, "tf"), Contains("empty"));
}

TEST_CASE("the reference integral of a homogeneous box is the closed form", "[volume]") {
    // Constant value v -> constant colour c, opacity a per unit: a ray crossing length L gives
    // c (1 - (1 - a)^(L / unit)) + background (1 - a)^(L / unit), whatever the step.
    Volume v;
    v.grid.dims = {1, 1, 1};
    v.grid.values = {0.5f};
    v.transfer.unitLength = 0.5;
    v.transfer.points = {{0.0, {0.2, 0.4, 0.8}, 0.3}, {1.0, {0.2, 0.4, 0.8}, 0.3}};
    REQUIRE_NOTHROW(validateVolume(v, "box"));
    const VolumeView::Ray ray{{-3.0, 0.1, 0.2}, {1.0, 0.0, 0.0}}; // crosses x in [-1, 1]: L = 2
    const glm::dvec3 bg(1.0, 0.5, 0.0);
    const double t = std::pow(0.7, 2.0 / 0.5);
    for (const double step : {1.0, 0.01}) {
        const glm::dvec3 c = integrateRay(v, ray, bg, step);
        CHECK(c.r == Approx(0.2 * (1 - t) + 1.0 * t));
        CHECK(c.g == Approx(0.4 * (1 - t) + 0.5 * t));
        CHECK(c.b == Approx(0.8 * (1 - t)));
    }
    // A ray that misses the box sees the background.
    const glm::dvec3 miss = integrateRay(v, {{-3.0, 2.0, 0.0}, {1.0, 0.0, 0.0}}, bg, 0.01);
    CHECK(miss == bg);
}
