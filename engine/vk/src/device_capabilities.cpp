#include "weave/vk/device_capabilities.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "weave/vk/device_selection.hpp"

namespace weave::vulkan {

namespace {

constexpr uint32_t kVendorNvidia = 0x10DE;

bool hasExtension(const vk::raii::PhysicalDevice& device, const char* name) {
    const auto extensions = device.enumerateDeviceExtensionProperties();
    return std::ranges::any_of(extensions, [&](const vk::ExtensionProperties& e) {
        return std::string_view(e.extensionName.data()) == name;
    });
}

std::string countList(const std::vector<int>& counts) {
    std::string text;
    for (int c : counts) text += (text.empty() ? "" : ", ") + std::to_string(c);
    return text.empty() ? "none" : text;
}

} // namespace

std::vector<int> sampleCountList(vk::SampleCountFlags flags) {
    std::vector<int> counts;
    for (int bit = 1; bit <= 64; bit *= 2)
        if (flags & static_cast<vk::SampleCountFlagBits>(bit)) counts.push_back(bit);
    return counts;
}

std::string driverVersionString(uint32_t vendorId, uint32_t v) {
    if (vendorId == kVendorNvidia)
        return fmt::format("{}.{}.{}.{}", (v >> 22) & 0x3ff, (v >> 14) & 0xff, (v >> 6) & 0xff,
                           v & 0x3f);
    return versionString(v);
}

DeviceCapabilities queryDeviceCapabilities(const vk::raii::PhysicalDevice& device) {
    DeviceCapabilities caps;
    const auto chain =
        device.getProperties2<vk::PhysicalDeviceProperties2, vk::PhysicalDeviceDriverProperties>();
    const vk::PhysicalDeviceProperties& p = chain.get<vk::PhysicalDeviceProperties2>().properties;
    const auto& driver = chain.get<vk::PhysicalDeviceDriverProperties>();
    caps.name = p.deviceName.data();
    caps.type = p.deviceType;
    caps.vendorId = p.vendorID;
    caps.deviceId = p.deviceID;
    caps.apiVersion = p.apiVersion;
    caps.driverName = driver.driverName.data();
    caps.driverInfo = driver.driverInfo.data();
    caps.driverVersion = p.driverVersion;
    caps.colorSampleCounts = sampleCountList(p.limits.framebufferColorSampleCounts);
    caps.depthSampleCounts = sampleCountList(p.limits.framebufferDepthSampleCounts);
    caps.stencilSampleCounts = sampleCountList(p.limits.framebufferStencilSampleCounts);
    caps.standardSampleLocations = p.limits.standardSampleLocations != VK_FALSE;
    caps.subPixelPrecisionBits = p.limits.subPixelPrecisionBits;
    if (!hasExtension(device, VK_EXT_SAMPLE_LOCATIONS_EXTENSION_NAME)) return caps;

    const auto withLocations =
        device.getProperties2<vk::PhysicalDeviceProperties2,
                              vk::PhysicalDeviceSampleLocationsPropertiesEXT>();
    const auto& sl = withLocations.get<vk::PhysicalDeviceSampleLocationsPropertiesEXT>();
    SampleLocationsSupport support;
    support.sampleCounts = sampleCountList(sl.sampleLocationSampleCounts);
    support.maxGridSize = sl.maxSampleLocationGridSize;
    support.coordinateRange = {sl.sampleLocationCoordinateRange[0],
                               sl.sampleLocationCoordinateRange[1]};
    support.subPixelBits = sl.sampleLocationSubPixelBits;
    support.variableLocations = sl.variableSampleLocations != VK_FALSE;
    for (int count : support.sampleCounts)
        support.gridSizes.push_back(
            device.getMultisamplePropertiesEXT(static_cast<vk::SampleCountFlagBits>(count))
                .maxSampleLocationGridSize);
    caps.sampleLocations = std::move(support);
    return caps;
}

std::vector<DeviceCapabilities> queryAllDeviceCapabilities(const vk::raii::Instance& instance) {
    std::vector<DeviceCapabilities> all;
    for (const vk::raii::PhysicalDevice& device : instance.enumeratePhysicalDevices())
        all.push_back(queryDeviceCapabilities(device));
    return all;
}

std::string describe(const DeviceCapabilities& d) {
    std::string text = fmt::format(
        "{} ({}, Vulkan {}, vendor 0x{:04x} device 0x{:04x})\n"
        "  driver: {} {} (version {})\n"
        "  native MSAA sample counts: colour {}; depth {}; stencil {}; standard locations {}; "
        "sub-pixel precision {} bits\n",
        d.name, deviceTypeName(d.type), versionString(d.apiVersion), d.vendorId, d.deviceId,
        d.driverName, d.driverInfo, driverVersionString(d.vendorId, d.driverVersion),
        countList(d.colorSampleCounts), countList(d.depthSampleCounts),
        countList(d.stencilSampleCounts), d.standardSampleLocations ? "yes" : "no",
        d.subPixelPrecisionBits);
    if (!d.sampleLocations)
        return text + "  VK_EXT_sample_locations: absent (no programmable sample locations on "
                      "this device)\n";
    const SampleLocationsSupport& s = *d.sampleLocations;
    std::string grids;
    for (std::size_t i = 0; i < s.sampleCounts.size(); ++i)
        grids += fmt::format("{}{} spp {}x{}", i ? ", " : "", s.sampleCounts[i],
                             s.gridSizes[i].width, s.gridSizes[i].height);
    return text + fmt::format("  VK_EXT_sample_locations: present; grid per sample count: {}; "
                              "max grid {}x{}; sub-pixel bits {}; coordinate range [{}, {}]; "
                              "variable locations {}\n",
                              grids.empty() ? "none" : grids, s.maxGridSize.width,
                              s.maxGridSize.height, s.subPixelBits, s.coordinateRange[0],
                              s.coordinateRange[1], s.variableLocations ? "yes" : "no");
}

} // namespace weave::vulkan
