# test_demo: the real weave-demo binary in a window under Xvfb (GLFW 3.3 has X11 only), with
# the validation layer on, plus its command-line errors; test_demo_events resizes and
# minimises it (minimising under twm). xvfb-run, twm and xwininfo come from tools/setup.
add_executable(test_demo test_demo.cpp test_demo_events.cpp test_demo_temporal.cpp demo_run.cpp)
target_include_directories(test_demo SYSTEM PRIVATE /usr/include/stb)
target_link_libraries(test_demo PRIVATE weave_io nlohmann_json::nlohmann_json weave_catch_main stb weave_compile_options)
target_compile_definitions(test_demo PRIVATE WEAVE_DEMO_BINARY="$<TARGET_FILE:weave-demo>"
                                             WEAVE_DEMO_TWMRC="${CMAKE_CURRENT_SOURCE_DIR}/twmrc")
add_dependencies(test_demo weave-demo)
# One X server at a time: concurrent `xvfb-run -a` can pick the same display number.
catch_discover_tests(test_demo TEST_PREFIX "demo." EXTRA_ARGS --warn NoTests
                     PROPERTIES TIMEOUT 300 RESOURCE_LOCK xvfb SKIP_RETURN_CODE 77)

# RenderSession, the engine's persistent renderer that the panes use: no window needed.
add_executable(test_demo_session test_session.cpp test_session_view.cpp)
target_link_libraries(test_demo_session PRIVATE weave_render weave_catch_main weave_compile_options)
catch_discover_tests(test_demo_session TEST_PREFIX "demo." EXTRA_ARGS --warn NoTests PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
