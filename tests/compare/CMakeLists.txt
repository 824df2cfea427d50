# test_compare: the metrics, the reference cache and the sweep of `weave compare`. The
# sweep tests render on the device at hand (lavapipe in CI) under the validation layer with
# zero messages allowed. Sources are globbed (test_*.cpp).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_compare ${sources})
target_link_libraries(test_compare PRIVATE weave_compare weave_catch_main weave_compile_options)
catch_discover_tests(test_compare TEST_PREFIX "compare." EXTRA_ARGS --warn NoTests PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
