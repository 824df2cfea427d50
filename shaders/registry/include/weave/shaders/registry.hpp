// The SPIR-V of every shader built by weave_add_shaders (shaders/CMakeLists.txt), embedded
// in the binary and found by name at run time.
//
// A shader's name is its path under shaders/, e.g. "test/fill.comp". Each generated
// source registers its shader during static initialisation (the shader libraries are
// linked whole, so none is dropped); look-ups are valid from main() on.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace weave::shaders {

// Thrown by get() for a name that no linked shader library registered.
class ShaderNotFound : public std::out_of_range {
public:
    using std::out_of_range::out_of_range;
};

// The SPIR-V words of shader `name`. Throws ShaderNotFound with the names that are
// registered (a missing one usually means its weave_add_shaders target is not linked).
std::span<const std::uint32_t> get(std::string_view name);

// As get(), but empty when no such shader is registered.
std::optional<std::span<const std::uint32_t>> find(std::string_view name);

// Every registered name, sorted.
std::vector<std::string> names();

// Used by the generated sources only: registers `spirv` (static storage) under `name`.
// Registering one name twice with different words is a build mistake that get() reports.
struct Registration {
    Registration(std::string_view name, std::span<const std::uint32_t> spirv) noexcept;
};

} // namespace weave::shaders
