// The CPU reference of the temporal resolve (temporal.hpp for the modes and rules): one
// history per image, fed one resolved frame at a time. render::GpuTemporal does the same
// in a compute shader (shaders/temporal/accumulate.comp), operation for operation in fp32,
// and the tests compare the two.
#pragma once

#include <cstdint>
#include <vector>

#include "weave/io/image.hpp"
#include "weave/temporal/temporal.hpp"

namespace weave::temporal {

// Neumaier's compensated addition in fp32: sum + compensation is the sum of every term to
// about one rounding of the total, whatever the order and magnitudes of the terms.
inline void compensatedAdd(float& sum, float& compensation, float term) {
    const float t = sum + term;
    if ((sum < 0 ? -sum : sum) >= (term < 0 ? -term : term))
        compensation += (sum - t) + term;
    else
        compensation += (term - t) + sum;
    sum = t;
}

class TemporalHistory {
public:
    // Throws TemporalError for invalid options (validate).
    explicit TemporalHistory(const TemporalOptions& options);

    // Adds `frame` (RGBA32F, linear) to the history and returns the accumulated image. A frame
    // of another size than the last one resets the history first.
    const io::Image& accumulate(const io::Image& frame);
    // The next frame starts a new history (a camera cut).
    void reset() { frames_ = 0; }

    const io::Image& output() const { return output_; }
    const TemporalOptions& options() const { return options_; }
    // Frames since the last reset (or size change), and resets so far (size changes included).
    std::uint64_t frames() const { return frames_; }
    std::uint64_t resets() const { return resets_; }
    // Pixels kept out of the history because a channel was NaN or infinite, over all frames.
    std::uint64_t rejectedPixels() const { return rejected_; }

    // The push values of the frame about to be added (GpuTemporal mirrors them): the ring slot,
    // whether the history is cleared first, whether mean's sum is recomputed after it.
    static std::uint32_t slotOf(const TemporalOptions& options, std::uint64_t frame);
    static bool renormalisesAfter(const TemporalOptions& options, std::uint64_t frame);

private:
    struct PixelState {
        io::Rgba sum, compensation;
        float count = 0;
    };
    void clear(int width, int height);

    TemporalOptions options_;
    std::uint64_t frames_ = 0;
    std::uint64_t resets_ = 0;
    std::uint64_t rejected_ = 0;
    std::vector<PixelState> state_;
    std::vector<io::Rgba> ring_; // mean: window x pixels, NaN = no frame in that slot
    io::Image output_;
};

} // namespace weave::temporal
