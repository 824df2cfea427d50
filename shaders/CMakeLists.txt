# shaders: all of weave's GLSL. Each folder that needs shaders compiles them with
# weave_add_shaders (cmake/weave_add_shaders.cmake: build-time SPIR-V, validated, embedded)
# and links the resulting target; look-ups go through weave::shaders::get("dir/name.comp").
include(cmake/weave_add_shaders.cmake)

# weave_shaders: the registry of embedded SPIR-V, plus the include path for the headers
# that C++ and GLSL share (shared/*.h; GLSL sees the same folder through -I shaders/).
find_package(glm REQUIRED)
add_library(weave_shaders STATIC registry/registry.cpp)
target_include_directories(weave_shaders PUBLIC registry/include ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(weave_shaders PUBLIC glm::glm PRIVATE weave_compile_options)
