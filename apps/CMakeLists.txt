add_subdirectory(weave)
if(WEAVE_BUILD_DEMO AND WEAVE_BUILD_ENGINE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/demo/CMakeLists.txt)
    add_subdirectory(demo)
endif()
