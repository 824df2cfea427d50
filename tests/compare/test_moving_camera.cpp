// compare's moving camera (moving_camera.hpp): camera paths, the per-frame rows of a run on
// fence along a yaw and a truck, the cut, and its refusals. Under the validation layer.
#include <cmath>
#include <map>
#include <string>

#include <catch2/catch.hpp>
#include <glm/glm.hpp>

#include "../vk/vk_test_context.hpp"
#include "weave/compare/moving_camera.hpp"
#include "weave/compare/sweep.hpp"

using namespace weave;

TEST_CASE("camera paths parse, print, and move the camera as they say") {
    const compare::CameraPath yaw = compare::CameraPath::parse("yaw:0.5");
    CHECK(yaw.kind == compare::CameraPath::Kind::Yaw);
    CHECK(yaw.perFrame == 0.5);
    CHECK(yaw.toString() == "yaw:0.5");
    scene::Camera base;
    base.type = scene::CameraType::perspective;
    base.eye = {0, 1, 0};
    base.target = {0, 1, -2};
    // 90 degrees of yaw about +y turn -z into -x (right-handed), the eye stays.
    const scene::Camera turned = yaw.at(base, 180.0);
    CHECK(turned.eye == base.eye);
    CHECK(turned.target.x == Approx(-2.0));
    CHECK(turned.target.z == Approx(0.0).margin(1e-12));
    // A truck moves both along the camera's right (+x when looking down -z).
    const scene::Camera trucked = compare::CameraPath::parse("truck:0.25").at(base, 4.0);
    CHECK(trucked.eye.x == Approx(1.0));
    CHECK(trucked.target.x == Approx(1.0));
    CHECK(trucked.target.z == Approx(-2.0));
    for (const char* bad : {"orbit:1", "yaw", "yaw:", "yaw:x", "yaw:1x", "truck:nan", "truck:inf"})
        CHECK_THROWS_WITH(compare::CameraPath::parse(bad), Catch::Contains(bad));
}

TEST_CASE_METHOD(vulkan::testing::ValidatedContext,
                 "a camera path: per-frame rows, the history helps, the cut starts it again",
                 "[moving-camera]") {
    compare::MovingCameraRequest request;
    request.scene = "fence";
    request.width = request.height = 64;
    request.table = "il-4x4-4";
    request.variation = temporal::Variation::Offset;
    request.path = compare::CameraPath::parse("yaw:1"); // 1.4 px a frame at the centre
    request.frames = 8;
    request.cutAt = 6;
    request.referenceSpp = 128;
    const std::vector<compare::MovingCameraRow> rows = compare::runMovingCamera(ctx, request);
    REQUIRE(rows.size() == 3u * 8u);
    std::map<std::string, std::vector<double>> rmse;
    for (const compare::MovingCameraRow& row : rows) {
        INFO(row.frame << " " << row.temporal << " rmse " << row.rmse << " lowpass "
                       << row.lowpassRmse << " offscreen " << row.counts.offScreen
                       << " disoccluded " << row.counts.disoccluded << " clamped "
                       << row.counts.clamped);
        CHECK(std::isfinite(row.rmse));
        CHECK(row.rmse > 0.0);
        rmse[row.temporal].push_back(row.rmse);
    }
    // Frame 0 and the cut's frame have no history: the frame itself.
    for (const int f : {0, 6}) {
        CHECK(rmse["reproject"][std::size_t(f)] ==
              Approx(rmse["none"][std::size_t(f)]).epsilon(1e-6));
        CHECK(rmse["reproject-clamp"][std::size_t(f)] ==
              Approx(rmse["none"][std::size_t(f)]).epsilon(1e-6));
    }
    // Five frames of history before the cut: both histories are better than the frame alone
    // (the offset's patterns differ per frame, and the camera moves them over the scene).
    CHECK(rmse["reproject"][5] < rmse["none"][5]);
    CHECK(rmse["reproject-clamp"][5] < rmse["none"][5]);
    // The yaw moves every pixel: something was clamped and the left or right edge came in.
    CHECK(rows[3 * 5 + 1].counts.clamped > 0u);
    CHECK(rows[3 * 5 + 1].counts.offScreen > 0u);
}

TEST_CASE_METHOD(vulkan::testing::ValidatedContext, "a moving camera refuses what it cannot do",
                 "[moving-camera]") {
    compare::MovingCameraRequest request;
    request.width = request.height = 16;
    request.frames = 2;
    request.referenceSpp = 128;
    request.path = compare::CameraPath::parse("yaw:1");
    auto refused = [&](compare::MovingCameraRequest r, const std::string& message) {
        INFO(message);
        CHECK_THROWS_WITH(compare::runMovingCamera(ctx, r), Catch::Contains(message));
    };
    compare::MovingCameraRequest r = request;
    r.scene = "zoneplate";
    refused(r, "pixel camera");
    r = request;
    r.scene = "wheel";
    refused(r, "moving");
    r = request;
    r.frames = 0;
    refused(r, "frames 0");
    r = request;
    r.cutAt = 2;
    refused(r, "cut at frame 2");
    r = request;
    r.referenceSpp = 100;
    refused(r, "reference spp 100");
    r = request;
    r.alpha = 0.0f;
    refused(r, "alpha");
    r = request;
    r.table = "accum-1x1-4";
    r.variation = temporal::Variation::Offset;
    refused(r, "variation offset");
}
