# Runs the real `weave` binary: exit codes and messages as a user sees them.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_cli ${sources} run_command.cpp)
target_link_libraries(test_cli PRIVATE weave_samplepatterns weave_io nlohmann_json::nlohmann_json weave_catch_main weave_compile_options)
target_compile_definitions(test_cli PRIVATE WEAVE_BINARY="$<TARGET_FILE:weave>")
add_dependencies(test_cli weave)
catch_discover_tests(test_cli TEST_PREFIX "cli." EXTRA_ARGS --warn NoTests
                     PROPERTIES SKIP_RETURN_CODE 77)
