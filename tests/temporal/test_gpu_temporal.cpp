// render::GpuTemporal against the CPU reference temporal::TemporalHistory: the same frames
// (noise with NaN, Inf and 1e30 pixels), the same rules operation for operation, so the
// images agree to fp32 rounding (the GPU's division may differ by an ulp or two) and the
// rejected-pixel counts exactly. Under the validation layer, zero messages.
#include <cstring>
#include <string>

#include "../render/render_test_util.hpp"
#include "temporal_test_util.hpp"
#include "weave/render/gpu_temporal.hpp"
#include "weave/temporal/history.hpp"
#include "weave/vk/commands.hpp"

using namespace weave;
using weave::render::testing::ValidatedContext;

namespace {

vulkan::Image uploadFrame(const vulkan::Context& ctx, const io::Image& frame) {
    vulkan::Image image = vulkan::createImage(
        ctx,
        {.format = vk::Format::eR32G32B32A32Sfloat,
         .extent = {std::uint32_t(frame.width()), std::uint32_t(frame.height())},
         .usage = vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferDst},
        "test temporal frame");
    vulkan::uploadImage(ctx, image, std::as_bytes(std::span(frame.data(), frame.pixelCount())),
                        vk::ImageLayout::eGeneral);
    return image;
}

// Feeds `frames` sizes in turn to both and compares every output.
void checkAgainstCpu(const vulkan::Context& ctx, const temporal::TemporalOptions& options,
                     const std::vector<std::pair<int, int>>& sizes, int resetAt = -1) {
    temporal::TemporalHistory cpu(options);
    render::GpuTemporal gpu(ctx, options);
    for (std::size_t f = 0; f < sizes.size(); ++f) {
        if (int(f) == resetAt) {
            cpu.reset();
            gpu.reset();
        }
        const io::Image frame =
            temporal::testing::noiseFrame(sizes[f].first, sizes[f].second, f, 0.0f, 2.0f, true);
        const vulkan::Image input = uploadFrame(ctx, frame);
        vulkan::submitAndWait(ctx, "test temporal", [&](const vk::raii::CommandBuffer& cmd) {
            gpu.record(cmd, input, vk::ImageLayout::eGeneral);
        });
        const io::Image& expected = cpu.accumulate(frame);
        const std::string name = "temporal_" + options.label() + "_frame" + std::to_string(f);
        const auto diff =
            render::testing::compareImages(gpu.downloadOutput(), expected, 1e-6, 1e-5, name);
        INFO(name << ": " << diff.describe());
        REQUIRE(diff.ok());
        REQUIRE(gpu.rejectedPixels() == cpu.rejectedPixels());
        REQUIRE(gpu.frames() == cpu.frames());
    }
    CHECK(gpu.resets() == cpu.resets());
}

} // namespace

TEST_CASE_METHOD(ValidatedContext, "GpuTemporal equals the CPU history in every mode",
                 "[temporal][gpu]") {
    // 37x29: partial workgroups at the borders. Window 4 over 11 frames: the ring wraps and
    // the sum is recomputed twice; ema's cap (1/alpha = 4) is reached.
    const std::vector<std::pair<int, int>> sizes(11, {37, 29});
    checkAgainstCpu(ctx, {temporal::TemporalMode::None}, sizes);
    checkAgainstCpu(ctx, {temporal::TemporalMode::Mean, 4, 0.1f}, sizes);
    checkAgainstCpu(ctx, {temporal::TemporalMode::Ema, 16, 0.25f}, sizes);
    checkAgainstCpu(ctx, {temporal::TemporalMode::Mean, 1, 0.1f},
                    std::vector<std::pair<int, int>>(3, {8, 8}));
}

TEST_CASE_METHOD(ValidatedContext, "GpuTemporal resets on a size change and on reset()",
                 "[temporal][gpu]") {
    const std::vector<std::pair<int, int>> sizes = {{16, 16}, {16, 16}, {16, 16}, {24, 10},
                                                    {24, 10}, {24, 10}, {24, 10}, {24, 10}};
    checkAgainstCpu(ctx, {temporal::TemporalMode::Mean, 3, 0.1f}, sizes, 6);
    checkAgainstCpu(ctx, {temporal::TemporalMode::Ema, 16, 0.1f}, sizes, 6);
}

TEST_CASE_METHOD(ValidatedContext, "GpuTemporal refuses a history beyond 4 GiB with a clear error",
                 "[temporal][gpu]") {
    // 256 frames of 4096x4096 RGBA32F is 64 GiB.
    render::GpuTemporal gpu(ctx, {temporal::TemporalMode::Mean, 256, 0.1f});
    const vulkan::Image input = vulkan::createImage(ctx,
                                                    {.format = vk::Format::eR32G32B32A32Sfloat,
                                                     .extent = {4096, 4096},
                                                     .usage = vk::ImageUsageFlagBits::eStorage},
                                                    "test big frame");
    vulkan::submitAndWait(ctx, "test temporal too big", [&](const vk::raii::CommandBuffer& cmd) {
        CHECK_THROWS_WITH(gpu.record(cmd, input, vk::ImageLayout::eUndefined),
                          Catch::Contains("mean256") && Catch::Contains("4096x4096"));
    });
}
