#include "weave/scene/builtin_scenes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "weave/scene/camera.hpp"
#include "weave/scene/light.hpp"
#include "weave/scene/shapes.hpp"
#include "weave/scene/volume_scenes.hpp"
#include "weave/scene/wheel.hpp"

namespace weave::scene {

namespace {

constexpr double kFenceDepth = 1.0; // view depth of the fence: in front of the ground everywhere
// Lens diameter of depth-of-field, in world units (the eye is 1 above the ground). With the
// focus on the fence, a point at view depth z blurs to a circle of A |z - f| / z times
// H / (2 f tan(fov / 2)) pixels: the ground at the horizon to 0.043 H (11 px at 256^2), at
// the bottom edge (view depth 1.51) to 0.014 H.
constexpr double kDepthOfFieldAperture = 0.04;
constexpr int kFencePosts = 9;
constexpr int kWiresPerAngle = 3;
constexpr double kWireAngles[] = {0, 3, 15, 30, 45, 60, 75, -10, -45, -80};

double radians(double degrees) {
    return degrees * std::numbers::pi / 180.0;
}

Material flat(glm::vec3 colour, const char* name) {
    Material m;
    m.name = name;
    m.kind = MaterialKind::flat;
    m.color = colour;
    return m;
}

Scene zoneplate(int width, int height) {
    Scene scene;
    Material m;
    m.name = "zoneplate";
    m.kind = MaterialKind::zoneplate;
    m.zoneplate.center = glm::dvec2(width, height) * 0.5;
    m.zoneplate.radius = std::max(width, height) * 0.5;
    Mesh quad = makeQuad({0.0, 0.0}, {double(width), double(height)});
    quad.material = addMaterial(scene, m);
    addObject(scene, std::move(quad), glm::dmat4(1.0), "zoneplate");
    return scene;
}

void addCheckerPlane(Scene& scene, glm::vec3 dark, glm::vec3 light) {
    Material m;
    m.name = "checker";
    m.kind = MaterialKind::checker;
    m.checker.colors[0] = dark;
    m.checker.colors[1] = light;
    m.checker.scale = 1.0;
    // Eight divisions keep vertex uvs within +-1250 of any point, for float interpolation.
    Mesh plane = makePlane({0.0, 0.0, 0.0}, {2e4, 2e4}, 8);
    plane.material = addMaterial(scene, m);
    addObject(scene, std::move(plane), rotationAxisAngle({0, 1, 0}, 20.0), "ground");
}

Scene checkerHorizon() {
    Scene scene;
    scene.camera = horizonCamera();
    scene.background = {0.3f, 0.45f, 0.7f};
    addCheckerPlane(scene, glm::vec3(0.0f), glm::vec3(1.0f));
    return scene;
}

Scene fence(int width, int height) {
    Scene scene;
    scene.camera = horizonCamera();
    scene.background = {0.3f, 0.45f, 0.7f};
    addCheckerPlane(scene, glm::vec3(0.15f), glm::vec3(0.35f));

    // The fence plane is fronto-parallel at view depth d, where one pixel is d * 2 tan(fov/2) / H
    // world units in both directions; a strip of world width w thus projects to w / pixel.
    const CameraMatrices frame = cameraMatrices(scene.camera, width, height);
    const double halfHeight = kFenceDepth * std::tan(radians(scene.camera.fovYDegrees) * 0.5);
    const double halfWidth = halfHeight * double(width) / double(height);
    const double pixel = 2.0 * halfHeight / double(height);
    const glm::dvec3 center = scene.camera.eye + frame.forward * kFenceDepth;
    const glm::dvec3 facing = -frame.forward;
    const std::vector<double> widths = fenceStripWidths();
    std::size_t strip = 0;
    auto addStrip = [&](glm::dvec3 a, glm::dvec3 b, int material, const char* name) {
        Mesh mesh = makeRibbon(a, b, widths[strip++] * pixel, facing);
        mesh.material = material;
        addObject(scene, std::move(mesh), glm::dmat4(1.0), name);
    };

    const int postMaterial = addMaterial(scene, flat({1.0f, 1.0f, 1.0f}, "posts"));
    const int wireMaterial = addMaterial(scene, flat({1.0f, 0.85f, 0.4f}, "wires"));
    for (int i = 0; i < kFencePosts; ++i) {
        const double s = (double(i) / (kFencePosts - 1) * 2.0 - 1.0) * 0.9 * halfWidth;
        addStrip(center + frame.right * s - frame.up * (1.05 * halfHeight),
                 center + frame.right * s + frame.up * (1.05 * halfHeight), postMaterial, "post");
    }
    // Strips just cross the frame: shorter strips keep their float vertices small, which matters
    // for a width of 1e-4 of the distance to the camera.
    const double reach = 1.05 * std::sqrt(halfWidth * halfWidth + halfHeight * halfHeight);
    for (double angle : kWireAngles) {
        const glm::dvec3 along =
            frame.right * std::cos(radians(angle)) + frame.up * std::sin(radians(angle));
        const glm::dvec3 across = glm::cross(facing, along);
        for (int k = 0; k < kWiresPerAngle; ++k) {
            const glm::dvec3 middle = center + across * ((k - 1) * 0.5 * halfHeight);
            addStrip(middle - along * reach, middle + along * reach, wireMaterial, "wire");
        }
    }
    return scene;
}

// The fence seen through a thin lens focused on it: the posts and wires stay sharp (and
// alias as in `fence`), the checker ground behind them blurs with distance, so a few lens
// points per pixel show as ghost copies of the checker where every pixel shares them.
Scene depthOfField(int width, int height) {
    Scene scene = fence(width, height);
    scene.camera.aperture = kDepthOfFieldAperture;
    scene.camera.focusDistance = kFenceDepth;
    return scene;
}

Scene triangles(int width, int height) {
    Scene scene;
    scene.background = glm::vec3(0.02f);
    const double w = width, h = height, s = std::min(w, h);
    auto at = [&](double x, double y, double z) { return glm::dvec3(x * w, y * h, z); };
    auto add = [&](Mesh mesh, glm::vec3 colour, const char* name) {
        mesh.material = addMaterial(scene, flat(colour, name));
        addObject(scene, std::move(mesh), glm::dmat4(1.0), name);
    };
    auto append = [](Mesh& into, const Mesh& part) {
        const auto base = std::uint32_t(into.positions.size());
        into.positions.insert(into.positions.end(), part.positions.begin(), part.positions.end());
        into.uvs.insert(into.uvs.end(), part.uvs.begin(), part.uvs.end());
        for (std::uint32_t i : part.indices) into.indices.push_back(base + i);
    };

    add(makeTriangle(at(0.05, 0.1, 5), at(0.6, 0.05, 5), at(0.3, 0.7, 5)), {0.9f, 0.1f, 0.1f},
        "red");
    add(makeTriangle(at(0.4, 0.2, 4), at(0.95, 0.45, 4), at(0.5, 0.9, 4)), {0.1f, 0.8f, 0.1f},
        "green");
    add(makeTriangle(at(0.1, 0.55, 3), at(0.7, 0.6, 3), at(0.2, 0.95, 3)), {0.1f, 0.2f, 0.9f},
        "blue");
    add(makeTriangle(at(0.05, 0.3, 6), at(0.95, 0.3 + 0.9 / 64.0, 6), at(0.5, 0.4, 6)),
        {0.8f, 0.1f, 0.8f}, "slope-1/64");

    // Wedges of 7.5 degrees every 15 degrees around the centre: edges every 7.5 degrees.
    Mesh fan;
    const glm::dvec3 c = at(0.5, 0.5, 2);
    for (int k = 0; k < 24; ++k) {
        const double a0 = radians(15.0 * k), a1 = a0 + radians(7.5), r = 0.45 * s;
        append(fan, makeTriangle(c, c + glm::dvec3(r * std::cos(a0), r * std::sin(a0), 0),
                                 c + glm::dvec3(r * std::cos(a1), r * std::sin(a1), 0)));
    }
    add(std::move(fan), {0.9f, 0.8f, 0.1f}, "fan");

    // Slivers: 0.6 s long, 0.1 to 0.5 px wide at the base, at four angles.
    Mesh slivers;
    const double angles[] = {10, 37, 68, 89}, bases[] = {0.1, 0.2, 0.35, 0.5};
    for (int k = 0; k < 4; ++k) {
        const glm::dvec3 a = at(0.15 + 0.2 * k, 0.2, 1);
        const glm::dvec3 d(std::cos(radians(angles[k])), std::sin(radians(angles[k])), 0);
        const glm::dvec3 n(-d.y, d.x, 0);
        append(slivers,
               makeTriangle(a - n * (bases[k] * 0.5), a + n * (bases[k] * 0.5), a + d * (0.6 * s)));
    }
    add(std::move(slivers), {0.1f, 0.9f, 0.9f}, "slivers");

    // Sub-pixel triangles, 0.2 to 0.9 px, on a grid with varying sub-pixel offsets.
    Mesh small;
    for (int j = 0; j < 4; ++j) {
        for (int i = 0; i < 8; ++i) {
            const double size = 0.2 + 0.1 * ((i + j) % 8);
            const glm::dvec3 a(std::floor((i + 0.5) / 8.0 * w) + 0.13 * i,
                               std::floor((j + 0.5) / 4.0 * h) + 0.29 * j, 0.0);
            append(small, makeTriangle(a, a + glm::dvec3(size, 0.1 * size, 0),
                                       a + glm::dvec3(0.3 * size, size, 0)));
        }
    }
    add(std::move(small), {1.0f, 1.0f, 1.0f}, "sub-pixel");
    return scene;
}

// Thin foliage, as alpha-tested grass cards resolve to: 100 blades of grass, each bent once,
// 0.3 to 1.2 px wide at the base and tapering to a point, a quarter to two thirds of the image
// tall, leaning up to 25 degrees either way, over soil, against the sky. Blades overlap in
// depth (z from 1 to 2, nearer is smaller); positions from a fixed xorshift sequence, so the
// scene is the same at every size apart from its scale (widths stay in pixels).
Scene grass(int width, int height) {
    Scene scene;
    scene.background = {0.45f, 0.62f, 0.85f};
    const double w = width, h = height;
    Mesh soil = makeQuad({0.0, 0.8 * h}, {w, h}, 5.0);
    soil.material = addMaterial(scene, flat({0.18f, 0.12f, 0.07f}, "soil"));
    addObject(scene, std::move(soil), glm::dmat4(1.0), "soil");
    std::uint64_t state = 0x9e3779b97f4a7c15ull;
    const auto uniform = [&] { // xorshift64*, in [0, 1)
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        return double((state * 0x2545f4914f6cdd1dull) >> 11) * 0x1.0p-53;
    };
    const glm::vec3 greens[] = {
        {0.12f, 0.45f, 0.08f}, {0.25f, 0.6f, 0.12f}, {0.4f, 0.7f, 0.2f}, {0.08f, 0.32f, 0.1f}};
    Mesh blades[4];
    constexpr int kBlades = 100;
    for (int k = 0; k < kBlades; ++k) {
        const double x = uniform() * w, base = 0.3 + 0.9 * uniform();
        const double tall = (0.25 + 0.42 * uniform()) * h, lean = radians(50.0 * uniform() - 25.0);
        const double bend = lean + radians(30.0 * uniform() - 15.0);
        const double z = 1.0 + double(k) / kBlades;
        const glm::dvec3 root(x, 0.86 * h + 0.1 * h * uniform(), z);
        const glm::dvec3 up0(std::sin(lean), -std::cos(lean), 0),
            up1(std::sin(bend), -std::cos(bend), 0);
        const glm::dvec3 mid = root + up0 * (0.55 * tall), tip = mid + up1 * (0.45 * tall);
        const glm::dvec3 across0(-up0.y, up0.x, 0), across1(-up1.y, up1.x, 0);
        const glm::dvec3 a = root - across0 * (base / 2), b = root + across0 * (base / 2);
        const glm::dvec3 c = mid + across1 * (base / 4), d = mid - across1 * (base / 4);
        Mesh& m = blades[k % 4];
        const auto first = std::uint32_t(m.positions.size());
        for (const glm::dvec3& p : {a, b, c, d, tip}) {
            m.positions.push_back(p);
            m.uvs.push_back({0.0f, 0.0f});
        }
        for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u, 3u, 2u, 4u}) m.indices.push_back(first + i);
    }
    for (int i = 0; i < 4; ++i) {
        const std::string name = "grass-" + std::to_string(i);
        blades[i].material = addMaterial(scene, flat(greens[i], "grass"));
        addObject(scene, std::move(blades[i]), glm::dmat4(1.0), name);
    }
    return scene;
}

} // namespace

std::vector<std::string> builtinSceneNames() {
    return {"checker-horizon", "depth-of-field", "fence",  "grass", "marschner-lobb",
            "soft-shadows",    "triangles",      "walnut", "wheel", "zoneplate"};
}

bool isBuiltinScene(const std::string& name) {
    const auto names = builtinSceneNames();
    return std::find(names.begin(), names.end(), name) != names.end();
}

Camera horizonCamera() {
    Camera c;
    c.type = CameraType::perspective;
    c.eye = {0.0, 1.0, 0.0};
    c.target = c.eye + glm::dvec3(0.0, -std::sin(radians(12.0)), -std::cos(radians(12.0)));
    c.up = {0.0, 1.0, 0.0};
    c.fovYDegrees = 50.0;
    c.nearPlane = 0.05;
    c.farPlane = 1.5e4;
    c.focusDistance = kFenceDepth;
    return c;
}

std::vector<double> fenceStripWidths() {
    std::vector<double> widths;
    const int strips = kFencePosts + kWiresPerAngle * int(std::size(kWireAngles));
    // 0.11 to 0.29 rather than 0.1 to 0.3: the float rounding of the vertices changes projected
    // widths by up to 0.3% at 1024^2, and they must stay inside 0.1-0.3 px as the GPU sees them.
    const double nominal[] = {0.11, 0.15, 0.2, 0.25, 0.29};
    for (int k = 0; k < strips; ++k) widths.push_back(nominal[k % 5]);
    return widths;
}

Scene makeBuiltinScene(const std::string& name, int width, int height) {
    if (width < 1 || height < 1)
        throw SceneError(name + ": framebuffer size " + std::to_string(width) + "x" +
                         std::to_string(height) + " must be at least 1x1");
    Scene scene;
    if (name == "zoneplate")
        scene = zoneplate(width, height);
    else if (name == "checker-horizon")
        scene = checkerHorizon();
    else if (name == "fence")
        scene = fence(width, height);
    else if (name == "depth-of-field")
        scene = depthOfField(width, height);
    else if (name == "triangles")
        scene = triangles(width, height);
    else if (name == "grass")
        scene = grass(width, height);
    else if (name == "wheel")
        scene = wheelScene(width, height);
    else if (name == "soft-shadows")
        scene = softShadowsScene();
    else if (name == "marschner-lobb")
        scene = marschnerLobbScene();
    else if (name == "walnut")
        scene = walnutScene();
    else {
        std::string known;
        for (const auto& n : builtinSceneNames()) known += (known.empty() ? "" : ", ") + n;
        throw SceneError("unknown scene \"" + name + "\" (built-in scenes: " + known +
                         "; or a .json, .gltf or .glb file)");
    }
    scene.name = name;
    validateScene(scene);
    return scene;
}

} // namespace weave::scene
