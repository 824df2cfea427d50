# weave_vk: the Vulkan foundation of the engine (context, device choice, validation
# policy, memory, transfers, commands, timestamps, descriptors, pipelines).
find_package(Vulkan 1.3 REQUIRED)
find_package(fmt REQUIRED)

add_library(weave_vk STATIC
    src/barriers.cpp
    src/commands.cpp
    src/context.cpp
    src/descriptors.cpp
    src/device_capabilities.cpp
    src/device_info.cpp
    src/device_selection.cpp
    src/memory.cpp
    src/pipelines.cpp
    src/pipeline_cache.cpp
    src/timestamps.cpp
    src/transfer.cpp
    src/validation.cpp
)
target_include_directories(weave_vk PUBLIC include)
target_link_libraries(weave_vk
    PUBLIC Vulkan::Vulkan weave_shaders
    PRIVATE fmt::fmt weave_compile_options)
