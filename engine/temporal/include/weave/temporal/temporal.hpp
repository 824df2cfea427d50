// Temporal resolve (DESIGN.md section 6, "over frames"): how a frame's resolved image is
// combined with the frames before it. The CPU reference is TemporalHistory (history.hpp),
// the GPU one render::GpuTemporal; both follow the same rules step for step.
//
// Modes:
//   none  the frame as resolved (today's spatial resolve): no history.
//   mean  the mean over the last `window` frames (a ring of them per pixel).
//   ema   an exponential history h += w (x - h), w = max(alpha, 1/n) where n counts the
//         frames accepted since the last reset (so the first 1/alpha frames are their plain
//         mean, then the weight settles at alpha: the usual bias-free start of TAA).
// Rules shared by every mode:
//   - a pixel whose value has a NaN or infinite channel never enters the history: it is
//     counted (rejectedPixels) and the pixel keeps its history; a pixel with no accepted
//     frame in its history is 0 (as the resolve's empty pixel);
//   - finite values are clamped to +-kTemporalMaxMagnitude (1e36) first, so 1e30 stays finite;
//   - sums are compensated (Neumaier) and mean's sum is kept as the sum of value / N
//     (re-normalised, so N values near the clamp cannot overflow), recomputed from the ring
//     every N frames: no drift over any number of frames;
//   - a frame of another size than the history's resets it (as does reset()).
#pragma once

#include <stdexcept>
#include <string>

namespace weave::temporal {

class TemporalError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class TemporalMode { None, Mean, Ema };
// "none", "mean", "ema"; parse throws TemporalError listing them.
std::string toString(TemporalMode mode);
TemporalMode parseTemporalMode(const std::string& name);

struct TemporalOptions {
    TemporalMode mode = TemporalMode::None;
    int window = 16;    // mean: frames, [1, kMaxWindow]
    float alpha = 0.1f; // ema: weight of the newest frame, (0, 1]

    static constexpr int kMaxWindow = 256;
    // "none", "mean16", "ema0.1": the mode with its parameter.
    std::string label() const;
};

// Throws TemporalError naming the field (window outside [1, 256], alpha outside (0, 1] or NaN).
void validate(const TemporalOptions& options);

} // namespace weave::temporal
