#include "progress_bar.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace weave::cli {

std::string duration(double seconds) {
    const long s = std::lround(std::max(0.0, seconds));
    char text[32];
    if (s >= 3600)
        std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, s / 60 % 60);
    else if (s >= 60)
        std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
    else
        std::snprintf(text, sizeof text, "%lds", s);
    return text;
}

ProgressBar::ProgressBar(std::string program)
    : program_(std::move(program)), terminal_(isatty(STDERR_FILENO) != 0), start_(Clock::now()) {}

void ProgressBar::operator()(double fraction, const std::string& what) {
    constexpr int kWidth = 30;
    fraction = std::clamp(fraction, 0.0, 1.0);
    const int filled = int(fraction * kWidth);
    std::string bar(std::size_t(filled), '#');
    bar.resize(kWidth, '.');
    const Clock::time_point now = Clock::now();
    const bool loaded = what.find("(done before)") != std::string::npos ||
                        what.find("(before)") != std::string::npos ||
                        what.find("(from the cache)") != std::string::npos;
    if (loaded || !working_) { // the rate counts from the last step that did no work
        working_ = !loaded;
        workStart_ = now;
        base_ = fraction;
    }
    std::string eta = "";
    const double worked = fraction - base_;
    if (working_ && worked > 0 && fraction < 1) {
        const double seconds = std::chrono::duration<double>(now - workStart_).count();
        eta = ", ETA " + duration(seconds / worked * (1 - fraction));
    }
    const std::string elapsed = duration(std::chrono::duration<double>(now - start_).count());
    if (terminal_)
        std::fprintf(stderr, "\r\033[K[%s] %3d%% %s%s %s", bar.c_str(), int(fraction * 100),
                     elapsed.c_str(), eta.c_str(), what.c_str());
    else
        std::fprintf(stderr, "%s: [%s] %3d%% %s%s %s\n", program_.c_str(), bar.c_str(),
                     int(fraction * 100), elapsed.c_str(), eta.c_str(), what.c_str());
    std::fflush(stderr);
}

void ProgressBar::message(const std::string& text) {
    std::fprintf(stderr, "%s%s: %s\n", terminal_ ? "\r\033[K" : "", program_.c_str(), text.c_str());
}

void ProgressBar::finish() {
    if (terminal_) std::fprintf(stderr, "\n");
}

} // namespace weave::cli
