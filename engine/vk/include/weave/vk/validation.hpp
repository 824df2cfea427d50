// Validation is policy (DESIGN.md section 9): with validation on, every message the
// Khronos layer sends at warning or error severity (general, validation or performance)
// is counted and kept; tests require none. Messages are dropped only by message id, each
// id in kSuppressedMessageIds (validation.cpp) or ContextOptions with its reason.
#pragma once

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "weave/vk/vulkan.hpp"

namespace weave::vulkan {

struct ValidationMessage {
    vk::DebugUtilsMessageSeverityFlagBitsEXT severity{};
    int32_t id = 0;     // messageIdNumber: what suppressions match
    std::string idName; // e.g. "VUID-VkBufferCreateInfo-size-00912"
    std::string text;
};

// Collects the messages of one Context; thread-safe (the layer may call from any thread).
class ValidationLog {
public:
    ValidationLog(std::vector<int32_t> extraSuppressedIds, bool echoToStderr);

    size_t count() const;           // messages kept (not suppressed)
    size_t suppressedCount() const; // messages dropped by id
    std::vector<ValidationMessage> messages() const;
    void clear();
    // Every kept message, one per line: what a failing test prints.
    std::string summary() const;

    // The VkDebugUtilsMessengerCallbackEXT; pUserData is the ValidationLog.
    static VKAPI_ATTR VkBool32 VKAPI_CALL callback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT types,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                   void* userData);

    // The messenger settings the Context uses, with this log as user data.
    vk::DebugUtilsMessengerCreateInfoEXT messengerInfo();

private:
    void record(ValidationMessage message);

    mutable std::mutex mutex_;
    std::vector<int32_t> suppressed_;
    bool echo_;
    std::vector<ValidationMessage> messages_;
    size_t suppressedCount_ = 0;
};

} // namespace weave::vulkan
