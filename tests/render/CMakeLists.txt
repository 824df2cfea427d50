# test_render: the backends and the resolve on the device at hand (lavapipe in CI), always
# under the validation layer with zero messages allowed. Sources are globbed (test_*.cpp).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
if(NOT sources)
    return() # no render tests yet
endif()
add_executable(test_render ${sources})
target_link_libraries(test_render PRIVATE weave_render weave_catch_main weave_compile_options)
catch_discover_tests(test_render TEST_PREFIX "render." EXTRA_ARGS --warn NoTests PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
