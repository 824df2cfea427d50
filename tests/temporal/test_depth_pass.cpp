// render::DepthPass against the depth the test computes itself: checker-horizon's ground is
// the plane y = 0, so each pixel centre's ray meets it at a point whose projected depth is
// known in closed form; above the horizon the pass keeps its clear, 1. Also after a new
// camera (updateView). Under the validation layer.
#include <cmath>

#include "../render/render_test_util.hpp"
#include "weave/render/depth_pass.hpp"
#include "weave/render/session.hpp"
#include "weave/scene/scene_loader.hpp"
#include "weave/vk/commands.hpp"
#include "weave/vk/transfer.hpp"

using namespace weave;
using weave::render::testing::ValidatedContext;

namespace {

// The worst difference between the pass's depth and the ground's; `ground` counts the pixels
// whose ray meets the ground within 200 units, `sky` those above the horizon (depth must be 1).
double worstDepthError(const vulkan::Context& ctx, const render::RenderSession& session,
                       const render::DepthPass& pass, int& ground, int& sky) {
    vulkan::submitAndWait(ctx, "test depth pass",
                          [&](const vk::raii::CommandBuffer& cmd) { pass.record(cmd); });
    const std::vector<float> depth = vulkan::fromBytes<float>(
        vulkan::downloadImage(ctx, pass.depth(), vk::ImageLayout::eDepthAttachmentOptimal));
    const scene::CameraMatrices& m = session.gpuScene().matrices;
    const glm::dmat4 inverse = glm::inverse(m.viewProj);
    auto unproject = [&](glm::dvec2 ndc, double z) {
        const glm::dvec4 p = inverse * glm::dvec4(ndc, z, 1.0);
        return glm::dvec3(p) / p.w;
    };
    double worst = 0.0;
    ground = sky = 0;
    for (int y = 0; y < m.height; ++y)
        for (int x = 0; x < m.width; ++x) {
            const glm::dvec2 ndc =
                (glm::dvec2(x, y) + 0.5) / glm::dvec2(m.width, m.height) * 2.0 - 1.0;
            const glm::dvec3 near = unproject(ndc, 0.0), far = unproject(ndc, 1.0);
            const glm::dvec3 dir = far - near;
            const double planeY = -m.origin.y; // world y = 0, camera-relative
            const double t = (planeY - near.y) / dir.y;
            const float got = depth[std::size_t(y) * std::size_t(m.width) + std::size_t(x)];
            if (dir.y >= 0.0) { // looking up: only the sky
                ++sky;
                worst = std::max(worst, std::abs(double(got) - 1.0));
                continue;
            }
            const glm::dvec3 hit = near + t * dir;
            if (glm::length(hit) > 200.0) continue; // near the horizon: depth flattens out
            const glm::dvec4 clip = m.viewProj * glm::dvec4(hit, 1.0);
            worst = std::max(worst, std::abs(double(got) - clip.z / clip.w));
            ++ground;
        }
    return worst;
}

} // namespace

TEST_CASE_METHOD(ValidatedContext, "the depth pass writes the ground's depth at pixel centres",
                 "[temporal][gpu][depth]") {
    const int W = 48, H = 32;
    render::RenderRequest request;
    request.settings.width = W;
    request.settings.height = H;
    request.backendName = "mask";
    request.table = render::requestTable("il-4x4-4");
    scene::Scene scene = scene::loadScene("checker-horizon", W, H);
    scene.camera.target = scene.camera.eye + glm::dvec3(0.0, 0.1, -1.0); // the horizon in view
    render::RenderSession session(ctx, request, scene);
    render::DepthPass pass(ctx, session);
    int ground = 0, sky = 0;
    CHECK(worstDepthError(ctx, session, pass, ground, sky) < 2e-6);
    CHECK(ground > W * H / 4);
    CHECK(sky > W * H / 8);
    // A new camera, higher and looking down: updateView follows it.
    scene::Camera camera = scene.camera;
    camera.eye.y = 3.0;
    camera.target = camera.eye + glm::dvec3(0.3, -0.5, -1.0);
    session.setCamera(camera);
    pass.updateView();
    CHECK(worstDepthError(ctx, session, pass, ground, sky) < 2e-6);
    CHECK(ground > W * H / 2);
}
