// Hidden benchmark ([.bench], run with `test_render "[.bench]"`): GPU time of the gather
// resolve against a vkCmdCopyBuffer of the same bytes, in the same command buffer, on the
// device at hand. Prints the times and the resolve's share of copy bandwidth; asserts
// nothing about speed (DESIGN.md section 9: speed is measured by benchmarks, not tests).
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "render_test_util.hpp"
#include "weave/render/gpu_resolve.hpp"
#include "weave/samplepatterns/table_io.hpp"
#include "weave/vk/barriers.hpp"
#include "weave/vk/commands.hpp"
#include "weave/vk/timestamps.hpp"

using namespace weave;
using namespace weave::render;
using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;

namespace {

void benchResolve(const vulkan::Context& ctx, const std::string& tableName,
                  const std::string& filterName, int size, int runs) {
    const sp::InterleavedTable table = sp::loadTable(tableName);
    GpuResolve gpuResolve(ctx, table, resolve::parseFilter(filterName), size, size);
    const auto texels = static_cast<uint32_t>((size + table.tileWidth - 1) / table.tileWidth);
    const vulkan::Image samples = vulkan::createImage(
        ctx,
        {.format = vk::Format::eR32G32B32A32Sfloat,
         .extent = {texels,
                    static_cast<uint32_t>((size + table.tileHeight - 1) / table.tileHeight)},
         .layers = static_cast<uint32_t>(table.sampleCount()),
         .usage = vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferDst,
         .arrayView = true},
        "bench samples");
    const vulkan::Image output = vulkan::createImage(
        ctx,
        {.format = vk::Format::eR32G32B32A32Sfloat,
         .extent = {static_cast<uint32_t>(size), static_cast<uint32_t>(size)},
         .usage = vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferSrc},
        "bench output");
    const vk::DeviceSize bytes =
        vk::DeviceSize(samples.extent.width) * samples.extent.height * samples.layers * 16;
    using Usage = vk::BufferUsageFlagBits;
    const vulkan::Buffer src =
        vulkan::createBuffer(ctx, bytes, Usage::eTransferSrc | Usage::eTransferDst,
                             vulkan::MemoryUse::DeviceLocal, "bench copy src");
    const vulkan::Buffer dst = vulkan::createBuffer(
        ctx, bytes, Usage::eTransferDst, vulkan::MemoryUse::DeviceLocal, "bench copy dst");
    vulkan::submitAndWait(ctx, "bench fill", [&](const vk::raii::CommandBuffer& cmd) {
        vulkan::imageBarrier(cmd, samples,
                             {.srcStage = Stage::eNone,
                              .srcAccess = {},
                              .oldLayout = vk::ImageLayout::eUndefined,
                              .dstStage = Stage::eClear,
                              .dstAccess = Access::eTransferWrite,
                              .newLayout = vk::ImageLayout::eGeneral});
        cmd.clearColorImage(*samples.image, vk::ImageLayout::eGeneral,
                            vk::ClearColorValue(std::array<float, 4>{0.5f, 0.25f, 0.125f, 1.0f}),
                            samples.allSubresources());
        cmd.fillBuffer(*src.buffer, 0, VK_WHOLE_SIZE, 0x3f000000u);
        vulkan::memoryBarrier(cmd,
                              {.srcStage = Stage::eAllTransfer,
                               .srcAccess = Access::eTransferWrite,
                               .dstStage = Stage::eComputeShader | Stage::eAllTransfer,
                               .dstAccess = Access::eShaderStorageRead | Access::eTransferRead});
    });
    std::vector<double> resolveMs, copyMs;
    for (int run = 0; run < runs; ++run) {
        vulkan::TimestampQueries timer(ctx, 3, "bench timer");
        vulkan::submitAndWait(ctx, "bench frame", [&](const vk::raii::CommandBuffer& cmd) {
            timer.reset(cmd);
            timer.write(cmd, Stage::eTopOfPipe);
            gpuResolve.record(cmd, samples, output);
            timer.write(cmd, Stage::eAllCommands);
            cmd.copyBuffer(*src.buffer, *dst.buffer, vk::BufferCopy(0, 0, bytes));
            timer.write(cmd, Stage::eAllCommands);
        });
        const auto ms = timer.readMilliseconds();
        resolveMs.push_back(ms[1] - ms[0]);
        copyMs.push_back(ms[2] - ms[1]);
    }
    std::sort(resolveMs.begin(), resolveMs.end());
    std::sort(copyMs.begin(), copyMs.end());
    const double r = resolveMs[resolveMs.size() / 2], c = copyMs[copyMs.size() / 2];
    std::printf("bench %s %s %dx%d: %.1f MB samples, resolve %.2f ms (%.2f GB/s), copy %.2f ms "
                "(%.2f GB/s), resolve / copy bandwidth %.1f%%\n",
                tableName.c_str(), filterName.c_str(), size, size, double(bytes) / 1e6, r,
                double(bytes) / r / 1e6, c, double(bytes) / c / 1e6, 100.0 * c / r);
}

} // namespace

TEST_CASE_METHOD(testing::ValidatedContext, "bench: gather resolve vs buffer copy", "[.bench]") {
    for (int size : {512, 1024}) {
        benchResolve(ctx, "il-4x4-16", "box", size, 5);
        benchResolve(ctx, "il-4x4-16", "mitchell", size, 3);
    }
    benchResolve(ctx, "il-4x4-4", "box", 1024, 5);
}
