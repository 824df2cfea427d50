// A persistent renderer for interactive front ends (weave-demo): one scene through one
// backend, frame after frame, on a Context that the caller owns and that outlives the
// session. renderScene() (renderer.hpp) makes a Context per call; a window needs one
// Context for its swapchain and every pane, so it makes sessions on it instead.
//
// A session holds the scene, the resolved settings, the frame plan, the GPU scene and the
// backend, all made once. A new camera or shutter changes only what depends on the view:
// setCamera() and setShutter() rebuild the render geometry on the CPU, rewrite the
// camera-relative vertices into the GPU scene's own buffer (updateSceneView) and let the
// backend rewrite its per-layer transforms, push templates, posed vertices and frusta
// (Backend::updateView); pipelines, gather and mask tables, textures, images and descriptor
// sets stay. The frame after that is bit for bit the one a fresh session with that camera or
// shutter renders. A settings change (table, backend, filter, size) is a new session.
//
// Threading and lifetime as for the Context (context.hpp): one thread records and submits;
// renderFrame() waits for its frame, so the session can be destroyed or rebuilt whenever no
// renderFrame() is running.
#pragma once

#include <memory>

#include "weave/render/backend.hpp"
#include "weave/render/frame.hpp"
#include "weave/render/frame_plan.hpp"
#include "weave/render/gpu_scene.hpp"
#include "weave/render/output_route.hpp"
#include "weave/render/renderer.hpp"
#include "weave/scene/scene.hpp"

namespace weave::vulkan {
class Context;
}

namespace weave::render {

class RenderSession {
public:
    // Resolves request's backend and table and plans `scene` against ctx's limits
    // (planFrame), uploads it and makes the backend: the one setup path of renderScene, the
    // demo's panes and compare's table references. `scene` must have been made (or loaded) for
    // request.settings' size, as loadScene does. request.repeat, warmup and context are not
    // used. Throws as renderScene: RenderError, sp::TableError, resolve::ResolveError,
    // scene::SceneError, vulkan::VulkanError.
    RenderSession(const vulkan::Context& ctx, const RenderRequest& request, scene::Scene scene);
    // The same, loading request.scene (a built-in name or a file) at the settings' size.
    RenderSession(const vulkan::Context& ctx, const RenderRequest& request);
    RenderSession(const RenderSession&) = delete;
    RenderSession& operator=(const RenderSession&) = delete;
    ~RenderSession();

    // Records, submits and waits for one frame (Backend::renderFrame).
    FrameResult renderFrame();

    // Replaces the scene's camera and updates the GPU scene and the backend for it (see
    // above); the plan stays (a camera does not change what a frame needs, as long as its
    // type stays: changing pixel <-> perspective is a RenderError). Whatever it throws
    // (scene::SceneError for a camera whose camera-relative vertices do not fit a float,
    // Vulkan errors) leaves the session as it was: the previous camera is applied again.
    // Should even that fail, its error is thrown instead and the session may only be destroyed.
    void setCamera(const scene::Camera& camera);

    // Replaces the scene's shutter (a moving scene's next frame: the demo clock) and updates
    // as setCamera does; the plan stays, so the shutter must keep its length's sign (open vs
    // closed: whether the frame has a time dimension), else RenderError. Throws as setCamera,
    // leaving the session as it was.
    void setShutter(const scene::Shutter& shutter);

    // Replaces the table (Backend::setTable: the same layout, only the positions change);
    // settings().table follows. Throws RenderError, leaving the session as it was.
    void setTable(const sp::InterleavedTable& table);

    // Where each frame's image goes (output_route.hpp): with toHost false renderFrame()'s
    // FrameResult::image is empty and nothing is copied to the host; `recorder`, when set, is
    // recorded into every frame's command buffer after the last write of the output (the
    // demo's panes encode and composite it on the GPU). The next frame follows it.
    void setOutput(bool toHost, OutputRecorder recorder);
    // The last frame's image, read back now (one submission and wait): for the occasional
    // EXR when frames do not go to the host. RenderError before the first frame.
    io::Image downloadOutput() const;

    const scene::Scene& scene() const { return scene_; }
    const RenderSettings& settings() const { return settings_; }
    const FramePlan& plan() const { return plan_; }
    // The scene on the GPU at the current camera and shutter (a DepthPass draws it too).
    const GpuScene& gpuScene() const { return *gpuScene_; }

private:
    // The GPU scene and backend for scene_ as it is now.
    void build();
    // The GPU scene and backend brought to scene_'s camera and shutter.
    void updateView();
    // Sets `field` (scene_.camera or scene_.shutter) to `value` and updates the view; on
    // failure puts the previous value back, updates again and rethrows.
    template <class T>
    void changeView(T& field, const T& value);

    const vulkan::Context& ctx_;
    scene::Scene scene_;
    RenderSettings settings_;
    FramePlan plan_;
    // Heap-held so that its address, which the backend keeps, survives moves of the session.
    std::unique_ptr<GpuScene> gpuScene_;
    std::unique_ptr<Backend> backend_;
    std::shared_ptr<OutputRoute> output_; // bound to the backend's OutputReadback in build()
};

} // namespace weave::render
