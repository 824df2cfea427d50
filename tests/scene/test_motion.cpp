// Motion over the shutter and the spinning wheel (issue 5): rigid motion as transforms, the
// wheel's exact time-averaged coverage, its tessellation, the scene JSON and its bad input.
#include <cmath>
#include <numbers>
#include <random>

#include <catch2/catch.hpp>

#include "scene_test_util.hpp"
#include "weave/scene/builtin_scenes.hpp"
#include "weave/scene/motion.hpp"
#include "weave/scene/render_geometry.hpp"
#include "weave/scene/scene_json.hpp"
#include "weave/scene/wheel.hpp"

using namespace weave::scene;
using weave::scene::test::checkMessage;
using weave::scene::test::sceneErrorOf;

namespace {

constexpr double kPi = std::numbers::pi;

glm::dvec3 apply(const glm::dmat4& m, glm::dvec3 p) {
    return glm::dvec3(m * glm::dvec4(p, 1.0));
}

WheelShape testWheel(double turns) {
    WheelShape w;
    w.center = {32.0, 32.0};
    w.radiusIn = 5.0;
    w.radiusOut = 28.0;
    w.spokes = 8;
    w.duty = 0.3;
    w.turnsPerTime = turns;
    return w;
}

// Inside a spoke at time t, straight from the definition (spoke j starts at 2 pi j / n at
// time 0 and the wheel turns by 2 pi turns t).
bool insideAt(const WheelShape& w, glm::dvec2 p, double t) {
    const glm::dvec2 d = p - w.center;
    const double r = glm::length(d);
    if (r < w.radiusIn || r > w.radiusOut) return false;
    double a = std::atan2(d.y, d.x) - 2.0 * kPi * w.turnsPerTime * t;
    a = std::fmod(a, 2.0 * kPi / w.spokes);
    if (a < 0) a += 2.0 * kPi / w.spokes;
    return a < w.duty * 2.0 * kPi / w.spokes;
}

Scene parse(const std::string& text) {
    return parseSceneJson(text, "scene.json", ".", 64, 64);
}

const std::string kWheelJson =
    R"({"type": "wheel", "center": [32, 32], "radius_in": 4, "radius_out": 30, "spokes": 12,
        "duty": 0.4, "turns_per_shutter": 10, "color": [1, 1, 1]})";

} // namespace

TEST_CASE("motionBetween rotates about the centre by the time difference", "[motion]") {
    ObjectMotion m;
    m.center = {10.0, 20.0, 0.0};
    m.turnsPerTime = 0.25; // a quarter turn per unit time: +x goes to +y
    const glm::dvec3 p = apply(motionBetween(m, 0.0, 1.0), {11.0, 20.0, 0.0});
    CHECK(p.x == Approx(10.0).margin(1e-12));
    CHECK(p.y == Approx(21.0).margin(1e-12));
    // Ten turns come back to the start: a transform, not a lerp of end positions.
    m.turnsPerTime = 10.0;
    const glm::dvec3 q = apply(motionBetween(m, 0.0, 1.0), {13.0, 24.0, 0.0});
    CHECK(q.x == Approx(13.0).margin(1e-9));
    CHECK(q.y == Approx(24.0).margin(1e-9));
    // Half a shutter of 10 turns is 5 turns: also the start.
    const glm::dvec3 h = apply(motionBetween(m, 0.2, 0.7), {13.0, 24.0, 0.0});
    CHECK(h.x == Approx(13.0).margin(1e-9));
}

TEST_CASE("motionBetween composes poses and translates with the velocity", "[motion]") {
    ObjectMotion m;
    m.center = {1.0, 2.0, 3.0};
    m.axis = {1.0, 1.0, 0.0};
    m.turnsPerTime = 0.37;
    m.velocity = {4.0, -2.0, 0.5};
    const glm::dvec3 p{5.0, -1.0, 2.0};
    // Pose(b) Pose(a)^-1 Pose(a) = Pose(b): carrying a -> b after 0 -> a is 0 -> b.
    const glm::dvec3 direct = apply(motionBetween(m, 0.0, 0.8), p);
    const glm::dvec3 twoSteps =
        apply(motionBetween(m, 0.3, 0.8), apply(motionBetween(m, 0.0, 0.3), p));
    CHECK(glm::length(direct - twoSteps) < 1e-12);
    // The centre only translates.
    const glm::dvec3 c = apply(motionBetween(m, 0.0, 0.5), m.center);
    CHECK(glm::length(c - (m.center + 0.5 * m.velocity)) < 1e-12);
    // Static motion and zero intervals are the identity exactly.
    CHECK(motionBetween(ObjectMotion{}, 0.0, 1.0) == glm::dmat4(1.0));
    CHECK(motionBetween(m, 0.4, 0.4) == glm::dmat4(1.0));
    CHECK(shutterTime({0.5, 1.5}, 0.25) == 0.75);
}

TEST_CASE("wheelCoverage is the exact time average", "[motion][wheel]") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> coord(2.0, 62.0);
    for (const double turns : {0.0, 0.03, 0.3, -1.7, 10.0}) {
        const WheelShape w = testWheel(turns);
        for (int i = 0; i < 40; ++i) {
            const glm::dvec2 p(coord(rng), coord(rng));
            // Midpoint rule over 20000 moments: error <= (crossings / 20000) ~ 1e-3 here.
            const int steps = 20000;
            double inside = 0;
            for (int s = 0; s < steps; ++s) inside += insideAt(w, p, 0.1 + 0.8 * (s + 0.5) / steps);
            INFO("turns " << turns << " point " << p.x << ", " << p.y);
            CHECK(wheelCoverage(w, p, 0.1, 0.9) == Approx(inside / steps).margin(2e-3));
        }
    }
}

TEST_CASE("wheelCoverage: ten turns give the duty, zero-length shutters the instant",
          "[motion][wheel]") {
    const WheelShape w = testWheel(10.0);
    for (const glm::dvec2 p : {glm::dvec2(40, 33), glm::dvec2(20, 50), glm::dvec2(32, 6)})
        CHECK(wheelCoverage(w, p, 0.0, 1.0) ==
              Approx(w.duty).margin(1e-12));                // 80 whole spokes pass
    CHECK(wheelCoverage(w, {32.0, 32.0}, 0.0, 1.0) == 0.0); // the hub: inside radius_in
    CHECK(wheelCoverage(w, {63.0, 63.0}, 0.0, 1.0) == 0.0); // beyond radius_out
    const glm::dvec2 onSpoke = w.center + 20.0 * glm::dvec2(std::cos(0.1), std::sin(0.1));
    const glm::dvec2 offSpoke = w.center + 20.0 * glm::dvec2(std::cos(0.5), std::sin(0.5));
    CHECK(wheelCoverage(w, onSpoke, 0.0, 0.0) ==
          1.0); // spoke 0 spans [0, 0.3 * 2pi/8) = [0, 0.236)
    CHECK(wheelCoverage(w, offSpoke, 0.0, 0.0) == 0.0);
    CHECK(wheelCoverage(w, offSpoke, 0.5, 0.5) == 1.0 * insideAt(w, offSpoke, 0.5));
}

TEST_CASE("makeWheelMesh: annular sectors within the sagitta bound", "[motion][wheel]") {
    const WheelShape w = testWheel(0.0);
    const Mesh mesh = makeWheelMesh(w);
    REQUIRE(mesh.indices.size() % 3 == 0);
    double area = 0.0, maxChord = 0.0;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const glm::dvec3 a = mesh.positions[mesh.indices[t]],
                         b = mesh.positions[mesh.indices[t + 1]],
                         c = mesh.positions[mesh.indices[t + 2]];
        area += 0.5 * std::abs(glm::cross(b - a, c - a).z);
    }
    const std::size_t perSpoke =
        mesh.positions.size() / std::size_t(w.spokes); // inner, outer pairs
    for (std::size_t v = 0; v < mesh.positions.size(); v += 2) {
        const double r = glm::length(glm::dvec2(mesh.positions[v + 1]) - w.center);
        CHECK(r == Approx(w.radiusOut).epsilon(1e-12)); // odd vertices lie on the outer arc
        if ((v + 2) % perSpoke != 0)                    // the next pair is on the same spoke
            maxChord =
                std::max(maxChord, glm::length(mesh.positions[v + 3] - mesh.positions[v + 1]));
    }
    CHECK(maxChord > 0.0);
    // Sagitta of a chord c on radius r: r - sqrt(r^2 - c^2/4), within the promised bound.
    const double sagitta =
        w.radiusOut - std::sqrt(w.radiusOut * w.radiusOut - maxChord * maxChord / 4);
    CHECK(sagitta <= kWheelMaxSagitta * 1.0001);
    // The polygon's area is that of the sectors to within the sagitta along the arcs.
    const double exact = w.duty * kPi * (w.radiusOut * w.radiusOut - w.radiusIn * w.radiusIn);
    const double arcs = w.duty * 2.0 * kPi * (w.radiusOut + w.radiusIn);
    CHECK(std::abs(area - exact) <= arcs * kWheelMaxSagitta);
}

TEST_CASE("the wheel JSON object and the shutter", "[motion][wheel][json]") {
    const Scene scene = parse(R"({"camera": {"type": "pixel"}, "shutter": [0, 1], "objects": [)" +
                              kWheelJson + "]}");
    REQUIRE(scene.wheels.size() == 1);
    CHECK(scene.wheels[0].spokes == 12);
    CHECK(scene.wheels[0].turnsPerTime == 10.0);
    CHECK(scene.objects[0].motion.moves());
    const SceneFeatures f = scene.features();
    CHECK(f.hasMotion);
    CHECK(f.movingObjects == 1);
    CHECK_FALSE(f.needsDepth); // a single planar object

    // A zero-length shutter is a still image: nothing moves in the frame.
    const Scene still = parse(R"({"camera": {"type": "pixel"}, "shutter": [0.25, 0.25],
                                  "objects": [)" +
                              kWheelJson + "]}");
    CHECK_FALSE(still.features().hasMotion);
    CHECK(still.features().movingObjects == 0);
}

TEST_CASE("a zero-length shutter places moving objects at that moment", "[motion][wheel]") {
    // 10 turns per unit time: at t = 0.0125 the wheel has turned 0.125 turns (45 degrees).
    Scene scene =
        parse(R"({"camera": {"type": "pixel"}, "shutter": [0.0125, 0.0125], "objects": [)" +
              kWheelJson + "]}");
    const RenderGeometry g = buildRenderGeometry(scene, 64, 64);
    const glm::dvec3 first(g.vertices[1].position); // outer vertex of spoke 0 at angle 0
    const double angle = std::atan2(first.y - 32.0, first.x - 32.0);
    CHECK(angle == Approx(kPi / 4).margin(1e-6));
}

TEST_CASE("mesh motion in JSON", "[motion][json]") {
    const Scene scene = parse(R"({"camera": {"type": "pixel"}, "objects": [
        {"type": "quad", "min": [0, 0], "max": [4, 4], "material": {"type": "flat", "color": [1, 0, 0]},
         "motion": {"velocity": [8, 0, 0]}},
        {"type": "quad", "min": [10, 10], "max": [20, 20], "material": {"type": "flat", "color": [0, 1, 0]}}]})");
    CHECK(scene.objects[0].motion.velocity == glm::dvec3(8, 0, 0));
    CHECK_FALSE(scene.objects[1].motion.moves());
    const SceneFeatures f = scene.features();
    CHECK(f.movingObjects == 1);
    CHECK(f.needsDepth); // a moving object may cross the other
}

TEST_CASE("the built-in wheel scene", "[motion][wheel][builtin]") {
    const Scene scene = makeBuiltinScene("wheel", 128, 96);
    REQUIRE(scene.wheels.size() == 1);
    CHECK(scene.wheels[0].center == glm::dvec2(64, 48));
    CHECK(scene.wheels[0].radiusOut == Approx(0.45 * 96));
    CHECK(scene.features().hasMotion);
    CHECK(scene.camera.type == CameraType::pixel);
}

TEST_CASE("bad motion, shutter and wheel input: one-line errors", "[motion][json][errors]") {
    const auto errorOf = [](const std::string& text) { return sceneErrorOf([&] { parse(text); }); };
    const auto wheel = [](const std::string& fields) {
        return R"({"camera": {"type": "pixel"}, "objects": [{"type": "wheel", )" + fields + "}]}";
    };
    const std::string good = R"("center": [8, 8], "radius_out": 6, "spokes": 4, "duty": 0.5,
                                "turns_per_shutter": 1, "color": [1, 1, 1])";
    struct Case {
        std::string text;
        std::vector<const char*> fragments;
    };
    const std::vector<Case> cases = {
        {R"({"camera": {"type": "pixel"}, "shutter": [1, 0.5], "objects": [)" + kWheelJson + "]}",
         {"scene.json", "shutter", "closes (0.5) before it opens (1)"}},
        {R"({"camera": {"type": "pixel"}, "shutter": [0], "objects": [)" + kWheelJson + "]}",
         {"shutter"}},
        {wheel(R"("center": [8, 8], "radius_in": 6, "radius_out": 6, "spokes": 4, "duty": 0.5,
                  "turns_per_shutter": 1, "color": [1, 1, 1])"),
         {"objects[0].radius_out", "exceed radius_in"}},
        {wheel(R"("center": [8, 8], "radius_in": -1, "radius_out": 6, "spokes": 4, "duty": 0.5,
                  "turns_per_shutter": 1, "color": [1, 1, 1])"),
         {"objects[0].radius_in"}},
        {wheel(R"("center": [8, 8], "radius_out": 6, "spokes": 0, "duty": 0.5,
                  "turns_per_shutter": 1, "color": [1, 1, 1])"),
         {"objects[0].spokes"}},
        {wheel(R"("center": [8, 8], "radius_out": 6, "spokes": 4, "duty": 1.5,
                  "turns_per_shutter": 1, "color": [1, 1, 1])"),
         {"objects[0].duty", "(0, 1]"}},
        {wheel(
             R"("center": [8, 8], "radius_out": 6, "spokes": 4, "duty": 0.5, "color": [1, 1, 1])"),
         {"objects[0].turns_per_shutter", "missing"}},
        {wheel(good + R"(, "spin": 3)"), {"objects[0]", "spin"}},
        {wheel(good + R"(, "motion": {"turns": 1})"), {"objects[0].motion", "wheel"}},
        {R"({"camera": {"type": "pixel"}, "objects": [{"type": "quad", "min": [0, 0], "max": [1, 1],
             "material": {"type": "flat", "color": [1, 1, 1]}, "motion": {"turns": "fast"}}]})",
         {"objects[0].motion.turns"}},
        {R"({"camera": {"type": "pixel"}, "objects": [{"type": "quad", "min": [0, 0], "max": [1, 1],
             "material": {"type": "flat", "color": [1, 1, 1]}, "motion": {"spin": 1}}]})",
         {"objects[0].motion", "spin"}},
    };
    for (const Case& c : cases) {
        INFO(c.text);
        const std::string message = errorOf(c.text);
        for (const char* fragment : c.fragments) {
            INFO("message: " << message << " / wanted: " << fragment);
            CHECK(message.find(fragment) != std::string::npos);
        }
        CHECK(message.find('\n') == std::string::npos);
    }
}
