// The sweep over frames (compare/temporal_sweep.hpp) on a scene with an analytic reference:
// flat white triangles over black (pixel camera), whose exact per-pixel area coverage this
// test computes itself by clipping each triangle to each pixel square. With the box filter a
// pixel converges to that coverage, so the error over frames shows each variation's
// convergence order, fitted as the log-log slope of RMSE against frames 1..16.
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <vector>

#include <catch2/catch.hpp>

#include "compare_test_util.hpp"
#include "weave/compare/temporal_sweep.hpp"

using namespace weave;
using namespace weave::compare;

namespace {

using Point = std::array<double, 2>;
using Triangle = std::array<Point, 3>;

// Thin and wide triangles at many edge angles, none overlapping (the exact coverage adds).
const std::vector<Triangle> kTriangles = {
    {{{3.2, 2.7}, {29.6, 5.1}, {8.3, 27.9}}},     {{{36.1, 3.3}, {61.4, 12.8}, {40.7, 30.2}}},
    {{{2.6, 35.4}, {27.3, 61.2}, {4.9, 60.1}}},   {{{33.8, 58.7}, {60.2, 34.9}, {52.5, 61.3}}},
    {{{31.3, 33.1}, {46.6, 36.4}, {33.9, 48.6}}},
};

double polygonArea(const std::vector<Point>& p) {
    double a = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Point& u = p[i];
        const Point& v = p[(i + 1) % p.size()];
        a += u[0] * v[1] - v[0] * u[1];
    }
    return std::abs(a) / 2;
}

// Sutherland-Hodgman: the triangle clipped to the half plane axis-coordinate * sign <= limit *
// sign.
std::vector<Point> clip(const std::vector<Point>& in, int axis, double limit, double sign) {
    std::vector<Point> out;
    for (std::size_t i = 0; i < in.size(); ++i) {
        const Point& a = in[i];
        const Point& b = in[(i + 1) % in.size()];
        const bool ain = (a[std::size_t(axis)] - limit) * sign <= 0,
                   bin = (b[std::size_t(axis)] - limit) * sign <= 0;
        if (ain) out.push_back(a);
        if (ain != bin) {
            const double t =
                (limit - a[std::size_t(axis)]) / (b[std::size_t(axis)] - a[std::size_t(axis)]);
            out.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
        }
    }
    return out;
}

io::Image exactCoverage(int size) {
    io::Image image(size, size, {0, 0, 0, 1});
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            double covered = 0;
            for (const Triangle& t : kTriangles) {
                std::vector<Point> p(t.begin(), t.end());
                p = clip(p, 0, x, -1);
                p = clip(p, 0, x + 1, 1);
                p = clip(p, 1, y, -1);
                p = clip(p, 1, y + 1, 1);
                if (p.size() >= 3) covered += polygonArea(p);
            }
            const float c = float(covered);
            image.at(x, y) = {c, c, c, 1};
        }
    return image;
}

std::filesystem::path writeScene(const std::filesystem::path& dir) {
    const std::filesystem::path file = dir / "triangles.json";
    std::ofstream out(file);
    out << R"({"camera": {"type": "pixel"}, "background": [0, 0, 0], "objects": [)";
    for (std::size_t i = 0; i < kTriangles.size(); ++i) {
        const Triangle& t = kTriangles[i];
        out << (i ? "," : "") << R"({"type": "mesh", "positions": [)";
        for (int k = 0; k < 3; ++k)
            out << (k ? "," : "") << "[" << t[std::size_t(k)][0] << "," << t[std::size_t(k)][1]
                << ",0.5]";
        out << R"(], "indices": [[0, 1, 2]], "material": {"type": "flat", "color": [1, 1, 1]}})";
    }
    out << "]}";
    return file;
}

// Least-squares slope of log(rmse) over log(frames).
double slope(const std::vector<std::pair<int, double>>& points) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const auto& [f, e] : points) {
        const double x = std::log(double(f)), y = std::log(e);
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
    }
    const double n = double(points.size());
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

} // namespace

TEST_CASE_METHOD(vulkan::testing::ValidatedContext,
                 "over frames, each variation converges to the exact coverage at its order",
                 "[compare][temporal]") {
    const std::filesystem::path out = testing::freshOutDir("temporal-convergence");
    std::filesystem::create_directories(out / "images");
    const int size = 64;
    SweepRequest request = testing::smallRequest(writeScene(out).string(), size);
    request.backends = {render::BackendKind::Mask};
    request.frames = {1, 2, 4, 8, 16};
    request.temporal = {temporal::TemporalMode::Mean};
    Reference exact;
    exact.image = exactCoverage(size);
    SweepResult result;
    const auto run = [&](const std::string& scheme, const std::string& table,
                         temporal::Variation v) {
        TemporalSequence s{scheme,
                           render::BackendKind::Mask,
                           1,
                           resolve::Filter{},
                           table == "random" ? render::TableRequest::random()
                                             : render::requestTable(table),
                           v,
                           {}};
        const std::size_t first = result.rows.size();
        runTemporalSequence(request, s, exact, ctx, out, result, [](const std::string&) {});
        std::vector<std::pair<int, double>> points;
        for (std::size_t i = first; i < result.rows.size(); ++i)
            points.push_back({result.rows[i].frames, result.rows[i].metrics.rmse});
        REQUIRE(points.size() == 5);
        return std::pair{slope(points), points};
    };
    const auto [still, stillPoints] = run("accum", "accum-1x1-1", temporal::Variation::Static);
    const auto [taa, taaPoints] = run("accum", "accum-1x1-1", temporal::Variation::Taa16);
    const auto [offset, offsetPoints] = run("interleaved", "il-4x4-1", temporal::Variation::Offset);
    const auto [sequence, sequencePoints] =
        run("interleaved", "il-4x4-1", temporal::Variation::Sequence);
    INFO("slopes: static " << still << ", taa16 " << taa << ", offset " << offset << ", sequence "
                           << sequence);
    INFO("rmse at 1 and 16 frames: taa16 "
         << taaPoints.front().second << " " << taaPoints.back().second << ", offset "
         << offsetPoints.front().second << " " << offsetPoints.back().second << ", sequence "
         << sequencePoints.front().second << " " << sequencePoints.back().second);
    CHECK(still == Approx(0.0).margin(1e-9)); // the same samples every frame: nothing to gain
    // 16 Halton (2, 3) phases in every pixel: stratified, faster than Monte Carlo's -1/2
    // (measured -0.73 here).
    CHECK(taa < -0.6);
    // Independent tables (the generator with seeds 2001 + f): Monte Carlo, 1/sqrt(frames)
    // (measured -0.43: the first frames' patterns are blue noise, so better than white).
    CHECK(sequence == Approx(-0.5).margin(0.15));
    // Every pixel sees the tile's 16 patterns in 16 frames, then the cycle repeats: the error
    // falls to under half (measured 0.109 to 0.041), then stays (the slope flattens).
    CHECK(offsetPoints.back().second < 0.5 * offsetPoints.front().second);
    CHECK(offset < -0.25);
    CHECK(result.validationMessages == 0);
    std::filesystem::remove_all(out);
}
