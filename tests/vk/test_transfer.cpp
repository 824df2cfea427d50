#include <cmath>
#include <cstring>
#include <vector>

#include <catch2/catch.hpp>

#include "vk_test_context.hpp"
#include "weave/vk/memory.hpp"
#include "weave/vk/transfer.hpp"

using namespace weave::vulkan;
using Catch::Matchers::Contains;

TEST_CASE_METHOD(weave::vulkan::testing::ValidatedContext,
                 "An RGBA32F image survives upload and download bit for bit") {
    // Copies never convert a 32-bit float format, so every bit comes back, including
    // -0, denormals, infinities and the layer order; 37x19 has rows of no round size.
    const uint32_t width = 37, height = 19, layers = 3;
    std::vector<float> texels(size_t(width) * height * layers * 4);
    for (size_t i = 0; i < texels.size(); ++i) texels[i] = static_cast<float>(i) * 0.25f - 1000.0f;
    texels[0] = -0.0f;
    texels[1] = std::numeric_limits<float>::denorm_min();
    texels[2] = std::numeric_limits<float>::infinity();
    texels[3] = 1e30f;

    Image image = createImage(ctx,
                              {.format = vk::Format::eR32G32B32A32Sfloat,
                               .extent = {width, height},
                               .layers = layers,
                               .usage = vk::ImageUsageFlagBits::eTransferDst |
                                        vk::ImageUsageFlagBits::eTransferSrc |
                                        vk::ImageUsageFlagBits::eSampled},
                              "round trip image");
    uploadImage(ctx, image, std::as_bytes(std::span(texels)),
                vk::ImageLayout::eShaderReadOnlyOptimal);
    const auto back = downloadImage(ctx, image, vk::ImageLayout::eShaderReadOnlyOptimal);
    REQUIRE(back.size() == texels.size() * sizeof(float));
    CHECK(std::memcmp(back.data(), texels.data(), back.size()) == 0);
}

TEST_CASE_METHOD(weave::vulkan::testing::ValidatedContext,
                 "A device-local buffer round-trips through staging") {
    // uploadBuffer/downloadBuffer copy through staging buffers for unmapped memory; the
    // offset write must land exactly there and leave the rest as first uploaded.
    std::vector<uint32_t> values(1000);
    for (uint32_t i = 0; i < values.size(); ++i) values[i] = i * 2654435761u;
    Buffer buffer =
        createBuffer(ctx, values.size() * sizeof(uint32_t),
                     vk::BufferUsageFlagBits::eTransferDst | vk::BufferUsageFlagBits::eTransferSrc,
                     MemoryUse::DeviceLocal, "device buffer");
    CHECK(buffer.mapped == nullptr);
    uploadBuffer(ctx, buffer, std::as_bytes(std::span(values)));
    const uint32_t patch[] = {7, 8, 9};
    uploadBuffer(ctx, buffer, std::as_bytes(std::span(patch)), 10 * sizeof(uint32_t));
    std::copy(std::begin(patch), std::end(patch), values.begin() + 10);
    CHECK(fromBytes<uint32_t>(downloadBuffer(ctx, buffer)) == values);
}

TEST_CASE_METHOD(weave::vulkan::testing::ValidatedContext,
                 "Resources beyond the device's limits or the data's size are clear errors") {
    // Checked before any Vulkan call, so the validation log stays empty.
    const uint32_t tooWide = ctx.info().limits.maxImageDimension2D + 1;
    CHECK_THROWS_WITH(createImage(ctx,
                                  {.format = vk::Format::eR8G8B8A8Unorm,
                                   .extent = {tooWide, 1},
                                   .usage = vk::ImageUsageFlagBits::eSampled},
                                  "too wide"),
                      Contains("maxImageDimension2D"));
    CHECK_THROWS_AS(
        createBuffer(ctx, 0, vk::BufferUsageFlagBits::eStorageBuffer, MemoryUse::Upload, "empty"),
        VulkanError);

    Image image = createImage(ctx,
                              {.format = vk::Format::eR8G8B8A8Unorm,
                               .extent = {4, 4},
                               .usage = vk::ImageUsageFlagBits::eTransferDst},
                              "small");
    const std::vector<std::byte> tooFew(15);
    CHECK_THROWS_WITH(uploadImage(ctx, image, tooFew, vk::ImageLayout::eTransferDstOptimal),
                      Contains("15 bytes") && Contains("64"));
}
