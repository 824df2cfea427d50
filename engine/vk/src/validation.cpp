#include "weave/vk/validation.hpp"

#include <algorithm>
#include <array>
#include <cstdio>

namespace weave::vulkan {
namespace {

// Message ids the layer reports that are not weave's fault, each with why, e.g.
//   {0x12345678, "VUID-...: false positive of layer 1.3.239 with ..., see issue #N"},
// None is needed with Vulkan-ValidationLayers 1.3.239 on lavapipe 22.3.
struct Suppression {
    int32_t id;
    const char* reason;
};
constexpr std::array<Suppression, 0> kSuppressedMessageIds{};

const char* severityName(vk::DebugUtilsMessageSeverityFlagBitsEXT severity) {
    switch (severity) {
    case vk::DebugUtilsMessageSeverityFlagBitsEXT::eError:
        return "error";
    case vk::DebugUtilsMessageSeverityFlagBitsEXT::eWarning:
        return "warning";
    case vk::DebugUtilsMessageSeverityFlagBitsEXT::eInfo:
        return "info";
    default:
        return "verbose";
    }
}

std::string line(const ValidationMessage& message) {
    return std::string("validation ") + severityName(message.severity) + " [" + message.idName +
           "]: " + message.text;
}

} // namespace

ValidationLog::ValidationLog(std::vector<int32_t> extraSuppressedIds, bool echoToStderr)
    : suppressed_(std::move(extraSuppressedIds)), echo_(echoToStderr) {
    for (const Suppression& s : kSuppressedMessageIds) suppressed_.push_back(s.id);
}

size_t ValidationLog::count() const {
    std::lock_guard lock(mutex_);
    return messages_.size();
}

size_t ValidationLog::suppressedCount() const {
    std::lock_guard lock(mutex_);
    return suppressedCount_;
}

std::vector<ValidationMessage> ValidationLog::messages() const {
    std::lock_guard lock(mutex_);
    return messages_;
}

void ValidationLog::clear() {
    std::lock_guard lock(mutex_);
    messages_.clear();
    suppressedCount_ = 0;
}

std::string ValidationLog::summary() const {
    std::lock_guard lock(mutex_);
    std::string text;
    for (const ValidationMessage& message : messages_) text += line(message) + "\n";
    return text;
}

void ValidationLog::record(ValidationMessage message) {
    std::lock_guard lock(mutex_);
    if (std::ranges::find(suppressed_, message.id) != suppressed_.end()) {
        ++suppressedCount_;
        return;
    }
    if (echo_) std::fprintf(stderr, "%s\n", line(message).c_str());
    messages_.push_back(std::move(message));
}

VkBool32 ValidationLog::callback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                 VkDebugUtilsMessageTypeFlagsEXT /*types*/,
                                 const VkDebugUtilsMessengerCallbackDataEXT* data, void* userData) {
    ValidationMessage message;
    message.severity = static_cast<vk::DebugUtilsMessageSeverityFlagBitsEXT>(severity);
    message.id = data->messageIdNumber;
    message.idName = data->pMessageIdName ? data->pMessageIdName : "no id";
    message.text = data->pMessage ? data->pMessage : "";
    static_cast<ValidationLog*>(userData)->record(std::move(message));
    return VK_FALSE; // never abort the call: the message is the failure
}

vk::DebugUtilsMessengerCreateInfoEXT ValidationLog::messengerInfo() {
    using Severity = vk::DebugUtilsMessageSeverityFlagBitsEXT;
    using Type = vk::DebugUtilsMessageTypeFlagBitsEXT;
    return vk::DebugUtilsMessengerCreateInfoEXT()
        .setMessageSeverity(Severity::eWarning | Severity::eError)
        .setMessageType(Type::eGeneral | Type::eValidation | Type::ePerformance)
        .setPfnUserCallback(&ValidationLog::callback)
        .setPUserData(this);
}

} // namespace weave::vulkan
