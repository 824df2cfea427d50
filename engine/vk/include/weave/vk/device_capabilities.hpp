// What a physical device offers natively for multisampling, so that the emulation can be
// set beside it (`weave devices`, the demo's device page): identity and driver, the sample
// counts of colour, depth and stencil attachments, and VK_EXT_sample_locations where the
// device has it (the grid size per sample count from vkGetPhysicalDeviceMultisampleProperties
// EXT, the sub-pixel bits, the coordinate range, whether locations may vary per draw).
//
// Queries only: no logical device is made, nothing is enabled.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "weave/vk/vulkan.hpp"

namespace weave::vulkan {

struct SampleLocationsSupport {
    std::vector<int> sampleCounts; // sampleLocationSampleCounts, ascending (1, 2, 4 ...)
    // Per entry of sampleCounts: maxSampleLocationGridSize of that count
    // (vkGetPhysicalDeviceMultisamplePropertiesEXT); a 0x0 grid means no custom locations.
    std::vector<vk::Extent2D> gridSizes;
    vk::Extent2D maxGridSize;                   // the properties' own maximum
    std::array<float, 2> coordinateRange{0, 0}; // sampleLocationCoordinateRange, in pixels
    uint32_t subPixelBits = 0;                  // sampleLocationSubPixelBits
    bool variableLocations = false;             // variableSampleLocations
};

struct DeviceCapabilities {
    std::string name;
    vk::PhysicalDeviceType type = vk::PhysicalDeviceType::eOther;
    uint32_t vendorId = 0, deviceId = 0;
    uint32_t apiVersion = 0;
    std::string driverName;               // VkPhysicalDeviceDriverProperties, e.g. "llvmpipe"
    std::string driverInfo;               // e.g. "Mesa 22.3.6 (LLVM 15.0.6)"
    uint32_t driverVersion = 0;           // raw; driverVersionString() decodes it per vendor
    std::vector<int> colorSampleCounts;   // framebufferColorSampleCounts
    std::vector<int> depthSampleCounts;   // framebufferDepthSampleCounts
    std::vector<int> stencilSampleCounts; // framebufferStencilSampleCounts
    bool standardSampleLocations = false; // limits.standardSampleLocations
    uint32_t subPixelPrecisionBits = 0;   // rasterisation's vertex grid
    // Absent: the device does not offer VK_EXT_sample_locations.
    std::optional<SampleLocationsSupport> sampleLocations;
};

// The capabilities of one device; a device without VK_EXT_sample_locations is not an error.
DeviceCapabilities queryDeviceCapabilities(const vk::raii::PhysicalDevice& device);
// Every device the instance enumerates, in enumeration order.
std::vector<DeviceCapabilities> queryAllDeviceCapabilities(const vk::raii::Instance& instance);

// The counts set in `flags`, ascending: e1 | e4 -> {1, 4}.
std::vector<int> sampleCountList(vk::SampleCountFlags flags);
// The driver version as its vendor encodes it: NVIDIA 10.8.8.6 bits ("535.104.5.0"), everyone
// else on Linux (Mesa, AMD's own driver) as a Vulkan version ("22.3.6").
std::string driverVersionString(uint32_t vendorId, uint32_t driverVersion);

// Several lines for a person: identity, driver, sample counts, and either the sample
// locations properties or "VK_EXT_sample_locations: absent (...)".
std::string describe(const DeviceCapabilities& device);

} // namespace weave::vulkan
