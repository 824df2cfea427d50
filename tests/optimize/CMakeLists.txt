# test_optimize: pattern optimisation (engine/optimize): the moves on the CPU; the in-place
# table swap, the search and the held-out study on the device at hand (lavapipe in CI) under
# the validation layer with zero messages allowed. Sources are globbed (test_*.cpp).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_optimize ${sources})
target_link_libraries(test_optimize PRIVATE weave_optimize weave_catch_main weave_compile_options)
catch_discover_tests(test_optimize TEST_PREFIX "optimize." EXTRA_ARGS --warn NoTests PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
