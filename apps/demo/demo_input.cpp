// weave-demo's input: keys (and the scripted --keys), mouse buttons, cursor and wheel.
// Everything here changes DemoApp's state; the next frame shows it.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include "demo_app_impl.hpp"

namespace weave::demo::detail {

void DemoApp::onKey(int key, int mods) {
    const int dir = (mods & GLFW_MOD_SHIFT) ? -1 : 1;
    Pane& pane = *panes_[selected_];
    std::optional<std::string> failure;
    switch (key) {
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q:
        window_.requestClose();
        return;
    case GLFW_KEY_H:
        showHelp_ = !showHelp_;
        return;
    case GLFW_KEY_TAB:
        showHud_ = !showHud_;
        return;
    case GLFW_KEY_D:
        showDevice_ = !showDevice_;
        return;
    case GLFW_KEY_1:
    case GLFW_KEY_2:
    case GLFW_KEY_3:
    case GLFW_KEY_4:
        if (key - GLFW_KEY_1 < static_cast<int>(panes_.size())) selected_ = key - GLFW_KEY_1;
        return;
    case GLFW_KEY_T:
        failure = pane.cycleTable(catalogue_, dir);
        break;
    case GLFW_KEY_S:
        failure = pane.cycleSpp(catalogue_, dir);
        break;
    case GLFW_KEY_F:
        failure = pane.cycleFilter(dir);
        break;
    case GLFW_KEY_B:
        failure = pane.cycleBackend(dir);
        break;
    case GLFW_KEY_A:
        pane.cycleTemporal(dir);
        setMessage("pane " + std::to_string(selected_ + 1) + ": temporal " + pane.temporalLabel());
        return;
    case GLFW_KEY_SPACE:
        if (!sceneMoves_ && !animating_) {
            setMessage("nothing moves in this scene (o swings the camera)");
            return;
        }
        paused_ = !paused_;
        setMessage(paused_ ? "paused" : "playing");
        return;
    case GLFW_KEY_O:
        if (!orbit_) setMessage("this scene has a pixel camera: no orbit");
        animating_ = orbit_ && !animating_;
        if (animating_) paused_ = false;
        return;
    case GLFW_KEY_R:
        if (orbit_) {
            orbit_->reset();
            cameraDirty_ = true;
        }
        return;
    case GLFW_KEY_M:
        magnifier_ = !magnifier_;
        return;
    case GLFW_KEY_Z:
        magnifierZoom_ = std::clamp(dir > 0 ? magnifierZoom_ * 2 : magnifierZoom_ / 2, 2, 16);
        return;
    case GLFW_KEY_P: {
        const std::string path = nextOutputName(".png");
        pendingScreenshot_ = path;
        return;
    }
    case GLFW_KEY_E:
        writePaneExrs(nextOutputName(""));
        return;
    default:
        return;
    }
    if (failure)
        setMessage("pane " + std::to_string(selected_ + 1) + ": " + *failure);
    else
        setMessage("pane " + std::to_string(selected_ + 1) + ": " + pane.label());
}

void DemoApp::pressScripted(char c) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (std::isdigit(u))
        onKey(GLFW_KEY_0 + (c - '0'), 0);
    else if (std::isalpha(u))
        onKey(GLFW_KEY_A + (std::tolower(u) - 'a'), std::isupper(u) ? GLFW_MOD_SHIFT : 0);
    else
        onKey(GLFW_KEY_SPACE, 0);
}

void DemoApp::applyScripted(const WindowEvent& event) {
    // Long enough for a window manager on a loaded machine; X11 without one answers a resize
    // at once and ignores an iconify, which then costs this wait.
    constexpr double kEventTimeout = 2.0;
    const EventOutcome outcome = applyWindowEvent(window_.handle(), event, kEventTimeout);
    appliedEvents_.push_back({toString(event), outcome});
    if (!outcome.tookEffect)
        setMessage("--events: " + toString(event) + " had no effect after " +
                   std::to_string(static_cast<int>(kEventTimeout)) + " s" +
                   (event.kind == WindowEvent::Kind::Resize
                        ? ""
                        : " (under X11 only a window manager iconifies and restores)"));
}

void DemoApp::onMouseButton(int button, int action) {
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    if (action == GLFW_RELEASE) {
        draggingDivider_ = -1;
        orbiting_ = false;
        return;
    }
    if (Hud::wantsMouse()) return;
    for (int i = 1; i < static_cast<int>(panes_.size()); ++i) {
        if (std::abs(cursorX_ - dividerX(i)) <= kDividerGrab) {
            draggingDivider_ = i;
            return;
        }
    }
    orbiting_ = orbit_.has_value();
}

void DemoApp::onCursor(double x, double y) {
    const double dx = x - cursorX_, dy = y - cursorY_;
    cursorX_ = x;
    cursorY_ = y;
    const double width = swapchain_->extent().width;
    if (draggingDivider_ > 0) {
        // Keep every strip at least a few pixels wide, in order.
        const double margin = 8.0 / std::max(width, 1.0);
        const std::size_t i = static_cast<std::size_t>(draggingDivider_ - 1);
        const double lo = (i == 0 ? 0.0 : dividers_[i - 1]) + margin;
        const double hi = (i + 1 == dividers_.size() ? 1.0 : dividers_[i + 1]) - margin;
        dividers_[i] = std::clamp(x / std::max(width, 1.0), lo, hi);
    } else if (orbiting_ && orbit_) {
        orbit_->drag(dx, dy, swapchain_->extent().height);
        cameraDirty_ = true;
    }
}

void DemoApp::onScroll(double dy) {
    if (!orbit_) return;
    orbit_->zoom(dy);
    cameraDirty_ = true;
}

} // namespace weave::demo::detail
