// A VkPipelineCache kept on disk between processes, so that a second run does not compile
// the same pipelines again (DESIGN.md section 7's study: "pipelines cached on disk"). One file
// per key, `<dir>/pipelines-<key>.bin`, the key a hash of the device's pipelineCacheUUID,
// vendor and device ids, driver version and the SPIR-V of every embedded shader: another
// device, driver or shader build uses another file. The file holds a small header (magic,
// key, size, checksum) before the driver's own data, which the driver validates again.
// Written at the end under a temporary name and renamed, so a killed process leaves the old
// file or the new one, never half of one.
#pragma once

#include <filesystem>
#include <string>

#include "weave/vk/vulkan.hpp"

namespace weave::vulkan {

class PipelineCacheFile {
public:
    // No directory: an empty in-memory cache that is never saved.
    PipelineCacheFile() = default;
    // Loads `dir`'s file for this device when present and valid (status() says which); never
    // throws for a missing or damaged file (the cache then starts empty).
    PipelineCacheFile(const vk::raii::Device& device, const vk::raii::PhysicalDevice& physical,
                      const std::filesystem::path& dir);

    const vk::raii::PipelineCache& cache() const { return cache_; }
    // "off", "missing", "loaded", or "invalid: <why>" (rebuilt from empty).
    const std::string& status() const { return status_; }
    const std::filesystem::path& file() const { return file_; }
    // Writes the cache's data (atomically). Returns "" or why it could not.
    std::string save() const;

private:
    vk::raii::PipelineCache cache_ = nullptr;
    std::filesystem::path file_;
    std::string key_;
    std::string status_ = "off";
};

} // namespace weave::vulkan
