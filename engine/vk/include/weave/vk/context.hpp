// The headless Vulkan context: instance, optional validation, the chosen physical device,
// one logical device with one graphics+compute queue, and a pool for one-shot commands.
//
// Lifetime model (the whole engine): every Vulkan object is owned by a Vulkan-Hpp RAII
// handle (vk::raii::*) or by a small aggregate of them (Buffer, Image, ComputePipeline),
// and is destroyed when its owner goes out of scope. Owners must not outlive the Context
// that made them, and must not be destroyed while the GPU may still use them: weave's
// helpers wait for their submissions (submitAndWait), so a frame's objects can be released
// once its fence has signalled. No object is destroyed by hand.
//
// Threading: a Context may be shared read-only; recording and submitting go through one
// thread (the one-shot pool and the queue are not synchronised).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "weave/vk/device_info.hpp"
#include "weave/vk/device_selection.hpp"
#include "weave/vk/pipeline_cache.hpp"
#include "weave/vk/validation.hpp"
#include "weave/vk/vulkan.hpp"

namespace weave::vulkan {

struct ContextOptions {
    // Physical device by name substring, case-insensitive (--device); empty: default policy.
    std::string device;
    // VK_LAYER_KHRONOS_validation and a messenger counting its messages (--validate).
    bool validation = false;
    // With validation: the layer's synchronization validation (VK_EXT_validation_features).
    bool synchronizationValidation = true;
    // With validation: print each message on stderr as it arrives (they are kept anyway).
    bool echoValidationMessages = true;
    // Extra message ids to drop, each one with its reason next to it at the call site.
    std::vector<int32_t> suppressedMessageIds;
    // Devices lacking one of these are rejected (the rest is enabled where available).
    std::vector<Feature> requiredFeatures;
    // Hooks for a windowing front end; the engine itself includes no window headers.
    std::vector<std::string> instanceExtensions; // e.g. from glfwGetRequiredInstanceExtensions
    std::vector<std::string> deviceExtensions;   // e.g. VK_KHR_swapchain
    // When set, the queue family must also present: the demo answers with
    // glfwGetPhysicalDevicePresentationSupport(instance, device, family).
    std::function<bool(vk::Instance, vk::PhysicalDevice, uint32_t queueFamily)> presentSupport;
    std::string applicationName = "weave";
    // A folder for the on-disk pipeline cache (pipeline_cache.hpp): loaded when the context is
    // made, saved when it is destroyed. Empty: no file (pipelines are compiled every run).
    std::filesystem::path pipelineCacheDir;
};

// `options` with what the environment asks for and the options leave open: WEAVE_DEVICE
// fills an empty device; WEAVE_VALIDATE=1 turns validation on (never off);
// WEAVE_PIPELINE_CACHE fills an empty pipelineCacheDir.
ContextOptions withEnvironment(ContextOptions options);

// mallopt(M_TRIM_THRESHOLD, INT_MAX) and M_MMAP_THRESHOLD 32 MiB, once per process: glibc
// otherwise returns freed heap to the system, or serves llvmpipe's per-draw buffers of a few
// MiB by mmap, and llvmpipe faults its buffers back in every frame (DESIGN.md section 2:
// halved frame times; the mmap threshold: grids on FlightHelmet 2-5x slower in a process
// whose heap layout sent those buffers to mmap). Harmless on a GPU. A process-wide setting,
// so the library never makes it: the programs (weave, weave-demo) and the Vulkan tests call
// it first thing.
void tuneAllocatorForLlvmpipe();

class Context {
public:
    // Throws VulkanError when the validation layer is asked for but missing, when no device
    // is suitable, or when options.device matches none (the message lists the devices).
    explicit Context(ContextOptions options = {});
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;
    // Saves the pipeline cache (when it has a folder); a failure to save is not an error.
    ~Context();

    const vk::raii::Instance& instance() const { return instance_; }
    const vk::raii::PhysicalDevice& physicalDevice() const { return physicalDevice_; }
    const vk::raii::Device& device() const { return device_; }
    const vk::raii::Queue& queue() const { return queue_; }
    uint32_t queueFamily() const { return info_.queueFamily; }
    // For one-shot recording (submitAndWait); transient, resettable buffers.
    const vk::raii::CommandPool& commandPool() const { return commandPool_; }

    const DeviceInfo& info() const { return info_; }
    const DeviceSelection& selection() const { return selection_; }
    bool has(Feature feature) const { return info_.features.has(feature); }

    bool validationEnabled() const { return validationEnabled_; }
    bool synchronizationValidationEnabled() const { return syncValidationEnabled_; }
    // The messages so far (always empty without validation).
    ValidationLog& validation() { return *validationLog_; }
    const ValidationLog& validation() const { return *validationLog_; }
    std::vector<ValidationMessage> validationMessages() const { return validationLog_->messages(); }
    // The log itself, to read after the Context is gone: it then also holds what the layer
    // said while destroying the device and instance (e.g. objects never destroyed).
    std::shared_ptr<const ValidationLog> sharedValidationLog() const { return validationLog_; }

    // VK_EXT_debug_utils is on (whenever the loader has it): names and labels work.
    bool debugUtilsEnabled() const { return debugUtils_; }

    // Names `handle` (a vk::raii:: object or a vk:: handle) for validation messages and
    // debuggers; a no-op without VK_EXT_debug_utils.
    template <class Handle>
    void name(const Handle& handle, std::string_view text) const;

    // Waits for the device to be idle; the wait counts into gpuWaitTime().
    void waitIdle() const;

    // Host time spent blocked on this device so far: the fence waits of weave's helpers
    // (submitAndWait), waitIdle(), and whatever callers report through addGpuWait (e.g. a
    // front end's own frame fence). A front end subtracts its growth over a frame from the
    // frame's wall time to get the CPU's own share (weave-demo --stats cpu_frame_ms_median).
    std::chrono::nanoseconds gpuWaitTime() const {
        return std::chrono::nanoseconds(gpuWaitNs_.load(std::memory_order_relaxed));
    }
    void addGpuWait(std::chrono::nanoseconds waited) const {
        gpuWaitNs_.fetch_add(waited.count(), std::memory_order_relaxed);
    }

    // Every pipeline is created with this cache (a null handle without one is valid too).
    const vk::raii::PipelineCache& pipelineCache() const { return pipelineCache_.cache(); }
    const PipelineCacheFile& pipelineCacheFile() const { return pipelineCache_; }

private:
    void createInstance(const ContextOptions& options);
    void chooseDevice(const ContextOptions& options);
    void createDevice(const ContextOptions& options);
    void nameObject(vk::ObjectType type, uint64_t handle, std::string_view text) const;

    // Declared first so that it outlives the messengers that write into it.
    std::shared_ptr<ValidationLog> validationLog_;
    bool validationEnabled_ = false;
    bool syncValidationEnabled_ = false;
    bool debugUtils_ = false;
    vk::raii::Context loader_;
    vk::raii::Instance instance_ = nullptr;
    vk::raii::DebugUtilsMessengerEXT messenger_ = nullptr;
    vk::raii::PhysicalDevice physicalDevice_ = nullptr;
    DeviceSelection selection_;
    DeviceInfo info_;
    vk::raii::Device device_ = nullptr;
    vk::raii::Queue queue_ = nullptr;
    vk::raii::CommandPool commandPool_ = nullptr;
    mutable std::atomic<std::int64_t> gpuWaitNs_{0};
    PipelineCacheFile pipelineCache_; // after the device: destroyed before it
};

template <class Handle>
void Context::name(const Handle& handle, std::string_view text) const {
    if constexpr (!vk::isVulkanHandleType<Handle>::value) {
        name(*handle, text); // a vk::raii:: object: name the handle it owns
    } else {
        using CType = typename Handle::CType;
        auto raw = static_cast<CType>(handle);
        if constexpr (std::is_pointer_v<CType>)
            nameObject(Handle::objectType, reinterpret_cast<uint64_t>(raw), text);
        else
            nameObject(Handle::objectType, static_cast<uint64_t>(raw), text);
    }
}

} // namespace weave::vulkan
