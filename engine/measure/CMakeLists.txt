# weave_measure: measuring renders — benchmarks (weave bench) with ratios taken side by side.
if(NOT TARGET weave_render)
    return() # measuring needs the renderer
endif()
add_library(weave_measure STATIC src/bench.cpp src/temporal_bench.cpp)
target_include_directories(weave_measure PUBLIC include)
target_link_libraries(weave_measure PUBLIC weave_render PRIVATE weave_compile_options)
