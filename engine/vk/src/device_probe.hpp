// Internal to weave_vk: what Context learns from each physical device, and the feature
// chain it enables on the chosen one.
#pragma once

#include <string>

#include "weave/vk/context.hpp"

namespace weave::vulkan::detail {

// The device's info and, when it cannot serve `options`, why not (else empty).
struct DeviceProbe {
    DeviceInfo info;
    std::string problem;
};
DeviceProbe probeDevice(const vk::raii::Instance& instance,
                        const vk::raii::PhysicalDevice& physicalDevice,
                        const ContextOptions& options);

// Core 1.3 (synchronization2, dynamicRendering) plus every optional feature in `features`.
using FeatureChain =
    vk::StructureChain<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceVulkan12Features,
                       vk::PhysicalDeviceVulkan13Features>;
FeatureChain featuresToEnable(const DeviceFeatures& features);

} // namespace weave::vulkan::detail
