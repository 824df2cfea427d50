// Choosing the physical device: a pure function over what each device offers, so the
// policy is testable without the devices, plus the report of what was chosen and why
// each other device was not.
//
// Policy: among the suitable devices (whose name contains the request, --device SUBSTRING
// or WEAVE_DEVICE, case-insensitive, when there is one), the one of the most preferred
// type: discrete GPU > integrated GPU > virtual GPU > CPU (lavapipe) > other; the first
// enumerated among equals.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "weave/vk/vulkan.hpp"

namespace weave::vulkan {

// What the selection needs to know about one physical device.
struct DeviceCandidate {
    std::string name;
    vk::PhysicalDeviceType type = vk::PhysicalDeviceType::eOther;
    uint32_t apiVersion = 0;
    // Empty when the device can run weave; otherwise why not, e.g. "Vulkan 1.2.0 < 1.3".
    std::string problem;
};

// The outcome: every device with its verdict, in enumeration order.
struct DeviceSelection {
    struct Verdict {
        DeviceCandidate device;
        bool chosen = false;
        std::string reason; // why chosen, or why rejected
    };
    std::vector<Verdict> devices;
    size_t chosen = 0;   // index into devices
    std::string request; // the name substring asked for; empty = default policy

    const DeviceCandidate& chosenDevice() const { return devices[chosen].device; }
    // "Vulkan device: NAME [type, Vulkan x.y.z]: REASON", then one line per rejected one.
    std::string describe() const;
};

// Applies the policy above. Throws VulkanError (one line, listing every device with its
// problem) when no device is suitable or when the request matches no device's name.
DeviceSelection selectDevice(std::vector<DeviceCandidate> candidates, std::string_view request);

// "discrete GPU", "integrated GPU", "virtual GPU", "CPU", "other".
std::string_view deviceTypeName(vk::PhysicalDeviceType type);

// "1.3.230"
std::string versionString(uint32_t apiVersion);

} // namespace weave::vulkan
