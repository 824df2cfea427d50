#include "weave/vk/pipeline_cache.hpp"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#include "weave/shaders/registry.hpp"

namespace weave::vulkan {

namespace {

constexpr char kMagic[8] = {'W', 'V', 'P', 'C', 'A', 'C', 'H', '1'};

struct Header {
    char magic[8];
    char key[16];
    std::uint64_t size;
    std::uint64_t checksum;
};

std::uint64_t fnv1a(std::uint64_t hash, const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) hash = (hash ^ p[i]) * 0x100000001b3ull;
    return hash;
}
constexpr std::uint64_t kOffset = 0xcbf29ce484222325ull;

std::string cacheKey(const vk::raii::PhysicalDevice& physical) {
    const vk::PhysicalDeviceProperties p = physical.getProperties();
    std::uint64_t h = kOffset;
    h = fnv1a(h, p.pipelineCacheUUID.data(), VK_UUID_SIZE);
    for (const std::uint32_t v : {p.vendorID, p.deviceID, p.driverVersion})
        h = fnv1a(h, &v, sizeof v);
    for (const std::string& name : shaders::names()) {
        h = fnv1a(h, name.data(), name.size());
        const auto words = shaders::get(name);
        h = fnv1a(h, words.data(), words.size_bytes());
    }
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
    return text;
}

} // namespace

PipelineCacheFile::PipelineCacheFile(const vk::raii::Device& device,
                                     const vk::raii::PhysicalDevice& physical,
                                     const std::filesystem::path& dir)
    : key_(cacheKey(physical)) {
    file_ = dir / ("pipelines-" + key_ + ".bin");
    std::vector<char> data;
    std::ifstream in(file_, std::ios::binary);
    if (!in) {
        status_ = "missing";
    } else {
        const std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
        Header header{};
        if (bytes.size() < sizeof header) {
            status_ = "invalid: shorter than its header";
        } else {
            std::memcpy(&header, bytes.data(), sizeof header);
            const char* payload = bytes.data() + sizeof header;
            const std::size_t size = bytes.size() - sizeof header;
            if (std::memcmp(header.magic, kMagic, sizeof kMagic) != 0)
                status_ = "invalid: not a weave pipeline cache";
            else if (std::string(header.key, sizeof header.key) != key_)
                status_ = "invalid: made for another device, driver or shader build";
            else if (header.size != size)
                status_ = "invalid: truncated";
            else if (header.checksum != fnv1a(kOffset, payload, size))
                status_ = "invalid: damaged (checksum)";
            else {
                data.assign(payload, payload + size);
                status_ = "loaded";
            }
        }
    }
    const vk::PipelineCacheCreateInfo info({}, data.size(), data.empty() ? nullptr : data.data());
    try {
        cache_ = vk::raii::PipelineCache(device, info);
    } catch (const vk::SystemError& e) { // the driver refused the data: start empty
        status_ = std::string("invalid: the driver refused it (") + e.what() + ")";
        cache_ = vk::raii::PipelineCache(device, vk::PipelineCacheCreateInfo());
    }
}

std::string PipelineCacheFile::save() const {
    if (file_.empty() || !*cache_) return "";
    try {
        const std::vector<std::uint8_t> data = cache_.getData();
        Header header{};
        std::memcpy(header.magic, kMagic, sizeof kMagic);
        std::memcpy(header.key, key_.data(), sizeof header.key);
        header.size = data.size();
        header.checksum = fnv1a(kOffset, data.data(), data.size());
        std::filesystem::create_directories(file_.parent_path());
        std::filesystem::path temporary = file_;
        temporary += ".partial-" + std::to_string(::getpid());
        {
            std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
            out.write(reinterpret_cast<const char*>(&header), sizeof header);
            out.write(reinterpret_cast<const char*>(data.data()), std::streamsize(data.size()));
            if (!out) return "cannot write " + temporary.string();
        }
        std::filesystem::rename(temporary, file_);
        return "";
    } catch (const std::exception& e) {
        return e.what();
    }
}

} // namespace weave::vulkan
