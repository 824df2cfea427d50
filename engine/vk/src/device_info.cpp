#include "weave/vk/device_info.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>

#include "device_probe.hpp"

namespace weave::vulkan {

std::string_view featureName(Feature feature) {
    switch (feature) {
    case Feature::GeometryShader:
        return "geometryShader";
    case Feature::SampleRateShading:
        return "sampleRateShading";
    case Feature::FragmentStoresAndAtomics:
        return "fragmentStoresAndAtomics";
    case Feature::ShaderInt64:
        return "shaderInt64";
    case Feature::StorageImageExtendedFormats:
        return "shaderStorageImageExtendedFormats";
    case Feature::HostQueryReset:
        return "hostQueryReset";
    case Feature::Timestamps:
        return "timestamps";
    case Feature::ComputeSubgroupArithmetic:
        return "computeSubgroupArithmetic";
    case Feature::FragmentSubgroupArithmetic:
        return "fragmentSubgroupArithmetic";
    case Feature::BufferInt64Atomics:
        return "shaderBufferInt64Atomics";
    }
    return "unknown feature";
}

bool DeviceFeatures::has(Feature feature) const {
    switch (feature) {
    case Feature::GeometryShader:
        return geometryShader;
    case Feature::SampleRateShading:
        return sampleRateShading;
    case Feature::FragmentStoresAndAtomics:
        return fragmentStoresAndAtomics;
    case Feature::ShaderInt64:
        return shaderInt64;
    case Feature::StorageImageExtendedFormats:
        return storageImageExtendedFormats;
    case Feature::HostQueryReset:
        return hostQueryReset;
    case Feature::Timestamps:
        return timestamps;
    case Feature::ComputeSubgroupArithmetic:
        return computeSubgroupArithmetic;
    case Feature::FragmentSubgroupArithmetic:
        return fragmentSubgroupArithmetic;
    case Feature::BufferInt64Atomics:
        return bufferInt64Atomics;
    }
    return false;
}

std::string DeviceInfo::describe() const {
    const DeviceLimits& l = limits;
    std::string featureList;
    for (Feature f :
         {Feature::GeometryShader, Feature::SampleRateShading, Feature::FragmentStoresAndAtomics,
          Feature::ShaderInt64, Feature::StorageImageExtendedFormats, Feature::HostQueryReset,
          Feature::Timestamps, Feature::ComputeSubgroupArithmetic,
          Feature::FragmentSubgroupArithmetic, Feature::BufferInt64Atomics})
        featureList += fmt::format(" {}{}", features.has(f) ? "+" : "-", featureName(f));
    return fmt::format(
        "{} ({}, Vulkan {}), driver {} {}\n"
        "  timestamps: period {} ns, {} valid bits; queue family {}\n"
        "  maxImageDimension2D {}, maxImageArrayLayers {}, maxFramebufferLayers {}, "
        "maxFramebuffer {}x{}\n"
        "  maxComputeWorkGroupSize {}x{}x{}, maxComputeWorkGroupInvocations {}, "
        "maxComputeWorkGroupCount {}x{}x{}\n"
        "  maxStorageBufferRange {}, maxUniformBufferRange {}, maxTexelBufferElements {}, "
        "maxPushConstantsSize {}, maxGeometryOutputVertices {}, "
        "color sample counts {}\n"
        "  features:{}",
        name, deviceTypeName(type), versionString(apiVersion), driverName, driverInfo,
        timestampPeriodNs, timestampValidBits, queueFamily, l.maxImageDimension2D,
        l.maxImageArrayLayers, l.maxFramebufferLayers, l.maxFramebufferWidth,
        l.maxFramebufferHeight, l.maxComputeWorkGroupSize[0], l.maxComputeWorkGroupSize[1],
        l.maxComputeWorkGroupSize[2], l.maxComputeWorkGroupInvocations,
        l.maxComputeWorkGroupCount[0], l.maxComputeWorkGroupCount[1], l.maxComputeWorkGroupCount[2],
        l.maxStorageBufferRange, l.maxUniformBufferRange, l.maxTexelBufferElements,
        l.maxPushConstantsSize, l.maxGeometryOutputVertices,
        vk::to_string(l.framebufferColorSampleCounts), featureList);
}

namespace detail {
namespace {

constexpr uint32_t kRequiredApi = VK_API_VERSION_1_3;

DeviceLimits limitsOf(const vk::PhysicalDeviceLimits& l) {
    DeviceLimits limits;
    limits.maxImageDimension2D = l.maxImageDimension2D;
    limits.maxImageArrayLayers = l.maxImageArrayLayers;
    limits.maxFramebufferLayers = l.maxFramebufferLayers;
    limits.maxFramebufferWidth = l.maxFramebufferWidth;
    limits.maxFramebufferHeight = l.maxFramebufferHeight;
    std::ranges::copy(l.maxComputeWorkGroupSize, limits.maxComputeWorkGroupSize.begin());
    limits.maxComputeWorkGroupInvocations = l.maxComputeWorkGroupInvocations;
    std::ranges::copy(l.maxComputeWorkGroupCount, limits.maxComputeWorkGroupCount.begin());
    limits.maxStorageBufferRange = l.maxStorageBufferRange;
    limits.maxUniformBufferRange = l.maxUniformBufferRange;
    limits.maxTexelBufferElements = l.maxTexelBufferElements;
    limits.maxPushConstantsSize = l.maxPushConstantsSize;
    limits.maxGeometryOutputVertices = l.maxGeometryOutputVertices;
    limits.framebufferColorSampleCounts = l.framebufferColorSampleCounts;
    return limits;
}

// The first family with graphics and compute (and present, when asked); nullopt if none.
std::optional<uint32_t> chooseQueueFamily(const vk::raii::Instance& instance,
                                          const vk::raii::PhysicalDevice& physicalDevice,
                                          const ContextOptions& options) {
    const auto families = physicalDevice.getQueueFamilyProperties();
    const auto needed = vk::QueueFlagBits::eGraphics | vk::QueueFlagBits::eCompute;
    for (uint32_t i = 0; i < families.size(); ++i) {
        if ((families[i].queueFlags & needed) != needed) continue;
        if (options.presentSupport && !options.presentSupport(*instance, *physicalDevice, i))
            continue;
        return i;
    }
    return std::nullopt;
}

} // namespace

DeviceProbe probeDevice(const vk::raii::Instance& instance,
                        const vk::raii::PhysicalDevice& physicalDevice,
                        const ContextOptions& options) {
    DeviceProbe probe;
    DeviceInfo& info = probe.info;
    const auto properties =
        physicalDevice
            .getProperties2<vk::PhysicalDeviceProperties2, vk::PhysicalDeviceDriverProperties,
                            vk::PhysicalDeviceSubgroupProperties>();
    const auto& core = properties.get<vk::PhysicalDeviceProperties2>().properties;
    const auto& driver = properties.get<vk::PhysicalDeviceDriverProperties>();
    info.name = core.deviceName.data();
    info.type = core.deviceType;
    info.apiVersion = core.apiVersion;
    info.limits = limitsOf(core.limits);
    info.timestampPeriodNs = static_cast<double>(core.limits.timestampPeriod);
    // The driver properties are only filled in by a 1.2+ device.
    if (core.apiVersion >= VK_API_VERSION_1_2) {
        info.driverName = driver.driverName.data();
        info.driverInfo = driver.driverInfo.data();
    }
    if (core.apiVersion < kRequiredApi) {
        probe.problem = "Vulkan " + versionString(core.apiVersion) +
                        " < 1.3 (weave needs synchronization2 and dynamic rendering)";
        return probe;
    }

    auto family = chooseQueueFamily(instance, physicalDevice, options);
    if (!family) {
        probe.problem = options.presentSupport
                            ? "no queue family with graphics, compute and present"
                            : "no queue family with graphics and compute";
        return probe;
    }
    info.queueFamily = *family;
    info.timestampValidBits = physicalDevice.getQueueFamilyProperties()[*family].timestampValidBits;

    const auto supported =
        physicalDevice.getFeatures2<vk::PhysicalDeviceFeatures2, vk::PhysicalDeviceVulkan12Features,
                                    vk::PhysicalDeviceVulkan13Features>();
    const auto& f10 = supported.get<vk::PhysicalDeviceFeatures2>().features;
    const auto& f12 = supported.get<vk::PhysicalDeviceVulkan12Features>();
    const auto& f13 = supported.get<vk::PhysicalDeviceVulkan13Features>();
    DeviceFeatures& features = info.features;
    features.geometryShader = f10.geometryShader;
    features.sampleRateShading = f10.sampleRateShading;
    features.fragmentStoresAndAtomics = f10.fragmentStoresAndAtomics;
    features.shaderInt64 = f10.shaderInt64;
    features.storageImageExtendedFormats = f10.shaderStorageImageExtendedFormats;
    features.hostQueryReset = f12.hostQueryReset;
    features.timestamps = info.timestampValidBits > 0;
    const auto& subgroup = properties.get<vk::PhysicalDeviceSubgroupProperties>();
    const bool arithmetic =
        (subgroup.supportedOperations & vk::SubgroupFeatureFlagBits::eBasic) &&
        (subgroup.supportedOperations & vk::SubgroupFeatureFlagBits::eArithmetic);
    features.computeSubgroupArithmetic =
        arithmetic && (subgroup.supportedStages & vk::ShaderStageFlagBits::eCompute);
    features.fragmentSubgroupArithmetic =
        arithmetic && (subgroup.supportedStages & vk::ShaderStageFlagBits::eFragment);
    features.bufferInt64Atomics = f12.shaderBufferInt64Atomics;

    if (!f13.synchronization2 || !f13.dynamicRendering) {
        probe.problem = "lacks synchronization2 or dynamicRendering";
        return probe;
    }
    for (Feature required : options.requiredFeatures) {
        if (!features.has(required)) {
            probe.problem = "lacks " + std::string(featureName(required)) + " (required)";
            return probe;
        }
    }
    const auto extensions = physicalDevice.enumerateDeviceExtensionProperties();
    for (const std::string& wanted : options.deviceExtensions) {
        auto same = [&](const vk::ExtensionProperties& e) {
            return wanted == e.extensionName.data();
        };
        if (std::ranges::none_of(extensions, same)) {
            probe.problem = "lacks device extension " + wanted;
            return probe;
        }
    }
    return probe;
}

FeatureChain featuresToEnable(const DeviceFeatures& features) {
    FeatureChain chain;
    auto& f10 = chain.get<vk::PhysicalDeviceFeatures2>().features;
    f10.geometryShader = features.geometryShader;
    f10.sampleRateShading = features.sampleRateShading;
    f10.fragmentStoresAndAtomics = features.fragmentStoresAndAtomics;
    f10.shaderInt64 = features.shaderInt64;
    f10.shaderStorageImageExtendedFormats = features.storageImageExtendedFormats;
    chain.get<vk::PhysicalDeviceVulkan12Features>()
        .setHostQueryReset(features.hostQueryReset)
        .setShaderBufferInt64Atomics(features.bufferInt64Atomics);
    chain.get<vk::PhysicalDeviceVulkan13Features>().setSynchronization2(true).setDynamicRendering(
        true);
    return chain;
}

} // namespace detail
} // namespace weave::vulkan
