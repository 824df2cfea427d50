#include <string>

#include "weave/render/backend.hpp"

// Each backend family declares its factory in its own header.
#include "weave/render/backends/forward_backends.hpp"
#include "weave/render/backends/mask_backend.hpp"

namespace weave::render {

void Backend::setTable(const sp::InterleavedTable& table) {
    throw RenderError("backend " + toString(kind()) + " cannot replace its table (with " +
                      table.name + ") in place: only mask can");
}

std::unique_ptr<Backend> makeBackend(const vulkan::Context& ctx, const FramePlan& plan,
                                     const GpuScene& scene, const RenderSettings& settings) {
    if (plan.backend != settings.backend)
        throw RenderError("makeBackend: the plan is for backend " + toString(plan.backend) +
                          ", the settings ask for " + toString(settings.backend));
    if (plan.volume)
        throw RenderError("makeBackend: a volume plan is rendered by makeVolumeBackend "
                          "(backends/volume_pass.hpp), which takes the scene's volume");
    switch (plan.backend) {
    case BackendKind::Ssaa:
        return makeSsaaBackend(ctx, plan, scene, settings);
    case BackendKind::Grids:
        return makeGridsBackend(ctx, plan, scene, settings, false);
    case BackendKind::Multipass:
        return makeGridsBackend(ctx, plan, scene, settings, true);
    case BackendKind::Msaa:
        return makeMsaaBackend(ctx, plan, scene, settings);
    case BackendKind::Mask:
        return makeMaskBackend(ctx, plan, scene, settings);
    }
    throw RenderError("makeBackend: backend value " + std::to_string(int(plan.backend)) +
                      " is none of BackendKind's");
}

} // namespace weave::render
