#include "weave/shaders/registry.hpp"

#include <algorithm>
#include <map>

namespace weave::shaders {
namespace {

struct Entry {
    std::span<const std::uint32_t> spirv;
    bool conflicting = false; // two different binaries under one name
};

// Function-local so that registrations from other translation units' static
// initialisers always find it constructed.
std::map<std::string_view, Entry, std::less<>>& registry() {
    static std::map<std::string_view, Entry, std::less<>> entries;
    return entries;
}

} // namespace

Registration::Registration(std::string_view name, std::span<const std::uint32_t> spirv) noexcept {
    auto [it, inserted] = registry().try_emplace(name, Entry{spirv});
    if (!inserted && !std::ranges::equal(it->second.spirv, spirv)) it->second.conflicting = true;
}

std::optional<std::span<const std::uint32_t>> find(std::string_view name) {
    auto it = registry().find(name);
    if (it == registry().end()) return std::nullopt;
    if (it->second.conflicting)
        throw ShaderNotFound("shader '" + std::string(name) +
                             "' is embedded twice with different SPIR-V; build it in one "
                             "weave_add_shaders target only");
    return it->second.spirv;
}

std::span<const std::uint32_t> get(std::string_view name) {
    if (auto spirv = find(name)) return *spirv;
    std::string known;
    for (const std::string& n : names()) known += (known.empty() ? "" : ", ") + n;
    throw ShaderNotFound("shader '" + std::string(name) +
                         "' is not embedded (known: " + (known.empty() ? "none" : known) +
                         "); is its weave_add_shaders target linked?");
}

std::vector<std::string> names() {
    std::vector<std::string> result;
    for (const auto& [name, entry] : registry()) result.emplace_back(name);
    return result; // std::map keeps them sorted
}

} // namespace weave::shaders
