#include <cstdint>
#include <vector>

#include <catch2/catch.hpp>

#include "test/fill.h" // shared with shaders/test/fill.comp: bindings, push constants
#include "vk_test_context.hpp"
#include "weave/vk/barriers.hpp"
#include "weave/vk/commands.hpp"
#include "weave/vk/descriptors.hpp"
#include "weave/vk/memory.hpp"
#include "weave/vk/pipelines.hpp"
#include "weave/vk/transfer.hpp"

using namespace weave::vulkan;
namespace gpu = weave::gpu;
using Stage = vk::PipelineStageFlagBits2;
using Access = vk::AccessFlagBits2;

static_assert(sizeof(gpu::FillPushConstants) == 16, "std430 push constants: 4 uints");

namespace {

// The value fill.comp's fillValue() gives texel (x, y), written out independently here.
uint32_t expectedFill(uint32_t x, uint32_t y, uint32_t seed) {
    return (y << 16) + x + seed;
}

} // namespace

TEST_CASE_METHOD(weave::vulkan::testing::ValidatedContext,
                 "fill.comp writes its pattern into a storage buffer and a storage image") {
    // Every texel's value is computed from its coordinates alone, so any binding, push
    // constant, indexing or barrier mistake shows as a wrong value somewhere. The size is
    // not a multiple of the 8x8 workgroup, so the bounds test in the shader is exercised.
    const uint32_t width = 37, height = 21, seed = 1000;
    Buffer values =
        createBuffer(ctx, sizeof(uint32_t) * width * height,
                     vk::BufferUsageFlagBits::eStorageBuffer, MemoryUse::Readback, "fill values");
    Image image = createImage(
        ctx,
        {.format = vk::Format::eR32G32B32A32Uint,
         .extent = {width, height},
         .usage = vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferSrc},
        "fill image");

    const std::vector<DescriptorBinding> bindings = {
        {gpu::kFillBufferBinding, vk::DescriptorType::eStorageBuffer},
        {gpu::kFillImageBinding, vk::DescriptorType::eStorageImage}};
    ComputePipeline fill = makeComputePipeline(ctx,
                                               {.shader = "test/fill.comp",
                                                .bindings = bindings,
                                                .pushConstantSize = sizeof(gpu::FillPushConstants)},
                                               "fill");
    DescriptorPool pool(ctx, bindings, 1, "fill descriptors");
    vk::DescriptorSet set = pool.allocate(ctx, *fill.setLayout, "fill set");
    DescriptorWriter(set)
        .storageBuffer(gpu::kFillBufferBinding, values)
        .storageImage(gpu::kFillImageBinding, image)
        .update(ctx);

    submitAndWait(ctx, "fill", [&](const vk::raii::CommandBuffer& cmd) {
        imageBarrier(cmd, image,
                     {.srcStage = Stage::eNone,
                      .srcAccess = {},
                      .oldLayout = vk::ImageLayout::eUndefined,
                      .dstStage = Stage::eComputeShader,
                      .dstAccess = Access::eShaderStorageWrite,
                      .newLayout = vk::ImageLayout::eGeneral});
        fill.bind(cmd, set);
        fill.push(cmd, gpu::FillPushConstants{{width, height}, seed, 0});
        cmd.dispatch(groupCount(width, gpu::kFillGroupSize),
                     groupCount(height, gpu::kFillGroupSize), 1);
    });

    const auto buffer = fromBytes<uint32_t>(downloadBuffer(ctx, values));
    const auto texels = fromBytes<uint32_t>(downloadImage(ctx, image, vk::ImageLayout::eGeneral));
    REQUIRE(buffer.size() == size_t(width) * height);
    REQUIRE(texels.size() == size_t(width) * height * 4);
    size_t wrong = 0;
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            const uint32_t v = expectedFill(x, y, seed);
            const size_t i = size_t(y) * width + x;
            bool ok = buffer[i] == v;
            for (uint32_t c = 0; c < 4; ++c) ok = ok && texels[4 * i + c] == v + c;
            if (!ok && wrong++ < 5) UNSCOPED_INFO("texel " << x << "," << y << ": " << buffer[i]);
        }
    }
    CHECK(wrong == 0);
}
