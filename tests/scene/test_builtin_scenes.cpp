// Built-in scenes: they build at every size and keep their pixel-scale promises.
#include <cmath>

#include <catch2/catch.hpp>

#include "scene_test_util.hpp"
#include "weave/scene/builtin_scenes.hpp"
#include "weave/scene/render_geometry.hpp"
#include "weave/scene/scene_loader.hpp"

using namespace weave::scene;

namespace {

const int kSizes[][2] = {{1, 1}, {17, 9}, {512, 512}, {1024, 1024}};

// Framebuffer position of render vertex v through the float matrices, as the GPU computes it.
glm::dvec2 project(const RenderGeometry& g, std::uint32_t v) {
    const glm::vec4 clip = g.matrices.viewProjF() * glm::vec4(g.vertices[v].position, 1.0f);
    const glm::dvec2 ndc = glm::dvec2(clip) / double(clip.w);
    return {(ndc.x + 1.0) * 0.5 * g.matrices.width, (ndc.y + 1.0) * 0.5 * g.matrices.height};
}

double distanceToLine(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    const glm::dvec2 d = glm::normalize(b - a);
    const glm::dvec2 q = p - a;
    return std::abs(q.x * d.y - q.y * d.x);
}

} // namespace

TEST_CASE("every built-in scene builds at 1x1, 17x9, 512^2 and 1024^2") {
    for (const std::string& name : builtinSceneNames()) {
        for (const auto& size : kSizes) {
            INFO(name << " at " << size[0] << "x" << size[1]);
            const Scene scene = makeBuiltinScene(name, size[0], size[1]);
            validateScene(scene);
            CHECK(scene.name == name);
            const RenderGeometry g = buildRenderGeometry(scene, size[0], size[1]);
            CHECK(g.triangleCount() == scene.features().triangleCount);
            // Modest counts for lavapipe; the wheel's arcs take more (sagitta <= 1e-3 px).
            CHECK(g.triangleCount() <= (name == "wheel" ? 2000u : 400u));
            for (const auto& v : g.vertices) {
                CHECK(std::isfinite(v.position.x));
                CHECK(std::isfinite(v.position.y));
                CHECK(std::isfinite(v.position.z));
            }
            CHECK(scene.warnings.empty());
        }
    }
    CHECK(loadScene("fence", 8, 8).objects.size() == 1 + fenceStripWidths().size());
}

TEST_CASE("unknown built-in names list the known ones") {
    const std::string message =
        weave::scene::test::sceneErrorOf([] { makeBuiltinScene("spinner", 8, 8); });
    weave::scene::test::checkMessage(message, {"unknown scene \"spinner\"",
                                               "checker-horizon, depth-of-field, fence",
                                               "triangles", "wheel", "zoneplate"});
}

TEST_CASE("depth-of-field is the fence through a lens focused on the fence") {
    const Scene lens = makeBuiltinScene("depth-of-field", 256, 256);
    const Scene pinhole = makeBuiltinScene("fence", 256, 256);
    CHECK(lens.features().hasAperture);
    CHECK_FALSE(pinhole.features().hasAperture);
    CHECK(lens.camera.aperture == 0.04);
    // The focal plane is the fence's: its strips keep their projected widths.
    CHECK(lens.camera.focusDistance == 1.0);
    CHECK(lens.camera.eye == pinhole.camera.eye);
    CHECK(lens.objects.size() == pinhole.objects.size());
    CHECK(lens.features().triangleCount == pinhole.features().triangleCount);
}

TEST_CASE("zoneplate covers the frame and reaches 1 cycle/pixel at the edge") {
    for (const auto& size : kSizes) {
        const Scene s = makeBuiltinScene("zoneplate", size[0], size[1]);
        const Material& m = s.materials[0];
        REQUIRE(m.kind == MaterialKind::zoneplate);
        const Bounds b = s.bounds();
        CHECK(b.min == glm::dvec3(0, 0, 0)); // the quad is the framebuffer [0,W]x[0,H]
        CHECK(b.max == glm::dvec3(size[0], size[1], 0));
        // Local frequency r / R at the midpoint of the longer side's edge: (max/2) / R = 1.
        const double edge = std::max(size[0], size[1]) * 0.5;
        CHECK(edge / m.zoneplate.radius == Approx(1.0));
        CHECK(m.zoneplate.center == glm::dvec2(size[0], size[1]) * 0.5);
        CHECK_FALSE(s.features().needsDepth); // one quad
        CHECK(s.features().usesZonePlate);
    }
}

TEST_CASE("checker-horizon recedes from large squares to far below a pixel") {
    const Scene s = makeBuiltinScene("checker-horizon", 512, 512);
    const CameraMatrices m = cameraMatrices(s.camera, 512, 512);
    // Ground points straight ahead at distance d along -z (eye height 1): the screen height of a
    // unit step shrinks as 1/d^2 (f h / d^2 with f = 256 / tan 25 deg = 549 px).
    auto rowAt = [&](double d) { return m.toFramebuffer({0.0, 0.0, -d}).y; };
    CHECK(rowAt(2.0) - rowAt(3.0) > 30.0);  // near squares: tens of pixels
    CHECK(rowAt(50.0) - rowAt(51.0) < 0.5); // far squares: below Nyquist
    // The horizon (the plane's far edge) lies inside the frame, in its upper part.
    const double horizon = rowAt(9000.0);
    CHECK(horizon > 0.0);
    CHECK(horizon < 256.0);
    const SceneFeatures f = s.features();
    CHECK(f.usesChecker);
    CHECK(f.perspective);
    CHECK_FALSE(f.needsDepth); // a single plane
}

TEST_CASE("fence strips project to 0.1-0.3 px at every size") {
    const std::vector<double> widths = fenceStripWidths();
    for (const auto& size : kSizes) {
        INFO(size[0] << "x" << size[1]);
        const Scene s = makeBuiltinScene("fence", size[0], size[1]);
        const RenderGeometry g = buildRenderGeometry(s, size[0], size[1]);
        REQUIRE(g.draws.size() == 1 + widths.size()); // the ground plane, then one draw per strip
        for (std::size_t k = 0; k < widths.size(); ++k) {
            const DrawRecord& d = g.draws[k + 1];
            // A ribbon's corners are a - side, b - side, b + side, a + side (shapes.hpp); the
            // distance of a + side from the projected edge a - side .. b - side is the width.
            const std::uint32_t base = g.indices[d.firstIndex]; // index 0 of the ribbon = a - side
            const glm::dvec2 p0 = project(g, base), p1 = project(g, base + 1),
                             p3 = project(g, base + 3);
            const glm::dvec2 p2 = project(g, base + 2);
            const double width = distanceToLine(p3, p0, p1);
            // Float vertices ~1 unit from the eye carry ~1e-7 error on widths of ~1e-4 units.
            const double far = distanceToLine(p2, p0, p1); // the other end: constant along
            for (double measured : {width, far}) {
                CHECK(measured == Approx(widths[k]).epsilon(5e-3));
                CHECK(measured >= 0.1);
                CHECK(measured <= 0.3);
            }
        }
        CHECK(s.features().needsDepth); // strips in front of the plane
    }
}

TEST_CASE("fence strips lie in front of the ground, facing the camera, at several angles") {
    const Scene s = makeBuiltinScene("fence", 512, 512);
    const CameraMatrices m = cameraMatrices(s.camera, 512, 512);
    std::vector<double> angles;
    for (std::size_t o = 1; o < s.objects.size(); ++o) {
        const Mesh& mesh = s.meshes[std::size_t(s.objects[o].mesh)];
        for (const auto& p : mesh.positions) // constant view depth 1 (ground is farther below)
            CHECK(glm::dot(p - s.camera.eye, m.forward) == Approx(1.0));
        const glm::dvec3 a = m.toFramebuffer(mesh.positions[0]),
                         b = m.toFramebuffer(mesh.positions[1]);
        const double angle =
            std::round(std::atan2(-(b.y - a.y), b.x - a.x) * 180.0 / std::acos(-1.0));
        if (std::find(angles.begin(), angles.end(), angle) == angles.end()) angles.push_back(angle);
    }
    CHECK(angles.size() >= 8); // posts (90) and wires at 0, 3, 15, 30, 45, 60, 75, -10, -45, -80
}

TEST_CASE("triangles: slopes, slivers, sub-pixel triangles, z order") {
    const Scene s = makeBuiltinScene("triangles", 512, 512);
    CHECK(s.camera.type == CameraType::pixel);
    CHECK(s.features().needsDepth); // overlapping triangles at different z
    std::vector<double> zs;
    for (const Object& o : s.objects) {
        const Mesh& mesh = s.meshes[std::size_t(o.mesh)];
        zs.push_back(mesh.positions[0].z);
        for (const auto& p : mesh.positions) CHECK(p.z == mesh.positions[0].z); // flat layers
    }
    std::vector<double> sorted = zs;
    std::sort(sorted.begin(), sorted.end());
    CHECK(std::adjacent_find(sorted.begin(), sorted.end()) ==
          sorted.end()); // distinct z per object
    // Distinct flat colours per object.
    for (std::size_t i = 0; i < s.materials.size(); ++i)
        for (std::size_t j = i + 1; j < s.materials.size(); ++j)
            CHECK(s.materials[i].color != s.materials[j].color);
    // The last group is the sub-pixel one: every triangle fits in a 1 px box.
    const Mesh& small = s.meshes[std::size_t(s.objects.back().mesh)];
    for (std::size_t t = 0; t < small.indices.size(); t += 3) {
        Bounds b;
        for (int k = 0; k < 3; ++k) b.add(small.positions[small.indices[t + std::size_t(k)]]);
        CHECK(b.extent().x < 1.0);
        CHECK(b.extent().y < 1.0);
    }
}
