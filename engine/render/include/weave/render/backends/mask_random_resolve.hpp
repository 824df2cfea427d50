// The GPU resolve of the random scheme (resolve/gather_random.comp): reads the random sample
// buffer (frame.hpp's contract with a 1x1 tile: spp layers of W x H) and writes the W x H
// RGBA32F image with exactly resolve::resolveRandom's rules (resolve/random_pattern.hpp). No
// gather table: every pixel recomputes its neighbours' sample positions from the hash and
// evaluates the filter itself, since the pattern never repeats.
//
// Lifetime as GpuResolve's (gpu_resolve.hpp): it owns its pipeline, set and counters and must
// outlive the GPU work recorded with it; frames are recorded one after another's fence.
#pragma once

#include <cstdint>

#include "weave/render/gpu_resolve.hpp"
#include "weave/resolve/filter.hpp"
#include "weave/resolve/random_pattern.hpp"
#include "weave/vk/descriptors.hpp"
#include "weave/vk/memory.hpp"
#include "weave/vk/pipelines.hpp"

namespace weave::vulkan {
class Context;
}

namespace weave::render {

class RandomResolve {
public:
    RandomResolve(const vulkan::Context& ctx, const resolve::RandomPattern& pattern,
                  const resolve::Filter& filter, int width, int height);

    // Records: counters cleared -> output Undefined -> General -> dispatch -> barriers making
    // the output visible to copies and shaders and the counters to the host (as
    // GpuResolve::record). Preconditions: sampleBuffer is RGBA32F, spp layers of W x H,
    // STORAGE, in GENERAL after the producer's barrier; output RGBA32F W x H, STORAGE |
    // TRANSFER_SRC. Throws RenderError for images of another shape.
    void record(const vk::raii::CommandBuffer& cmd, const vulkan::Image& sampleBuffer,
                const vulkan::Image& output);

    // The counters of the last recorded frame; call after its fence has signalled.
    ResolveCounters readCounters() const;

    // Modelled cost: every sample read once (W H spp texels), the image written once.
    std::uint64_t bytesRead() const;
    std::uint64_t bytesWritten() const;

private:
    const vulkan::Context* ctx_;
    resolve::RandomPattern pattern_;
    resolve::Filter filter_;
    int width_;
    int height_;
    vulkan::Buffer counters_;
    vulkan::ComputePipeline pipeline_;
    vulkan::DescriptorPool pool_;
    vk::DescriptorSet set_;
};

} // namespace weave::render
