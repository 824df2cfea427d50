cmake_minimum_required(VERSION 3.25)
project(weave VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(WEAVE_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(WEAVE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WEAVE_BUILD_ENGINE "Build the Vulkan engine and the weave render commands" ON)
option(WEAVE_BUILD_DEMO "Build weave-demo (GLFW window)" ON)
option(WEAVE_BUILD_TESTS "Build the Catch2 test suite" ON)
option(WEAVE_FUZZ "Build the libFuzzer targets of tests/fuzz with ASan and UBSan (clang; tools/fuzz)" OFF)

# Every weave target links this: one place for warnings and sanitizers.
add_library(weave_compile_options INTERFACE)
target_compile_options(weave_compile_options INTERFACE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
    -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
if(WEAVE_WERROR)
    target_compile_options(weave_compile_options INTERFACE -Werror)
endif()

if(WEAVE_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "WEAVE_FUZZ needs clang's libFuzzer: configure with "
                            "CC=clang-14 CXX=clang++-14 (tools/fuzz does)")
    endif()
    # Every weave library gets the fuzzer's coverage instrumentation and the sanitizers (so
    # WEAVE_SANITIZE adds nothing: one build serves the sanitized tests and the fuzz targets);
    # only the fuzz targets link libFuzzer itself.
    target_compile_options(weave_compile_options INTERFACE
        -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
        -fno-sanitize-recover=undefined)
    target_link_options(weave_compile_options INTERFACE -fsanitize=address,undefined)
elseif(WEAVE_SANITIZE)
    target_compile_options(weave_compile_options INTERFACE
        -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(weave_compile_options INTERFACE -fsanitize=address,undefined)
endif()

find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

# Where the shared assets (../shared/data) live; tests skip with a message when absent.
set(WEAVE_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Shared real assets")

add_subdirectory(samplepatterns)
if(WEAVE_BUILD_ENGINE AND EXISTS ${CMAKE_SOURCE_DIR}/shaders/CMakeLists.txt)
    add_subdirectory(shaders)
endif()
add_subdirectory(engine)
add_subdirectory(apps)
if(WEAVE_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(WEAVE_BUILD_TESTS OR WEAVE_FUZZ)
    add_subdirectory(tests/fuzz)
endif()

# cmake --install and find_package(weave): after every target exists (cmake/weave_install.cmake).
include(cmake/weave_install.cmake)
