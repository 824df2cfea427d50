// The temporal resolve on the GPU (temporal/temporal.hpp for the modes and rules): a compute
// pass (shaders/temporal/accumulate.comp) that adds each resolved frame to a per-pixel
// history and writes the accumulated image, operation for operation what the CPU reference
// temporal::TemporalHistory does (the tests compare them).
//
// It records into the frame's own command buffer after the frame's last write of its output:
// record() has the signature of an OutputRecorder (output_route.hpp), so a RenderSession's
// setOutput(toHost, [&](cmd, image, layout) { temporal.record(cmd, image, layout); }) puts it
// behind any backend.
//
// Memory: the state (3 RGBA32F layers: 48 bytes a pixel) and, for mean, a ring of `window`
// RGBA32F layers, as storage images (no buffer range limits them), at most 4 GiB together;
// both are made on the first frame and made again, with the history reset, when the size
// changes. Lifetime and threading as GpuResolve: record() must not be called while work
// recorded by an earlier call is still in flight (every weave frame waits for its fence).
#pragma once

#include <cstdint>
#include <optional>

#include "weave/io/image.hpp"
#include "weave/temporal/temporal.hpp"
#include "weave/vk/descriptors.hpp"
#include "weave/vk/memory.hpp"
#include "weave/vk/pipelines.hpp"

namespace weave::vulkan {
class Context;
}

namespace weave::render {

class GpuTemporal {
public:
    // Throws temporal::TemporalError for invalid options, vulkan::VulkanError.
    GpuTemporal(const vulkan::Context& ctx, const temporal::TemporalOptions& options);

    // Records: `frame` (RGBA32F, level 0 layer 0, usage STORAGE, or without a view TRANSFER_SRC
    // (copied in first); in `layout`, GENERAL or TRANSFER_DST_OPTIMAL, and left in it) made
    // readable by the pass after every earlier write
    // -> the pass -> the output's writes visible to copies, compute and fragment reads, the
    // counter's to the host. A size other than the last frame's (or reset()) resets the history.
    // RenderError when the history would pass 4 GiB or the device's image layers.
    void record(const vk::raii::CommandBuffer& cmd, const vulkan::Image& frame,
                vk::ImageLayout layout);
    // The next recorded frame starts a new history (a camera cut).
    void reset() { frames_ = 0; }

    // The accumulated image, RGBA32F W x H, in GENERAL after a frame (null before the first).
    const vulkan::Image* output() const { return output_ ? &*output_ : nullptr; }
    // The output read back now (one submission); call after the frame's fence. RenderError
    // before the first frame.
    io::Image downloadOutput() const;
    // Pixels kept out of the history (a non-finite channel) over every frame recorded so far
    // whose fence has signalled.
    std::uint64_t rejectedPixels() const;
    std::uint64_t frames() const { return frames_; } // since the last reset
    std::uint64_t resets() const { return resets_; }
    const temporal::TemporalOptions& options() const { return options_; }
    // Bytes the pass reads and writes per frame (the modelled cost of the history): the frame,
    // the state, the ring slot (mean) and the output.
    std::uint64_t bytesPerFrame() const;

private:
    void allocate(vk::Extent2D extent);
    // A frame without a view (no STORAGE usage, e.g. msaa's resolved image, which must have
    // TRANSFER_SRC) is copied into input_ first and left in `layout`.
    void recordCopyIn(const vk::raii::CommandBuffer& cmd, const vulkan::Image& frame,
                      vk::ImageLayout layout);

    const vulkan::Context* ctx_;
    temporal::TemporalOptions options_;
    vulkan::ComputePipeline pipeline_;
    vulkan::DescriptorPool pool_;
    vk::DescriptorSet set_;
    vulkan::Buffer counters_;
    std::optional<vulkan::Image> state_; // kTemporalStateLayers layers
    std::optional<vulkan::Image> ring_;  // mean: window layers
    bool fresh_ = false;                 // state_ and ring_ not yet in GENERAL
    std::optional<vulkan::Image> output_;
    std::optional<vulkan::Image> input_; // the copy of a frame without a view
    vk::Extent2D extent_{};
    std::uint64_t frames_ = 0;
    std::uint64_t resets_ = 0;
    bool recorded_ = false;
};

} // namespace weave::render
