// The one way weave includes Vulkan: Vulkan-Hpp with its RAII handles (vk::raii::*),
// exceptions on (a failed call throws vk::SystemError naming the call, e.g.
// "vk::raii::Device::createBuffer: ErrorOutOfDeviceMemory"), stock struct constructors.
// Include this header, not <vulkan/...>, so that a configuration change happens here.
//
// The engine's Vulkan layer lives in namespace weave::vulkan, not weave::vk: inside
// namespace weave, a weave::vk would hide Vulkan-Hpp's ::vk and break every "vk::Format".
#pragma once

#include <stdexcept>

#include <vulkan/vulkan_raii.hpp>

namespace weave::vulkan {

// Set-up that can legitimately fail (no suitable device, missing layer or feature, a
// timeout) throws this, with a one-line message that says why and what to do.
// Failed Vulkan calls throw vk::SystemError instead (both derive from std::runtime_error).
class VulkanError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace weave::vulkan
