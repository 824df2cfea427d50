# resolve: the CPU half of the resolve (DESIGN.md section 3) — reconstruction filters, the
# per-cell gather table that the GPU compute resolve consumes, and a CPU reference resolve.
# No Vulkan here.
add_library(weave_resolve STATIC
    src/filter.cpp
    src/gather_table.cpp
    src/sample_buffer.cpp
    src/cpu_resolve.cpp
)
target_include_directories(weave_resolve PUBLIC include)
target_link_libraries(weave_resolve
    PUBLIC weave_samplepatterns
    PRIVATE weave_compile_options)
