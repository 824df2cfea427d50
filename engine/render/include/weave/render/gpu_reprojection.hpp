// The temporal resolve under a moving camera (README "Over frames", moving camera): a compute
// pass (shaders/temporal/reproject.comp) that carries an exponential history from the previous
// frame's camera to this one's by reprojection and blends this frame into it.
//
// Per pixel: this frame's depth (D32, as the forward pipeline writes it) and the inverse of
// its camera's matrices give the world point the pixel centre sees; the previous camera's
// matrices give where that point was in the previous frame; the previous history is fetched
// there (bilinear over the four texels around it that saw this surface: a texel whose stored
// world position lies farther than positionTolerance x max(distance to the eye, 1) from this
// pixel's is left out and the others' weights renormalised) and rejected (the pixel starts
// again from this frame) off the previous frame or where no texel saw it (a disocclusion);
// optionally
// clamped to the min / max of this frame's 3x3 neighbourhood per channel (neighbourhood
// clamping: it bounds ghosting, at the price of losing some of the accumulated samples);
// then h += w (x - h), w = max(alpha, 1 / n), n the history's frames + 1 saturating at
// ceil(1 / alpha) (so a still camera gives temporal::TemporalMode::Ema's history). A pixel with
// a non-finite channel never enters the history (counted); values are clamped to 1e36.
//
// World positions are kept in float relative to each frame's camera origin, so the position
// test holds for scenes whose extent float resolves (every built-in scene). Memory: two
// RGBA32F outputs and two RGBA32F states (64 bytes a pixel), made on the first frame and made
// again, with the history reset, when the size changes. Lifetime and threading as
// GpuTemporal: record() must not be called while an earlier recording is in flight.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "weave/io/image.hpp"
#include "weave/scene/camera.hpp"
#include "weave/vk/descriptors.hpp"
#include "weave/vk/memory.hpp"
#include "weave/vk/pipelines.hpp"

namespace weave::vulkan {
class Context;
}

namespace weave::render {

struct ReprojectionOptions {
    float alpha = 0.1f;              // ema weight of the newest frame, (0, 1]
    bool clampHistory = true;        // neighbourhood clamping
    float positionTolerance = 0.05f; // relative, > 0
};

// What the pass counted in the last frame whose fence has signalled.
struct ReprojectionCounts {
    std::uint32_t offScreen = 0;   // history positions outside the previous frame
    std::uint32_t disoccluded = 0; // rejected by the position test
    std::uint32_t clamped = 0;     // histories the clamp changed
    std::uint32_t nonFinite = 0;   // frame pixels kept out
};

class GpuReprojection {
public:
    // Throws RenderError naming the field (alpha outside (0, 1], tolerance not > 0), VulkanError.
    GpuReprojection(const vulkan::Context& ctx, const ReprojectionOptions& options);

    // Records the pass for a frame seen through `camera` (its matrices, CameraMatrices: the
    // frame's size): `frame` RGBA32F with STORAGE usage in `layout` (GENERAL or
    // TRANSFER_DST/SRC_OPTIMAL; left in it), `depth` D32_SFLOAT of the same size with SAMPLED
    // usage in `depthLayout` after its pass's writes: DEPTH_ATTACHMENT_OPTIMAL (DepthPass), or
    // DEPTH_READ_ONLY_OPTIMAL, where a record() leaves it (a second pass on the same frame).
    // The first frame, a frame after reset() or of another size has no history. The output's
    // writes are visible to copies and compute reads after it.
    void record(const vk::raii::CommandBuffer& cmd, const vulkan::Image& frame,
                vk::ImageLayout layout, const vulkan::Image& depth,
                const scene::CameraMatrices& camera,
                vk::ImageLayout depthLayout = vk::ImageLayout::eDepthAttachmentOptimal);
    // The next frame starts a new history (a camera cut).
    void reset() { frames_ = 0; }

    // The new history (RGBA32F, GENERAL) after a frame; null before the first.
    const vulkan::Image* output() const;
    io::Image downloadOutput() const; // RenderError before the first frame
    ReprojectionCounts counts() const;
    std::uint64_t frames() const { return frames_; } // since the last reset
    const ReprojectionOptions& options() const { return options_; }

private:
    void allocate(vk::Extent2D extent);

    const vulkan::Context* ctx_;
    ReprojectionOptions options_;
    vulkan::ComputePipeline pipeline_;
    vulkan::DescriptorPool pool_;
    vk::DescriptorSet set_;
    vk::raii::Sampler sampler_ = nullptr;
    vulkan::Buffer uniforms_;
    vulkan::Buffer counters_;
    std::array<std::optional<vulkan::Image>, 2> color_; // ping-pong: written, then read
    std::array<std::optional<vulkan::Image>, 2> state_;
    int current_ = 0; // the pair the last frame wrote
    bool fresh_ = false;
    vk::Extent2D extent_{};
    scene::CameraMatrices previous_;
    std::uint64_t frames_ = 0;
};

} // namespace weave::render
