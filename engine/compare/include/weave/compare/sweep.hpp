// The sweep of `weave compare` (DESIGN.md sections 6 and 7): one scene rendered with every
// scheme x backend x spp x filter asked for, each image scored against a converged
// reference of the same scene and filter (reference.hpp) with the metrics of metrics.hpp.
//
// Schemes (what pattern each pixel samples with):
//   accum        one pattern in every pixel, the Accumulation Buffer: the shipped 1x1 table
//                accum-1x1-S.
//   interleaved  the shipped interleaved table render::defaultTableFor(S): il-4x4-S where
//                shipped, else il-2x2-S.
//   random       an independent stratified pattern per pixel (tableName "random" with a
//                seed, mask backend only); stochastic, so rendered with `seeds` seeds and
//                reported as the mean and the spread (standard deviation) over them.
//   table        each of SweepRequest::tables as it is, at its own spp.
// The backends ssaa and msaa sample their own fixed patterns (regular sqrt(S) x sqrt(S) and
// the standard 4x locations), so they are rows of their own, with scheme "regular" and
// "standard", not multiplied by the schemes; msaa exists at 4 spp only.
//
//
// The sweep follows the scene (scene::SceneFeatures, SceneKind below):
//   flat     xy tables as above; reference: random passes through mask (reference.hpp).
//   moving   (hasMotion) xyt tables, tableForScheme; default backends grids and multipass
//            (mask rasterises once and cannot move geometry); reference: the exact time
//            integral of the scene's wheels (exact_reference.hpp; other moving scenes have
//            none and are refused). `random` cannot hash a pattern per pixel here (grids share
//            one time per grid, mask has no time at all), so each seed renders a fresh table
//            of independent jittered xyt patterns, one per pixel of an 8x8 tile
//            (random-8x8-S-xyt, seed 1..seeds, written to outDir/tables/): uncorrelated
//            within 8 pixels, repeating beyond, 64 S grids (grids up to the device's layer
//            limit, else skipped with the engine's reason; multipass always).
//   volume   (hasVolume) xys tables at 1 spp, tableForScheme; default backend grids; two more
//            axes, planes and framebuffer (default 20, 40, 128 planes in rgba8 and rgba16f:
//            Figure 5); reference per (filter, table): the CPU ray integral at the table's
//            rays (exact_reference.hpp). `random` is skipped: slicing offsets planes per grid,
//            there is no per-pixel random offset.
//   lens     (hasAperture) xy-lens tables, tableForScheme; default backends grids and multipass
//            at 4 and 16 spp (every grid rasterises through its own lens point); reference:
//            makeTableReference (reference.hpp), passes of independent jittered xy + lens
//            samples. `random` is skipped: a per-pixel lens point per sample would need a
//            rasterisation per sample.
//   lit      (hasAreaLight) xyl tables, as lens with light points (one shadow map per grid);
//            reference the same. `random` is skipped: a light point per sample of every
//            pixel would need a shadow map per sample.
// A scene that needs two dimensions beyond xy (motion and a lens, ...) is refused: compare
// ships tables with one of t, lens, light.
// A combination that cannot be rendered (msaa at 16 spp, random through grids, a filter
// ssaa does not resolve with, more layers than the device has, ...) is skipped with the
// reason the engine gives, and the skip is reported; a scheme that cannot give a requested
// spp at all (no shipped table) is an error before anything is rendered.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "weave/compare/metrics.hpp"
#include "weave/compare/reference.hpp"
#include "weave/compare/sweep_scope.hpp"
#include "weave/io/image.hpp"
#include "weave/render/renderer.hpp"
#include "weave/temporal/temporal.hpp"
#include "weave/temporal/variation.hpp"

namespace weave::compare {

class CompareError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class SceneKind { Flat, Moving, Volume, Lens, Lit };
std::string toString(SceneKind kind); // "flat", "moving", "volume", "lens", "lit"
SceneKind sceneKindOf(const scene::SceneFeatures& features);
// Loads the scene (a built-in name or a file) at width x height; throws what loadScene throws.
SceneKind loadSceneKind(const std::string& scene, int width, int height);

enum class Scheme { Accum, Interleaved, Random };
// "accum", "interleaved", "random"; parseScheme throws CompareError listing them.
std::string toString(Scheme scheme);
Scheme parseScheme(const std::string& name);

// The shipped table a deterministic scheme uses at `spp` on a scene of `kind` ("random" for
// Random); CompareError naming the missing table when none is shipped:
//   flat    accum: accum-1x1-S; interleaved: il-4x4-S where shipped, else il-2x2-S
//   moving  accum: accum-1x1-S-xyt (shipped for 16 spp); interleaved: il-2x2-16-xyt at 16 spp
//           (Figure 4's 2x2 tile of 64 samples), else il-4x4-S-xyt, else il-2x2-S-xyt
//           (shipped: il-4x4-4-xyt)
//   volume  1 spp only; accum: accum-1x1-1-xys (the classic slicing, one grid); interleaved:
//           il-4x4-1-xys (16 slice offsets over a 4x4 tile, the renderer's default: finer
//           dither than Figure 3's four grids of il-2x2-1-xys)
//   lens    accum: accum-1x1-S-xy-lens; interleaved: il-4x4-S-xy-lens, else il-2x2-S-xy-lens
//           (shipped at 4 and 16 spp)
//   lit     accum: accum-1x1-S-xyl; interleaved: il-4x4-S-xyl, else il-2x2-S-xyl (the same)
std::string tableForScheme(Scheme scheme, int spp, SceneKind kind = SceneKind::Flat);

// The defaults of a scene kind, for request fields left empty.
// flat 1,4,16 | moving 16 | volume 1 | lens, lit 4,16
std::vector<int> defaultSpp(SceneKind kind);
// flat mask | moving, lens, lit grids,multipass | volume grids
std::vector<render::BackendKind> defaultBackends(SceneKind kind);
std::vector<int> defaultPlanes();                             // 20, 40, 128 (volumes)
std::vector<render::FramebufferFormat> defaultFramebuffers(); // rgba8, rgba16f (volumes)

struct SweepRequest {
    std::string scene = "fence"; // built-in name or scene file
    std::vector<Scheme> schemes{Scheme::Accum, Scheme::Interleaved, Scheme::Random};
    // Empty: the scene's defaults (defaultBackends, defaultSpp; planes and framebuffers only
    // for volumes, where they are sweep axes, and given for another scene they are an error).
    std::vector<render::BackendKind> backends;
    std::vector<int> spp;
    std::vector<int> planes;
    std::vector<render::FramebufferFormat> framebuffers;
    std::vector<resolve::Filter> filters{resolve::Filter{}};
    // Tables compared beside the schemes, each as it is (render::requestTable: a shipped
    // name, a file or a generator spec, or a table in hand): scheme "table", through every
    // requested backend that takes a table, at the table's own spp, which must be a whole
    // number and one of `spp` when schemes are swept (a table is judged against the schemes
    // at its own spp: its comparison group).
    std::vector<render::TableRequest> tables;
    int width = 256;
    int height = 256;
    int seeds = 4;  // renders per stochastic configuration, seeds 1..seeds
    int repeat = 3; // timed frames per render (median)
    int warmup = 1;
    ReferenceOptions reference; // spp, passes, cache folder
    vulkan::ContextOptions context;
    // Over frames (temporal_sweep.hpp; flat scenes): with `frames` given, each scheme and table
    // renders a sequence of max(frames) frames per variation of its samples, accumulated by
    // each temporal mode, and the rows are taken at every frame count instead of one frame.
    std::vector<int> frames;                      // empty: one frame per configuration
    std::vector<temporal::TemporalMode> temporal; // with frames; empty: mean, ema
    std::vector<temporal::Variation> variations;  // empty: every variation a scheme takes
    int temporalWindow = 0;                       // mean's N; 0: the largest of frames
    float emaAlpha = 0.1f;                        // ema's alpha
};

// The request with its empty fields filled from the scene's kind (loads the scene).
SweepRequest withSceneDefaults(const SweepRequest& request);

// Checks names, sizes and counts, and that every scheme can give every spp on this scene, and
// that the scene has a reference (moving: exactWheelProblem); CompareError naming the field
// otherwise (empty fields count as the scene's defaults; planes or framebuffers given for a
// scene without volume are an error). runSweep calls it first.
void validate(const SweepRequest& request);

struct SweepRow {
    std::string scene;
    std::string scheme;  // accum, interleaved, random, table, or regular / standard (ssaa / msaa)
    std::string pattern; // table name, "random", ssaa "regular-SxxSy", msaa "msaa4-standard"
    std::string backend;
    std::string filter;
    int spp = 0;
    int width = 0;
    int height = 0;
    int planes = 0;          // volumes only (0 otherwise)
    std::string framebuffer; // volumes only ("" otherwise)
    // GPU time per pass from timestamps: the median over the repeat frames (and, for random,
    // the median over seeds); wallMs the median wall time of a frame.
    double rasterMs = 0;
    double resolveMs = 0;
    double totalMs = 0;
    double wallMs = 0;
    ImageMetrics metrics; // the mean over seeds for random
    double rmseStd = 0;   // standard deviation of RMSE over seeds (0 for one seed)
    double lowpassRmseStd = 0;
    int seeds = 1;
    std::uint64_t modelledSamplesShaded = 0;
    // What the proposed hardware would spend (render/hardware_cost.hpp; the last seed's
    // frame for random).
    render::HardwareCost hardwareCost;
    std::uint64_t nanSamples = 0;
    std::string image; // path of the EXR under the output folder, relative ("images/...")
    // The row's table (0 without one: random, ssaa, msaa): tile and sub-pixel bits, so that
    // the study's summary finds each table's Accumulation-Buffer baseline (1x1, same bits).
    int tileWidth = 0;
    int tileHeight = 0;
    int subPixelBits = 0;
    // Over frames (temporal_sweep.hpp); a one-frame row has frames 1, temporal "none",
    // variation "static" and the accumulated costs of its one frame.
    bool overFrames = false;       // a row of the temporal sweep (left out of the summary)
    int frames = 1;                // frames accumulated
    std::string temporal = "none"; // none, mean, ema
    std::string temporalParameter; // mean: the window N; ema: alpha; none: empty
    std::string variation = "static";
    // The proposed hardware's cost summed over the frames: coverage tests, and bytes (the
    // resolve's plus the history's, temporal_sweep.hpp), and the table storage every frame's
    // table needs (a sequence stores each of its tables).
    std::uint64_t accumulatedCoverageTests = 0;
    std::uint64_t accumulatedBytes = 0;
    std::uint64_t accumulatedTableBits = 0;
    std::uint64_t temporalRejectedPixels =
        0; // pixels the history kept out (non-finite), all frames
    // Not in the CSV: the image itself (seed 1 for random), kept for the report.
    io::Image rendered;
};

struct SkippedCombination {
    std::string scheme;
    std::string backend;
    std::string filter;
    int spp = 0;
    int planes = 0;          // volumes only
    std::string framebuffer; // volumes only
    std::string reason;
};

struct SweepResult {
    SweepRequest request; // as run: withSceneDefaults of the request given
    SceneKind kind = SceneKind::Flat;
    // In sweep order: filter, (volumes: framebuffer, planes), spp, scheme, backend.
    std::vector<SweepRow> rows;
    std::vector<SkippedCombination> skipped;
    // One per filter in request order; volumes: one per filter and table (Reference::pattern).
    std::vector<Reference> references;
    std::string device;
    // Validation messages over every render, references included (with validation on; tests
    // require 0).
    std::size_t validationMessages = 0;
    // The reference is judged against the rows that use it: its error estimate must be
    // below a tenth of the smallest RMSE (and low-pass RMSE) among them.
    // One per reference, in the same order; it judges the rows of its filter (and pattern).
    struct ReferenceCheck {
        std::string filter;
        std::string pattern;
        double estimate = 0;        // Reference::rmseEstimate
        double smallestRmse = 0;    // over the rows with this filter
        double lowpassEstimate = 0; // Reference::lowpassRmseEstimate
        double smallestLowpassRmse = 0;
        bool converged = false; // both estimates below a tenth of their smallest error
    };
    std::vector<ReferenceCheck> referenceChecks;
};

// Progress: (done, total, what is being rendered now).
using SweepProgress = std::function<void(int, int, const std::string&)>;

// Renders the references (or loads them from the cache) and then every combination.
// Images are written to `outDir`/images as they are made, and every combination's result
// to `outDir`/renders (render_cache.hpp): a rerun loads the valid ones instead of rendering. `log`
// gets the messages a user must see (a cache file that is invalid and rendered again). Throws
// CompareError for a bad request, and what renderScene throws for a failure that is not a skippable
// combination. Every render (and every pass of a flat, lens or lit reference) runs on one Vulkan
// context: `context` when given (a study's, kept across scenes), else one made from request.context
// for this call when something renders, whose destruction messages are counted too.
// `scope`: only a part of the sweep (sweep_scope.hpp; null: all of it). A reference that a
// scope of one render needs and the cache lacks is a CompareError naming it.
SweepResult runSweep(const SweepRequest& request, const std::filesystem::path& outDir,
                     const SweepProgress& progress = {}, const ReferenceLog& log = {},
                     const vulkan::Context* context = nullptr, SweepScope* scope = nullptr);

// The image name of DESIGN.md section 7: "<scene>_<pattern>_<backend>_<filter>_<spp>.exr",
// for volume rows (planes > 0) "..._<spp>_<planes>p_<framebuffer>.exr"; the scene is reduced
// to its file stem for files, and characters outside [A-Za-z0-9._-] become '-'.
std::string imageName(const std::string& scene, const std::string& pattern,
                      const std::string& backend, const std::string& filter, int spp,
                      int planes = 0, const std::string& framebuffer = {});
// "<scene>_reference_<filter>.exr"; a reference of one table (volumes):
// "<scene>_reference_<filter>_<pattern>.exr".
std::string referenceImageName(const std::string& scene, const std::string& filter,
                               const std::string& pattern = {});
std::string sceneLabel(const std::string& scene); // the built-in name or the file stem

} // namespace weave::compare
