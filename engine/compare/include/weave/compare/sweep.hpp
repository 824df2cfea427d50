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
// The backends ssaa and msaa sample their own fixed patterns (regular sqrt(S) x sqrt(S) and
// the standard 4x locations), so they are rows of their own, with scheme "regular" and
// "standard", not multiplied by the schemes; msaa exists at 4 spp only.
//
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
#include "weave/io/image.hpp"
#include "weave/render/renderer.hpp"

namespace weave::compare {

class CompareError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class Scheme { Accum, Interleaved, Random };
// "accum", "interleaved", "random"; parseScheme throws CompareError listing them.
std::string toString(Scheme scheme);
Scheme parseScheme(const std::string& name);

// The shipped table a deterministic scheme uses at `spp`; CompareError when none is shipped.
std::string tableForScheme(Scheme scheme, int spp);

struct SweepRequest {
    std::string scene = "fence"; // built-in name or scene file
    std::vector<Scheme> schemes{Scheme::Accum, Scheme::Interleaved, Scheme::Random};
    std::vector<render::BackendKind> backends{render::BackendKind::Mask};
    std::vector<int> spp{1, 4, 16};
    std::vector<resolve::Filter> filters{resolve::Filter{}};
    int width = 256;
    int height = 256;
    int seeds = 4;   // renders per stochastic configuration, seeds 1..seeds
    int repeat = 3;  // timed frames per render (median)
    int warmup = 1;
    ReferenceOptions reference; // spp, passes, cache folder
    vulkan::ContextOptions context;
};

// Checks names, sizes and counts, and that every scheme can give every spp; CompareError
// naming the field otherwise. runSweep calls it first.
void validate(const SweepRequest& request);

struct SweepRow {
    std::string scene;
    std::string scheme;  // accum, interleaved, random, or regular / standard (ssaa / msaa)
    std::string pattern; // table name, "random", ssaa "regular-SxxSy", msaa "msaa4-standard"
    std::string backend;
    std::string filter;
    int spp = 0;
    int width = 0;
    int height = 0;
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
    std::uint64_t nanSamples = 0;
    std::string image; // path of the EXR under the output folder, relative ("images/...")
    // Not in the CSV: the image itself (seed 1 for random), kept for the report.
    io::Image rendered;
};

struct SkippedCombination {
    std::string scheme;
    std::string backend;
    std::string filter;
    int spp = 0;
    std::string reason;
};

struct SweepResult {
    std::vector<SweepRow> rows; // in sweep order: filter, spp, scheme, backend
    std::vector<SkippedCombination> skipped;
    std::vector<Reference> references; // one per filter, in request order
    std::string device;
    // Validation messages over every render, references included (with validation on; tests
    // require 0).
    std::size_t validationMessages = 0;
    // The reference is judged against the rows that use it: its error estimate must be
    // below a tenth of the smallest RMSE (and low-pass RMSE) among them.
    struct ReferenceCheck {
        std::string filter;
        double estimate = 0;          // Reference::rmseEstimate
        double smallestRmse = 0;      // over the rows with this filter
        double lowpassEstimate = 0;   // Reference::lowpassRmseEstimate
        double smallestLowpassRmse = 0;
        bool converged = false;       // both estimates below a tenth of their smallest error
    };
    std::vector<ReferenceCheck> referenceChecks;
};

// Progress: (done, total, what is being rendered now).
using SweepProgress = std::function<void(int, int, const std::string&)>;

// Renders the references (or loads them from the cache) and then every combination.
// Images are written to `outDir`/images as they are made. `log` gets the messages a user
// must see (a cache file that is invalid and rendered again). Throws CompareError for a bad
// request, and what renderScene throws for a failure that is not a skippable combination.
SweepResult runSweep(const SweepRequest& request, const std::filesystem::path& outDir,
                     const SweepProgress& progress = {}, const ReferenceLog& log = {});

// The image name of DESIGN.md section 7: "<scene>_<pattern>_<backend>_<filter>_<spp>.exr";
// the scene is reduced to its file stem for files, and characters outside [A-Za-z0-9._-]
// become '-'.
std::string imageName(const std::string& scene, const std::string& pattern,
                      const std::string& backend, const std::string& filter, int spp);
std::string referenceImageName(const std::string& scene, const std::string& filter);
std::string sceneLabel(const std::string& scene); // the built-in name or the file stem

} // namespace weave::compare
