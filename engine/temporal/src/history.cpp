#include "weave/temporal/history.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "temporal/temporal_interop.h"

namespace weave::temporal {

namespace {

using Channels = std::array<float, 4>;

Channels channels(const io::Rgba& c) {
    return {c.r, c.g, c.b, c.a};
}
io::Rgba rgba(const Channels& c) {
    return {c[0], c[1], c[2], c[3]};
}

bool allFinite(const io::Rgba& c) {
    return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a);
}

Channels clamped(const io::Rgba& c) {
    Channels v = channels(c);
    for (float& x : v) x = std::clamp(x, -gpu::kTemporalMaxMagnitude, gpu::kTemporalMaxMagnitude);
    return v;
}

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

} // namespace

TemporalHistory::TemporalHistory(const TemporalOptions& options) : options_(options) {
    validate(options_);
}

std::uint32_t TemporalHistory::slotOf(const TemporalOptions& options, std::uint64_t frame) {
    return options.mode == TemporalMode::Mean ? std::uint32_t(frame % std::uint64_t(options.window))
                                              : 0u;
}

bool TemporalHistory::renormalisesAfter(const TemporalOptions& options, std::uint64_t frame) {
    return options.mode == TemporalMode::Mean &&
           slotOf(options, frame) == std::uint32_t(options.window - 1);
}

void TemporalHistory::clear(int width, int height) {
    if (!output_.empty()) ++resets_;
    const std::size_t pixels = std::size_t(width) * std::size_t(height);
    state_.assign(pixels, PixelState{});
    if (options_.mode == TemporalMode::Mean)
        ring_.assign(pixels * std::size_t(options_.window), io::Rgba{kNaN, kNaN, kNaN, kNaN});
    output_ = io::Image(width, height);
}

const io::Image& TemporalHistory::accumulate(const io::Image& frame) {
    if (frame.empty()) throw TemporalError("temporal: the frame is empty");
    if (output_.empty() || frame.width() != output_.width() || frame.height() != output_.height())
        frames_ = 0;
    if (frames_ == 0) clear(frame.width(), frame.height());
    const std::size_t pixels = frame.pixelCount();
    const std::uint32_t slot = slotOf(options_, frames_);
    const bool renormalise = renormalisesAfter(options_, frames_);
    const float invWindow = 1.0f / float(options_.window);
    const float emaCap = std::ceil(1.0f / options_.alpha);
    for (std::size_t p = 0; p < pixels; ++p) {
        const io::Rgba& in = frame.data()[p];
        const bool accepted = allFinite(in);
        if (!accepted) ++rejected_;
        io::Rgba& out = output_.data()[p];
        PixelState& s = state_[p];
        Channels sum = channels(s.sum), comp = channels(s.compensation);
        switch (options_.mode) {
        case TemporalMode::None:
            out = accepted ? rgba(clamped(in)) : io::Rgba{};
            continue;
        case TemporalMode::Mean: {
            io::Rgba& entry = ring_[std::size_t(slot) * pixels + p];
            if (allFinite(entry)) {
                const Channels old = channels(entry);
                for (int c = 0; c < 4; ++c) compensatedAdd(sum[c], comp[c], -(old[c] * invWindow));
                s.count -= 1.0f;
            }
            if (accepted) {
                const Channels x = clamped(in);
                entry = rgba(x);
                for (int c = 0; c < 4; ++c) compensatedAdd(sum[c], comp[c], x[c] * invWindow);
                s.count += 1.0f;
            } else {
                entry = {kNaN, kNaN, kNaN, kNaN};
            }
            if (renormalise) {
                sum = comp = Channels{};
                s.count = 0.0f;
                for (int i = 0; i < options_.window; ++i) {
                    const io::Rgba& v = ring_[std::size_t(i) * pixels + p];
                    if (!allFinite(v)) continue;
                    const Channels x = channels(v);
                    for (int c = 0; c < 4; ++c) compensatedAdd(sum[c], comp[c], x[c] * invWindow);
                    s.count += 1.0f;
                }
            }
            if (s.count <= 0.0f) sum = comp = Channels{};
            Channels value{};
            if (s.count > 0.0f) {
                const float scale = float(options_.window) / s.count;
                for (int c = 0; c < 4; ++c) value[c] = (sum[c] + comp[c]) * scale;
            }
            out = rgba(value);
            break;
        }
        case TemporalMode::Ema: {
            if (accepted) {
                const Channels x = clamped(in);
                s.count = std::min(s.count + 1.0f, emaCap);
                const float w = std::max(options_.alpha, 1.0f / s.count);
                for (int c = 0; c < 4; ++c)
                    compensatedAdd(sum[c], comp[c], w * (x[c] - (sum[c] + comp[c])));
            }
            Channels value{};
            if (s.count > 0.0f)
                for (int c = 0; c < 4; ++c) value[c] = sum[c] + comp[c];
            out = rgba(value);
            break;
        }
        }
        s.sum = rgba(sum);
        s.compensation = rgba(comp);
    }
    ++frames_;
    return output_;
}

} // namespace weave::temporal
