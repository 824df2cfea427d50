// render::GpuReprojection on frames whose answer the test knows: hand-made frames, depths and
// pixel cameras (world (x, y) at screen (x, y) minus the camera's pan), so that a pan by whole
// pixels must carry every surviving pixel's history exactly, new pixels start from their frame,
// a changed depth rejects, and the clamp bounds the history. Under the validation layer.
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "../render/render_test_util.hpp"
#include "temporal_test_util.hpp"
#include "weave/render/frame.hpp"
#include "weave/render/gpu_reprojection.hpp"
#include "weave/temporal/history.hpp"
#include "weave/vk/barriers.hpp"
#include "weave/vk/commands.hpp"

using namespace weave;
using weave::render::testing::ValidatedContext;

namespace {

constexpr double kDepthRange = 1000.0; // world z = depth x 1000 under the pixel camera below

// A pixel camera panned by `pan` pixels: screen (x, y) sees world (x + pan.x, y + pan.y).
scene::CameraMatrices pannedCamera(int width, int height, glm::dvec2 pan) {
    scene::CameraMatrices m;
    m.width = width;
    m.height = height;
    m.proj = glm::dmat4(1.0);
    m.proj[0][0] = 2.0 / width;
    m.proj[3][0] = -1.0;
    m.proj[1][1] = 2.0 / height;
    m.proj[3][1] = -1.0;
    m.proj[2][2] = 1.0 / kDepthRange;
    m.view = glm::translate(glm::dmat4(1.0), glm::dvec3(-pan, 0.0));
    m.viewProj = m.proj * m.view;
    return m;
}

struct Inputs {
    vulkan::Image frame, depth;
};

// The frame and its depth (D32, left in DEPTH_ATTACHMENT_OPTIMAL as after a depth pass).
Inputs upload(const vulkan::Context& ctx, const io::Image& frame,
              const std::function<float(int, int)>& depth) {
    const vk::Extent2D extent{std::uint32_t(frame.width()), std::uint32_t(frame.height())};
    Inputs in{vulkan::createImage(ctx,
                                  {.format = vk::Format::eR32G32B32A32Sfloat,
                                   .extent = extent,
                                   .usage = vk::ImageUsageFlagBits::eStorage |
                                            vk::ImageUsageFlagBits::eTransferDst},
                                  "test reprojection frame"),
              vulkan::createImage(ctx,
                                  {.format = vk::Format::eD32Sfloat,
                                   .extent = extent,
                                   .usage = vk::ImageUsageFlagBits::eSampled |
                                            vk::ImageUsageFlagBits::eTransferDst |
                                            vk::ImageUsageFlagBits::eDepthStencilAttachment},
                                  "test reprojection depth")};
    vulkan::uploadImage(ctx, in.frame, std::as_bytes(std::span(frame.data(), frame.pixelCount())),
                        vk::ImageLayout::eGeneral);
    std::vector<float> depths;
    for (int y = 0; y < frame.height(); ++y)
        for (int x = 0; x < frame.width(); ++x) depths.push_back(depth(x, y));
    vulkan::uploadImage(ctx, in.depth, std::as_bytes(std::span(depths)),
                        vk::ImageLayout::eDepthAttachmentOptimal);
    return in;
}

float flatDepth(int, int) {
    return 0.5f;
}

// One frame through the pass.
io::Image step(const vulkan::Context& ctx, render::GpuReprojection& pass, const io::Image& frame,
               const scene::CameraMatrices& camera,
               const std::function<float(int, int)>& depth = flatDepth) {
    const Inputs in = upload(ctx, frame, depth);
    vulkan::submitAndWait(ctx, "test reprojection", [&](const vk::raii::CommandBuffer& cmd) {
        pass.record(cmd, in.frame, vk::ImageLayout::eGeneral, in.depth, camera);
    });
    return pass.downloadOutput();
}

io::Image constantFrame(int width, int height, float value) {
    io::Image image(width, height);
    for (std::size_t i = 0; i < image.pixelCount(); ++i)
        image.data()[i] = {value, value, value, 1.0f};
    return image;
}

// The ema rule of temporal.hpp for one value sequence.
struct Ema {
    float alpha, h = 0.0f, n = 0.0f;
    void add(float x) {
        n = std::min(n + 1.0f, std::ceil(1.0f / alpha));
        const float w = std::max(alpha, 1.0f / n);
        h = n == 1.0f ? x : h + w * (x - h);
    }
};

} // namespace

TEST_CASE_METHOD(ValidatedContext, "a still camera: the reprojected history is the ema",
                 "[temporal][gpu][reprojection]") {
    // Every pixel finds its own history where it was: the pass is temporal's ema (its
    // compensated sum against this plain one: fp32 rounding). 37x29: partial workgroups.
    const int W = 37, H = 29;
    render::GpuReprojection pass(ctx, {.alpha = 0.25f, .clampHistory = false});
    temporal::TemporalHistory cpu({temporal::TemporalMode::Ema, 16, 0.25f});
    const scene::CameraMatrices camera = pannedCamera(W, H, {0, 0});
    for (int f = 0; f < 9; ++f) {
        const io::Image frame = temporal::testing::noiseFrame(W, H, std::uint64_t(f));
        const io::Image out = step(ctx, pass, frame, camera);
        const auto diff = render::testing::compareImages(out, cpu.accumulate(frame), 1e-5, 1e-5,
                                                         "reproject_still_" + std::to_string(f));
        INFO("frame " << f << ": " << diff.describe());
        REQUIRE(diff.ok());
        CHECK(pass.counts().offScreen == 0);
        CHECK(pass.counts().disoccluded == 0);
    }
    CHECK(pass.frames() == 9);
}

TEST_CASE_METHOD(ValidatedContext,
                 "a pan by whole pixels carries each surface's history: a still ema, shifted",
                 "[temporal][gpu][reprojection]") {
    // Frame f looks at world (x + 2f, y + f). A world point keeps its history while it stays
    // on screen (the ema of its own values since it came in, as a still camera would give
    // it); the pixels entering at the right and bottom edges start from their frame.
    const int W = 40, H = 24, frames = 6;
    auto world = [](int f, int wx, int wy) { // a value per world point and frame
        return temporal::testing::hashUnit(std::uint64_t(f), std::uint64_t(wy * 1000 + wx), 0);
    };
    render::GpuReprojection pass(ctx, {.alpha = 0.2f, .clampHistory = false});
    for (int f = 0; f < frames; ++f) {
        io::Image frame(W, H);
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                const float v = world(f, x + 2 * f, y + f);
                frame.at(x, y) = {v, 1.0f - v, 0.5f, 1.0f};
            }
        const io::Image out = step(ctx, pass, frame, pannedCamera(W, H, {2.0 * f, 1.0 * f}));
        double worst = 0.0;
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                const int wx = x + 2 * f, wy = y + f;
                // The frames since the point came in: it was on screen at frame g when
                // 0 <= wx - 2g < W and 0 <= wy - g < H; the pan only moves it left and up.
                int first = f;
                while (first > 0 && wx - 2 * (first - 1) < W && wy - (first - 1) < H) --first;
                Ema ema{0.2f};
                for (int g = first; g <= f; ++g) ema.add(world(g, wx, wy));
                worst = std::max(worst, double(std::abs(out.at(x, y).r - ema.h)));
                worst = std::max(worst, double(std::abs(out.at(x, y).g - (1.0f - ema.h))));
            }
        INFO("frame " << f);
        CHECK(worst < 2e-5);
        // Off the previous frame: the 2 right columns and the bottom row.
        CHECK(pass.counts().offScreen == (f == 0 ? 0u : std::uint32_t(W * H - (W - 2) * (H - 1))));
        CHECK(pass.counts().disoccluded == 0);
    }
}

TEST_CASE_METHOD(ValidatedContext, "a surface the previous frame did not see starts again",
                 "[temporal][gpu][reprojection]") {
    // Frame 1 has a block 400 units nearer (depth 0.1 against 0.5 of 1000): its pixels saw
    // another surface before (0.4 x 1000 apart, far beyond 5 % of the distance), so they are
    // this frame alone; the rest is the ema of 0.2 and 0.8, n = 2: 0.5.
    const int W = 24, H = 16;
    render::GpuReprojection pass(ctx, {.alpha = 0.1f, .clampHistory = false});
    const scene::CameraMatrices camera = pannedCamera(W, H, {0, 0});
    auto block = [](int x, int y) { return x >= 4 && x < 12 && y >= 2 && y < 7; };
    (void)step(ctx, pass, constantFrame(W, H, 0.2f), camera);
    const io::Image out = step(ctx, pass, constantFrame(W, H, 0.8f), camera,
                               [&](int x, int y) { return block(x, y) ? 0.1f : 0.5f; });
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            INFO(x << ", " << y);
            REQUIRE(out.at(x, y).r == Approx(block(x, y) ? 0.8f : 0.5f).epsilon(1e-6));
        }
    CHECK(pass.counts().disoccluded == 8u * 5u);
}

TEST_CASE_METHOD(ValidatedContext, "the clamp bounds the history by this frame's neighbourhood",
                 "[temporal][gpu][reprojection]") {
    // 0.2 then 0.8 everywhere: clamped to [0.8, 0.8] the history is 0.8 and so is the blend;
    // unclamped the ema of the two, 0.5. A reset (a camera cut) forgets the history.
    const int W = 16, H = 16;
    const scene::CameraMatrices camera = pannedCamera(W, H, {0, 0});
    for (const bool clampHistory : {true, false}) {
        render::GpuReprojection pass(ctx, {.alpha = 0.1f, .clampHistory = clampHistory});
        (void)step(ctx, pass, constantFrame(W, H, 0.2f), camera);
        const io::Image out = step(ctx, pass, constantFrame(W, H, 0.8f), camera);
        CHECK(out.at(5, 7).r == Approx(clampHistory ? 0.8f : 0.5f).epsilon(1e-6));
        CHECK(pass.counts().clamped == (clampHistory ? std::uint32_t(W * H) : 0u));
        pass.reset();
        const io::Image cut = step(ctx, pass, constantFrame(W, H, 0.3f), camera);
        CHECK(cut.at(5, 7).r == 0.3f);
        CHECK(pass.frames() == 1);
    }
}

TEST_CASE_METHOD(ValidatedContext, "non-finite pixels stay out of the reprojected history",
                 "[temporal][gpu][reprojection]") {
    const int W = 19, H = 13;
    render::GpuReprojection pass(ctx, {.alpha = 0.5f, .clampHistory = true});
    const scene::CameraMatrices camera = pannedCamera(W, H, {0, 0});
    for (int f = 0; f < 6; ++f) {
        const io::Image out =
            step(ctx, pass, temporal::testing::noiseFrame(W, H, std::uint64_t(f), 0.0f, 1.0f, true),
                 camera);
        for (std::size_t i = 0; i < out.pixelCount(); ++i) {
            const io::Rgba& c = out.data()[i];
            REQUIRE((std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b)));
            REQUIRE(std::abs(c.r) <= 1e36f);
        }
        CHECK(pass.counts().nonFinite > 0);
    }
}

TEST_CASE_METHOD(ValidatedContext, "bad reprojection options and inputs are clear errors",
                 "[temporal][gpu][reprojection]") {
    CHECK_THROWS_WITH(render::GpuReprojection(ctx, {.alpha = 0.0f}), Catch::Contains("alpha"));
    CHECK_THROWS_WITH(render::GpuReprojection(ctx, {.alpha = 1.5f}), Catch::Contains("alpha"));
    CHECK_THROWS_WITH(render::GpuReprojection(ctx, {.positionTolerance = -1.0f}),
                      Catch::Contains("tolerance"));
    render::GpuReprojection pass(ctx, {});
    const Inputs in = upload(ctx, constantFrame(8, 8, 0.5f), flatDepth);
    vulkan::submitAndWait(
        ctx, "test reprojection wrong camera", [&](const vk::raii::CommandBuffer& cmd) {
            CHECK_THROWS_WITH(pass.record(cmd, in.frame, vk::ImageLayout::eGeneral, in.depth,
                                          pannedCamera(9, 8, {0, 0})),
                              Catch::Contains("9x8"));
        });
    CHECK_THROWS_WITH(pass.downloadOutput(), Catch::Contains("no frame"));
}
