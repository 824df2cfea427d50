#include "weave/render/backend.hpp"

// Each backend family declares its factory in its own header; a family whose header is not
// in the tree yet is reported as not built.
#if __has_include("weave/render/backends/forward_backends.hpp")
#include "weave/render/backends/forward_backends.hpp"
#define WEAVE_HAVE_FORWARD_BACKENDS 1
#endif
#if __has_include("weave/render/backends/mask_backend.hpp")
#include "weave/render/backends/mask_backend.hpp"
#define WEAVE_HAVE_MASK_BACKEND 1
#endif

namespace weave::render {

std::unique_ptr<Backend> makeBackend(const vulkan::Context& ctx, const FramePlan& plan,
                                     const GpuScene& scene, const RenderSettings& settings) {
    if (plan.backend != settings.backend)
        throw RenderError("makeBackend: the plan is for backend " + toString(plan.backend) +
                          ", the settings ask for " + toString(settings.backend));
    if (plan.hasVolume)
        throw RenderError("makeBackend: a volume plan is rendered by makeVolumeBackend "
                          "(backends/volume_pass.hpp), which takes the scene's volume");
    switch (plan.backend) {
#ifdef WEAVE_HAVE_FORWARD_BACKENDS
    case BackendKind::Ssaa: return makeSsaaBackend(ctx, plan, scene, settings);
    case BackendKind::Grids: return makeGridsBackend(ctx, plan, scene, settings, false);
    case BackendKind::Multipass: return makeGridsBackend(ctx, plan, scene, settings, true);
    case BackendKind::Msaa: return makeMsaaBackend(ctx, plan, scene, settings);
#endif
#ifdef WEAVE_HAVE_MASK_BACKEND
    case BackendKind::Mask: return makeMaskBackend(ctx, plan, scene, settings);
#endif
    default: break;
    }
    throw RenderError("backend " + toString(plan.backend) + " is not built yet");
}

} // namespace weave::render
