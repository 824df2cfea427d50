add_executable(test_io test_image_io.cpp)
target_link_libraries(test_io PRIVATE weave_io weave_catch_main weave_compile_options)
catch_discover_tests(test_io TEST_PREFIX "io." EXTRA_ARGS --warn NoTests
                     PROPERTIES SKIP_RETURN_CODE 77)
