// The progress line of the long commands (compare, pattern optimize) on stderr: redrawn in
// place on a terminal, one line per step otherwise (logs stay readable).
#pragma once

#include <chrono>
#include <string>

namespace weave::cli {

// "1h02m", "3m05s", "42s".
std::string duration(double seconds);

// A bar with the elapsed time and an estimate of the time left. The estimate extrapolates the
// rate since the last step that loaded a result (renders/, the reference cache) instead of
// rendering it, so that a resumed run's loaded results do not make it optimistic.
class ProgressBar {
public:
    explicit ProgressBar(std::string program);
    void operator()(double fraction, const std::string& what);
    // A line of its own that the next redraw does not overwrite.
    void message(const std::string& text);
    void finish();

private:
    using Clock = std::chrono::steady_clock;
    std::string program_; // each line's prefix when not on a terminal: "weave compare"
    bool terminal_;
    Clock::time_point start_, workStart_;
    bool working_ = false;
    double base_ = 0;
};

} // namespace weave::cli
