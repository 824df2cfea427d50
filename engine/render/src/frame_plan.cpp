#include "weave/render/frame_plan.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include "mask/mask_interop.h"
#include "weave/render/backends/shadow_pass.hpp"
#include "weave/render/backends/volume_pass.hpp"
#include "weave/vk/device_info.hpp"
#include "weave/vk/memory.hpp"

namespace weave::render {

namespace {

constexpr vk::Format kSampleFormat = vk::Format::eR32G32B32A32Sfloat;
constexpr vk::Format kDepthFormat = vk::Format::eD32Sfloat;
constexpr vk::Format kCoverageFormat = vk::Format::eR64Uint; // a buffer of uint64 slots

[[noreturn]] void fail(const std::string& message) {
    throw RenderError(message);
}

std::string sizeText(std::uint64_t w, std::uint64_t h) {
    return std::to_string(w) + "x" + std::to_string(h);
}

PlanMaterials materialsOf(const scene::SceneFeatures& f) {
    return {f.usesFlat,      f.usesVertexColor, f.usesChecker,
            f.usesZonePlate, f.usesTexture,     f.usesAlphaMask};
}

// The sample buffer of a table over the screen (frame.hpp's contract).
void addSampleBuffer(FramePlan& plan, const sp::InterleavedTable& table) {
    plan.layers = static_cast<std::uint32_t>(table.sampleCount());
    plan.gridWidth =
        static_cast<std::uint32_t>((plan.width + table.tileWidth - 1) / table.tileWidth);
    plan.gridHeight =
        static_cast<std::uint32_t>((plan.height + table.tileHeight - 1) / table.tileHeight);
    plan.attachments.push_back(
        {"samples", kSampleFormat, plan.gridWidth, plan.gridHeight, plan.layers, 1});
}

// The mask's coverage buffer and its bands (planMaskBands under the plan's limits): one
// uint64 slot per sample of the largest mask for each pixel of the band, the largest band's.
void planBands(FramePlan& plan, const PlanLimits& limits, int lattice, std::uint32_t slots) {
    MaskPlan& mask = plan.mask.emplace();
    mask.bands = planMaskBands(plan.width, plan.height, limits.maxImageDimension2D,
                               limits.bandMemoryBudget, maskCoverageBytesPerPixel(slots));
    mask.lattice = static_cast<std::uint32_t>(lattice);
    mask.coverageSlots = slots;
    std::uint32_t bandWidth = 0;
    std::uint32_t bandHeight = 0;
    for (const MaskBand& b : mask.bands) {
        bandWidth = std::max(bandWidth, static_cast<std::uint32_t>(b.width));
        bandHeight = std::max(bandHeight, static_cast<std::uint32_t>(b.height));
    }
    plan.attachments.push_back({"coverage", kCoverageFormat, bandWidth, bandHeight, slots, 1});
}

const sp::InterleavedTable& requireTable(const RenderSettings& settings) {
    if (!settings.table)
        fail("backend " + toString(settings.backend) + " needs an interleaved table (--pattern)");
    return *settings.table;
}

void requireBox(const RenderSettings& settings) {
    if (settings.filter.kind != resolve::FilterKind::Box || settings.filter.hdrRobust)
        fail("backend " + toString(settings.backend) + " resolves with the box filter only, not " +
             settings.filter.name() + ": use --backend grids or mask for other filters");
}

std::string rasterPipeline(const std::string& base, const FramePlan& plan) {
    return plan.needsTextures ? base + "+textures" : base;
}

// The random scheme's sample buffer: spp layers of W x H (frame.hpp, 1x1 tile).
void addRandomSampleBuffer(FramePlan& plan, const PlanLimits& limits) {
    plan.layers = static_cast<std::uint32_t>(plan.random->spp);
    plan.gridWidth = static_cast<std::uint32_t>(plan.width);
    plan.gridHeight = static_cast<std::uint32_t>(plan.height);
    const PlanAttachment samples{"samples",       kSampleFormat, plan.gridWidth,
                                 plan.gridHeight, plan.layers,   1};
    if (plan.layers > limits.maxImageArrayLayers)
        fail("pattern random: " + std::to_string(plan.layers) +
             " samples per pixel pass "
             "maxImageArrayLayers " +
             std::to_string(limits.maxImageArrayLayers));
    if (samples.bytes() > limits.randomSampleBufferBudget)
        fail("pattern random: the sample buffer of " + sizeText(plan.width, plan.height) + " x " +
             std::to_string(plan.layers) + " samples takes " + std::to_string(samples.bytes()) +
             " bytes, more than the budget of " + std::to_string(limits.randomSampleBufferBudget) +
             ": use fewer --spp (and average several --seed passes) or a smaller --size");
    plan.attachments.push_back(samples);
}

// The triangle setup pass and its tables (setup.comp), before the bands: the shade pass's
// planes and the coverage pass's set-up, a texel buffer (one row of texels here).
void planTriangleSetup(FramePlan& plan, std::size_t triangles, const PlanLimits& limits) {
    const vk::Extent2D extent = maskSetupExtent(triangles, limits.maxImageDimension2D);
    plan.attachments.push_back(
        {"triangle setup", vk::Format::eR32G32B32A32Sfloat, extent.width, extent.height, 1, 1});
    const std::uint64_t texels =
        std::uint64_t{gpu::kMaskCoverageSetupTexels} * std::max<std::size_t>(triangles, 1);
    if (texels > limits.maxTexelBufferElements)
        fail("backend mask: the coverage set-up of " + std::to_string(triangles) +
             " triangles needs " + std::to_string(texels) +
             " texels, more than maxTexelBufferElements " +
             std::to_string(limits.maxTexelBufferElements) + ": use --backend grids");
    plan.attachments.push_back({"coverage setup", vk::Format::eR32G32B32A32Uint,
                                static_cast<std::uint32_t>(texels), 1, 1, 1});
    plan.passes.push_back({"triangle setup", "compute"});
}

void planMaskRandom(FramePlan& plan, std::size_t triangles, const PlanLimits& limits) {
    planBands(plan, limits, plan.random->lattice(), static_cast<std::uint32_t>(plan.random->spp));
    addRandomSampleBuffer(plan, limits);
    planTriangleSetup(plan, triangles, limits);
    for (std::size_t i = 0; i < plan.mask->bands.size(); ++i) {
        plan.passes.push_back({"coverage band " + std::to_string(i), "graphics"});
        plan.passes.push_back({"shade band " + std::to_string(i), "compute"});
    }
    plan.passes.push_back({"resolve", "compute"});
    plan.pipelines = {"mask.coverage", "mask.setup", rasterPipeline("mask.shade (random)", plan),
                      "resolve.random"};
}

void planMask(FramePlan& plan, const RenderSettings& s, std::size_t triangles,
              const PlanLimits& limits) {
    if (plan.random) return planMaskRandom(plan, triangles, limits);
    const sp::InterleavedTable& table = requireTable(s);
    if (!table.dims.onlyXY())
        fail("backend mask serves xy tables only; table " + table.name + " has dims " +
             table.dims.shortName() + ": use --backend grids");
    planBands(plan, limits, table.lattice(), maskSlots(table));
    const bool inShade = s.maskResolve == MaskResolve::Auto && masksResolveInShade(table, s.filter);
    plan.mask->resolveInShade = inShade;
    addSampleBuffer(plan, table);
    if (inShade) plan.attachments.pop_back(); // the grids' sizes, no buffer
    planTriangleSetup(plan, triangles, limits);
    for (std::size_t i = 0; i < plan.mask->bands.size(); ++i) {
        plan.passes.push_back({"coverage band " + std::to_string(i), "graphics"});
        plan.passes.push_back(
            {(inShade ? "shade+resolve band " : "shade band ") + std::to_string(i), "compute"});
    }
    if (inShade) {
        plan.pipelines = {"mask.coverage", "mask.setup",
                          rasterPipeline("mask.shade+resolve", plan)};
        return;
    }
    plan.passes.push_back({"resolve", "compute"});
    plan.pipelines = {"mask.coverage", "mask.setup", rasterPipeline("mask.shade", plan),
                      "resolve.gather"};
}

void planGrids(FramePlan& plan, const RenderSettings& s, const PlanLimits& limits, bool multipass) {
    const sp::InterleavedTable& table = requireTable(s);
    addSampleBuffer(plan, table);
    if (!multipass && plan.layers > limits.maxFramebufferLayers)
        fail("backend grids renders the " + std::to_string(plan.layers) +
             " grids as the layers of one pass, more than maxFramebufferLayers " +
             std::to_string(limits.maxFramebufferLayers) + ": use --backend multipass");
    if (plan.layers > limits.maxImageArrayLayers)
        fail("the table's " + std::to_string(plan.layers) + " samples pass maxImageArrayLayers " +
             std::to_string(limits.maxImageArrayLayers) + " of the sample buffer");
    if (plan.needsDepth)
        plan.attachments.push_back({"depth", kDepthFormat, plan.gridWidth, plan.gridHeight,
                                    multipass ? 1 : plan.layers, 1});
    if (multipass) {
        for (std::uint32_t k = 0; k < plan.layers; ++k)
            plan.passes.push_back({"grid " + std::to_string(k), "graphics"});
    } else {
        plan.passes.push_back({"grids", "graphics"});
        plan.cullSampleMisses = true;
    }
    plan.passes.push_back({"resolve", "compute"});
    plan.pipelines = {rasterPipeline(multipass ? "multipass.raster" : "grids.raster", plan),
                      "resolve.gather"};
    addShadowMaps(plan, limits, multipass);
}

void planSsaa(FramePlan& plan, const RenderSettings& s, const PlanLimits& limits) {
    requireBox(s);
    const auto root = [](int n) {
        const int r = static_cast<int>(std::lround(std::sqrt(static_cast<double>(n))));
        return r * r == n ? r : 0;
    };
    int sy = root(s.spp), sx = sy;
    if (sy == 0 && s.spp % 2 == 0 && root(s.spp / 2) > 0) {
        sy = root(s.spp / 2);
        sx = 2 * sy;
    }
    if (sy == 0)
        fail("backend ssaa needs spp = n^2 or 2 n^2 (1, 2, 4, 8, 9, 16, ...), not " +
             std::to_string(s.spp));
    const std::uint64_t w = std::uint64_t(sx) * plan.width, h = std::uint64_t(sy) * plan.height;
    if (std::max(w, h) > limits.maxImageDimension2D)
        fail("backend ssaa: the supersampled image " + sizeText(w, h) +
             " passes maxImageDimension2D " + std::to_string(limits.maxImageDimension2D));
    plan.ssaa = SsaaPlan{static_cast<std::uint32_t>(sx), static_cast<std::uint32_t>(sy)};
    const auto W = static_cast<std::uint32_t>(w), H = static_cast<std::uint32_t>(h);
    plan.attachments.push_back({"color", kSampleFormat, W, H, 1, 1});
    if (plan.needsDepth) plan.attachments.push_back({"depth", kDepthFormat, W, H, 1, 1});
    plan.passes = {{"raster", "graphics"}, {"downsample", "compute"}};
    plan.pipelines = {rasterPipeline("ssaa.raster", plan), "ssaa.downsample"};
}

void planMsaa(FramePlan& plan, const RenderSettings& s) {
    requireBox(s);
    if (s.spp != 4)
        fail("backend msaa is the driver's 4x MSAA: spp must be 4, not " + std::to_string(s.spp));
    const auto W = static_cast<std::uint32_t>(plan.width),
               H = static_cast<std::uint32_t>(plan.height);
    plan.attachments.push_back({"color", kSampleFormat, W, H, 1, 4});
    if (plan.needsDepth) plan.attachments.push_back({"depth", kDepthFormat, W, H, 1, 4});
    plan.passes = {{"raster", "graphics"}, {"resolve", "transfer"}};
    plan.pipelines = {rasterPipeline("msaa.raster", plan)};
}

// The dimensions beyond xy that the scene uses (DESIGN.md section 4): t only when something
// moves, lens only with an aperture; a table's other t / lens values are not used. Both need
// one rasterisation per sample at its own moment or lens point: grids or multipass.
void planSceneDims(FramePlan& plan, const scene::SceneFeatures& features,
                   const RenderSettings& settings) {
    const auto need = [&](bool used, const char* dim, const std::string& what,
                          const std::string& generate) {
        const auto at = std::find(plan.dims.begin(), plan.dims.end(), dim);
        if (!used) {
            if (at != plan.dims.end()) plan.dims.erase(at);
            return;
        }
        if (settings.table && at == plan.dims.end())
            fail("the scene has " + what + " but table " + plan.pattern + " has no " + dim +
                 " dimension: " + generate);
        const BackendKind b = settings.backend;
        if (b != BackendKind::Grids && b != BackendKind::Multipass)
            fail("the scene has " + what + ", which needs one rasterisation per sample: backend " +
                 toString(b) + " cannot render it; use --backend grids or multipass with a table " +
                 "with a " + dim + " dimension");
    };
    need(features.hasMotion, "t", "motion (an open shutter)",
         "use an xyt table (il-2x2-16-xyt, il-4x4-16-xyt, accum-1x1-16-xyt, il-4x4-4-xyt)");
    need(features.hasAperture, "lens", "a lens aperture (depth of field)",
         "use an xy-lens table (il-4x4-16-xy-lens, il-2x2-16-xy-lens, il-4x4-4-xy-lens, "
         "accum-1x1-16-xy-lens)");
    need(features.hasAreaLight, "light", "an area light (soft shadows)",
         "use an xyl table (il-4x4-16-xyl, il-2x2-16-xyl, il-4x4-4-xyl, accum-1x1-16-xyl)");
    need(features.hasVolume, "slice", "a volume (slice offsets per grid)",
         "use an xys table (il-4x4-1-xys, il-2x2-1-xys, or accum-1x1-1-xys without interleaving)");
}

} // namespace

PlanLimits PlanLimits::fromDevice(const vulkan::DeviceInfo& info) {
    PlanLimits limits;
    limits.maxImageDimension2D = info.limits.maxImageDimension2D;
    limits.maxFramebufferLayers = info.limits.maxFramebufferLayers;
    limits.maxImageArrayLayers = info.limits.maxImageArrayLayers;
    limits.bandMemoryBudget =
        std::min<std::uint64_t>(std::uint64_t{256} << 20, info.limits.maxStorageBufferRange);
    limits.maxTexelBufferElements = info.limits.maxTexelBufferElements;
    return limits;
}

std::uint64_t PlanAttachment::bytes() const {
    return std::uint64_t{width} * height * layers * samples * vulkan::texelSize(format);
}

std::vector<std::string> PlanMaterials::names() const {
    std::vector<std::string> out;
    if (flat) out.emplace_back("flat");
    if (vertexColor) out.emplace_back("vertexColor");
    if (checker) out.emplace_back("checker");
    if (zonePlate) out.emplace_back("zoneplate");
    if (texture) out.emplace_back("texture");
    if (alphaMask) out.emplace_back("alphaMask");
    return out;
}

vk::Extent2D maskSetupExtent(std::size_t triangles, std::uint32_t maxDimension) {
    const std::uint64_t width = std::clamp<std::uint64_t>(triangles, 1, maxDimension);
    const std::uint64_t height = std::uint64_t{gpu::kMaskSetupTexels} *
                                 ((std::max<std::uint64_t>(triangles, 1) + width - 1) / width);
    if (height > maxDimension)
        fail("backend mask: the triangle setup table of " + std::to_string(triangles) +
             " triangles needs " + std::to_string(width) + " x " + std::to_string(height) +
             " texels, more than maxImageDimension2D " + std::to_string(maxDimension) +
             ": use --backend grids");
    return {static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height)};
}

bool masksResolveInShade(const sp::InterleavedTable& table, const resolve::Filter& filter) {
    if (filter.kind != resolve::FilterKind::Box) return false;
    const sp::CellMasks masks = sp::buildCellMasks(table);
    for (int c = 0; c < table.cellCount(); ++c)
        if (masks.offsets[c + 1] == masks.offsets[c]) return false;
    return true;
}

bool FramePlan::usesGatherResolve() const {
    return backend == BackendKind::Mask || backend == BackendKind::Grids ||
           backend == BackendKind::Multipass;
}

const PlanAttachment* FramePlan::attachment(const std::string& name) const {
    for (const auto& a : attachments)
        if (a.name == name) return &a;
    return nullptr;
}

bool FramePlan::hasPass(const std::string& name) const {
    return std::any_of(passes.begin(), passes.end(),
                       [&](const PlanPass& p) { return p.name == name; });
}

bool FramePlan::hasPipeline(const std::string& name) const {
    return std::find(pipelines.begin(), pipelines.end(), name) != pipelines.end();
}

FramePlan makeFramePlan(const scene::SceneFeatures& features, const RenderSettings& settings,
                        const PlanLimits& limits) {
    if (settings.width < 1 || settings.height < 1 ||
        std::uint64_t(std::max(settings.width, settings.height)) > limits.maxImageDimension2D)
        fail("image size " +
             sizeText(std::uint64_t(std::max(settings.width, 0)),
                      std::uint64_t(std::max(settings.height, 0))) +
             " must lie in [1, " + std::to_string(limits.maxImageDimension2D) + "] per side");
    if (settings.spp < 1) fail("spp must be at least 1, not " + std::to_string(settings.spp));
    FramePlan plan;
    plan.backend = settings.backend;
    plan.width = settings.width;
    plan.height = settings.height;
    plan.spp = settings.spp;
    plan.filter = settings.filter;
    plan.shading = settings.shading;
    plan.shadingCost = settings.shadingCost;
    plan.needsDepth = features.needsDepth;
    plan.needsTextures = features.hasTextures;
    plan.materials = materialsOf(features);
    plan.dims = {"x", "y"};
    if (settings.table) {
        plan.pattern = settings.table->name;
        plan.dims = settings.table->dims.names();
    }
    if (settings.random) {
        if (settings.backend != BackendKind::Mask)
            fail("backend " + toString(settings.backend) +
                 " cannot render pattern random: random needs backend mask");
        if (settings.random->spp != settings.spp)
            fail("pattern random has " + std::to_string(settings.random->spp) +
                 " samples per pixel, the settings ask for " + std::to_string(settings.spp));
        plan.pattern = "random";
        plan.random = settings.random;
    }
    planSceneDims(plan, features, settings);
    planAreaLight(plan, features);
    switch (settings.backend) {
    case BackendKind::Mask:
        planMask(plan, settings, features.triangleCount, limits);
        break;
    case BackendKind::Grids:
    case BackendKind::Multipass:
        if (features.hasVolume)
            planVolume(plan, features, settings, limits);
        else
            planGrids(plan, settings, limits, settings.backend == BackendKind::Multipass);
        break;
    case BackendKind::Ssaa:
        planSsaa(plan, settings, limits);
        break;
    case BackendKind::Msaa:
        planMsaa(plan, settings);
        break;
    }
    const bool tableBackend = settings.backend == BackendKind::Mask ||
                              settings.backend == BackendKind::Grids ||
                              settings.backend == BackendKind::Multipass;
    sp::DimSet readDims; // the extra dimensions the frame reads
    for (const std::string& dim : plan.dims) {
        readDims.t |= dim == "t";
        readDims.lens |= dim == "lens";
        readDims.light |= dim == "light";
        readDims.slice |= dim == "slice";
    }
    plan.hardwareCost = modelHardwareCost(
        {.width = settings.width,
         .height = settings.height,
         .table = tableBackend && settings.table ? &*settings.table : nullptr,
         .samplesPerPixel = settings.spp,
         .primitives = plan.volume ? std::uint64_t(plan.volume->planes) : features.triangleCount,
         .dims = &readDims});
    if (features.hasMotion) { // grids / multipass (planSceneDims refuses the others)
        plan.motionTransforms =
            std::uint32_t(features.movingObjects - features.posedObjects) * plan.layers;
        plan.posedObjects = std::uint32_t(features.posedObjects);
        plan.posedVertices = std::uint64_t(features.posedVertices) * plan.layers;
    }
    if (plan.backend == BackendKind::Ssaa || plan.backend == BackendKind::Msaa) {
        // They bring their own patterns: a regular sx x sy grid per pixel, or Vulkan's
        // standard 4x locations (the msaa4-standard table).
        plan.pattern = plan.backend == BackendKind::Msaa
                           ? "msaa4-standard"
                           : "regular-" + std::to_string(plan.ssaa->scaleX) + "x" +
                                 std::to_string(plan.ssaa->scaleY);
        plan.dims = {"x", "y"};
    }
    plan.attachments.push_back({"output", kSampleFormat, static_cast<std::uint32_t>(plan.width),
                                static_cast<std::uint32_t>(plan.height), 1, 1});
    plan.passes.push_back({"readback", "transfer"});
    return plan;
}

std::string formatName(vk::Format format) {
    std::string s = vk::to_string(format);
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) { // "R32G32B32A32Sfloat" -> "R32G32B32A32_SFLOAT"
        const char c = s[i];
        if (i > 0 && std::isupper(static_cast<unsigned char>(c)) &&
            std::islower(static_cast<unsigned char>(s[i + 1 < s.size() ? i + 1 : i])))
            out += '_';
        out += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
    return out;
}

nlohmann::json toJson(const FramePlan& plan) {
    nlohmann::json j;
    j["backend"] = toString(plan.backend);
    j["pattern"] = plan.pattern;
    if (plan.random) {
        j["seed"] = plan.random->seed;
        j["strata"] = {plan.random->strataX, plan.random->strataY};
    }
    j["spp"] = plan.spp;
    j["width"] = plan.width;
    j["height"] = plan.height;
    j["dims"] = plan.dims;
    j["filter"] = plan.filter.name();
    j["shading"] = plan.shading == ShadingRate::PerSample ? "per-sample" : "per-pixel";
    j["shading_cost"] = plan.shadingCost == ShadingCost::Cheap ? "cheap" : "expensive";
    j["passes"] = nlohmann::json::array();
    for (const auto& p : plan.passes) j["passes"].push_back({{"name", p.name}, {"kind", p.kind}});
    j["attachments"] = nlohmann::json::array();
    for (const auto& a : plan.attachments)
        j["attachments"].push_back({{"name", a.name},
                                    {"format", formatName(a.format)},
                                    {"width", a.width},
                                    {"height", a.height},
                                    {"layers", a.layers},
                                    {"samples", a.samples},
                                    {"bytes", a.bytes()}});
    j["pipelines"] = plan.pipelines;
    j["needs_depth"] = plan.needsDepth;
    j["needs_textures"] = plan.needsTextures;
    j["materials"] = plan.materials.names();
    if (plan.volume) j["volume"] = volumePlanJson(plan);
    if (plan.shadows) j["shadows"] = shadowPlanJson(plan);
    if (plan.motionTransforms > 0 || plan.posedObjects > 0)
        j["motion"] = {{"moving_objects", plan.motionTransforms / plan.layers + plan.posedObjects},
                       {"layer_transforms", plan.motionTransforms},
                       {"posed_objects", plan.posedObjects},
                       {"posed_vertices", plan.posedVertices}};
    if (plan.attachment("samples"))
        j["sample_buffer"] = {
            {"layers", plan.layers}, {"width", plan.gridWidth}, {"height", plan.gridHeight}};
    if (plan.backend == BackendKind::Grids) j["cull_sample_misses"] = plan.cullSampleMisses;
    if (plan.mask) {
        j["lattice"] = {{"k", plan.mask->lattice}};
        j["coverage"] = {{"slots_per_pixel", plan.mask->coverageSlots}};
        j["resolve"] = plan.mask->resolveInShade ? "in-shade" : "sample-buffer";
        j["bands"] = nlohmann::json::array();
        for (const auto& b : plan.mask->bands)
            j["bands"].push_back(
                {{"x", b.x}, {"y", b.y}, {"width", b.width}, {"height", b.height}});
    }
    if (plan.ssaa) j["ssaa_scale"] = {plan.ssaa->scaleX, plan.ssaa->scaleY};
    j["hardware_cost"] = plan.hardwareCost.toJson();
    return j;
}

} // namespace weave::render
