#include "weave/scene/wheel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace weave::scene {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr int kMaxSegments = 1 << 20;

// Time spent inside spokes while u runs from 0 to u, in units of u: floor(u) whole periods
// of `duty` each plus the part of the last one.
double coveredPart(double u, double duty) {
    const double whole = std::floor(u);
    return whole * duty + std::min(u - whole, duty);
}

} // namespace

Mesh makeWheelMesh(const WheelShape& wheel, double maxSagitta) {
    Mesh mesh;
    mesh.name = "wheel";
    const double spokeAngle = wheel.duty * kTwoPi / wheel.spokes;
    // Segment angle a with r (1 - cos(a / 2)) = maxSagitta at the outer radius.
    const double maxSegment = 2.0 * std::acos(std::max(-1.0, 1.0 - maxSagitta / wheel.radiusOut));
    // Capped so that absurd radii cannot exhaust memory: at most kMaxSegments in all.
    const double wanted = std::ceil(spokeAngle / maxSegment);
    const int segments =
        int(std::clamp(wanted, 1.0, double(std::max(1, kMaxSegments / wheel.spokes))));
    const glm::dvec3 c(wheel.center, 0.0);
    for (int j = 0; j < wheel.spokes; ++j) {
        const double start = kTwoPi * j / wheel.spokes;
        const auto base = static_cast<std::uint32_t>(mesh.positions.size());
        for (int s = 0; s <= segments; ++s) {
            const double a = start + spokeAngle * s / segments;
            const glm::dvec3 dir(std::cos(a), std::sin(a), 0.0);
            mesh.positions.push_back(c + wheel.radiusIn * dir);
            mesh.positions.push_back(c + wheel.radiusOut * dir);
        }
        for (std::uint32_t s = 0; s < std::uint32_t(segments); ++s) {
            const std::uint32_t in0 = base + 2 * s, out0 = in0 + 1, in1 = in0 + 2, out1 = in0 + 3;
            mesh.indices.insert(mesh.indices.end(), {in0, out0, out1});
            if (wheel.radiusIn > 0.0) mesh.indices.insert(mesh.indices.end(), {in0, out1, in1});
        }
    }
    for (const glm::dvec3& p : mesh.positions) mesh.uvs.emplace_back(float(p.x), float(p.y));
    mesh.normals.assign(mesh.positions.size(), glm::vec3(0.0f, 0.0f, -1.0f));
    return mesh;
}

ObjectMotion wheelMotion(const WheelShape& wheel) {
    ObjectMotion motion;
    motion.center = glm::dvec3(wheel.center, 0.0);
    motion.axis = {0.0, 0.0, 1.0};
    motion.turnsPerTime = wheel.turnsPerTime;
    return motion;
}

double wheelCoverage(const WheelShape& wheel, glm::dvec2 point, double t0, double t1) {
    const glm::dvec2 d = point - wheel.center;
    const double r = glm::length(d);
    if (r < wheel.radiusIn || r > wheel.radiusOut) return 0.0;
    double phi = std::atan2(d.y, d.x);
    if (phi < 0.0) phi += kTwoPi;
    const double n = wheel.spokes, omega = kTwoPi * wheel.turnsPerTime;
    const double u0 = n * (phi - omega * t0) / kTwoPi;
    const double u1 = n * (phi - omega * t1) / kTwoPi;
    if (u0 == u1) return u0 - std::floor(u0) < wheel.duty ? 1.0 : 0.0;
    return std::abs(coveredPart(u0, wheel.duty) - coveredPart(u1, wheel.duty)) / std::abs(u0 - u1);
}

glm::dvec3 wheelPixel(const WheelShape& wheel, glm::vec3 background, const Shutter& shutter, int x,
                      int y, int n) {
    double coverage = 0.0;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            coverage += wheelCoverage(wheel, {x + (i + 0.5) / n, y + (j + 0.5) / n}, shutter.open,
                                      shutter.close);
    coverage /= double(n) * n;
    const glm::dvec3 bg(background);
    return bg + coverage * (glm::dvec3(wheel.color) - bg);
}

int addWheel(Scene& scene, const WheelShape& wheel, std::string name) {
    Material material;
    material.name = name;
    material.kind = MaterialKind::flat;
    material.color = wheel.color;
    Mesh mesh = makeWheelMesh(wheel);
    mesh.material = addMaterial(scene, std::move(material));
    const int object = addObject(scene, std::move(mesh), glm::dmat4(1.0), std::move(name));
    scene.objects[std::size_t(object)].motion = wheelMotion(wheel);
    scene.wheels.push_back(wheel);
    return object;
}

WheelShape builtinWheel(int width, int height) {
    const double size = std::min(width, height);
    WheelShape wheel;
    wheel.center = glm::dvec2(width, height) * 0.5;
    wheel.radiusIn = 0.15 * size;
    wheel.radiusOut = 0.45 * size;
    wheel.spokes = 16;
    wheel.duty = 0.5;
    wheel.turnsPerTime = 0.04;
    wheel.color = {0.95f, 0.85f, 0.6f};
    return wheel;
}

Scene wheelScene(int width, int height) {
    Scene scene;
    scene.background = {0.05f, 0.05f, 0.08f};
    addWheel(scene, builtinWheel(width, height));
    return scene;
}

std::string wheelProblem(const WheelShape& wheel) {
    if (!std::isfinite(wheel.center.x) || !std::isfinite(wheel.center.y))
        return "center: not finite";
    if (!(wheel.radiusIn >= 0.0) || !std::isfinite(wheel.radiusIn))
        return "radius_in: must be a finite number >= 0";
    if (!(wheel.radiusOut > wheel.radiusIn) || !std::isfinite(wheel.radiusOut))
        return "radius_out: must be finite and exceed radius_in";
    if (wheel.spokes < 1) return "spokes: must be at least 1";
    if (!(wheel.duty > 0.0 && wheel.duty <= 1.0)) return "duty: must lie in (0, 1]";
    if (!std::isfinite(wheel.turnsPerTime)) return "turns_per_shutter: not finite";
    const glm::vec3 c = wheel.color;
    if (!(c.r >= 0 && c.g >= 0 && c.b >= 0) || !std::isfinite(c.r + c.g + c.b))
        return "color: not finite or negative";
    return {};
}

} // namespace weave::scene
