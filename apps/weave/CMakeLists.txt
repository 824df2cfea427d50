# weave: the command-line program. Thin over the libraries: each sub-command parses its
# options into a struct, validates them, and calls the library. The command line itself is
# the library weave_cli (runCommandLine), so that the CLI fuzz target drives the same code.
add_library(weave_cli STATIC
    cli_app.cpp
    cli_util.cpp
    pattern_command.cpp
    render_command.cpp
    bench_command.cpp
    compare_command.cpp
    compare_jobs.cpp
    compare_temporal_flags.cpp
    compare_moving_camera.cpp
    progress_bar.cpp
    pattern_optimize_command.cpp
    pattern_optimize_jobs.cpp
    job_threads.cpp
    devices_command.cpp
)
target_include_directories(weave_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(weave_cli PUBLIC weave_measure weave_compare weave_engine CLI11::CLI11
                                PRIVATE weave_compile_options)

add_executable(weave main.cpp)
target_link_libraries(weave PRIVATE weave_cli weave_compile_options)
