// The bridge that lets one header declare what C++ and GLSL share: binding numbers,
// push-constant and buffer structs, constants. Include it first from such a header.
//
//   WEAVE_CONSTANT(uint, kName, 3u)    C++: inline constexpr weave::gpu::uint kName = 3u;
//                                      GLSL: const uint kName = 3u;
//   WEAVE_GPU_BEGIN ... WEAVE_GPU_END  C++: namespace weave::gpu { ... }; GLSL: nothing
//
// Inside, write GLSL types (uint, int, float, uvec2, vec4, mat4...): C++ sees them as the
// glm types of the same size. Structs shared with std430 / push-constant blocks must use
// only scalars, vec2, vec4 and mat4 (vec3 is 12 bytes in C++ but 16-aligned in std430) and
// be padded to a multiple of 16 bytes by hand; the C++ side should static_assert the size.
#ifndef WEAVE_SHADERS_SHARED_INTEROP_H
#define WEAVE_SHADERS_SHARED_INTEROP_H

#ifdef __cplusplus

#include <cstdint>

#include <glm/glm.hpp>

namespace weave::gpu {
using uint = std::uint32_t;
using glm::ivec2;
using glm::ivec4;
using glm::mat4;
using glm::uvec2;
using glm::uvec4;
using glm::vec2;
using glm::vec4;
} // namespace weave::gpu

#define WEAVE_GPU_BEGIN namespace weave::gpu {
#define WEAVE_GPU_END }
#define WEAVE_CONSTANT(type, name, value) inline constexpr type name = value;

#else // GLSL

#define WEAVE_GPU_BEGIN
#define WEAVE_GPU_END
#define WEAVE_CONSTANT(type, name, value) const type name = value;

#endif

#endif // WEAVE_SHADERS_SHARED_INTEROP_H
