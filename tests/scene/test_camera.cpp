// Camera matrices: Vulkan conventions, the exact pixel camera, the thin lens, far-away cameras.
#include <cmath>

#include <catch2/catch.hpp>

#include "weave/scene/camera.hpp"
#include "weave/scene/render_geometry.hpp"
#include "weave/scene/shapes.hpp"

using namespace weave::scene;

namespace {

// Framebuffer position of a float camera-relative position through the float matrices, the way
// a vertex shader and the viewport transform compute it.
glm::dvec3 framebufferOf(const glm::mat4& viewProj, glm::vec3 relative, int w, int h) {
    const glm::vec4 clip = viewProj * glm::vec4(relative, 1.0f);
    const glm::dvec3 ndc = glm::dvec3(clip) / double(clip.w);
    return {(ndc.x + 1.0) * 0.5 * w, (ndc.y + 1.0) * 0.5 * h, ndc.z};
}

Camera lookingDownZ() {
    Camera c;
    c.type = CameraType::perspective;
    c.eye = {0, 0, 0};
    c.target = {0, 0, -1};
    c.fovYDegrees = 90.0;
    c.nearPlane = 0.5;
    c.farPlane = 100.0;
    c.focusDistance = 10.0;
    c.aperture = 0.4;
    return c;
}

} // namespace

TEST_CASE("pixel camera maps scene x, y onto framebuffer x, y") {
    const int sizes[][2] = {{1, 1}, {17, 9}, {512, 512}, {1024, 768}};
    for (const auto& size : sizes) {
        const int w = size[0], h = size[1];
        Camera camera; // pixel
        camera.autoDepthRange = false;
        camera.depthNear = -2.0;
        camera.depthFar = 6.0;
        const CameraMatrices m = cameraMatrices(camera, w, h);
        CHECK(m.origin == glm::dvec3(0.0)); // pixel scenes are already camera-relative
        const glm::dvec2 corners[] = {
            {0, 0}, {double(w), 0}, {0, double(h)}, {double(w), double(h)}};
        for (const auto& corner : corners) {
            // The corners of [0,W]x[0,H] are the framebuffer's corners: ndc +-1 exactly in double,
            // and within float rounding of 2/W through the float matrix.
            const glm::dvec3 d = m.toFramebuffer({corner, 0.0});
            CHECK(d.x == Approx(corner.x).margin(1e-12));
            CHECK(d.y == Approx(corner.y).margin(1e-12));
            const glm::dvec3 f = framebufferOf(m.viewProjF(), glm::vec3(corner, 0.0f), w, h);
            CHECK(f.x == Approx(corner.x).margin(1e-6 * w));
            CHECK(f.y == Approx(corner.y).margin(1e-6 * h));
        }
        // A pixel centre lands on itself; depth is linear in z over the range.
        const glm::dvec3 centre = m.toFramebuffer({w * 0.5 + 0.25, h * 0.5 - 0.25, 2.0});
        CHECK(centre.x == Approx(w * 0.5 + 0.25));
        CHECK(centre.y == Approx(h * 0.5 - 0.25));
        CHECK(centre.z == Approx(0.5)); // (2 - (-2)) / (6 - (-2))
        CHECK(m.toFramebuffer({0, 0, -2.0}).z == Approx(0.0).margin(1e-15));
        CHECK(m.toFramebuffer({0, 0, 6.0}).z == Approx(1.0));
    }
}

TEST_CASE("pixel camera depth range is fitted to the scene when automatic") {
    Scene scene;
    addObject(scene, makeQuad({0, 0}, {4, 4}, 3.0));
    addObject(scene, makeQuad({1, 1}, {2, 2}, -1.0));
    scene.materials.push_back(Material{});
    const RenderGeometry g = buildRenderGeometry(scene, 4, 4);
    // One unit of margin either side of z in [-1, 3], so both quads lie strictly inside (0, 1).
    CHECK(g.camera.depthNear == -2.0);
    CHECK(g.camera.depthFar == 4.0);
    CHECK(g.matrices.toFramebuffer({0, 0, -1.0}).z < g.matrices.toFramebuffer({0, 0, 3.0}).z);
}

TEST_CASE("perspective camera follows Vulkan conventions") {
    Camera c = lookingDownZ();
    c.aperture = 0.0;
    const CameraMatrices m = cameraMatrices(c, 200, 100);
    // The target is on the optical axis: the framebuffer centre.
    const glm::dvec3 centre = m.toFramebuffer({0, 0, -10});
    CHECK(centre.x == Approx(100.0));
    CHECK(centre.y == Approx(50.0));
    // World up appears towards smaller framebuffer y (y points down), world right at larger x.
    CHECK(m.toFramebuffer({0, 1, -10}).y < 50.0);
    CHECK(m.toFramebuffer({1, 0, -10}).x > 100.0);
    // 90 degrees vertical fov: at depth 10 the top edge is y = 10 above the axis.
    CHECK(m.toFramebuffer({0, 10, -10}).y == Approx(0.0).margin(1e-9));
    // Aspect 2: the right edge at depth 10 is x = 20.
    CHECK(m.toFramebuffer({20, 0, -10}).x == Approx(200.0));
    // Depth 0 at the near plane, 1 at the far plane.
    CHECK(m.toFramebuffer({0, 0, -0.5}).z == Approx(0.0).margin(1e-12));
    CHECK(m.toFramebuffer({0, 0, -100}).z == Approx(1.0));
    // The view matrix of a perspective camera is a pure rotation (the eye is the origin).
    CHECK(glm::length(glm::dvec3(m.view[3])) == Approx(0.0).margin(1e-15));
}

TEST_CASE("thin lens keeps the focus plane fixed and moves everything else") {
    const Camera c = lookingDownZ();
    const CameraMatrices pinhole = cameraMatrices(c, 64, 64);
    const glm::dvec2 lens[] = {{1, 0}, {0, -1}, {0.6, 0.7}};
    for (const auto& l : lens) {
        const CameraMatrices shifted = cameraMatrices(c, 64, 64, l);
        // A point at the focus distance projects identically through every lens point.
        const glm::dvec3 inFocus(1.5, -2.0, -10.0);
        const glm::dvec3 a = pinhole.toFramebuffer(inFocus), b = shifted.toFramebuffer(inFocus);
        CHECK(b.x == Approx(a.x));
        CHECK(b.y == Approx(a.y));
        // A nearer point moves by aperture/2 * |l| * f (1/z - 1/F) pixels: parallax.
        const glm::dvec3 near(0.0, 0.0, -2.0);
        const double f = 32.0; // (H/2) / tan(45 deg)
        const double expected = 0.2 * glm::length(l) * f * (1.0 / 2.0 - 1.0 / 10.0);
        const glm::dvec3 p = pinhole.toFramebuffer(near), q = shifted.toFramebuffer(near);
        CHECK(glm::length(glm::dvec2(q - p)) == Approx(expected));
    }
}

TEST_CASE("lens samples map into the unit disk") {
    for (int i = 0; i <= 10; ++i)
        for (int j = 0; j <= 10; ++j) {
            const glm::dvec2 d = lensSampleToDisk({i / 10.0, j / 10.0});
            CHECK(glm::length(d) <= 1.0 + 1e-12); // concentric mapping: the square's edge -> circle
        }
    CHECK(lensSampleToDisk({0.5, 0.5}) ==
          glm::dvec2(0.0)); // the square's centre is the lens centre
    CHECK(glm::length(lensSampleToDisk({1.0, 0.5})) == Approx(1.0)); // edge midpoint -> rim
}

TEST_CASE("a camera 1e6 units from the origin keeps float precision") {
    Scene scene;
    scene.camera.type = CameraType::perspective;
    scene.camera.eye = {1e6, 2e6, -1e6};
    scene.camera.target = scene.camera.eye + glm::dvec3(0, 0, -1);
    scene.camera.nearPlane = 0.01;
    scene.camera.farPlane = 100.0;
    scene.materials.push_back(Material{});
    // A millimetre-scale triangle 1 unit in front of the camera: in world floats its vertices
    // would round to 0.0625 (ulp of 1e6 is 0.0625); camera-relative they stay exact.
    const glm::dvec3 e = scene.camera.eye;
    addObject(scene, makeTriangle(e + glm::dvec3(0.001, 0, -1), e + glm::dvec3(0, 0.002, -1),
                                  e + glm::dvec3(-0.003, -0.001, -1)));
    validateScene(scene);
    const RenderGeometry g = buildRenderGeometry(scene, 256, 256);
    CHECK(g.matrices.origin == e);
    const glm::vec3 expected[] = {
        {0.001f, 0.0f, -1.0f}, {0.0f, 0.002f, -1.0f}, {-0.003f, -0.001f, -1.0f}};
    for (int v = 0; v < 3; ++v) {
        const glm::vec3 p = g.vertices[std::size_t(v)].position;
        CHECK(std::isfinite(p.x));
        // Exact to float precision: within one float ulp of the value (relative 6e-8).
        CHECK(p.x == Approx(expected[v].x).margin(1e-9));
        CHECK(p.y == Approx(expected[v].y).margin(1e-9));
        CHECK(p.z == Approx(expected[v].z).epsilon(1e-7));
        const glm::dvec3 fb = framebufferOf(g.matrices.viewProjF(), p, 256, 256);
        CHECK(std::isfinite(fb.x));
        CHECK(std::isfinite(fb.z));
    }
    // The 3 mm wide triangle spans 128 * 0.004 / tan(22.5 deg) = 1.24 px on screen, as in double.
    const glm::dvec3 a = framebufferOf(g.matrices.viewProjF(), g.vertices[0].position, 256, 256);
    const glm::dvec3 b = framebufferOf(g.matrices.viewProjF(), g.vertices[2].position, 256, 256);
    CHECK(a.x - b.x == Approx(128.0 * 0.004 / std::tan(std::acos(-1.0) / 8.0)).epsilon(1e-5));
}

TEST_CASE("fitted camera sees the whole bounds") {
    Bounds b;
    b.add({-1, 0, -3});
    b.add({5, 2, 1});
    for (const auto& size : {glm::ivec2(512, 512), glm::ivec2(1024, 256), glm::ivec2(100, 800)}) {
        const Camera c = fitCamera(b, size.x, size.y);
        const CameraMatrices m = cameraMatrices(c, size.x, size.y);
        for (int corner = 0; corner < 8; ++corner) {
            const glm::dvec3 p((corner & 1) ? b.max.x : b.min.x, (corner & 2) ? b.max.y : b.min.y,
                               (corner & 4) ? b.max.z : b.min.z);
            const glm::dvec3 fb = m.toFramebuffer(p);
            // Every corner of the box inside the frame and between near and far.
            CHECK(fb.x >= 0.0);
            CHECK(fb.x <= size.x);
            CHECK(fb.y >= 0.0);
            CHECK(fb.y <= size.y);
            CHECK(fb.z > 0.0);
            CHECK(fb.z < 1.0);
        }
        CHECK(c.eye.z > b.center().z); // a front (+z) view, as glTF models face +z
    }
}
