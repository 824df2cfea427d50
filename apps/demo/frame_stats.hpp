// weave-demo's timings per frame, for the HUD and --stats: where a frame's time goes.
//
//   frame    wall time of one rendered frame (the main loop's iteration after the window's
//            events: scripted keys, the panes, the HUD, record, submit, present)
//   cpu      the main thread's CPU time in that frame (CLOCK_THREAD_CPUTIME_ID) less what it
//            spent inside vkAcquireNextImageKHR and vkQueuePresentKHR (the presentation
//            engine's work, on lavapipe's X11 surface the copy to the server): the CPU's own
//            work per frame, HUD included. A blocking wait for the GPU costs no CPU time, so
//            the waits are outside it by construction, and so is time the thread spends
//            runnable but descheduled on a loaded machine (which inflates wall - waits).
//   gpu wait wall time blocked on the device (Context::gpuWaitTime: every pane's
//            submitAndWait, the frame fence, waitIdle)
//   present  wall time inside acquire and present
//   hud      the HUD's own CPU time (building and recording its ImGui draw lists)
#pragma once

#include <chrono>
#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

namespace weave::demo {

double median(std::vector<double> values); // 0 for none

// Wall and calling-thread CPU time together.
struct Span {
    std::chrono::nanoseconds wall{}, cpu{};
    Span& operator+=(const Span& o) {
        wall += o.wall;
        cpu += o.cpu;
        return *this;
    }
};
// Now, on both clocks; end - start of two of them is the Span between.
Span spanNow();
inline Span operator-(const Span& a, const Span& b) {
    return {a.wall - b.wall, a.cpu - b.cpu};
}

// Runs f() and adds its duration to `total`.
template <class F>
auto timed(Span& total, F&& f) {
    struct Add {
        Span& total;
        Span start = spanNow();
        ~Add() { total += spanNow() - start; }
    } add{total};
    return f();
}

class FrameStats {
public:
    struct Frame {
        Span whole, present, hud;
        std::chrono::nanoseconds gpuWait{};
    };
    void add(const Frame& frame);
    std::size_t frames() const { return wallMs_.size(); }
    double lastWallMs() const { return wallMs_.empty() ? 0.0 : wallMs_.back(); }
    double lastCpuMs() const { return cpuMs_.empty() ? 0.0 : cpuMs_.back(); }
    // frame_ms_median / _min / _max, cpu_frame_ms_median, gpu_wait_ms_median,
    // present_ms_median, hud_ms_median, wall_outside_waits_ms_median (frame - gpu wait -
    // present, on the wall clock) into `j`.
    void writeJson(nlohmann::json& j) const;

private:
    std::vector<double> wallMs_, cpuMs_, gpuWaitMs_, presentMs_, hudMs_, outsideWaitsMs_;
};

} // namespace weave::demo
