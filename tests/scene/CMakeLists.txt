# The scene stage: types, scene JSON, built-in scenes, glTF, render geometry (CPU only).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_scene ${sources})
target_link_libraries(test_scene PRIVATE
    weave_scene weave_catch_main weave_compile_options nlohmann_json::nlohmann_json)
catch_discover_tests(test_scene TEST_PREFIX "scene." EXTRA_ARGS --warn NoTests
                     PROPERTIES SKIP_RETURN_CODE 77)
