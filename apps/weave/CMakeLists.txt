# weave: the command-line program. Thin over the libraries: each sub-command parses its
# options into a struct, validates them, and calls the library.
add_executable(weave
    main.cpp
    cli_util.cpp
    pattern_command.cpp
    render_command.cpp
    bench_command.cpp
    compare_command.cpp
    devices_command.cpp
)
target_link_libraries(weave PRIVATE weave_measure weave_compare weave_engine CLI11::CLI11 weave_compile_options)
