# engine: the renderer. Each folder is one stage of the data flow and one library;
# weave_engine links them all for the apps. `io` (image files) has no Vulkan and is
# built even without the engine, for the pattern tools.
find_package(glm REQUIRED)
add_subdirectory(io)
set(weave_engine_libs weave_io)
if(WEAVE_BUILD_ENGINE)
    foreach(part vk scene resolve temporal render measure volume compare optimize)
        add_subdirectory(${part})
        list(APPEND weave_engine_libs weave_${part})
    endforeach()
endif()
add_library(weave_engine INTERFACE)
target_link_libraries(weave_engine INTERFACE ${weave_engine_libs})
