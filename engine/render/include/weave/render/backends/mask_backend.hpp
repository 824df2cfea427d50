// The `mask` backend: the modelled hardware (DESIGN.md section 2, first row).
//
// A triangle setup pass (setup.comp: each triangle's attribute planes, once per frame), one
// rasterisation of the scene over the K x K candidate lattice of every pixel
// (K = table.lattice()) into a visibility buffer, then one compute pass that visits each
// pixel's sample mask (the table's samples of cell (x mod Tw, y mod Th)), shades exactly the
// enabled samples from the visibility buffer and writes them into the GPU sample buffer
// (frame.hpp), which core's GpuResolve filters into the image. Where each pixel's gather
// list is its own mask (FramePlan::resolveInShade: the box filter, MaskResolve::Auto), the
// shade pass applies the gather rules itself and writes the image: no sample buffer.
//
// Visibility buffer: R32G32_UINT, K*W x K*H lattice texels (split into pixel-aligned bands
// when that passes maxImageDimension2D or the band memory budget; each band is rasterised
// and shaded before the next one overwrites the band-sized target):
//   .x  global triangle index + 1 (firstIndex/3 + primitive; 0 = background)
//   .y  perspective-correct barycentrics (b1, b2) as 2 x unorm16 (packUnorm2x16), b0 = 1-b1-b2
//       (1.5e-5 steps). The shade pass evaluates the triangle's planes in fp32 at the sample's
//       exact position instead (it needs them for the derivatives anyway): unorm16 steps
//       times uv ~1e4 on the fence's plane flipped checker squares. The stored ones are used
//       only where the planes' normaliser vanishes (degenerate triangles).
// plus D32_SFLOAT depth (LESS_OR_EQUAL: equal depths, the later draw wins) when the plan
// needs depth. Lattice texel (i, j) is the screen point (i/K, j/K): the clip-space transform
// moves texel centres onto the lattice (half a lattice texel) and snaps vertices to the
// device's sub-pixel grid in SCREEN pixels, as the native rasteriser does, so that
// msaa4-standard (K = 8) reproduces the driver's coverage. Barycentrics come from vertex
// pulling: a non-indexed draw whose gl_VertexIndex reads the index buffer, so that the
// corner is gl_VertexIndex % 3 (gl_BaryCoordEXT is not on lavapipe 22.3).
//
// Shading (shade.comp, 8x8 pixels per workgroup, rows of workgroups in shadeRowStride's
// order): attributes and their analytic uv derivatives per screen pixel come from the
// triangle's planes in the setup table (up to 9 RGBA32F texels per triangle of its 18: the
// groups the scene's materials read, fetched once per pixel and triangle); SurfacePoint.screen is
// the sample's exact position. ShadingRate::PerPixel shades once per pixel and primitive, at
// the first covered sample of that primitive in mask order, and gives that colour to all its
// samples.
//
// The random scheme (settings.random instead of a table, resolve/random_pattern.hpp): the
// pixel's mask is its spp samples from the hash (same lattice, same visibility pass), sample s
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
