# weave_volume: volumes for texture-based volume rendering (paper section 3.3) - voxel grids
# (procedural Marschner-Lobb, raw 8/16-bit files), 1D transfer functions and the CPU
# reference integral. No Vulkan here; the slicing pass lives in weave_render
# (engine/render/src/backends/volume_pass.cpp) and its shaders in shaders/volume, compiled
# below and linked into weave_render, which this folder is added after.
find_package(glm REQUIRED)
add_library(weave_volume STATIC
    src/marschner_lobb.cpp
    src/raw_volume.cpp
    src/reference.cpp
    src/transfer_function.cpp
    src/voxel_grid.cpp
)
target_include_directories(weave_volume PUBLIC include)
target_link_libraries(weave_volume PUBLIC glm::glm weave_io PRIVATE weave_compile_options)
# The built-in `walnut` scene finds its raw file here unless WEAVE_SHARED_DATA_DIR is set.
target_compile_definitions(weave_volume PRIVATE
    WEAVE_DEFAULT_SHARED_DATA_DIR="${WEAVE_SHARED_DATA_DIR}")

if(TARGET weave_render)
    file(GLOB volume_shader_files CONFIGURE_DEPENDS RELATIVE ${CMAKE_SOURCE_DIR}/shaders
        ${CMAKE_SOURCE_DIR}/shaders/volume/*.vert ${CMAKE_SOURCE_DIR}/shaders/volume/*.frag)
    weave_add_shaders(TARGET weave_volume_shaders SOURCES ${volume_shader_files})
    target_link_libraries(weave_render PUBLIC weave_volume weave_volume_shaders)
endif()
