#include "weave/vk/context.hpp"

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <mutex>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "device_probe.hpp"

namespace weave::vulkan {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool hasExtension(const std::vector<vk::ExtensionProperties>& list, std::string_view name) {
    return std::ranges::any_of(
        list, [&](const vk::ExtensionProperties& e) { return name == e.extensionName.data(); });
}

std::vector<const char*> pointers(const std::vector<std::string>& names) {
    std::vector<const char*> result;
    for (const std::string& n : names) result.push_back(n.c_str());
    return result;
}

} // namespace

ContextOptions withEnvironment(ContextOptions options) {
    const char* device = std::getenv("WEAVE_DEVICE");
    if (options.device.empty() && device) options.device = device;
    const char* pipelineCache = std::getenv("WEAVE_PIPELINE_CACHE");
    if (options.pipelineCacheDir.empty() && pipelineCache && *pipelineCache)
        options.pipelineCacheDir = pipelineCache;
    const char* validate = std::getenv("WEAVE_VALIDATE");
    if (validate && std::string_view(validate) == "1") options.validation = true;
    return options;
}

void tuneAllocatorForLlvmpipe() {
#if defined(__GLIBC__)
    static std::once_flag once;
    std::call_once(once, [] {
        mallopt(M_TRIM_THRESHOLD, INT_MAX);
        // Setting the trim threshold freezes the mmap threshold at 128 KiB, and llvmpipe's
        // geometry path allocates and frees buffers of a few MiB per draw: each would be a
        // fresh mmap, faulted in page by page. 32 MiB is the most glibc accepts (64-bit).
        mallopt(M_MMAP_THRESHOLD, 32 << 20);
    });
#endif
}

Context::Context(ContextOptions options)
    : validationLog_(std::make_shared<ValidationLog>(options.suppressedMessageIds,
                                                     options.echoValidationMessages)) {
    createInstance(options);
    chooseDevice(options);
    createDevice(options);
    if (!options.pipelineCacheDir.empty())
        pipelineCache_ = PipelineCacheFile(device_, physicalDevice_, options.pipelineCacheDir);
}

Context::~Context() {
    (void)pipelineCache_.save(); // best effort: the next run compiles again without it
}

void Context::createInstance(const ContextOptions& options) {
    const auto available = loader_.enumerateInstanceExtensionProperties();
    for (const std::string& wanted : options.instanceExtensions) {
        if (!hasExtension(available, wanted))
            throw VulkanError("the Vulkan loader offers no instance extension " + wanted);
    }
    std::vector<std::string> extensions = options.instanceExtensions;
    // Debug utils names objects for debuggers too, so it is on whenever it exists.
    debugUtils_ = hasExtension(available, VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (debugUtils_) extensions.emplace_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);

    std::vector<const char*> layers;
    if (options.validation) {
        const auto installed = loader_.enumerateInstanceLayerProperties();
        if (std::ranges::none_of(installed, [](const vk::LayerProperties& l) {
                return std::string_view(kValidationLayer) == l.layerName.data();
            }))
            throw VulkanError(std::string("validation asked for (--validate / WEAVE_VALIDATE) "
                                          "but ") +
                              kValidationLayer +
                              " is not installed (Debian: apt install vulkan-validationlayers)");
        if (!debugUtils_)
            throw VulkanError("validation needs VK_EXT_debug_utils, which the loader lacks");
        layers.push_back(kValidationLayer);
        validationEnabled_ = true;
        const auto layerExtensions =
            loader_.enumerateInstanceExtensionProperties(std::string(kValidationLayer));
        if (options.synchronizationValidation &&
            hasExtension(layerExtensions, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME)) {
            extensions.emplace_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
            syncValidationEnabled_ = true;
        }
    }

    const auto extensionPointers = pointers(extensions);
    const vk::ApplicationInfo app(options.applicationName.c_str(), 1, "weave", 1,
                                  VK_API_VERSION_1_3);
    vk::InstanceCreateInfo createInfo({}, &app, layers, extensionPointers);

    // Chained into the create info, the messenger also hears vkCreateInstance and
    // vkDestroyInstance themselves.
    vk::DebugUtilsMessengerCreateInfoEXT instanceMessenger = validationLog_->messengerInfo();
    const vk::ValidationFeatureEnableEXT enables[] = {
        vk::ValidationFeatureEnableEXT::eSynchronizationValidation};
    const vk::ValidationFeaturesEXT validationFeatures(enables);
    if (validationEnabled_) {
        createInfo.setPNext(&instanceMessenger);
        if (syncValidationEnabled_) instanceMessenger.setPNext(&validationFeatures);
    }
    instance_ = vk::raii::Instance(loader_, createInfo);
    if (validationEnabled_)
        messenger_ = vk::raii::DebugUtilsMessengerEXT(instance_, validationLog_->messengerInfo());
}

void Context::chooseDevice(const ContextOptions& options) {
    const char* noDevice = "no Vulkan device found (no driver installed? Debian: apt install "
                           "mesa-vulkan-drivers for lavapipe)";
    vk::raii::PhysicalDevices devices = nullptr;
    try {
        devices = vk::raii::PhysicalDevices(instance_);
    } catch (const vk::InitializationFailedError&) { // what some loaders say without drivers
        throw VulkanError(noDevice);
    }
    if (devices.empty()) throw VulkanError(noDevice);
    std::vector<detail::DeviceProbe> probes;
    std::vector<DeviceCandidate> candidates;
    for (const vk::raii::PhysicalDevice& device : devices) {
        probes.push_back(detail::probeDevice(instance_, device, options));
        const DeviceInfo& info = probes.back().info;
        candidates.push_back({info.name, info.type, info.apiVersion, probes.back().problem});
    }
    selection_ = selectDevice(std::move(candidates), options.device);
    physicalDevice_ = std::move(devices[selection_.chosen]);
    info_ = probes[selection_.chosen].info;
}

void Context::createDevice(const ContextOptions& options) {
    const float priority = 1.0f;
    const vk::DeviceQueueCreateInfo queueInfo({}, info_.queueFamily, 1, &priority);
    const auto extensions = pointers(options.deviceExtensions);
    const auto features = detail::featuresToEnable(info_.features);
    const vk::DeviceCreateInfo createInfo =
        vk::DeviceCreateInfo()
            .setQueueCreateInfos(queueInfo)
            .setPEnabledExtensionNames(extensions)
            .setPNext(&features.get<vk::PhysicalDeviceFeatures2>());
    device_ = vk::raii::Device(physicalDevice_, createInfo);
    queue_ = vk::raii::Queue(device_, info_.queueFamily, 0);
    commandPool_ = vk::raii::CommandPool(
        device_, vk::CommandPoolCreateInfo(vk::CommandPoolCreateFlagBits::eTransient |
                                               vk::CommandPoolCreateFlagBits::eResetCommandBuffer,
                                           info_.queueFamily));
    name(device_, "weave device");
    name(queue_, "weave queue");
    name(commandPool_, "one-shot command pool");
}

void Context::waitIdle() const {
    const auto start = std::chrono::steady_clock::now();
    device_.waitIdle();
    addGpuWait(std::chrono::steady_clock::now() - start);
}

void Context::nameObject(vk::ObjectType type, uint64_t handle, std::string_view text) const {
    if (!debugUtils_ || !*device_) return;
    const std::string name(text);
    device_.setDebugUtilsObjectNameEXT(vk::DebugUtilsObjectNameInfoEXT(type, handle, name.c_str()));
}

} // namespace weave::vulkan
