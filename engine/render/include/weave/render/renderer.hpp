// The facade the CLI calls: one request (scene, options) -> one report (image, timings,
// plan, device). It owns the Vulkan context for the call.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "weave/render/frame.hpp"
#include "weave/render/frame_plan.hpp"
#include "weave/render/table_request.hpp"
#include "weave/vk/context.hpp"

namespace weave::render {

struct RenderRequest {
    std::string scene; // built-in name or file
    // width, height, spp, filter, shading, shadingCost are used as given; backend, table and
    // random are filled from backendName and table.
    RenderSettings settings;
    std::string backendName; // "" = default: mask for xy tables, grids otherwise
    // Default: defaultTableFor(settings.spp) (mask, grids, multipass); Random: the random
    // scheme (mask only, settings.spp samples); Table: that table, used as it is. Made by
    // requestTable (table_request.hpp) from a user's words, or TableRequest::of.
    TableRequest table;
    std::uint32_t seed = 1; // the random scheme's seed (same seed -> same image)
    int repeat = 1;         // timed frames (>= 1)
    int warmup = 1;         // untimed frames before them (>= 0)
    vulkan::ContextOptions context;
};

struct RenderReport {
    FrameResult frame; // the image of the last run; timings = per-field medians over runs
    PassTimings minTimings;
    PassTimings maxTimings;
    double wallMs = 0; // median wall time of renderFrame()
    FramePlan plan;
    std::string device;
    std::string scene;
    int repeat = 1;
    std::size_t validationMessages = 0; // with validation on; tests require 0
    // What the library does not print itself (it writes nothing to stderr): the loader's
    // warnings (what it approximated or ignored, e.g. glTF animation not evaluated), and the
    // layer's summary of the messages counted in validationMessages ("" when none).
    std::vector<std::string> warnings;
    std::string validationSummary;

    // The keys of DESIGN.md section 7: device, backend, pattern, spp, filter, width, height,
    // raster_ms, resolve_ms, total_ms, wall_ms, modelled_cost, hardware_cost (hardwareCost()),
    // nan_samples; also
    // empty_pixels, min / max (raster_ms, resolve_ms, total_ms), repeat, scene, shading,
    // shading_cost, validation_messages.
    nlohmann::json toJson() const;
    // The plan's hardware cost (hardware_cost.hpp) with the frame's samples shaded where the
    // backend counts them (mask).
    HardwareCost hardwareCost() const;
};

// The shipped interleaved table for spp samples per pixel with the dimensions `dims`:
// il-4x4-<spp>[-<dims.shortName()>] when shipped, else il-2x2-...; RenderError when neither
// is. xy alone gives il-4x4-<spp>; with t il-4x4-<spp>-xyt, with light ...-xyl, with lens
// ...-xy-lens.
std::string defaultTableFor(int spp, const sp::DimSet& dims = {});
// The dimensions a scene asks of its table beyond xy (DESIGN.md section 4): t when something
// moves, lens with an aperture, light with an area light. Volumes take xys tables of their own
// (kDefaultVolumeTable).
sp::DimSet tableDimsFor(const scene::SceneFeatures& features);
// The table of a volume scene when none is given: interleaved slice offsets over 4x4 grids.
inline constexpr const char* kDefaultVolumeTable = "il-4x4-1-xys";

// The backend and table a request resolves to: request.table as it is, or for the default
// the shipped table that fits (loaded through requestTable); RenderError / sp::TableError
// for a combination that cannot be. settings.spp becomes the table's samples per pixel when
// it has a table. With the scene's features, a default table fits the scene
// (defaultTableFor(spp, tableDimsFor(features))).
RenderSettings resolveSettings(const RenderRequest& request,
                               const scene::SceneFeatures* features = nullptr);

// The settings and the plan of a request on a scene against `limits`: the one place where a
// request becomes what a frame needs (planScene and RenderSession, and through the session
// renderScene and compare's references, call it). Throws as resolveSettings and
// makeFramePlan.
struct PlannedFrame {
    RenderSettings settings;
    FramePlan plan;
};
PlannedFrame planFrame(const RenderRequest& request, const scene::Scene& scene,
                       const PlanLimits& limits);

// The plan of the request against the default PlanLimits: no Vulkan device needed. Throws
// RenderError, scene::SceneError, sp::TableError, resolve::ResolveError for bad requests.
FramePlan planScene(const RenderRequest& request);

// Loads the scene, makes the context and a RenderSession on it (session.hpp: plan against
// the device's limits, upload, backend), renders warmup + repeat frames. Validation
// messages (when on) are printed on stderr and counted in the report. Throws as planScene,
// RenderError for a backend not built, vulkan::VulkanError.
RenderReport renderScene(const RenderRequest& request);
// The same on a context the caller owns and keeps (request.context is not used): a sweep
// renders every configuration on one context (one device, one pipeline cache). The report's
// validationMessages are the messages the context logged during this call; what the context
// logs when it is destroyed is the caller's to count.
RenderReport renderScene(const RenderRequest& request, const vulkan::Context& ctx);

} // namespace weave::render
