// The frame plan (DESIGN.md section 4): what a frame of a scene needs, derived on the CPU
// before anything is recorded, so that nothing outside it is allocated or compiled. Backends
// build exactly the passes, attachments and pipelines the plan lists; `weave plan` prints it.
//
// Per backend (W x H screen, table of N samples in a Tw x Th tile, K = table.lattice()):
//   mask       the triangle setup, then per band of pixel rows (and columns where a row is
//              too wide, see PlanLimits and planMaskBands) a coverage pass at pixel rate
//              that tests each pixel's mask samples exactly into a coverage buffer, and a
//              compute pass shading the enabled samples into the sample buffer; the gather
//              resolve. Attachments: coverage (a storage buffer: one uint64 slot per sample
//              of the largest mask per pixel of the band, listed as R64_UINT with the slots
//              as layers), samples (the sample buffer), output. Nothing depends on K. The
//              random scheme (settings.random): spp slots, the sample buffer spp layers of
//              W x H (within randomSampleBufferBudget), pipelines mask.shade (random) and
//              resolve.random.
//   grids      one layered render pass (N layers of ceil(W/Tw) x ceil(H/Th)), the resolve.
//   multipass  the same grids, one pass per grid, the resolve.
//              With an area light (grids, multipass): first the N shadow maps, one per light
//              point ("shadow maps" D32 shadowMapSize^2 x N; one layered pass, or one pass per
//              map for multipass; backends/shadow_pass.hpp).
//   ssaa       one sx W x sy H image (sx sy = S), a box downsample.
//   msaa       one 4x multisampled W x H image, vkCmdResolveImage (S = 4 only).
// Every plan ends in "output": RGBA32F W x H, read back into FrameResult::image.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "weave/render/frame.hpp"
#include "weave/render/hardware_cost.hpp"
#include "weave/scene/scene.hpp"
#include "weave/vk/vulkan.hpp"

namespace weave::vulkan {
struct DeviceInfo;
}

namespace weave::render {

// What the plan is sized against. The defaults are the lavapipe limits (planScene uses them
// without a device); fromDevice takes the real ones.
struct PlanLimits {
    std::uint32_t maxImageDimension2D = 16384;
    std::uint32_t maxFramebufferLayers = 2048;
    std::uint32_t maxImageArrayLayers = 2048;
    // Mask: the most bytes one band's coverage buffer may take: maxStorageBufferRange
    // (lavapipe's 128 MiB) and at most 256 MiB.
    std::uint64_t bandMemoryBudget = std::uint64_t{128} << 20;
    // Mask: the coverage set-up is a texel buffer of kMaskCoverageSetupTexels per triangle.
    std::uint32_t maxTexelBufferElements = 1u << 27; // lavapipe's
    // Mask with the random scheme: the most bytes its sample buffer (W x H x spp RGBA32F) may
    // take; more samples are rendered as several seeds' passes.
    std::uint64_t randomSampleBufferBudget = std::uint64_t{1} << 30;

    static PlanLimits fromDevice(const vulkan::DeviceInfo& info);
};

struct PlanPass {
    std::string name; // e.g. "coverage band 0", "grids", "grid 3", "resolve"
    std::string kind; // "graphics", "compute" or "transfer"
};

struct PlanAttachment {
    std::string name; // "coverage", "depth", "samples", "color", "output" ...
    vk::Format format = vk::Format::eUndefined;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::uint32_t layers = 1;
    std::uint32_t samples = 1;

    std::uint64_t bytes() const; // width * height * layers * samples * texel size
};

// Mask: a pixel-aligned rectangle of the screen, rasterised and shaded as one unit: pixels
// [x, x + width) x [y, y + height), their coverage slots one buffer. A plan's bands tile the
// screen, row by row, left to right.
struct MaskBand {
    int x = 0;
    int y = 0;
    int width = 0;
    int height = 0;
};

// The coverage buffer's slots per pixel for a table: its largest mask (a cell's sample count).
std::uint32_t maskSlots(const sp::InterleavedTable& table);
// Bytes of one pixel's coverage slots: 8 (a uint64 key) per slot.
std::uint64_t maskCoverageBytesPerPixel(std::uint32_t slots);

// The mask backend's triangle setup table (RGBA32F, mask_interop.h's layout) for `triangles`:
// min(triangles, maxDimension) (at least 1) triangles per row, kMaskSetupTexels (9) each, rows
// stacked. Throws RenderError when its height passes maxDimension (about 13.4 million triangles at
// 16384).
vk::Extent2D maskSetupExtent(std::size_t triangles, std::uint32_t maxDimension);

// The bands for a width x height screen of pixelBytes per pixel (the mask backend's coverage
// slots, maskCoverageBytesPerPixel): the fewest equal-ish pixel-aligned rectangles (rows,
// split into columns only where one row does not fit) that are <= maxDimension px on each
// axis and whose pixels x pixelBytes is <= budgetBytes. Throws RenderError when even one
// pixel does not fit.
std::vector<MaskBand> planMaskBands(int width, int height, std::uint32_t maxDimension,
                                    std::uint64_t budgetBytes, std::uint64_t pixelBytes);

// Which material evaluations the shaders compile in (the scene's used kinds).
struct PlanMaterials {
    bool flat = false;
    bool vertexColor = false;
    bool checker = false;
    bool zonePlate = false;
    bool texture = false;
    bool alphaMask = false;

    std::vector<std::string> names() const; // "flat", "vertexColor", ... in this order
};

// The mask backend's part of a plan: the lattice the samples lie on, the coverage slots per
// pixel and the bands; whether the shade pass resolves (MaskResolve: then the plan's grids
// are the table's, but no sample buffer exists).
struct MaskPlan {
    bool resolveInShade = false;
    std::uint32_t lattice = 0;       // K = 2^subPixelBits
    std::uint32_t coverageSlots = 0; // the largest mask (random: spp)
    std::vector<MaskBand> bands;
};

// ssaa's part: the image is scaleX W x scaleY H, sx sy = S: sx = sy = sqrt(S) for squares,
// else sx = 2 sy (as the forward backends' header says).
struct SsaaPlan {
    std::uint32_t scaleX = 0;
    std::uint32_t scaleY = 0;
};

// A volume scene's part (grids, multipass): the slicing pass of backends/volume_pass.hpp.
struct VolumePlan {
    int planes = 0;
    FramebufferFormat framebuffer = FramebufferFormat::Rgba32f;
};

// An area light's part (grids, multipass): N shadow maps of mapSize^2, one per grid's light
// point, rendered before the grids (backends/shadow_pass.hpp).
struct ShadowPlan {
    std::uint32_t mapSize = 0;
};

struct FramePlan {
    BackendKind backend = BackendKind::Mask;
    int width = 0;
    int height = 0;
    int spp = 0;
    std::string pattern; // the table's name ("random" for the random scheme)
    std::optional<resolve::RandomPattern> random; // the random scheme's pattern (mask only)
    // {"x", "y"} + what the scene uses of the table: "t" only when something moves (and the
    // shutter is open), "lens" only with an aperture (RenderError when the table lacks it or
    // the backend is not grids / multipass), other dims of the table as they are.
    std::vector<std::string> dims;
    resolve::Filter filter;
    ShadingRate shading = ShadingRate::PerSample;
    ShadingCost shadingCost = ShadingCost::Cheap;

    std::vector<PlanPass> passes;
    std::vector<PlanAttachment> attachments;
    std::vector<std::string> pipelines; // e.g. "grids.raster", "resolve.gather"

    bool needsDepth = false;    // a depth attachment exists and depth testing is on
    bool needsTextures = false; // textures uploaded, textured shader variants compiled
    PlanMaterials materials;

    // Motion blur: one clip-space transform per (rigidly moving draw, layer) after the shared
    // layer table (forward_pipeline.hpp), and for skinned draws whose joints move one posed
    // copy of their vertices per layer (posedObjects draws, posedVertices vertices in all
    // copies); 0 for a static scene (no motion resources).
    std::uint32_t motionTransforms = 0;
    std::uint32_t posedObjects = 0;
    std::uint64_t posedVertices = 0;
    // Sample buffer (mask, grids, multipass): N layers of gridWidth x gridHeight.
    std::uint32_t layers = 0;
    std::uint32_t gridWidth = 0;
    std::uint32_t gridHeight = 0;
    // grids: the geometry shader drops a triangle from a layer where it can cover none of the
    // layer's texel centres (none in its box, or the few in its box outside its edges; true; a
    // test may turn it off to check that the image does not change).
    bool cullSampleMisses = false;
    // What only some frames have, present only for them: the mask backend's coverage
    // (mask), ssaa's scale (ssaa), a volume's slicing (grids / multipass over a volume scene)
    // and an area light's shadow maps (grids / multipass over a lit scene).
    std::optional<MaskPlan> mask;
    std::optional<SsaaPlan> ssaa;
    std::optional<VolumePlan> volume;
    std::optional<ShadowPlan> shadows;
    // What the proposed hardware would spend on the frame, as far as it is known before the
    // frame (hardware_cost.hpp; samplesShaded unset): the frame's triangles (a volume's
    // planes), the masks' coverage tests, the resolve's bytes, the table's bits.
    HardwareCost hardwareCost;

    bool usesGatherResolve() const;                                  // mask, grids, multipass
    const PlanAttachment* attachment(const std::string& name) const; // or null
    bool hasPass(const std::string& name) const;
    bool hasPipeline(const std::string& name) const;
};

// The plan for a scene with `features` rendered with `settings` (backend resolved: no
// "default" here; the renderer picks mask for xy tables and grids otherwise). Throws
// RenderError for what cannot be done, saying what to do instead: mask with a table whose
// dims are not xy, mask/grids/multipass without a table, msaa with spp != 4, ssaa with an
// spp that is neither n^2 nor 2 n^2, ssaa / msaa with a filter other than box, grids with more
// layers than maxFramebufferLayers, a size below 1x1 or beyond the image limit, a lattice row wider
// than maxImageDimension2D or a band budget below K rows.
FramePlan makeFramePlan(const scene::SceneFeatures& features, const RenderSettings& settings,
                        const PlanLimits& limits = {});

// Whether the mask shade pass can resolve `table` with `filter` itself: every pixel's gather
// list must be exactly its own samples in mask order, which holds for the box filter (plain or
// HDR-robust) when every cell of the tile holds a sample (an empty cell gathers its nearest
// samples from other pixels).
bool masksResolveInShade(const sp::InterleavedTable& table, const resolve::Filter& filter);

// At least: backend, pattern, spp, width, height, dims, filter, passes [{name, kind}],
// attachments [{name, format, width, height, layers, samples}], pipelines, needs_depth,
// needs_textures, materials, hardware_cost, and for mask lattice / bands; with motion, motion
// {moving_objects, layer_transforms, posed_objects, posed_vertices}.
nlohmann::json toJson(const FramePlan& plan);

// "R32G32B32A32_SFLOAT" etc. (vk::to_string without the 'e').
std::string formatName(vk::Format format);

} // namespace weave::render
