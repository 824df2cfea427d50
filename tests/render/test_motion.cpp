// Motion blur through grids and multipass (issue 5, the paper's section 3.2): each grid
// renders its moment of the shutter; the wheel against its exact time integral.
#include <cmath>

#include <catch2/catch.hpp>

#include "forward_test_util.hpp"
#include "weave/samplepatterns/table_io.hpp"
#include "weave/scene/builtin_scenes.hpp"
#include "weave/scene/motion.hpp"
#include "weave/scene/shapes.hpp"
#include "weave/scene/wheel.hpp"

using namespace weave;
using namespace weave::render;
using namespace weave::render::testing;

namespace {

scene::Scene wheelScene(double turns, int size, scene::Shutter shutter = {}) {
    scene::Scene s;
    s.name = "test wheel";
    s.camera.type = scene::CameraType::pixel;
    s.background = glm::vec3(0.0f);
    s.shutter = shutter;
    scene::WheelShape w;
    w.center = glm::dvec2(size * 0.5);
    w.radiusIn = 0.1 * size;
    w.radiusOut = 0.45 * size;
    w.spokes = 12;
    w.duty = 0.5;
    w.turnsPerTime = turns;
    w.color = glm::vec3(1.0f);
    scene::addWheel(s, w);
    scene::validateScene(s);
    return s;
}

// The exact box-filtered image: the time integral in closed form, 16 x 16 points per pixel.
io::Image wheelReference(const scene::Scene& s, int width, int height) {
    io::Image out(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const glm::dvec3 c = scene::wheelPixel(s.wheels[0], s.background, s.shutter, x, y, 16);
            out.at(x, y) = {float(c.r), float(c.g), float(c.b), 1.0f};
        }
    return out;
}

double rmse(const io::Image& a, const io::Image& b) {
    double sum = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const double d = double(a.at(x, y).r) - double(b.at(x, y).r);
            sum += d * d;
        }
    return std::sqrt(sum / double(a.pixelCount()));
}

// A Gaussian blur of sigma 1.5 px of the red channel (the low-pass error of DESIGN.md 6).
io::Image blurred(const io::Image& in) {
    const int radius = 5;
    std::vector<double> w(2 * radius + 1);
    double total = 0;
    for (int i = -radius; i <= radius; ++i)
        total += w[i + radius] = std::exp(-i * i / (2 * 1.5 * 1.5));
    const auto pass = [&](const io::Image& src, bool horizontal) {
        io::Image dst(src.width(), src.height());
        for (int y = 0; y < src.height(); ++y)
            for (int x = 0; x < src.width(); ++x) {
                double v = 0;
                for (int i = -radius; i <= radius; ++i) {
                    const int sx = std::clamp(horizontal ? x + i : x, 0, src.width() - 1);
                    const int sy = std::clamp(horizontal ? y : y + i, 0, src.height() - 1);
                    v += w[i + radius] * double(src.at(sx, sy).r);
                }
                dst.at(x, y) = {float(v / total), 0.0f, 0.0f, 1.0f};
            }
        return dst;
    };
    return pass(pass(in, true), false);
}

RenderSettings gridsSettings(const std::string& table, int size,
                             BackendKind backend = BackendKind::Grids) {
    sp::InterleavedTable t = sp::loadTable(table);
    const int spp = int(std::lround(t.samplesPerPixel()));
    return forwardSettings(backend, size, size, spp, std::move(t));
}

void save(const io::Image& image, const std::string& name) {
    io::writePng(image, (testOutputDir() / (name + ".png")).string());
}

} // namespace

TEST_CASE_METHOD(ValidatedContext, "motion: ten turns per shutter blur to uniform grey",
                 "[motion][wheel]") {
    // Every point of the annulus is inside a spoke for exactly `duty` of the shutter: the
    // exact image is 0.5 there. 16 moments per pixel sample it with a per-pixel error of
    // about sqrt(0.25 / 16) = 0.125; the mean over the annulus is close to exact because
    // every moment covers half of each ring.
    const int size = 96;
    const scene::Scene s = wheelScene(10.0, size);
    ForwardRun run(ctx, s, gridsSettings("il-2x2-16-xyt", size));
    const FrameResult frame = run.render();
    save(frame.image, "motion_ten_turns");
    const scene::WheelShape& w = s.wheels[0];
    double sum = 0, sumSq = 0;
    std::size_t n = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const double r = glm::length(glm::dvec2(x + 0.5, y + 0.5) - w.center);
            if (r < w.radiusIn + 1.5 || r > w.radiusOut - 1.5) continue; // whole pixels inside
            const double v = frame.image.at(x, y).r;
            sum += v;
            sumSq += (v - 0.5) * (v - 0.5);
            ++n;
        }
    REQUIRE(n > 2000);
    const double mean = sum / double(n), rms = std::sqrt(sumSq / double(n));
    INFO("mean " << mean << ", rms deviation from 0.5: " << rms);
    CHECK(std::abs(mean - 0.5) < 0.02);
    CHECK(rms < 0.2);
    CHECK(frame.nanSamples == 0);
}

TEST_CASE_METHOD(ValidatedContext, "motion: the wheel at 16 spp, interleaved against accum",
                 "[motion][wheel]") {
    // The paper's Figure 4: with the same 16 moments in every pixel, accum draws 16 sharp
    // copies of each spoke (structured error that survives a low-pass filter); the 2x2
    // interleaved table spreads 64 moments over the tile, so its error is finer noise.
    const int size = 128;
    const scene::Scene s = scene::makeBuiltinScene("wheel", size, size);
    const io::Image reference = wheelReference(s, size, size);
    const io::Image accum =
        ForwardRun(ctx, s, gridsSettings("accum-1x1-16-xyt", size)).render().image;
    const io::Image il = ForwardRun(ctx, s, gridsSettings("il-2x2-16-xyt", size)).render().image;
    save(reference, "motion_wheel_reference");
    save(accum, "motion_wheel_accum");
    save(il, "motion_wheel_il");
    const double accumRmse = rmse(accum, reference), ilRmse = rmse(il, reference);
    const double accumLow = rmse(blurred(accum), blurred(reference));
    const double ilLow = rmse(blurred(il), blurred(reference));
    INFO("rmse accum " << accumRmse << ", il " << ilRmse << "; low-pass accum " << accumLow
                       << ", il " << ilLow);
    // Both are 16-sample estimates of the same integral: errors of a few percent, never 0.
    CHECK(accumRmse > 0.0);
    CHECK(accumRmse < 0.15);
    CHECK(ilRmse > 0.0);
    CHECK(ilRmse < 0.15);
    // Interleaving turns the structured error into noise that a low-pass filter removes.
    CHECK(ilLow < 0.75 * accumLow);
}

TEST_CASE_METHOD(ValidatedContext, "motion: grids and multipass render the same moments",
                 "[motion][multipass]") {
    const int size = 64;
    const scene::Scene s = scene::makeBuiltinScene("wheel", size, size);
    const io::Image grids = ForwardRun(ctx, s, gridsSettings("il-4x4-16-xyt", size)).render().image;
    const io::Image multipass =
        ForwardRun(ctx, s, gridsSettings("il-4x4-16-xyt", size, BackendKind::Multipass))
            .render()
            .image;
    // The same transforms per (draw, layer), applied in the geometry or the vertex shader.
    CHECK(compareImages(multipass, grids, 1e-6, 0.0, "motion_grids_multipass").ok());
}

TEST_CASE_METHOD(ValidatedContext,
                 "motion: a zero-length shutter is the still image at that moment",
                 "[motion][wheel]") {
    // 10 turns per unit time, shutter closed at t = 0.0125: the wheel turned by 45 degrees.
    const int size = 64;
    const scene::Scene moving = wheelScene(10.0, size, {0.0125, 0.0125});
    scene::Scene still = wheelScene(0.0, size);
    still.objects[0].transform =
        scene::motionBetween(scene::wheelMotion(moving.wheels[0]), 0.0, 0.0125);
    const auto settings = gridsSettings("il-4x4-16-xyt", size);
    ForwardRun run(ctx, moving, settings);
    CHECK(run.plan.dims == std::vector<std::string>{"x", "y"}); // nothing moves in the frame
    CHECK(run.plan.motionTransforms == 0);
    const io::Image a = run.render().image;
    const io::Image b = ForwardRun(ctx, still, settings).render().image;
    // The same pose built two ways (the shutter-open pose, a static transform): bit-identical
    // vertices, so the same image.
    CHECK(compareImages(a, b, 0.0, 0.0, "motion_zero_shutter").ok());
    // And it is the instant's exact coverage, up to 16-sample spatial aliasing at edges.
    CHECK(rmse(a, wheelReference(moving, size, size)) < 0.08);
}

TEST_CASE_METHOD(ValidatedContext, "motion: a static scene ignores the table's time dimension",
                 "[motion][plan]") {
    // Same sample positions, with and without t: a static scene renders bit-identically and
    // its plan has no time dimension and no motion transforms.
    sp::InterleavedTable xyt = sp::loadTable("il-4x4-16-xyt");
    sp::InterleavedTable xy = xyt;
    xy.dims.t = false;
    xy.name = "il-4x4-16-xyt as xy";
    ForwardRun withTime(ctx, scene::loadScene("triangles", 64, 48),
                        forwardSettings(BackendKind::Grids, 64, 48, 16, xyt));
    CHECK(withTime.plan.dims == std::vector<std::string>{"x", "y"});
    CHECK(withTime.plan.motionTransforms == 0);
    const io::Image a = withTime.render().image;
    const io::Image b =
        renderBuiltin(ctx, "triangles", forwardSettings(BackendKind::Grids, 64, 48, 16, xy)).image;
    CHECK(compareImages(a, b, 0.0, 0.0, "motion_static_xyt").ok());
}

TEST_CASE_METHOD(ValidatedContext, "motion: very fast motion stays finite and in range",
                 "[motion][extreme]") {
    const int size = 48;
    scene::Scene s = wheelScene(1e7, size); // ten million turns per shutter
    scene::Material m;
    m.kind = scene::MaterialKind::flat;
    m.color = glm::vec3(0.5f, 0.25f, 1.0f);
    scene::Mesh quad = scene::makeQuad({2, 2}, {10, 10});
    quad.material = scene::addMaterial(s, m);
    const int bar = scene::addObject(s, quad);
    s.objects[std::size_t(bar)].motion.velocity = {1e6, 3e5, 0.0}; // far off screen quickly
    const FrameResult frame = ForwardRun(ctx, s, gridsSettings("il-4x4-16-xyt", size)).render();
    CHECK(frame.nanSamples == 0);
    std::size_t bad = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const io::Rgba& c = frame.image.at(x, y);
            bad +=
                !(std::isfinite(c.r) && c.r >= 0.0f && c.r <= 1.0f + 1e-6f && c.g <= 1.0f + 1e-6f);
        }
    CHECK(bad == 0);
}

TEST_CASE_METHOD(ValidatedContext, "motion: a turning lit surface turns its normals with it",
                 "[motion][shading]") {
    // A plane lit by the fixed Lambert light (texture materials under a perspective camera),
    // turning about z at 1/6 turn per unit time, seen through a one-sample table at t = 0.75:
    // every pixel sees the plane turned by 45 degrees. A still plane turned 45 degrees by its
    // transform (normals turned on the CPU) is what it must look like; with rest-pose normals
    // the moving one would be lit as the unturned plane is.
    const int size = 48;
    const auto litPlane = [](const glm::dmat4& transform, scene::ObjectMotion motion,
                             scene::Shutter shutter) {
        scene::Scene s;
        s.name = "turning lit plane";
        s.camera = perspectiveCamera({0.0, 4.0, 3.0}, {0.0, 0.0, 0.0});
        s.shutter = shutter;
        scene::Material m;
        m.kind = scene::MaterialKind::texture; // no image: its base colour factor, lit
        m.texture.baseColorFactor = glm::vec4(1.0f);
        scene::Mesh plane = scene::makePlane({0.0, 0.0, 0.0}, {2.0, 2.0});
        plane.material = scene::addMaterial(s, m);
        const int object = scene::addObject(s, plane, transform);
        s.objects[std::size_t(object)].motion = motion;
        scene::validateScene(s);
        return s;
    };
    scene::ObjectMotion turning;
    turning.axis = {0.0, 0.0, 1.0};
    turning.turnsPerTime = 1.0 / 6.0;
    const scene::Scene moving = litPlane(glm::dmat4(1.0), turning, {0.0, 1.0});
    const scene::Scene still =
        litPlane(scene::motionBetween(turning, 0.0, 0.75), scene::ObjectMotion{}, {0.0, 0.0});
    const scene::Scene rest = litPlane(glm::dmat4(1.0), scene::ObjectMotion{}, {0.0, 0.0});

    sp::InterleavedTable oneMoment;
    oneMoment.name = "one sample at t = 0.75";
    oneMoment.subPixelBits = 1;
    oneMoment.dims.t = true;
    sp::Sample sample;
    sample.pos = {0.5, 0.5};
    sample.t = 0.75;
    oneMoment.samples = {sample};
    for (const BackendKind backend : {BackendKind::Grids, BackendKind::Multipass}) {
        INFO(toString(backend)); // the geometry shader's path and the vertex shader's
        ForwardRun run(ctx, moving, forwardSettings(backend, size, size, 1, oneMoment));
        REQUIRE(run.plan.dims == std::vector<std::string>{"x", "y", "t"});
        const io::Image a = run.render().image;
        const io::Image b =
            ForwardRun(ctx, still, forwardSettings(backend, size, size, 1, oneMoment))
                .render()
                .image;
        const io::Image flat =
            ForwardRun(ctx, rest, forwardSettings(backend, size, size, 1, oneMoment))
                .render()
                .image;
        const float centre = a.at(size / 2, size / 2).r;
        INFO("centre: turning " << centre << ", turned still " << b.at(size / 2, size / 2).r
                                << ", unturned " << flat.at(size / 2, size / 2).r);
        CHECK(std::abs(centre - flat.at(size / 2, size / 2).r) > 0.2f); // its light changed
        // The same pose two ways: equal up to float rounding (an edge sample could flip,
        // hence the mean).
        double difference = 0;
        for (std::size_t i = 0; i < a.pixelCount(); ++i)
            difference += std::abs(double(a.data()[i].r) - double(b.data()[i].r));
        CHECK(difference / double(a.pixelCount()) < 1e-3);
        CHECK(std::abs(centre - b.at(size / 2, size / 2).r) < 1e-4f);
    }
}
