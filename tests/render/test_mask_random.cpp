// The random scheme through the mask backend (resolve/random_pattern.hpp): the shade pass
// picks each pixel's samples from the hash exactly as the CPU does, the GPU resolve follows
// the CPU reference for every filter, seeds behave, the image converges to exact coverage,
// and its error has no coherent aliasing where the Accumulation Buffer's has.
#include <cmath>
#include <complex>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "test_mask_coverage.hpp"
#include "test_mask_util.hpp"
#include "weave/render/backends/mask_random_resolve.hpp"
#include "weave/render/renderer.hpp"
#include "weave/resolve/random_pattern.hpp"
#include "weave/vk/commands.hpp"

using namespace weave;
using namespace weave::render;
using namespace weave::render::testing;

namespace {

RenderSettings randomSettings(int width, int height, int spp, std::uint32_t seed,
                              const std::string& filter = "box") {
    RenderSettings s = backendSettings(BackendKind::Mask, width, height, std::nullopt, filter);
    s.spp = spp;
    s.random = resolve::makeRandomPattern(spp, seed);
    return s;
}

// A pixel-camera quad over the whole screen (2 px margin) whose vertex colour is
// ((x + 4) / (W + 8), (y + 4) / (H + 8), 0, 1): the value of a sample encodes its position.
scene::Scene positionScene(int w, int h) {
    scene::Scene s;
    s.name = "position quad";
    s.camera.type = scene::CameraType::pixel;
    scene::Material m;
    m.kind = scene::MaterialKind::vertexColor;
    m.color = glm::vec3(1.0f);
    scene::Mesh mesh;
    const double x0 = -2, y0 = -2, x1 = w + 2, y1 = h + 2;
    mesh.positions = {{x0, y0, 0.5}, {x1, y0, 0.5}, {x1, y1, 0.5}, {x0, y1, 0.5}};
    for (const auto& p : mesh.positions)
        mesh.colors.push_back({float((p.x + 4) / (w + 8)), float((p.y + 4) / (h + 8)), 0.0f, 1.0f});
    mesh.indices = {0, 1, 2, 0, 2, 3};
    mesh.material = scene::addMaterial(s, m);
    scene::addObject(s, std::move(mesh));
    scene::validateScene(s);
    return s;
}

bool identical(const io::Image& a, const io::Image& b) {
    if (a.width() != b.width() || a.height() != b.height()) return false;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            if (std::memcmp(&a.at(x, y), &b.at(x, y), sizeof(io::Rgba)) != 0) return false;
    return true;
}

// Disjoint triangles with edges at many angles, as in test_mask_reference.cpp.
const std::vector<FlatTriangle>& referenceTriangles() {
    static const std::vector<FlatTriangle> triangles = {
        {{4.4, 6.2}, {61.4, 11.8}, {18.8, 56.6}},
        {{68.2, 5.0}, {124.6, 60.4}, {73.2, 62.2}},
        {{7.0, 80.4}, {121.6, 67.4}, {40.2, 83.8}},
        {{10.6, 95.4}, {117.8, 122.8}, {24.4, 125.6}}};
    return triangles;
}

double rmseAgainstCoverage(const io::Image& image, const std::vector<FlatTriangle>& triangles,
                           std::vector<double>* errors = nullptr) {
    double sum = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const double d = double(image.at(x, y).r) - coveredArea(triangles, x, y);
            if (errors) errors->push_back(d);
            sum += d * d;
        }
    return std::sqrt(sum / (image.width() * image.height()));
}

// The periodogram of an n x n image (DC removed) as max / median power over the non-zero
// frequencies: about ln(n^2) / ln 2 (~12 at 64 x 64) for white noise, far more where a
// coherent pattern concentrates power at a few frequencies.
double peakToMedian(const std::vector<double>& values, int n) {
    double mean = 0;
    for (const double v : values) mean += v;
    mean /= static_cast<double>(values.size());
    using C = std::complex<double>;
    std::vector<C> rows(values.size()), spectrum(values.size());
    const auto twiddle = [n](int a, int b) {
        return std::polar(1.0, -2.0 * 3.14159265358979323846 * a * b / n);
    };
    for (int y = 0; y < n; ++y)
        for (int u = 0; u < n; ++u) {
            C s = 0;
            for (int x = 0; x < n; ++x) s += (values[y * n + x] - mean) * twiddle(u, x);
            rows[y * n + u] = s;
        }
    for (int u = 0; u < n; ++u)
        for (int v = 0; v < n; ++v) {
            C s = 0;
            for (int y = 0; y < n; ++y) s += rows[y * n + u] * twiddle(v, y);
            spectrum[v * n + u] = s;
        }
    std::vector<double> power;
    for (std::size_t i = 1; i < spectrum.size(); ++i) power.push_back(std::norm(spectrum[i]));
    std::vector<double> sorted = power;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    return *std::max_element(power.begin(), power.end()) / sorted[sorted.size() / 2];
}

} // namespace

TEST_CASE_METHOD(ValidatedContext, "mask random: the shade pass takes the CPU hash's samples",
                 "[mask][random]") {
    // Every sample's value encodes its screen position (positionScene): decoded back to a lattice
    // point it must be the one RandomPattern::candidate gives, for every pixel and sample
    // (fp32 interpolation errors ~1e-5 px are far below the 1/K lattice step).
    const int w = 40, h = 24;
    for (const auto& [spp, seed] : {std::pair{8, 1u}, {16, 77u}, {2, 4000000000u}}) {
        BackendRun run(ctx, positionScene(w, h), randomSettings(w, h, spp, seed));
        run.render();
        const resolve::SampleBuffer samples = run.mask().downloadSampleBuffer();
        const resolve::RandomPattern& p = *run.settings.random;
        const int k = p.lattice();
        int mismatches = 0;
        for (int s = 0; s < spp; ++s)
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    const resolve::Rgba c = samples.at(s, x, y);
                    const auto i = std::lround((double(c[0]) * (w + 8) - 4 - x) * k);
                    const auto j = std::lround((double(c[1]) * (h + 8) - 4 - y) * k);
                    const auto expected = p.candidate(x, y, s);
                    if (i != long(expected[0]) || j != long(expected[1])) {
                        if (mismatches++ == 0)
                            UNSCOPED_INFO("pixel (" << x << "," << y << ") sample " << s
                                                    << ": GPU (" << i << "," << j << "), CPU ("
                                                    << expected[0] << "," << expected[1] << ")");
                    }
                }
        INFO(spp << " spp, seed " << seed);
        CHECK(mismatches == 0);
    }
}

TEST_CASE_METHOD(ValidatedContext, "mask random: the GPU resolve equals the CPU reference",
                 "[mask][random]") {
    // Same buffer (smooth colours, a NaN, an Inf, a 1e30 sample and an all-NaN pixel), same
    // rules: fp32 agreement and equal counters, for every filter and -hdr. The GPU evaluates
    // the filter in fp32, the CPU in double: 1e-5 relative, except where mitchell's negative
    // lobes cancel most of a pixel's weight (1 spp), which magnifies that difference: 2e-4.
    const int w = 23, h = 17;
    for (const int spp : {1, 4, 8}) {
        const resolve::RandomPattern p = resolve::makeRandomPattern(spp, 5);
        resolve::SampleBuffer samples =
            resolve::shadeRandomSampleBuffer(p, w, h, [](double x, double y) {
                return resolve::Rgba{float(0.5 + 0.5 * std::sin(0.7 * x + 0.3 * y)),
                                     float(0.5 + 0.5 * std::cos(0.45 * x * y / 8.0)),
                                     float(std::fmod(x + 2.0 * y, 3.0)), 1.0f};
            });
        samples.set(0, 3, 4, {std::numeric_limits<float>::quiet_NaN(), 0, 0, 1});
        samples.set(spp - 1, 10, 0, {0, std::numeric_limits<float>::infinity(), 0, 1});
        samples.set(0, 12, 9, {1e30f, 1e30f, 1e30f, 1});
        for (int s = 0; s < spp; ++s)
            samples.set(s, 22, 16, {std::numeric_limits<float>::quiet_NaN(), 0, 0, 0});
        const vulkan::Image input = uploadSampleBuffer(ctx, samples);
        const vulkan::Image output = vulkan::createImage(
            ctx,
            {.format = vk::Format::eR32G32B32A32Sfloat,
             .extent = {uint32_t(w), uint32_t(h)},
             .usage = vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferSrc},
            "test random output");
        for (const std::string& name : resolve::filterNames()) {
            for (const bool hdr : {false, true}) {
                resolve::Filter filter = resolve::parseFilter(name);
                filter.hdrRobust = hdr;
                const resolve::ResolveResult cpu = resolve::resolveRandom(p, filter, samples);
                RandomResolve gpu(ctx, p, filter, w, h);
                vulkan::submitAndWait(
                    ctx, "test random resolve",
                    [&](const vk::raii::CommandBuffer& cmd) { gpu.record(cmd, input, output); });
                const std::string label =
                    "random_resolve_" + std::to_string(spp) + "_" + filter.name();
                const double relative = filter.hasNegativeLobes() ? 2e-4 : 1e-5;
                const auto diff = compareImages(downloadImage(ctx, output), toImage(cpu.image),
                                                1e-6, relative, label);
                INFO(label << ": " << diff.describe());
                CHECK(diff.ok());
                const ResolveCounters counters = gpu.readCounters();
                CHECK(counters.nanSamples == cpu.stats.nonFiniteSamples);
                CHECK(counters.emptyPixels == cpu.stats.emptyPixels);
            }
        }
    }
}

TEST_CASE_METHOD(ValidatedContext, "mask random: same seed, same image, and another seed another",
                 "[mask][random]") {
    const int w = 48, h = 40;
    const std::vector<FlatTriangle> triangles = {{{3.3, 2.1}, {45.7, 9.9}, {12.2, 37.6}},
                                                 {{30.1, 20.4}, {47.0, 38.2}, {20.5, 39.0}}};
    const auto render = [&](std::uint32_t seed, ShadingRate shading) {
        RenderSettings s = randomSettings(w, h, 4, seed, "mitchell");
        s.shading = shading;
        BackendRun run(ctx, flatScene(triangles), s);
        return run.render().image;
    };
    const io::Image a = render(9, ShadingRate::PerSample);
    CHECK(identical(a, render(9, ShadingRate::PerSample)));
    CHECK_FALSE(identical(a, render(10, ShadingRate::PerSample)));
    // Flat colours: shading once per pixel and primitive gives every sample the same colour.
    CHECK(identical(a, render(9, ShadingRate::PerPixel)));
}

TEST_CASE_METHOD(ValidatedContext, "mask random: box converges to the exact pixel coverage",
                 "[mask][random][reference]") {
    // Stratified samples: the pixel's mean estimates its covered area with an error that falls
    // as spp grows (edge pixels ~ spp^-3/4): 4 > 16 > 64, and below 0.01 at 64 spp.
    const int w = 128, h = 128;
    std::vector<double> errors;
    for (const int spp : {4, 16, 64}) {
        BackendRun run(ctx, flatScene(referenceTriangles()), randomSettings(w, h, spp, 3));
        const FrameResult frame = run.render();
        errors.push_back(rmseAgainstCoverage(frame.image, referenceTriangles()));
        UNSCOPED_INFO(spp << " spp random: RMSE " << errors.back());
        CHECK(frame.nanSamples == 0);
        CHECK(frame.emptyPixels == 0);
    }
    CHECK(errors[0] > errors[1]);
    CHECK(errors[1] > errors[2]);
    CHECK(errors[2] < 0.01);
}

TEST_CASE_METHOD(ValidatedContext,
                 "mask random: its error has no spectral peaks where accum-1x1-4's has",
                 "[mask][random][reference]") {
    // A grating of thin slanted stripes (period 2.3 px): with one pattern in every pixel the
    // coverage error is a function of the edges' sub-pixel phase, which drifts regularly, so
    // its periodogram has strong peaks (moire); independent per-pixel patterns turn most of it
    // into noise. Not all: positions on the K = 16 lattice bias every pixel's estimate by the
    // edge's phase against the lattice, which keeps a periodic part; the margin asserted is 3x.
    const int n = 64;
    std::vector<FlatTriangle> stripes;
    for (int i = 0; i < 34; ++i) {
        const double x0 = -6.0 + 2.3 * i, width = 1.1, slant = 0.09, y0 = -1.0, y1 = n + 1.0;
        const glm::dvec2 a{x0 + slant * y0, y0}, b{x0 + width + slant * y0, y0},
            c{x0 + width + slant * y1, y1}, d{x0 + slant * y1, y1};
        stripes.push_back({a, b, c});
        stripes.push_back({a, c, d});
    }
    std::vector<double> accumError, randomError;
    BackendRun accum(ctx, flatScene(stripes), maskSettings(n, n, testTable(1, 4)));
    const double accumRmse = rmseAgainstCoverage(accum.render().image, stripes, &accumError);
    BackendRun random(ctx, flatScene(stripes), randomSettings(n, n, 4, 1));
    const double randomRmse = rmseAgainstCoverage(random.render().image, stripes, &randomError);
    const double accumPeak = peakToMedian(accumError, n), randomPeak = peakToMedian(randomError, n);
    INFO("accum-1x1-4: RMSE " << accumRmse << ", peak/median " << accumPeak << "; random: RMSE "
                              << randomRmse << ", peak/median " << randomPeak);
    CHECK(accumPeak > 3.0 * randomPeak);
}

TEST_CASE("mask random: the plan and the request select it as the contract says",
          "[mask][random]") {
    scene::SceneFeatures features;
    RenderSettings s = randomSettings(96, 64, 16, 8);
    const FramePlan plan = makeFramePlan(features, s, PlanLimits{});
    CHECK(plan.pattern == "random");
    REQUIRE(plan.random);
    CHECK(plan.random->seed == 8u);
    CHECK(plan.mask.value().lattice == 16u);       // the hardware's 1/16 px
    CHECK(plan.mask.value().coverageSlots == 16u); // one slot per sample of the pixel
    CHECK(plan.layers == 16u);
    CHECK(plan.gridWidth == 96u);
    CHECK(plan.gridHeight == 64u);
    REQUIRE(plan.attachment("samples"));
    CHECK(plan.attachment("samples")->bytes() == 96u * 64u * 16u * 16u);
    CHECK(plan.hasPipeline("resolve.random"));
    CHECK_FALSE(plan.hasPipeline("resolve.gather"));
    CHECK(toJson(plan)["seed"] == 8);

    // 1024 x 2048 x 64 samples of 16 bytes are 2 GiB: past the 1 GiB sample buffer budget
    // (the lattice, 16384 texels wide, still fits).
    CHECK_THROWS_WITH(makeFramePlan(features, randomSettings(1024, 2048, 64, 1), PlanLimits{}),
                      Catch::Contains("pattern random") && Catch::Contains("budget"));

    RenderRequest request;
    request.table = render::requestTable("random");
    request.settings.spp = 32;
    request.seed = 12;
    const RenderSettings resolved = resolveSettings(request);
    CHECK(resolved.backend == BackendKind::Mask);
    REQUIRE(resolved.random);
    CHECK(resolved.random->spp == 32);
    CHECK(resolved.random->seed == 12u);
    CHECK_FALSE(resolved.table);
    request.backendName = "grids";
    CHECK_THROWS_WITH(resolveSettings(request), Catch::Contains("backend grids") &&
                                                    Catch::Contains("random needs --backend mask"));
}
