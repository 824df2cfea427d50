# Image files: OpenEXR (RGBA32F, the measured output) and PNG (sRGB 8-bit previews).
# CPU only; the pattern tools use it too.
find_package(OpenEXR REQUIRED)
add_library(weave_io STATIC src/image.cpp src/image_io.cpp)
target_include_directories(weave_io PUBLIC include)
target_include_directories(weave_io SYSTEM PRIVATE /usr/include/stb)
target_link_libraries(weave_io PRIVATE OpenEXR::OpenEXR stb weave_compile_options)
