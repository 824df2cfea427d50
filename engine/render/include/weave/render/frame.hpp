// The values that flow through a frame (STYLE.md: scene + table + options -> frame plan ->
// backend -> sample buffer -> resolve -> image), shared by every backend.
//
// The GPU sample buffer, the contract between the backends that rasterise grids or shade
// masks (`grids`, `multipass`, `mask`) and the compute resolve:
//   an RGBA32F 2D-array image with one layer per table sample k, each layer
//   ceil(W/Tw) x ceil(H/Th) texels; texel (a, b) of layer k holds the sample at screen
//   position pos_k + (a Tw, b Th) (DESIGN.md section 1: "grid k"); texels whose position is
//   off screen exist but are never read (the gather table's rule). Usage STORAGE (plus what
//   the producer needs, e.g. COLOR_ATTACHMENT); it is in VK_IMAGE_LAYOUT_GENERAL when the
//   resolve reads it, after a barrier written by the producer.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "weave/io/image.hpp"
#include "weave/resolve/filter.hpp"
#include "weave/resolve/random_pattern.hpp"
#include "weave/samplepatterns/table.hpp"

namespace weave::render {

enum class BackendKind { Mask, Grids, Multipass, Ssaa, Msaa };
// "mask", "grids", "multipass", "ssaa", "msaa"; parse throws RenderError listing them.
std::string toString(BackendKind kind);
BackendKind parseBackend(const std::string& name);

// Mask backend only: shade every enabled sample (supersampling), or once per pixel and
// primitive with per-sample coverage (multisampling).
enum class ShadingRate { PerSample, PerPixel };

// Mask backend with a table only: where the samples are resolved (DESIGN.md section 3).
//   Auto          in the shade pass when every pixel's gather list is exactly its own mask
//                 (the box filter, plain or HDR-robust, on a table with a sample in every
//                 pixel): no sample buffer, no gather pass, the image bit for bit the same
//                 with per-sample shading (masksResolveInShade); else as SampleBuffer
//   SampleBuffer  the shade pass writes the sample buffer, the gather resolve reads it
// The random scheme always resolves through its sample buffer.
enum class MaskResolve { Auto, SampleBuffer };

// How expensive the material evaluation is: `cheap` = the material itself; `expensive` adds
// kExpensiveShadingIterations of dependent ALU work per evaluation (the same in fragment and
// compute shaders), so that benchmarks can show shading-bound behaviour.
enum class ShadingCost { Cheap, Expensive };
inline constexpr std::uint32_t kExpensiveShadingIterations = 256;

class RenderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Volume scenes (texture-based slicing, backends/volume_pass.hpp): the format the slices are
// blended in. rgba8 is UNORM (the paper's limited-precision framebuffer), the others float.
enum class FramebufferFormat { Rgba8, Rgba16f, Rgba32f };
// "rgba8", "rgba16f", "rgba32f"; parse throws RenderError listing them.
std::string toString(FramebufferFormat format);
FramebufferFormat parseFramebufferFormat(const std::string& name);
inline constexpr int kMaxVolumePlanes = 65536;

struct RenderSettings {
    int width = 512;
    int height = 512;
    BackendKind backend = BackendKind::Mask;
    // The interleaved table: required by mask, grids and multipass; ssaa and msaa take none
    // (they use their own regular / standard patterns of `spp` samples).
    std::optional<sp::InterleavedTable> table;
    // The `random` scheme instead of a table (mask only; resolve/random_pattern.hpp): an
    // independent stratified pattern per pixel from a hash of (pixel, sample, seed), with
    // random->spp == spp. Its sample buffer is the contract above with a 1x1 tile: spp
    // layers of W x H, layer s texel (x, y) = sample s of pixel (x, y).
    std::optional<resolve::RandomPattern> random;
    int spp = 4; // samples per pixel (table.samplesPerPixel() when a table is given)
    resolve::Filter filter;
    ShadingRate shading = ShadingRate::PerSample;
    ShadingCost shadingCost = ShadingCost::Cheap;
    MaskResolve maskResolve = MaskResolve::Auto;
    // Volume scenes only: view-aligned planes over the volume's depth range, in [1,
    // kMaxVolumePlanes], and the framebuffer they are composited in.
    int planes = 128;
    FramebufferFormat framebuffer = FramebufferFormat::Rgba32f;
};

// What the emulator spent on the frame, in the units the hardware would count (DESIGN.md
// section 2): `modelled_cost`. The proposed hardware's own cost is HardwareCost
// (hardware_cost.hpp).
struct ModelledCost {
    std::uint64_t primitives = 0; // triangles processed (x passes/layers replicated to)
    std::uint64_t candidatesTested =
        0; // coverage tests: mask's sample tests per fragment, grid texels
    std::uint64_t samplesShaded = 0;    // material evaluations
    std::uint64_t resolveBytesRead = 0; // sample buffer + gather table bytes the resolve reads
    std::uint64_t resolveBytesWritten = 0;

    nlohmann::json toJson() const;
};

// GPU time of one frame from timestamps, in milliseconds.
struct PassTimings {
    double rasterMs = 0;  // geometry passes (and, for mask, the coverage passes)
    double resolveMs = 0; // shading (mask) + resolve / downsample
    double totalMs = 0;   // first to last timestamp of the frame
};

// The timings of a frame stamped three times: at its start, after the geometry passes and
// after the resolve (or downsample): ms as TimestampQueries::readMilliseconds returns them.
PassTimings threeStampTimings(const std::vector<double>& ms);

struct FrameResult {
    io::Image image; // RGBA32F, linear, W x H
    PassTimings timings;
    ModelledCost cost;
    std::uint64_t nanSamples = 0;  // non-finite samples dropped by the resolve
    std::uint64_t emptyPixels = 0; // pixels with no usable sample (written as 0)
};

} // namespace weave::render
