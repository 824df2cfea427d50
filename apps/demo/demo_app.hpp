// The demo's main loop: window, Vulkan context with the window's hooks, swapchain, panes,
// HUD; input; one frame in flight (the panes' renders wait for their own frames anyway).
//
// A frame: panes that need it re-render (camera moved, scheme changed, animation running)
// and upload their sRGB bytes; the swapchain image gets each pane's strip between the
// dividers and, with the magnifier on, one nearest-neighbour inset per pane of the same
// region; the HUD draws over it; a screenshot copies the image back before it is presented.
#pragma once

#include "demo_options.hpp"

namespace weave::demo {

// Runs until the window closes (or --frames are done). Returns the exit status: 0, or 1
// when validation was on and reported messages, or when --screenshot found the window
// minimised at the last frame. Throws for set-up failures (no display, no device, bad
// scene or pane) with one-line messages.
int runDemo(const DemoOptions& options);

} // namespace weave::demo
