#include "weave/vk/device_selection.hpp"

#include <algorithm>
#include <cctype>
#include <optional>

namespace weave::vulkan {
namespace {

int preference(vk::PhysicalDeviceType type) {
    switch (type) {
    case vk::PhysicalDeviceType::eDiscreteGpu:
        return 4;
    case vk::PhysicalDeviceType::eIntegratedGpu:
        return 3;
    case vk::PhysicalDeviceType::eVirtualGpu:
        return 2;
    case vk::PhysicalDeviceType::eCpu:
        return 1;
    default:
        return 0;
    }
}

bool containsIgnoringCase(std::string_view text, std::string_view part) {
    // std::search, not std::ranges::search: clang 14 (the fuzz and sanitizer build) cannot
    // compile libstdc++ 12's ranges::subrange.
    auto lower = [](char c) { return std::tolower(static_cast<unsigned char>(c)); };
    auto same = [&](char a, char b) { return lower(a) == lower(b); };
    return part.empty() ||
           std::search(text.begin(), text.end(), part.begin(), part.end(), same) != text.end();
}

std::string label(const DeviceCandidate& device) {
    return device.name + " [" + std::string(deviceTypeName(device.type)) + ", Vulkan " +
           versionString(device.apiVersion) + "]";
}

std::string listing(const std::vector<DeviceSelection::Verdict>& devices) {
    std::string text;
    for (const auto& verdict : devices) {
        if (!text.empty()) text += "; ";
        text += label(verdict.device);
        if (!verdict.device.problem.empty()) text += ": " + verdict.device.problem;
    }
    return text.empty() ? "none" : text;
}

} // namespace

std::string_view deviceTypeName(vk::PhysicalDeviceType type) {
    switch (type) {
    case vk::PhysicalDeviceType::eDiscreteGpu:
        return "discrete GPU";
    case vk::PhysicalDeviceType::eIntegratedGpu:
        return "integrated GPU";
    case vk::PhysicalDeviceType::eVirtualGpu:
        return "virtual GPU";
    case vk::PhysicalDeviceType::eCpu:
        return "CPU";
    default:
        return "other";
    }
}

std::string versionString(uint32_t apiVersion) {
    return std::to_string(VK_API_VERSION_MAJOR(apiVersion)) + "." +
           std::to_string(VK_API_VERSION_MINOR(apiVersion)) + "." +
           std::to_string(VK_API_VERSION_PATCH(apiVersion));
}

DeviceSelection selectDevice(std::vector<DeviceCandidate> candidates, std::string_view request) {
    DeviceSelection selection;
    selection.request = std::string(request);
    for (auto& candidate : candidates)
        selection.devices.push_back({std::move(candidate), false, {}});
    auto& devices = selection.devices;

    bool anyNameMatches = false;
    std::optional<size_t> best;
    for (size_t i = 0; i < devices.size(); ++i) {
        const DeviceCandidate& device = devices[i].device;
        bool nameMatches = containsIgnoringCase(device.name, request);
        anyNameMatches = anyNameMatches || nameMatches;
        if (!nameMatches) {
            devices[i].reason = "name does not contain '" + selection.request + "'";
        } else if (!device.problem.empty()) {
            devices[i].reason = device.problem;
        } else if (!best || preference(device.type) > preference(devices[*best].device.type)) {
            best = i;
        }
    }
    if (!anyNameMatches)
        throw VulkanError("no Vulkan device name contains '" + selection.request +
                          "' (--device / WEAVE_DEVICE); available: " + listing(devices));
    if (!best) {
        std::string asked = request.empty() ? "" : " matching '" + selection.request + "'";
        throw VulkanError("no suitable Vulkan device" + asked + ": " + listing(devices));
    }

    selection.chosen = *best;
    devices[*best].chosen = true;
    devices[*best].reason =
        request.empty() ? "the most preferred type among suitable devices (discrete GPU > "
                          "integrated GPU > virtual GPU > CPU)"
                        : "its name contains '" + selection.request + "' (--device / WEAVE_DEVICE)";
    for (size_t i = 0; i < devices.size(); ++i) {
        if (devices[i].reason.empty()) {
            devices[i].reason = "suitable, but " + label(devices[*best].device) + " is " +
                                (request.empty() ? "preferred" : "an earlier or better match");
        }
    }
    return selection;
}

std::string DeviceSelection::describe() const {
    std::string text = "Vulkan device: " + label(chosenDevice()) + ": " + devices[chosen].reason;
    for (const auto& verdict : devices) {
        if (!verdict.chosen)
            text += "\n  not chosen: " + label(verdict.device) + ": " + verdict.reason;
    }
    return text;
}

} // namespace weave::vulkan
