// The HUD's device page (key d): what the demo's device offers natively, as `weave devices`
// prints it (vulkan::queryDeviceCapabilities): sample counts and VK_EXT_sample_locations,
// beside the emulated patterns in the panes.
#pragma once

#include "weave/vk/device_capabilities.hpp"

namespace weave::demo {

// Draws the page as an ImGui window between NewFrame and Render; `open` is cleared by its
// close button.
void drawDevicePage(const vulkan::DeviceCapabilities& device, bool& open);

} // namespace weave::demo
