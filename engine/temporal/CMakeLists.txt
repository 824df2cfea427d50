# temporal: the temporal resolve's CPU half (DESIGN.md section 6, "over frames"): the modes
# (none, mean, ema), the CPU reference history, and the per-frame variation of the samples
# (cell index offsets, table sequences, TAA's Halton jitter, reseeded random). No Vulkan;
# the GPU history is render::GpuTemporal.
add_library(weave_temporal STATIC
    src/temporal.cpp
    src/history.cpp
    src/variation.cpp
)
target_include_directories(weave_temporal PUBLIC include)
# weave_shaders: the rules' constants are shaders/temporal/temporal_interop.h, shared with GLSL.
target_link_libraries(weave_temporal
    PUBLIC weave_io weave_samplepatterns
    PRIVATE weave_shaders weave_compile_options)
