# test_vk: the Vulkan foundation on the device at hand (lavapipe in CI), always under the
# validation layer with zero messages allowed.
weave_add_shaders(TARGET weave_test_shaders SOURCES
    test/fill.comp
    test/fullscreen.vert
    test/fragcoord.frag)

file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_vk ${sources})
target_link_libraries(test_vk PRIVATE weave_vk weave_test_shaders weave_catch_main
                                      weave_compile_options)
catch_discover_tests(test_vk TEST_PREFIX "vk." EXTRA_ARGS --warn NoTests
                     PROPERTIES SKIP_RETURN_CODE 77)
