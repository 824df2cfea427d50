// GpuResolve (the compute gather resolve) against the CPU reference resolve
// (resolve::resolveWithGatherTable): same sample buffer, same gather table, same rules, so the
// images agree to fp32 rounding (1e-5 relative) and the counters agree exactly.
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "render_test_util.hpp"
#include "resolve/resolve_interop.h"
#include "weave/render/gpu_resolve.hpp"
#include "weave/render/gpu_scene.hpp"
#include "weave/resolve/cpu_resolve.hpp"
#include "weave/samplepatterns/table_io.hpp"
#include "weave/vk/commands.hpp"

using namespace weave;
using namespace weave::render;
using weave::render::testing::ValidatedContext;

namespace {

// A 3x5 tile, K = 4, one or two samples in most cells and none in cells 4 and 11 (so the
// box filter falls back to the nearest sample there): hand-made, every position distinct.
sp::InterleavedTable table3x5() {
    sp::InterleavedTable t;
    t.name = "test-3x5";
    t.tileWidth = 3;
    t.tileHeight = 5;
    t.subPixelBits = 2;
    for (int c = 0; c < 15; ++c) {
        if (c == 4 || c == 11) continue;
        const double x = c % 3, y = c / 3;
        t.samples.push_back({{x + 0.25 * ((c * 3) % 4), y + 0.25 * ((c * 5 + 1) % 4)}});
        if (c % 2 == 0)
            t.samples.push_back({{x + 0.25 * ((c + 2) % 4), y + 0.25 * ((c * 3 + 2) % 4)}});
    }
    sp::validate(t, "test-3x5");
    return t;
}

// A smooth, non-negative colour with structure at every scale the tests use.
resolve::Rgba shade(double x, double y) {
    return {static_cast<float>(0.5 + 0.5 * std::sin(0.7 * x + 0.3 * y)),
            static_cast<float>(0.5 + 0.5 * std::cos(0.45 * x * y / 8.0)),
            static_cast<float>(std::fmod(x + 2.0 * y, 3.0)), 1.0f};
}

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

struct GpuResult {
    io::Image image;
    ResolveCounters counters;
};

GpuResult resolveOnGpu(const vulkan::Context& ctx, const sp::InterleavedTable& table,
                       const resolve::Filter& filter, const resolve::SampleBuffer& samples) {
    GpuResolve gpuResolve(ctx, table, filter, samples.width, samples.height);
    const vulkan::Image input = testing::uploadSampleBuffer(ctx, samples);
    const vulkan::Image output = vulkan::createImage(
        ctx,
        {.format = vk::Format::eR32G32B32A32Sfloat,
         .extent = {static_cast<uint32_t>(samples.width), static_cast<uint32_t>(samples.height)},
         .usage = vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferSrc},
        "test resolve output");
    vulkan::submitAndWait(ctx, "test resolve", [&](const vk::raii::CommandBuffer& cmd) {
        gpuResolve.record(cmd, input, output);
    });
    return {downloadImage(ctx, output), gpuResolve.readCounters()};
}

void checkAgainstCpu(const vulkan::Context& ctx, const sp::InterleavedTable& table,
                     const resolve::Filter& filter, const resolve::SampleBuffer& samples,
                     const std::string& name) {
    const resolve::ResolveResult cpu =
        resolve::resolveWithGatherTable(resolve::buildGatherTable(table, filter), samples);
    const GpuResult gpu = resolveOnGpu(ctx, table, filter, samples);
    const auto diff =
        testing::compareImages(gpu.image, testing::toImage(cpu.image), 1e-6, 1e-5, name);
    INFO(name << ": " << diff.describe());
    CHECK(diff.ok());
    CHECK(gpu.counters.nanSamples == cpu.stats.nonFiniteSamples);
    CHECK(gpu.counters.emptyPixels == cpu.stats.emptyPixels);
}

} // namespace

TEST_CASE_METHOD(ValidatedContext,
                 "GpuResolve equals the CPU resolve for every filter, tile and size", "[resolve]") {
    // Off-screen texels hold NaN: had the GPU read one, a pixel would change or be counted.
    const std::vector<sp::InterleavedTable> tables = {sp::loadTable("accum-1x1-4"),
                                                      sp::loadTable("il-2x2-4"),
                                                      sp::loadTable("il-4x4-4"), table3x5()};
    std::vector<resolve::Filter> filters;
    for (const auto& name : resolve::filterNames()) filters.push_back(resolve::parseFilter(name));
    filters.push_back(resolve::parseFilter("mitchell-hdr"));
    // 300x280: many workgroups per cell, most of them with no image border in reach.
    const int sizes[][2] = {{1, 1}, {7, 5}, {64, 48}, {300, 280}};
    for (const auto& table : tables) {
        for (const auto& size : sizes) {
            const resolve::SampleBuffer samples = resolve::shadeSampleBuffer(
                table, size[0], size[1], shade, resolve::Rgba{kNaN, kNaN, kNaN, kNaN});
            for (const auto& filter : filters) {
                checkAgainstCpu(ctx, table, filter, samples,
                                "resolve_" + table.name + "_" + std::to_string(size[0]) + "x" +
                                    std::to_string(size[1]) + "_" + filter.name());
            }
        }
    }
}

TEST_CASE_METHOD(ValidatedContext, "GpuResolve drops and counts NaN/Inf samples as the CPU does",
                 "[resolve]") {
    // Every 7th on-screen texel NaN, +Inf or -Inf in one channel; others up to 1e30: the
    // counts match the CPU's, the huge samples stay finite (clamp rule 3), nothing is NaN.
    // 37x29: every workgroup touches a border; 150x300: most do not.
    for (const auto& [tableName, width, height] :
         {std::tuple{"il-2x2-4", 37, 29}, std::tuple{"il-4x4-4", 37, 29},
          std::tuple{"il-2x2-4", 150, 300}}) {
        const sp::InterleavedTable table = sp::loadTable(tableName);
        resolve::SampleBuffer samples = resolve::shadeSampleBuffer(table, width, height, shade);
        int n = 0;
        for (int k = 0; k < samples.layers; ++k) {
            for (int b = 0; b < samples.texelsY; ++b) {
                for (int a = 0; a < samples.texelsX; ++a, ++n) {
                    resolve::Rgba c = samples.at(k, a, b);
                    if (n % 7 == 0) c[n % 4] = (n % 3 == 0) ? kNaN : (n % 3 == 1 ? kInf : -kInf);
                    if (n % 11 == 0) c = {1e30f, 3e29f, 1e30f, 1.0f};
                    samples.set(k, a, b, c);
                }
            }
        }
        for (const char* filter : {"box", "tent", "lanczos3", "gaussian-hdr"}) {
            const resolve::Filter f = resolve::parseFilter(filter);
            checkAgainstCpu(ctx, table, f, samples, std::string("nan_") + tableName + "_" + filter);
            const GpuResult gpu = resolveOnGpu(ctx, table, f, samples);
            CHECK(gpu.counters.nanSamples > 0);
            bool finite = true;
            for (std::size_t i = 0; i < gpu.image.pixelCount(); ++i) {
                const io::Rgba& p = gpu.image.data()[i];
                finite = finite && std::isfinite(p.r) && std::isfinite(p.g) && std::isfinite(p.b) &&
                         std::isfinite(p.a);
            }
            CHECK(finite);
        }
    }
}

TEST_CASE_METHOD(ValidatedContext, "GpuResolve writes 0 and counts pixels with no usable sample",
                 "[resolve]") {
    // All samples NaN: every pixel is empty (rule 5) and every on-screen sample counted once.
    const sp::InterleavedTable table = sp::loadTable("il-2x2-4");
    const resolve::SampleBuffer samples =
        resolve::shadeSampleBuffer(table, 9, 6, [](double, double) {
            return resolve::Rgba{kNaN, 0, 0, 1};
        });
    const GpuResult gpu = resolveOnGpu(ctx, table, resolve::parseFilter("tent"), samples);
    CHECK(gpu.counters.emptyPixels == 9 * 6);
    CHECK(gpu.counters.nanSamples == 9 * 6 * 4); // 4 samples per pixel, all on screen
    for (std::size_t i = 0; i < gpu.image.pixelCount(); ++i) CHECK(gpu.image.data()[i].r == 0.0f);
    checkAgainstCpu(ctx, table, resolve::parseFilter("tent"), samples, "empty_il-2x2-4");
    // The same through the own-pixel loop of the box filter.
    const GpuResult box = resolveOnGpu(ctx, table, resolve::parseFilter("box"), samples);
    CHECK(box.counters.emptyPixels == 9 * 6);
    CHECK(box.counters.nanSamples == 9 * 6 * 4);
    checkAgainstCpu(ctx, table, resolve::parseFilter("box"), samples, "empty_box_il-2x2-4");
}

TEST_CASE_METHOD(ValidatedContext,
                 "GpuResolve takes the own-pixel loop for box lists only, in rows of 64",
                 "[resolve]") {
    // The lean loop (no on-screen test, signed sums only) is correct only for lists of the
    // pixel's own samples with positive weights; the tests above compare both loops with the CPU.
    const sp::InterleavedTable il4 = sp::loadTable("il-4x4-4");
    CHECK(GpuResolve(ctx, il4, resolve::parseFilter("box"), 300, 280).ownPixel());
    CHECK(GpuResolve(ctx, il4, resolve::parseFilter("box-hdr"), 300, 280).ownPixel());
    CHECK_FALSE(GpuResolve(ctx, il4, resolve::parseFilter("tent"), 300, 280).ownPixel());
    CHECK_FALSE(GpuResolve(ctx, table3x5(), resolve::parseFilter("box"), 300, 280)
                    .ownPixel()); // fallback cells
    // Workgroups are rows of 64 texels, narrower only where the grid is: 300 / 4 = 75 texels
    // across, 7 / 3 = 3 (a group of 4 x 16), 1 (1 x 64).
    const auto shape = [&](const sp::InterleavedTable& t, int width) {
        const GpuResolve r(ctx, t, resolve::parseFilter("box"), width, 5);
        return std::pair{r.groupWidth(), r.groupHeight()};
    };
    CHECK(shape(il4, 300) == std::pair{64u, 1u});
    CHECK(shape(il4, 256) == std::pair{64u, 1u});
    CHECK(shape(il4, 100) == std::pair{32u, 2u});
    CHECK(shape(table3x5(), 7) == std::pair{4u, 16u});
    CHECK(shape(table3x5(), 1) == std::pair{1u, 64u});
}

TEST_CASE_METHOD(ValidatedContext,
                 "GpuResolve reads small tables from a uniform buffer, large ones from storage",
                 "[resolve]") {
    // gather_uniform.comp and gather.comp run the same loop over entries read from a uniform
    // and from a storage buffer: both must give the CPU's image. The tests above run the
    // uniform one (every table there fits); here a table too large for it takes the other.
    const sp::InterleavedTable il16 = sp::loadTable("il-4x4-16");
    for (const char* name : {"box", "tent", "lanczos3", "lanczos3-hdr"}) {
        const resolve::Filter filter = resolve::parseFilter(name);
        const GpuResolve r(ctx, il16, filter, 64, 48);
        const bool fits = r.gatherTable().entries.size() <= gpu::kResolveUniformEntries;
        INFO(name << ": " << r.gatherTable().entries.size() << " entries");
        CHECK(r.uniformEntries() == fits);
        const resolve::SampleBuffer samples =
            resolve::shadeSampleBuffer(il16, 64, 48, shade, resolve::Rgba{kNaN, kNaN, kNaN, kNaN});
        checkAgainstCpu(ctx, il16, filter, samples, std::string("entries_il-4x4-16_64x48_") + name);
    }
    CHECK(GpuResolve(ctx, il16, resolve::parseFilter("box"), 64, 48).uniformEntries());
    CHECK_FALSE(GpuResolve(ctx, il16, resolve::parseFilter("lanczos3"), 64, 48).uniformEntries());
}
