// The compute resolve (DESIGN.md section 3): reads the sample buffer (frame.hpp's contract)
// through the gather table of (table, filter) and writes the W x H RGBA32F image, following
// resolve::resolveWithGatherTable's rules exactly (cpu_resolve.hpp: on-screen test, non-
// finite samples dropped and counted, magnitudes clamped to 1e36, HDR weights, S >= P/4,
// empty pixels 0 and counted, output >= 0). Workgroups of 64 pixels that all lie in one
// tile cell (a row of 64 tiles where the image is that wide, the same cell of each): one
// uniform gather list per workgroup, and neighbouring invocations read neighbouring texels
// of one layer (see gather_main.glsl). A box filter's lists (GatherTable::ownPixelOnly) take
// a leaner loop that gives the same bits. A table of at most gpu::kResolveUniformEntries
// entries is read from a uniform buffer (gather_uniform.comp), a larger one from a storage
// buffer (gather.comp): the same loop, the same bits.
//
// Lifetime: the object owns the gather table buffers, the pipeline, one descriptor set and
// the counters; it must outlive the GPU work recorded with it. record() rewrites the
// descriptor set, so a command buffer recorded earlier must have finished before the next
// record() (every weave frame waits for its fence).
#pragma once

#include <cstdint>

#include "weave/render/frame.hpp"
#include "weave/render/gpu_scene.hpp"
#include "weave/resolve/filter.hpp"
#include "weave/resolve/gather_table.hpp"
#include "weave/samplepatterns/table.hpp"
#include "weave/vk/descriptors.hpp"
#include "weave/vk/memory.hpp"
#include "weave/vk/pipelines.hpp"
#include "weave/vk/timestamps.hpp"

namespace weave::vulkan {
class Context;
}

namespace weave::render {

struct ResolveCounters {
    std::uint64_t nanSamples = 0;  // distinct on-screen non-finite samples (rule 2)
    std::uint64_t emptyPixels = 0; // pixels with no usable sample (rule 5)
};

// The commands every compute resolve (this one, RandomResolve) records around its dispatch.
// Before: the counters are cleared and made visible to the shader, and the output's old
// contents are discarded (Undefined -> General) once earlier readers have finished. After:
// the output's writes are visible to copies (read-back) and to compute and fragment reads
// (previews, the demo), and the counters' to the host.
void recordResolveBegin(const vk::raii::CommandBuffer& cmd, const vulkan::Buffer& counters,
                        const vulkan::Image& output);
void recordResolveEnd(const vk::raii::CommandBuffer& cmd, const vulkan::Buffer& counters,
                      const vulkan::Image& output);
// The sample buffer's layers, just written as colour attachments, made readable by the
// resolve (storage reads, frame.hpp's contract) and by copies (sample buffer read-backs).
void recordSamplesRendered(const vk::raii::CommandBuffer& cmd, const vulkan::Image& samples);
// The counters (a gpu::ResolveCountersGpu) after the frame's fence has signalled.
ResolveCounters readResolveCounters(const vulkan::Buffer& counters);

class GpuResolve {
public:
    // Builds and uploads the gather table (resolve::ResolveError beyond its cap) and the
    // pipeline. width x height is the screen; the sample buffer must match the table there.
    GpuResolve(const vulkan::Context& ctx, const sp::InterleavedTable& table,
               const resolve::Filter& filter, int width, int height);

    // Records: counters cleared (transfer) -> barrier -> output Undefined -> General ->
    // dispatch -> barrier: output's writes visible to transfer reads (copies) and to compute
    // and fragment reads, the counters' to the host. Preconditions: sampleBuffer follows the
    // contract (RGBA32F array, N layers of ceil(W/Tw) x ceil(H/Th), STORAGE, in GENERAL after
    // the producer's barrier to compute-shader reads); output is RGBA32F W x H with usage
    // STORAGE | TRANSFER_SRC. Afterwards output is in GENERAL.
    void record(const vk::raii::CommandBuffer& cmd, const vulkan::Image& sampleBuffer,
                const vulkan::Image& output);

    // The counters of the last recorded frame; call after its fence has signalled.
    ResolveCounters readCounters() const;

    // The bytes one frame reads (every sample texel on screen once plus the gather table)
    // and writes (the output image): the modelled cost, not a measurement.
    std::uint64_t bytesRead() const { return bytesRead_; }
    std::uint64_t bytesWritten() const { return bytesWritten_; }

    const resolve::GatherTable& gatherTable() const { return gather_; }

    // The pipeline chosen: the workgroup's shape in texels (width x height = 64) and whether
    // it runs the own-pixel loop (gatherTable().ownPixelOnly()).
    std::uint32_t groupWidth() const { return groupWidth_; }
    std::uint32_t groupHeight() const;
    bool ownPixel() const { return ownPixel_; }
    // Whether the entries are in a uniform buffer (gather_uniform.comp), else a storage buffer.
    bool uniformEntries() const { return uniformEntries_; }

private:
    const vulkan::Context* ctx_;
    int width_;
    int height_;
    std::uint32_t layers_;
    resolve::GatherTable gather_;
    bool uniformEntries_;
    vulkan::Buffer offsets_;
    vulkan::Buffer entries_;
    vulkan::Buffer counters_;
    std::uint32_t groupWidth_;
    bool ownPixel_;
    vulkan::ComputePipeline pipeline_;
    vulkan::DescriptorPool pool_;
    vk::DescriptorSet set_;
    std::uint64_t bytesRead_ = 0;
    std::uint64_t bytesWritten_ = 0;
};

// What every backend that ends in this resolve reports alike, after the frame's fence: the
// output read back, the timings of its three timestamps (threeStampTimings; none without a
// timer), the resolve's counters and bytes. The backend adds the rest of its modelled cost.
FrameResult resolvedFrameResult(const OutputReadback& output, const vulkan::TimestampQueries* timer,
                                const GpuResolve& resolve);

} // namespace weave::render
