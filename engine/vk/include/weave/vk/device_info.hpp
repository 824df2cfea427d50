// What weave knows about the device it runs on: identity, the limits the backends size
// their work by, and the optional features (each enabled when the device has it).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "weave/vk/vulkan.hpp"

namespace weave::vulkan {

// Optional device capabilities. A Context enables each one the device supports;
// ContextOptions::requiredFeatures turns a missing one into a rejection of the device.
enum class Feature {
    GeometryShader,           // grids backend: layer replication
    SampleRateShading,        // msaa backend: per-sample shading
    FragmentStoresAndAtomics, // fragment shaders writing storage buffers/images
    ShaderInt64,
    StorageImageExtendedFormats, // storage images of e.g. rg32ui (visibility buffer)
    HostQueryReset,              // vkResetQueryPool from the host
    Timestamps,                  // the queue writes timestamps (timestampValidBits > 0)
    ComputeSubgroupArithmetic,   // mask shade pass: subgroup basic + arithmetic in compute
    FragmentSubgroupArithmetic,  // mask coverage pass: the same in fragment shaders
    BufferInt64Atomics,          // mask coverage pass: 64-bit atomic min on storage buffers
};
std::string_view featureName(Feature feature); // "geometryShader", ...

struct DeviceFeatures {
    bool geometryShader = false;
    bool sampleRateShading = false;
    bool fragmentStoresAndAtomics = false;
    bool shaderInt64 = false;
    bool storageImageExtendedFormats = false;
    bool hostQueryReset = false;
    bool timestamps = false;
    bool computeSubgroupArithmetic = false;
    bool fragmentSubgroupArithmetic = false;
    bool bufferInt64Atomics = false;

    bool has(Feature feature) const;
};

struct DeviceLimits {
    uint32_t maxImageDimension2D = 0;
    uint32_t maxImageArrayLayers = 0;
    uint32_t maxFramebufferLayers = 0;
    uint32_t maxFramebufferWidth = 0;
    uint32_t maxFramebufferHeight = 0;
    std::array<uint32_t, 3> maxComputeWorkGroupSize{};
    uint32_t maxComputeWorkGroupInvocations = 0;
    std::array<uint32_t, 3> maxComputeWorkGroupCount{};
    uint32_t maxStorageBufferRange = 0; // bytes
    uint32_t maxUniformBufferRange = 0; // bytes
    uint32_t maxTexelBufferElements = 0;
    uint32_t maxPushConstantsSize = 0; // bytes
    uint32_t maxGeometryOutputVertices = 0;
    vk::SampleCountFlags framebufferColorSampleCounts;
};

struct DeviceInfo {
    std::string name;
    vk::PhysicalDeviceType type = vk::PhysicalDeviceType::eOther;
    uint32_t apiVersion = 0;
    std::string driverName;          // e.g. "llvmpipe"
    std::string driverInfo;          // e.g. "Mesa 22.3.6 (LLVM 15.0.6)"
    uint32_t queueFamily = 0;        // the one family used: graphics + compute (+ present if asked)
    double timestampPeriodNs = 0;    // nanoseconds per timestamp tick
    uint32_t timestampValidBits = 0; // of the queue family; 0 = no timestamps
    DeviceLimits limits;
    DeviceFeatures features; // supported, and therefore enabled

    // Multi-line human-readable report of all of the above.
    std::string describe() const;
};

} // namespace weave::vulkan
