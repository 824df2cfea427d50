// RenderSession::setCamera / setShutter (session.hpp) keep the session's pipelines, tables and
// images and rewrite only what depends on the view: each frame after a change must be, bit for
// bit, the frame of a fresh session made with that camera or shutter from the start, in every
// backend that derives something from the view (mask, grids, multipass, ssaa, msaa, soft
// shadows, volumes, skinned glTF posed per grid, textured glTF).
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "../vk/vk_test_context.hpp"
#include "skip.hpp"
#include "weave/render/session.hpp"
#include "weave/scene/gltf_loader.hpp"
#include "weave/scene/scene_loader.hpp"

using weave::vulkan::testing::ValidatedContext;
namespace render = weave::render;
namespace scene = weave::scene;

namespace {

constexpr int kWidth = 64;
constexpr int kHeight = 48;

// One change of the view: a camera, a shutter, or both.
struct ViewStep {
    std::optional<scene::Camera> camera;
    std::optional<scene::Shutter> shutter;
};

render::RenderRequest request(const std::string& table, const std::string& backend = "") {
    render::RenderRequest r;
    r.settings.width = kWidth;
    r.settings.height = kHeight;
    r.table = render::requestTable(table);
    r.backendName = backend;
    return r;
}

bool sameImage(const weave::io::Image& a, const weave::io::Image& b) {
    return a.width() == b.width() && a.height() == b.height() &&
           std::memcmp(a.data(), b.data(), a.pixelCount() * sizeof(weave::io::Rgba)) == 0;
}

// The camera moved sideways and up by a tenth of its distance to the target, and turned to
// keep looking at it: every vertex moves on screen, and the camera-relative origin moves.
scene::Camera moved(scene::Camera camera, double step) {
    const double distance = glm::length(camera.eye - camera.target);
    camera.eye += glm::dvec3(0.1 * step * distance, 0.05 * step * distance, 0.0);
    return camera;
}

// Runs `steps` on one session and checks each frame against a fresh session for the scene
// with the same camera and shutter; each step must change the image (else the comparison
// could not tell an update from no update).
void requireFreshFrames(const weave::vulkan::Context& ctx, const render::RenderRequest& request,
                        const scene::Scene& start, const std::vector<ViewStep>& steps) {
    render::RenderSession session(ctx, request, start);
    weave::io::Image previous = session.renderFrame().image;
    scene::Scene expected = start;
    for (std::size_t i = 0; i < steps.size(); ++i) {
        INFO(start.name << " " << session.plan().pattern << " "
                        << render::toString(session.plan().backend) << ", step " << i);
        if (steps[i].camera) {
            session.setCamera(*steps[i].camera);
            expected.camera = *steps[i].camera;
        }
        if (steps[i].shutter) {
            session.setShutter(*steps[i].shutter);
            expected.shutter = *steps[i].shutter;
        }
        const weave::io::Image updated = session.renderFrame().image;
        render::RenderSession fresh(ctx, request, expected);
        CHECK(sameImage(updated, fresh.renderFrame().image));
        CHECK_FALSE(sameImage(updated, previous));
        previous = updated;
    }
}

std::vector<ViewStep> cameraSteps(const scene::Scene& s) {
    return {{moved(s.camera, 1.0), {}}, {moved(s.camera, -1.0), {}}, {s.camera, {}}};
}

scene::Scene builtin(const std::string& name) {
    return scene::loadScene(name, kWidth, kHeight);
}

std::string sharedData(const std::string& path) {
    return std::string(WEAVE_SHARED_DATA_DIR) + "/" + path;
}

} // namespace

TEST_CASE_METHOD(ValidatedContext, "session: after setCamera the fence is a fresh session's, "
                                   "in mask and in the forward backends") {
    const scene::Scene fence = builtin("fence");
    REQUIRE(fence.camera.type == scene::CameraType::perspective);
    // mask reads the matrices when it records; the forward backends bake layer transforms.
    requireFreshFrames(ctx, request("il-4x4-4"), fence, cameraSteps(fence));
    requireFreshFrames(ctx, request("il-4x4-4", "grids"), fence, cameraSteps(fence));
    requireFreshFrames(ctx, request("il-2x2-4", "multipass"), fence, cameraSteps(fence));
    render::RenderRequest supersampled = request("", "ssaa");
    requireFreshFrames(ctx, supersampled, fence, cameraSteps(fence));
    requireFreshFrames(ctx, request("", "msaa"), fence, cameraSteps(fence));
}

TEST_CASE_METHOD(ValidatedContext, "session: after setShutter the spinning wheel is a fresh "
                                   "session's (grids, xyt table)") {
    scene::Scene wheel = builtin("wheel");
    REQUIRE(wheel.features().hasMotion);
    // Each shutter poses the wheel differently in every grid: new moving-layer transforms.
    const double length = wheel.shutter.close - wheel.shutter.open;
    const std::vector<ViewStep> steps = {{{}, scene::Shutter{0.25, 0.25 + length}},
                                         {{}, scene::Shutter{0.6, 0.6 + 0.5 * length}},
                                         {{}, wheel.shutter}};
    requireFreshFrames(ctx, request("il-4x4-16-xyt", "grids"), wheel, steps);
    requireFreshFrames(ctx, request("il-4x4-4-xyt", "multipass"), wheel, steps);
}

TEST_CASE_METHOD(ValidatedContext, "session: a textured glTF after setCamera is a fresh "
                                   "session's (FlightHelmet)") {
    const std::string file = sharedData("gltf/FlightHelmet_bevy512/FlightHelmet.gltf");
    if (!std::filesystem::exists(file)) {
        WEAVE_SKIP(file << " is absent");
    }
    const scene::Scene helmet = scene::loadScene(file, kWidth, kHeight);
    requireFreshFrames(ctx, request("il-4x4-4"), helmet, cameraSteps(helmet));
    requireFreshFrames(ctx, request("il-4x4-4", "grids"), helmet, cameraSteps(helmet));
}

TEST_CASE_METHOD(ValidatedContext, "session: the running Fox after setShutter and setCamera is a "
                                   "fresh session's (skinned, posed per grid)") {
    const std::string file = sharedData("gltf/Fox/Fox.glb");
    if (!std::filesystem::exists(file)) {
        WEAVE_SKIP(file << " is absent");
    }
    scene::Scene fox = scene::loadGltfScene(file, kWidth, kHeight);
    fox.rigs[0].active = 2; // "Run", the fastest
    fox.shutter = {0.5, 0.55};
    // The clock of the demo: the shutter moves on, then the camera too.
    const std::vector<ViewStep> steps = {{{}, scene::Shutter{0.6, 0.65}},
                                         {moved(fox.camera, 1.0), scene::Shutter{0.7, 0.75}},
                                         {fox.camera, fox.shutter}};
    requireFreshFrames(ctx, request("il-4x4-16-xyt", "grids"), fox, steps);
    requireFreshFrames(ctx, request("il-4x4-4-xyt", "multipass"), fox, steps);
}

TEST_CASE_METHOD(ValidatedContext, "session: soft shadows and a volume after setCamera are a "
                                   "fresh session's") {
    // The shadow frusta's fragment-to-world transforms follow the grids' layer transforms.
    const scene::Scene shadows = builtin("soft-shadows");
    requireFreshFrames(ctx, request("il-4x4-4-xyl"), shadows, cameraSteps(shadows));
    // The volume's frame uniform, plane spacing and scissors follow the camera.
    const scene::Scene volume = builtin("marschner-lobb");
    requireFreshFrames(ctx, request("il-4x4-1-xys"), volume, cameraSteps(volume));
}

TEST_CASE_METHOD(ValidatedContext, "session: a camera whose vertices do not fit a float is "
                                   "refused and the session keeps its view") {
    const scene::Scene fence = builtin("fence");
    render::RenderSession session(ctx, request("il-4x4-4"), fence);
    const weave::io::Image before = session.renderFrame().image;
    scene::Camera far = fence.camera;
    far.eye = glm::dvec3(0.0, 0.0, 1e39); // camera-relative positions pass FLT_MAX
    far.target = glm::dvec3(0.0);
    CHECK_THROWS_AS(session.setCamera(far), scene::SceneError);
    CHECK(session.scene().camera.eye == fence.camera.eye);
    CHECK(sameImage(before, session.renderFrame().image));
}
