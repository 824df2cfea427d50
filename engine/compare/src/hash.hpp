// FNV-1a, 64 bits: the cache keys and pixel checksums of reference.cpp. Not cryptographic:
// it guards against stale and damaged files, not against forgery.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

namespace weave::compare {

inline std::uint64_t fnv1aAdd(std::uint64_t hash, const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) hash = (hash ^ p[i]) * 0x100000001b3ull;
    return hash;
}

inline constexpr std::uint64_t kFnv1aOffset = 0xcbf29ce484222325ull;

inline std::uint64_t fnv1a(const void* data, std::size_t bytes) {
    return fnv1aAdd(kFnv1aOffset, data, bytes);
}

inline std::string toHex(std::uint64_t value) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
    return text;
}

class Fnv1a {
public:
    void add(const void* data, std::size_t bytes) { hash_ = fnv1aAdd(hash_, data, bytes); }
    // Length first, so that ("ab", "c") and ("a", "bc") hash differently.
    void addString(const std::string& text) {
        const std::uint64_t size = text.size();
        add(&size, sizeof size);
        add(text.data(), text.size());
    }
    std::string hex() const { return toHex(hash_); }

private:
    std::uint64_t hash_ = kFnv1aOffset;
};

} // namespace weave::compare
