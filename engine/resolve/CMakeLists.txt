# resolve: the CPU half of the resolve (DESIGN.md section 3) — reconstruction filters, the
# per-cell gather table that the GPU compute resolve consumes, and a CPU reference resolve.
# No Vulkan here.
add_library(weave_resolve STATIC
    src/filter.cpp
    src/gather_table.cpp
    src/sample_buffer.cpp
    src/cpu_resolve.cpp
    src/random_pattern.cpp
)
target_include_directories(weave_resolve PUBLIC include)
# weave_shaders: the random pattern's hash is shaders/resolve/random_interop.h, shared with GLSL.
target_link_libraries(weave_resolve
    PUBLIC weave_samplepatterns
    PRIVATE weave_shaders weave_compile_options)
