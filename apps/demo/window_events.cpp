#include "window_events.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <charconv>

#include "demo_options.hpp"

namespace weave::demo {

namespace {

constexpr const char* kExpected =
    "expected FRAME:resize=WxH, FRAME:late-resize=WxH, FRAME:minimise or FRAME:restore";

[[noreturn]] void fail(const std::string& item, const std::string& why) {
    throw UsageError("--events: '" + item + "': " + why);
}

WindowEvent parseOne(const std::string& item, int maxSide) {
    const auto colon = item.find(':');
    if (colon == std::string::npos) fail(item, kExpected);
    WindowEvent event;
    const std::string frame = item.substr(0, colon), what = item.substr(colon + 1);
    const char* end = frame.data() + frame.size();
    const auto [ptr, ec] = std::from_chars(frame.data(), end, event.frame);
    if (frame.empty() || ec != std::errc() || ptr != end || event.frame < 0)
        fail(item, "the frame '" + frame + "' is not a whole number >= 0 (" + kExpected + ")");
    if (what == "minimise") {
        event.kind = WindowEvent::Kind::Minimise;
    } else if (what == "restore") {
        event.kind = WindowEvent::Kind::Restore;
    } else if (what.starts_with("resize=") || what.starts_with("late-resize=")) {
        event.kind = WindowEvent::Kind::Resize;
        event.late = what.starts_with("late-");
        const std::string size = what.substr(what.find('=') + 1);
        if (!parseWxH(size, event.width, event.height))
            fail(item, "the size '" + size + "' is not of the form WxH (e.g. 640x360)");
        if (event.width < 1 || event.height < 1 || event.width > maxSide || event.height > maxSide)
            fail(item, "the size '" + size + "' must have both sides between 1 and " +
                           std::to_string(maxSide));
    } else {
        fail(item, "unknown event '" + what + "' (" + kExpected + ")");
    }
    return event;
}

bool iconified(GLFWwindow* window) {
    return glfwGetWindowAttrib(window, GLFW_ICONIFIED) == GLFW_TRUE;
}

bool hasTakenEffect(GLFWwindow* window, const WindowEvent& event) {
    switch (event.kind) {
    case WindowEvent::Kind::Resize: {
        int w = 0, h = 0;
        glfwGetWindowSize(window, &w, &h);
        return w == event.width && h == event.height;
    }
    case WindowEvent::Kind::Minimise:
        return iconified(window);
    case WindowEvent::Kind::Restore:
        return !iconified(window);
    }
    return false;
}

} // namespace

std::string toString(const WindowEvent& event) {
    const std::string frame = std::to_string(event.frame) + ":";
    switch (event.kind) {
    case WindowEvent::Kind::Resize:
        return frame + (event.late ? "late-resize=" : "resize=") + std::to_string(event.width) +
               "x" + std::to_string(event.height);
    case WindowEvent::Kind::Minimise:
        return frame + "minimise";
    case WindowEvent::Kind::Restore:
        return frame + "restore";
    }
    return frame;
}

std::vector<WindowEvent> parseWindowEvents(const std::string& text, int frames, int maxSide,
                                           bool screenshot) {
    std::vector<WindowEvent> events;
    bool minimised = false;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        const std::string item = text.substr(start, comma - start);
        start = comma + 1;
        if (item.empty())
            throw UsageError("--events: empty event in '" + text + "' (" + kExpected +
                             ", comma-separated)");
        const WindowEvent event = parseOne(item, maxSide);
        if (event.frame >= frames)
            fail(item, "frame " + std::to_string(event.frame) +
                           " is past the last frame (--frames " + std::to_string(frames) +
                           " renders frames 0 to " + std::to_string(frames - 1) + ")");
        if (!events.empty() && event.frame < events.back().frame)
            fail(item, "comes after frame " + std::to_string(events.back().frame) +
                           " (list the events in frame order)");
        if (event.kind == WindowEvent::Kind::Minimise && minimised)
            fail(item, "the window is minimised already");
        if (event.kind == WindowEvent::Kind::Restore && !minimised)
            fail(item, "the window is not minimised");
        if (event.kind == WindowEvent::Kind::Resize && minimised)
            fail(item, "the window is minimised (restore it first)");
        if (event.kind != WindowEvent::Kind::Resize)
            minimised = event.kind == WindowEvent::Kind::Minimise;
        events.push_back(event);
    }
    if (minimised && screenshot)
        throw UsageError("--events: the window is still minimised at the last frame, so "
                         "--screenshot has nothing to show (add a FRAME:restore)");
    return events;
}

EventOutcome applyWindowEvent(GLFWwindow* window, const WindowEvent& event, double timeoutSeconds) {
    const double start = glfwGetTime();
    switch (event.kind) {
    case WindowEvent::Kind::Resize:
        glfwSetWindowSize(window, event.width, event.height);
        break;
    case WindowEvent::Kind::Minimise:
        glfwIconifyWindow(window);
        break;
    case WindowEvent::Kind::Restore:
        glfwRestoreWindow(window);
        break;
    }
    EventOutcome outcome;
    for (;;) {
        outcome.tookEffect = hasTakenEffect(window, event);
        if (outcome.tookEffect || glfwGetTime() - start >= timeoutSeconds) break;
        glfwWaitEventsTimeout(0.01);
    }
    outcome.waitedMs = 1000.0 * (glfwGetTime() - start);
    return outcome;
}

} // namespace weave::demo
