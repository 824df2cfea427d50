#include "weave/render/session.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "weave/render/backends/volume_pass.hpp"
#include "weave/scene/render_geometry.hpp"
#include "weave/scene/scene_loader.hpp"
#include "weave/vk/context.hpp"

namespace weave::render {

RenderSession::RenderSession(const vulkan::Context& ctx, const RenderRequest& request,
                             scene::Scene scene)
    : ctx_(ctx), scene_(std::move(scene)) {
    // With the scene's features: moving scenes default to xyt tables, volumes to the
    // slice-offset table.
    PlannedFrame planned = planFrame(request, scene_, PlanLimits::fromDevice(ctx_.info()));
    settings_ = std::move(planned.settings);
    plan_ = std::move(planned.plan);
    build();
}

RenderSession::RenderSession(const vulkan::Context& ctx, const RenderRequest& request)
    : RenderSession(
          ctx, request,
          scene::loadScene(request.scene, request.settings.width, request.settings.height)) {}

RenderSession::~RenderSession() = default;

FrameResult RenderSession::renderFrame() {
    return backend_->renderFrame();
}

void RenderSession::setCamera(const scene::Camera& camera) {
    if (camera.type != scene_.camera.type)
        throw RenderError(scene_.name + ": setCamera cannot change the camera type");
    changeView(scene_.camera, camera);
}

void RenderSession::setShutter(const scene::Shutter& shutter) {
    const bool open = shutter.close > shutter.open;
    if (!std::isfinite(shutter.open) || !std::isfinite(shutter.close) ||
        shutter.close < shutter.open)
        throw RenderError(scene_.name + ": setShutter: the shutter must be finite, open <= close");
    if (open != (scene_.shutter.close > scene_.shutter.open))
        throw RenderError(scene_.name + ": setShutter cannot open or close the shutter (the plan's "
                                        "time dimension)");
    changeView(scene_.shutter, shutter);
}

template <class T>
void RenderSession::changeView(T& field, const T& value) {
    const T previous = std::exchange(field, value);
    try {
        updateView();
    } catch (...) {
        // The failure may have come after the GPU scene was rewritten: the previous view,
        // which was applied before, is applied again.
        field = previous;
        updateView();
        throw;
    }
}

void RenderSession::build() {
    const scene::RenderGeometry geometry =
        scene::buildRenderGeometry(scene_, settings_.width, settings_.height);
    gpuScene_ = std::make_unique<GpuScene>(uploadScene(ctx_, scene_, geometry, plan_));
    output_ = std::make_shared<OutputRoute>();
    const OutputRouteScope scope(output_);
    backend_ = plan_.volume ? makeVolumeBackend(ctx_, plan_, scene_, settings_)
                            : makeBackend(ctx_, plan_, *gpuScene_, settings_);
    if (scope.bound() != 1)
        throw RenderError("backend " + toString(plan_.backend) + " made " +
                          std::to_string(scope.bound()) + " output read-backs, not 1");
}

void RenderSession::setTable(const sp::InterleavedTable& table) {
    if (!settings_.table)
        throw RenderError(scene_.name + ": setTable on a session without a table");
    backend_->setTable(table);
    settings_.table = table;
}

void RenderSession::setOutput(bool toHost, OutputRecorder recorder) {
    output_->toHost = toHost;
    output_->recorder = std::move(recorder);
}

io::Image RenderSession::downloadOutput() const {
    if (!output_->image || output_->layout == vk::ImageLayout::eUndefined)
        throw RenderError(scene_.name + ": downloadOutput before the first frame");
    return downloadImageIn(ctx_, *output_->image, output_->layout);
}

void RenderSession::updateView() {
    // Everything that may reject the view (a vertex that does not fit a float) runs on the
    // CPU first, before the GPU scene is touched.
    const scene::RenderGeometry geometry =
        scene::buildRenderGeometry(scene_, settings_.width, settings_.height);
    updateSceneView(ctx_, *gpuScene_, scene_, geometry);
    backend_->updateView(scene_);
}

} // namespace weave::render
