#include "frame_stats.hpp"

#include <time.h>

#include <algorithm>

namespace weave::demo {

namespace {

double ms(std::chrono::nanoseconds d) {
    return std::chrono::duration<double, std::milli>(d).count();
}

} // namespace

Span spanNow() {
    timespec cpu{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu);
    return {std::chrono::duration_cast<std::chrono::nanoseconds>(
                std::chrono::steady_clock::now().time_since_epoch()),
            std::chrono::seconds(cpu.tv_sec) + std::chrono::nanoseconds(cpu.tv_nsec)};
}

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

void FrameStats::add(const Frame& f) {
    wallMs_.push_back(ms(f.whole.wall));
    cpuMs_.push_back(std::max(0.0, ms(f.whole.cpu - f.present.cpu)));
    gpuWaitMs_.push_back(ms(f.gpuWait));
    presentMs_.push_back(ms(f.present.wall));
    hudMs_.push_back(ms(f.hud.cpu));
    outsideWaitsMs_.push_back(std::max(0.0, ms(f.whole.wall - f.gpuWait - f.present.wall)));
}

void FrameStats::writeJson(nlohmann::json& j) const {
    j["frame_ms_median"] = median(wallMs_);
    j["frame_ms_min"] = wallMs_.empty() ? 0 : *std::min_element(wallMs_.begin(), wallMs_.end());
    j["frame_ms_max"] = wallMs_.empty() ? 0 : *std::max_element(wallMs_.begin(), wallMs_.end());
    j["cpu_frame_ms_median"] = median(cpuMs_);
    j["gpu_wait_ms_median"] = median(gpuWaitMs_);
    j["present_ms_median"] = median(presentMs_);
    j["hud_ms_median"] = median(hudMs_);
    j["wall_outside_waits_ms_median"] = median(outsideWaitsMs_);
}

} // namespace weave::demo
