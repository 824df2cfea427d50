find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 main for every test executable.
add_library(weave_catch_main STATIC catch_main.cpp)
target_link_libraries(weave_catch_main PUBLIC Catch2::Catch2 PRIVATE weave_compile_options)
target_include_directories(weave_catch_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}) # test_files.hpp
target_compile_definitions(weave_catch_main PUBLIC
    WEAVE_SHARED_DATA_DIR="${WEAVE_SHARED_DATA_DIR}"
    WEAVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Each folder is one test executable over one part of the system. Every folder discovers its
# tests with EXTRA_ARGS --warn NoTests: a name that ctest cannot pass back to Catch unchanged
# (a ';' splits it into two list items) then fails instead of running nothing and passing.
add_subdirectory(skip)
add_subdirectory(samplepatterns)
add_subdirectory(cli)
add_subdirectory(io)
if(WEAVE_BUILD_ENGINE)
    foreach(part vk scene resolve temporal render volume compare optimize)
        add_subdirectory(${part})
    endforeach()
    # compare's jobs under GNU parallel and Slurm (the real binary).
    add_subdirectory(scaleout)
    # cmake --install, then a project of a user's built against it with find_package(weave).
    add_subdirectory(install)
    # The demo's window tests run the real binary under Xvfb.
    if(WEAVE_BUILD_DEMO)
        add_subdirectory(demo)
    endif()
endif()
