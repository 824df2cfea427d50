# A user's own project against an installed weave (tests/install/consumer_test.sh): only
# find_package(weave), no path into weave's source or build tree.
cmake_minimum_required(VERSION 3.25)
project(weave_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(weave 0.1 REQUIRED)

# Every installed public header, in one translation unit: each one finds what it includes in
# the installed tree alone (the shader interop headers too).
cmake_path(GET weave_DIR PARENT_PATH lib_cmake)
cmake_path(GET lib_cmake PARENT_PATH libdir)
cmake_path(GET libdir PARENT_PATH prefix)
file(GLOB_RECURSE weave_headers RELATIVE "${prefix}/include" "${prefix}/include/weave/*.hpp")
if(NOT weave_headers)
    message(FATAL_ERROR "no public headers under ${prefix}/include/weave")
endif()
set(includes "")
foreach(header IN LISTS weave_headers)
    string(APPEND includes "#include \"${header}\"\n")
endforeach()
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/all_headers.cpp" "${includes}")

add_executable(weave_consumer main.cpp "${CMAKE_CURRENT_BINARY_DIR}/all_headers.cpp")
target_link_libraries(weave_consumer PRIVATE weave::samplepatterns weave::engine)
# The package's tables folder, for the program to check against shippedTablesDir().
target_compile_definitions(weave_consumer PRIVATE
    CONSUMER_TABLES_DIR="${weave_TABLES_DIR}"
    CONSUMER_WEAVE_PROGRAM="$<TARGET_FILE:weave::weave>")
