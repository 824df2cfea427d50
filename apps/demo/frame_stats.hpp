// weave-demo's timings per frame, for the HUD and --stats: where a frame's wall time goes.
//
//   frame    wall time of one rendered frame (the main loop's iteration after the window's
//            events: scripted keys, the panes, the HUD, record, submit, present)
//   gpu wait host time blocked on the device in that frame (Context::gpuWaitTime: every
//            pane's submitAndWait, the frame fence, waitIdle)
//   present  time inside vkAcquireNextImageKHR and vkQueuePresentKHR (the presentation
//            engine's waits; on lavapipe's X11 surface also the copy to the server)
//   hud      the HUD's own CPU work (building and recording its ImGui draw lists)
//   cpu      frame - gpu wait - present: the CPU's own time per frame, HUD included
#pragma once

#include <chrono>
#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

namespace weave::demo {

double median(std::vector<double> values); // 0 for none

class FrameStats {
public:
    using Duration = std::chrono::steady_clock::duration;
    struct Frame {
        Duration wall{}, gpuWait{}, present{}, hud{};
    };
    void add(const Frame& frame);
    std::size_t frames() const { return wallMs_.size(); }
    double lastWallMs() const { return wallMs_.empty() ? 0.0 : wallMs_.back(); }
    double lastCpuMs() const { return cpuMs_.empty() ? 0.0 : cpuMs_.back(); }
    // frame_ms_median / _min / _max, cpu_frame_ms_median, gpu_wait_ms_median,
    // present_ms_median, hud_ms_median into `j`.
    void writeJson(nlohmann::json& j) const;

private:
    std::vector<double> wallMs_, cpuMs_, gpuWaitMs_, presentMs_, hudMs_;
};

} // namespace weave::demo
