// --events: window changes scripted by frame under --frames, so that tests drive the demo's
// resize and minimise paths through the windowing system itself (a resize is a real
// glfwSetWindowSize, a minimise a real glfwIconifyWindow), not by calling them directly.
//
// Syntax: a comma-separated list of FRAME:EVENT in frame order, FRAME counted from 0 (the
// first frame) and below --frames, EVENT one of
//   resize=WxH   glfwSetWindowSize(W, H), both sides 1 to kMaxWindowSide
//   late-resize=WxH  the same, but after the frame's size check: the frame then acquires
//                and presents with the swapchain of the old size, as when a user resizes
//                mid-frame, so the surface's suboptimal / out-of-date answers are what flag it
//   minimise     glfwIconifyWindow (the window must not be minimised already)
//   restore      glfwRestoreWindow (the window must be minimised)
// e.g. "3:resize=640x360,6:minimise,9:restore". Events of one frame apply in the order given,
// at the start of that frame, before it polls the window's events (late-resize: after).
#pragma once

#include <string>
#include <vector>

struct GLFWwindow;

namespace weave::demo {

struct WindowEvent {
    enum class Kind { Resize, Minimise, Restore };
    int frame = 0;
    Kind kind = Kind::Resize;
    int width = 0, height = 0; // Resize only
    bool late = false;         // Resize only: after the frame's size check
};

// "6:minimise", "3:resize=640x360": the text the event was written as.
std::string toString(const WindowEvent& event);

// Parses --events for a run of `frames` frames (> 0). Throws UsageError naming --events and
// the culprit for bad syntax, a frame outside [0, frames), events out of frame order, a size
// outside [1, maxSide], a minimise of a minimised window, a restore or resize of one that is
// not / is minimised, and (with `screenshot`) a window still minimised at the last frame.
std::vector<WindowEvent> parseWindowEvents(const std::string& text, int frames, int maxSide,
                                           bool screenshot);

// What an applied event did: the windowing system is asynchronous (a window manager answers
// a resize or an iconify request when it gets to it), so the event is waited for, up to a
// bound, until the window reports it: its size, or its iconified attribute.
struct EventOutcome {
    bool tookEffect = false;
    double waitedMs = 0;
};

// Applies `event` to `window` through GLFW and waits at most `timeoutSeconds` for it to
// take effect, processing the window's events meanwhile (callbacks run). Without a window
// manager X11 ignores iconify requests: the outcome then says it did not take effect.
EventOutcome applyWindowEvent(GLFWwindow* window, const WindowEvent& event, double timeoutSeconds);

} // namespace weave::demo
