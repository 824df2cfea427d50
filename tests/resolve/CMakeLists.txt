file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_resolve ${sources})
target_include_directories(test_resolve PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_resolve PRIVATE weave_resolve weave_catch_main weave_compile_options)
catch_discover_tests(test_resolve TEST_PREFIX "resolve." EXTRA_ARGS --warn NoTests
                     PROPERTIES SKIP_RETURN_CODE 77)
