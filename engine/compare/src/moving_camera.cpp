#include "weave/compare/moving_camera.hpp"

#include <cmath>
#include <memory>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

#include "weave/compare/metrics.hpp"
#include "weave/compare/sweep.hpp"
#include "weave/render/depth_pass.hpp"
#include "weave/render/session.hpp"
#include "weave/render/table_request.hpp"
#include "weave/scene/scene_loader.hpp"

namespace weave::compare {

namespace {

constexpr int kReferencePassSpp = 64;
constexpr std::uint32_t kReferenceFirstSeed = 1000001; // as ReferenceOptions::firstSeed
constexpr double kCutSteps = 40.0;

void validate(const MovingCameraRequest& r) {
    auto fail = [](const std::string& what) { throw CompareError("moving camera: " + what); };
    if (r.width < 1 || r.height < 1 || r.width > 8192 || r.height > 8192)
        fail("size " + std::to_string(r.width) + "x" + std::to_string(r.height) +
             " must be 1 to 8192 a side");
    if (r.frames < 1 || r.frames > 1024)
        fail("frames " + std::to_string(r.frames) + " must be between 1 and 1024");
    if (r.cutAt != -1 && (r.cutAt < 1 || r.cutAt >= r.frames))
        fail("the cut at frame " + std::to_string(r.cutAt) + " must be inside frames 1 to " +
             std::to_string(r.frames - 1));
    if (!(r.alpha > 0.0f && r.alpha <= 1.0f))
        fail("alpha " + std::to_string(r.alpha) + " must be in (0, 1]");
    if (r.referenceSpp < 2 * kReferencePassSpp || r.referenceSpp % (2 * kReferencePassSpp) != 0)
        fail("reference spp " + std::to_string(r.referenceSpp) +
             " must be a positive multiple of 128 (an even number of 64-spp passes)");
}

render::RenderRequest requestFor(const MovingCameraRequest& r, render::TableRequest table, int spp,
                                 std::uint32_t seed) {
    render::RenderRequest request;
    request.scene = r.scene;
    request.settings.width = r.width;
    request.settings.height = r.height;
    request.settings.spp = spp;
    request.backendName = "mask";
    request.table = std::move(table);
    request.seed = seed;
    return request;
}

struct FrameReference {
    io::Image image;
    double rmseEstimate = 0, lowpassRmseEstimate = 0; // reference.hpp's half-split estimate
};

io::Image meanOf(const std::vector<io::Image>& images) {
    io::Image mean(images.front().width(), images.front().height());
    const float scale = 1.0f / float(images.size());
    for (const io::Image& image : images)
        for (std::size_t i = 0; i < image.pixelCount(); ++i) {
            io::Rgba& m = mean.data()[i];
            const io::Rgba& v = image.data()[i];
            m = {m.r + v.r * scale, m.g + v.g * scale, m.b + v.b * scale, m.a + v.a * scale};
        }
    return mean;
}

// The mean of the passes, each brought to `camera` first, and the error estimate of its
// even and odd halves.
FrameReference referenceAt(const std::vector<std::unique_ptr<render::RenderSession>>& passes,
                           const scene::Camera& camera) {
    std::vector<io::Image> all, halves[2];
    for (std::size_t p = 0; p < passes.size(); ++p) {
        passes[p]->setCamera(camera);
        all.push_back(passes[p]->renderFrame().image);
        halves[p % 2].push_back(all.back());
    }
    const io::Image a = meanOf(halves[0]), b = meanOf(halves[1]);
    return {meanOf(all), rmse(a, b) / 2.0, lowpassRmse(a, b) / 2.0};
}

} // namespace

CameraPath CameraPath::parse(const std::string& text) {
    const auto colon = text.find(':');
    const std::string kind = text.substr(0, colon);
    CameraPath path;
    if (kind == "yaw")
        path.kind = Kind::Yaw;
    else if (kind == "truck")
        path.kind = Kind::Truck;
    else
        throw CompareError("camera path '" + text + "': expected yaw:DEG or truck:DIST");
    if (colon == std::string::npos)
        throw CompareError("camera path '" + text + "': the step per frame is missing");
    const std::string number = text.substr(colon + 1);
    std::size_t used = 0;
    try {
        path.perFrame = std::stod(number, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != number.size() || !std::isfinite(path.perFrame))
        throw CompareError("camera path '" + text + "': the step '" + number +
                           "' is not a finite number");
    return path;
}

std::string CameraPath::toString() const {
    std::ostringstream s;
    s << (kind == Kind::Yaw ? "yaw:" : "truck:") << perFrame;
    return s.str();
}

scene::Camera CameraPath::at(const scene::Camera& base, double steps) const {
    scene::Camera camera = base;
    const glm::dvec3 up = glm::normalize(base.up);
    const glm::dvec3 view = base.target - base.eye;
    if (kind == Kind::Yaw) {
        const glm::dmat4 turn = glm::rotate(glm::dmat4(1.0), glm::radians(perFrame * steps), up);
        camera.target = base.eye + glm::dvec3(turn * glm::dvec4(view, 0.0));
    } else {
        const glm::dvec3 right = glm::normalize(glm::cross(view, up));
        camera.eye += right * (perFrame * steps);
        camera.target += right * (perFrame * steps);
    }
    return camera;
}

std::vector<MovingCameraRow> runMovingCamera(const vulkan::Context& ctx,
                                             const MovingCameraRequest& r) {
    validate(r);
    const scene::Scene scene = scene::loadScene(r.scene, r.width, r.height);
    if (sceneKindOf(scene.features()) != SceneKind::Flat)
        throw CompareError("moving camera: scene '" + r.scene + "' is " +
                           compare::toString(sceneKindOf(scene.features())) +
                           "; only flat scenes have a still reference per camera");
    if (scene.camera.type != scene::CameraType::perspective)
        throw CompareError("moving camera: scene '" + r.scene +
                           "' has a pixel camera; a camera path needs a perspective one");
    render::TableRequest table = render::requestTable(r.table);
    const sp::InterleavedTable base = *table.table;
    if (const std::string problem = temporal::variationProblem(r.variation, &base);
        !problem.empty())
        throw CompareError("moving camera: variation " + temporal::toString(r.variation) + " on " +
                           r.table + ": " + problem);
    const int spp = int(std::lround(base.samplesPerPixel()));
    render::RenderSession session(ctx, requestFor(r, std::move(table), spp, 1), scene);
    render::DepthPass depth(ctx, session);
    render::GpuReprojection clamped(ctx, {.alpha = r.alpha, .clampHistory = true});
    render::GpuReprojection plain(ctx, {.alpha = r.alpha, .clampHistory = false});
    session.setOutput(true, [&](const vk::raii::CommandBuffer& cmd, const vulkan::Image& image,
                                vk::ImageLayout layout) {
        depth.record(cmd);
        const scene::CameraMatrices& matrices = session.gpuScene().matrices;
        clamped.record(cmd, image, layout, depth.depth(), matrices);
        plain.record(cmd, image, layout, depth.depth(), matrices,
                     vk::ImageLayout::eDepthReadOnlyOptimal);
    });
    std::vector<std::unique_ptr<render::RenderSession>> passes;
    for (int p = 0; p < r.referenceSpp / kReferencePassSpp; ++p)
        passes.push_back(std::make_unique<render::RenderSession>(
            ctx,
            requestFor(r, render::TableRequest::random(), kReferencePassSpp,
                       kReferenceFirstSeed + std::uint32_t(p)),
            scene));

    std::vector<MovingCameraRow> rows;
    for (int f = 0; f < r.frames; ++f) {
        const bool cut = f == r.cutAt;
        const double steps = f + (r.cutAt >= 0 && f >= r.cutAt ? kCutSteps : 0.0);
        const scene::Camera camera = r.path.at(scene.camera, steps);
        session.setCamera(camera);
        depth.updateView();
        if (r.variation != temporal::Variation::Static)
            session.setTable(temporal::tableOfFrame(base, r.variation, std::uint64_t(f)));
        if (cut) {
            clamped.reset();
            plain.reset();
        }
        const io::Image frame = session.renderFrame().image;
        const FrameReference reference = referenceAt(passes, camera);
        auto row = [&](const std::string& name, const io::Image& image,
                       render::ReprojectionCounts counts) {
            rows.push_back({f, name, rmse(image, reference.image),
                            lowpassRmse(image, reference.image), reference.rmseEstimate,
                            reference.lowpassRmseEstimate, counts});
        };
        row("none", frame, {});
        row("reproject-clamp", clamped.downloadOutput(), clamped.counts());
        row("reproject", plain.downloadOutput(), plain.counts());
    }
    return rows;
}

} // namespace weave::compare
