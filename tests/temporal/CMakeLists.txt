# test_temporal: the temporal resolve. CPU: the modes' rules, stiff cases, 10,000-frame
# stability, the per-frame variations. GPU (the device at hand, under the validation layer,
# zero messages): GpuTemporal against the CPU reference.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_temporal ${sources})
target_link_libraries(test_temporal PRIVATE weave_temporal weave_render weave_catch_main weave_compile_options)
catch_discover_tests(test_temporal TEST_PREFIX "temporal." EXTRA_ARGS --warn NoTests
                     PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
