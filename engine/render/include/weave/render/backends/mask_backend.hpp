// The `mask` backend: the modelled hardware (DESIGN.md section 2, first row).
//
// A triangle setup pass (setup.comp: each triangle's attribute planes, once per frame), one
// coverage pass over the scene at pixel rate that tests each pixel's sample mask (the
// table's samples of cell (x mod Tw, y mod Th)) exactly and keeps each sample's nearest
// triangle in a coverage buffer, then one compute pass that shades exactly the enabled
// samples and writes them into the GPU sample buffer (frame.hpp), which core's GpuResolve
// filters into the image. Where each pixel's gather list is its own mask
// (FramePlan::resolveInShade: the box filter, MaskResolve::Auto), the shade pass applies the
// gather rules itself and writes the image: no sample buffer.
//
// Coverage (shaders/mask/coverage*): the geometry stage snaps each triangle's corners to the
// device's sub-pixel grid in screen pixels (subPixelPrecisionBits, as the native rasteriser
// does), culls its face and emits a conservative polygon (the triangle's box cut by its
// edges pushed out by half a pixel's extent), so that every pixel that may own a covered
// sample gets one fragment. The fragment stage evaluates the edge functions in 64-bit
// integers at each mask sample's lattice position, with Vulkan's top-left rule, so coverage
// is the driver's own at any table precision (msaa4-standard reproduces native 4x MSAA), and
// the cost per pixel is its mask, N tests, whatever the sub-pixel bits. Triangles with a
// corner behind the eye (or past 2^21 px) are tested by homogeneous rasterisation in floats
// instead. Depth is the atomic min's (coverage_body.glsl): LESS_OR_EQUAL, the later draw wins
// at equal depth; without a depth test the last drawn triangle wins.
//
// Coverage buffer: a storage buffer of uint64 keys, (depth bits << 32) | ~triangle (all ones:
// no triangle), one slot per sample of the table's largest mask for each pixel of the band
// (split into pixel-aligned bands when one passes the band memory budget; each band is
// covered and shaded before the next overwrites the buffer).
//
// Shading (shade.comp, 8x8 pixels per workgroup, rows of workgroups in shadeRowStride's
// order): attributes and their analytic uv derivatives per screen pixel come from the
// triangle's planes in the setup table (up to 9 RGBA32F texels per triangle of its 20: the
// groups the scene's materials read, fetched once per pixel and triangle); SurfacePoint.screen is
// the sample's exact position. Where the planes' normaliser vanishes (a triangle seen
// edge-on that covers samples only once snapped) the snapped corners' screen-space
// barycentrics interpolate the corner attributes instead. ShadingRate::PerPixel shades once
// per pixel and primitive, at the first covered sample of that primitive in mask order, and
// gives that colour to all its samples.
//
// The random scheme (settings.random instead of a table, resolve/random_pattern.hpp): the
// pixel's mask is its spp samples from the hash (the same coverage pass), sample s
// of pixel (x, y) written into layer s, texel (x, y) of a W x H x spp sample buffer, resolved
// by RandomResolve (mask_random_resolve.hpp) instead of the gather table.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "weave/render/backend.hpp"
#include "weave/render/frame.hpp"
#include "weave/render/frame_plan.hpp"
#include "weave/resolve/sample_buffer.hpp"

namespace weave::vulkan {
class Context;
}

namespace weave::render {

struct GpuScene;

class MaskBackend final : public Backend {
public:
    // Throws RenderError when the settings carry neither a table nor a random pattern, or the
    // table is not xy only.
    MaskBackend(const vulkan::Context& ctx, const FramePlan& plan, const GpuScene& scene,
                const RenderSettings& settings);
    ~MaskBackend() override;
    MaskBackend(const MaskBackend&) = delete;
    MaskBackend& operator=(const MaskBackend&) = delete;

    BackendKind kind() const override { return BackendKind::Mask; }
    FrameResult renderFrame() override;
    // Nothing to rewrite: the frame reads the GpuScene's matrices when it is recorded and its
    // vertices through the scene's descriptor sets, and tables, masks and the gather table
    // do not depend on the view.
    void updateView(const scene::Scene&) override {}
    // A table of the same tile, lattice and per-cell counts (so the same masks and slots):
    // uploads its sample positions (and, resolving in shade, their weights) into the
    // existing buffers; without resolveInShade the gather resolve is rebuilt for it.
    void setTable(const sp::InterleavedTable& table) override;

    // Debugging and tests: the sample buffer of the last frame, read back (CPU layout of
    // resolve::SampleBuffer). Precondition: renderFrame() has run.
    resolve::SampleBuffer downloadSampleBuffer() const;
    // The bands this backend renders, in order.
    const std::vector<MaskBand>& bands() const;

    // Banding beyond the plan's: by default the backend renders the plan's bands; with either
    // field set it bands with planMaskBands under these limits instead, so that tests can
    // force bands (and columns) on small frames.
    struct Options {
        std::uint64_t bandBudgetBytes = 0;  // 0: the plan's bands (or 256 MiB with the other)
        std::uint32_t maxBandDimension = 0; // 0: the plan's bands (or maxImageDimension2D)
    };
    MaskBackend(const vulkan::Context& ctx, const FramePlan& plan, const GpuScene& scene,
                const RenderSettings& settings, const Options& options);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The order of the shade pass's rows of workgroups (shade_body.glsl): dispatch row j shades
// row (j * s) mod rows of the band, s = shadeRowStride(rows). llvmpipe hands each of its N
// threads one contiguous N-th of a dispatch's workgroups; in image order the thread with
// the sky idles while another shades the ground (fence, 2 threads: 1.5x from the second
// thread where fragment shading gets 1.9x). s is coprime to rows (a permutation), between
// 0.3 and 0.45 rows (near rows / phi^2) and, of those, the one that spreads each half and
// each quarter of the dispatch rows most evenly over the band. 1 for rows <= 2; rows >= 1.
std::uint32_t shadeRowStride(std::uint32_t rows);

// The factory makeBackend calls for BackendKind::Mask.
std::unique_ptr<Backend> makeMaskBackend(const vulkan::Context& ctx, const FramePlan& plan,
                                         const GpuScene& scene, const RenderSettings& settings);

} // namespace weave::render
