// The sweep over frames (DESIGN.md section 6, "over frames"; `weave compare --frames
// 1,2,4,8,16 --temporal mean,ema`): a static scene and camera, each scheme and table
// rendered as a sequence of max(frames) frames under each variation of its samples
// (temporal/variation.hpp), every frame's resolved image added on the GPU to one history
// per temporal mode (render::GpuTemporal, recorded into the frame's own command buffer),
// and each history scored against the scene's reference after every frame count asked for.
//
// Variations per scheme when none are asked for: accum static, taa8, taa16, sequence;
// interleaved and tables with a tile static, offset, sequence; random static, reseed. Asked
// for explicitly, a variation that does not apply to a scheme is skipped with the reason.
// Only flat scenes (xy tables through mask, grids, multipass; random through mask): their
// reference is still; ssaa and msaa have no table to vary and are skipped with the reason.
//
// Rows: one per sequence x mode x frame count, with `frames`, `temporal`, `variation` and the
// proposed hardware's cost summed over the frames: coverage tests, bytes (each frame's resolve
// bytes plus the history's, modelled as fp32 RGBA read and written per pixel and frame: ema
// 32 bytes, mean 64 (the sum and the ring's newest and oldest), none 0), and table bits (a
// sequence stores every table it used; an offset or a jitter adds no storage). The rows are
// not resumable: a rerun renders the sequences again (the references are still cached).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "weave/compare/sweep.hpp"

namespace weave::compare {

struct TemporalSequence {
    std::string scheme; // accum, interleaved, random, table
    render::BackendKind backend;
    int spp = 0;
    resolve::Filter filter;
    render::TableRequest table; // the base table, or random
    temporal::Variation variation = temporal::Variation::Static;
    std::string skipReason; // not rendered: why
};

// Every sequence of one filter, in sweep order (spp, scheme, backend, variation; then tables).
std::vector<TemporalSequence> temporalSequences(const SweepRequest& request,
                                                const resolve::Filter& filter);
// The temporal modes of the request with their parameters (window: temporalWindow or the
// largest frame count).
std::vector<temporal::TemporalOptions> temporalModes(const SweepRequest& request);

// CompareError naming the flag: frames outside [1, 1024] or repeated, --temporal or
// --variations without --frames, a scene other than flat, a window or alpha out of range.
void validateTemporal(const SweepRequest& request, SceneKind kind);

// Renders the sequence on ctx (max(frames) frames; `frameDone` after each) and appends one row
// per mode and frame count to result.rows, its images to outDir/images.
void runTemporalSequence(const SweepRequest& request, const TemporalSequence& sequence,
                         const Reference& reference, const vulkan::Context& ctx,
                         const std::filesystem::path& outDir, SweepResult& result,
                         const std::function<void(const std::string&)>& frameDone);

// History bytes per pixel and frame of the hardware model above.
std::uint64_t historyBytesPerPixel(temporal::TemporalMode mode);

} // namespace weave::compare
