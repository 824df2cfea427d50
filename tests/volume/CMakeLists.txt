# test_volume: the volume library on the CPU (Marschner-Lobb, raw files, transfer functions,
# the reference integral) and the slicing pass on the device at hand (lavapipe in CI), always
# under the validation layer with zero messages allowed. Sources are globbed (test_*.cpp).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
if(NOT sources)
    return() # no volume tests yet
endif()
add_executable(test_volume ${sources})
target_link_libraries(test_volume PRIVATE weave_render weave_volume weave_catch_main weave_compile_options)
catch_discover_tests(test_volume TEST_PREFIX "volume." EXTRA_ARGS --warn NoTests PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
