file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_samplepatterns ${sources})
target_link_libraries(test_samplepatterns PRIVATE weave_samplepatterns weave_catch_main weave_compile_options)
catch_discover_tests(test_samplepatterns TEST_PREFIX "samplepatterns." EXTRA_ARGS --warn NoTests
                     PROPERTIES SKIP_RETURN_CODE 77)

# Not a test: Google Benchmark timings of the generators (run by hand or by tools/bench).
find_package(benchmark QUIET)
if(benchmark_FOUND AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_generator.cpp)
    add_executable(bench_samplepatterns bench_generator.cpp)
    target_link_libraries(bench_samplepatterns PRIVATE weave_samplepatterns benchmark::benchmark weave_compile_options)
endif()
