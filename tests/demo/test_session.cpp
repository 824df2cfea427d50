// RenderSession (engine/render/include/weave/render/session.hpp), the persistent renderer
// under weave-demo's panes, on the device at hand under the validation layer.
#include <cstring>
#include <string>

#include <catch2/catch.hpp>

#include "../vk/vk_test_context.hpp"
#include "weave/render/renderer.hpp"
#include "weave/render/session.hpp"

using weave::vulkan::testing::ValidatedContext;
namespace render = weave::render;

namespace {

render::RenderRequest fenceRequest() {
    render::RenderRequest request;
    request.scene = "fence";
    request.settings.width = 64;
    request.settings.height = 48;
    request.table = render::requestTable("il-4x4-4");
    return request;
}

bool sameImage(const weave::io::Image& a, const weave::io::Image& b) {
    return a.width() == b.width() && a.height() == b.height() &&
           std::memcmp(a.data(), b.data(), a.pixelCount() * sizeof(weave::io::Rgba)) == 0;
}

} // namespace

TEST_CASE_METHOD(ValidatedContext,
                 "session: a frame is the image renderScene makes for the request") {
    render::RenderRequest request = fenceRequest();
    render::RenderSession session(ctx, request);
    CHECK(session.plan().pattern == "il-4x4-4");
    CHECK(session.plan().width == 64);
    const render::FrameResult frame = session.renderFrame();
    request.context = weave::vulkan::testing::validatedOptions();
    const render::RenderReport report = render::renderScene(request);
    CHECK(report.validationMessages == 0);
    // Same device, same plan, same GPU work: bit for bit.
    CHECK(sameImage(frame.image, report.frame.image));
    CHECK(sameImage(frame.image, session.renderFrame().image)); // and frame after frame
}

TEST_CASE_METHOD(ValidatedContext,
                 "session: setCamera moves the view, and the home camera restores it") {
    render::RenderSession session(ctx, fenceRequest());
    const weave::scene::Camera home = session.scene().camera;
    const weave::io::Image before = session.renderFrame().image;

    weave::scene::Camera turned = home;
    turned.eye += glm::dvec3(0.3, 0.0, 0.0);
    session.setCamera(turned);
    CHECK(session.scene().camera.eye.x == Approx(home.eye.x + 0.3));
    CHECK_FALSE(sameImage(before, session.renderFrame().image));

    session.setCamera(home);
    CHECK(sameImage(before, session.renderFrame().image)); // the camera is all that changed

    // Another camera type would need another plan: refused, the session left as it was.
    weave::scene::Camera pixel;
    pixel.type = weave::scene::CameraType::pixel;
    CHECK_THROWS_AS(session.setCamera(pixel), render::RenderError);
    CHECK(sameImage(before, session.renderFrame().image));
}

TEST_CASE_METHOD(ValidatedContext,
                 "session: an output kept on the GPU reaches the recorder, not the host") {
    // Every backend ends in its OutputReadback, which the session routes: mask (general
    // layout), msaa (transfer-dst after vkCmdResolveImage), grids.
    for (const char* backend : {"mask", "msaa", "grids"}) {
        INFO(backend);
        render::RenderRequest request = fenceRequest();
        request.backendName = backend;
        if (std::string(backend) == "msaa") request.table = {}; // the driver's own 4x pattern
        render::RenderSession session(ctx, request);
        const weave::io::Image onHost = session.renderFrame().image;
        REQUIRE(onHost.width() == 64);
        CHECK_THROWS_AS(render::RenderSession(ctx, request).downloadOutput(), render::RenderError);

        int recorded = 0;
        session.setOutput(false, [&](const vk::raii::CommandBuffer&,
                                     const weave::vulkan::Image& out, vk::ImageLayout layout) {
            ++recorded;
            CHECK(out.extent.width == 64);
            CHECK(layout != vk::ImageLayout::eUndefined);
        });
        const render::FrameResult kept = session.renderFrame();
        CHECK(kept.image.pixelCount() == 0); // nothing came to the host
        CHECK(recorded == 1);
        // The same frame, fetched on demand: bit for bit what the host route gave.
        CHECK(sameImage(session.downloadOutput(), onHost));
        session.setOutput(true, {});
        CHECK(sameImage(session.renderFrame().image, onHost));
        CHECK(recorded == 1);
    }
}
