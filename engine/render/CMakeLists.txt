# weave_render: frame plan, GPU scene, backends, GPU resolve and the renderer facade.
# Sources and shaders are globbed per folder so that each stage's files can be added
# without touching this list: src/**.cpp, and shaders/{forward,resolve,mask}.
file(GLOB_RECURSE render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB render_shader_files CONFIGURE_DEPENDS
    RELATIVE ${CMAKE_SOURCE_DIR}/shaders
    ${CMAKE_SOURCE_DIR}/shaders/forward/*.vert ${CMAKE_SOURCE_DIR}/shaders/forward/*.geom
    ${CMAKE_SOURCE_DIR}/shaders/forward/*.frag ${CMAKE_SOURCE_DIR}/shaders/forward/*.comp
    ${CMAKE_SOURCE_DIR}/shaders/resolve/*.comp ${CMAKE_SOURCE_DIR}/shaders/temporal/*.comp
    ${CMAKE_SOURCE_DIR}/shaders/mask/*.vert ${CMAKE_SOURCE_DIR}/shaders/mask/*.geom
    ${CMAKE_SOURCE_DIR}/shaders/mask/*.frag
    ${CMAKE_SOURCE_DIR}/shaders/mask/*.comp)
weave_add_shaders(TARGET weave_render_shaders SOURCES ${render_shader_files})

add_library(weave_render STATIC ${render_sources})
target_include_directories(weave_render PUBLIC include)
target_link_libraries(weave_render
    PUBLIC weave_vk weave_scene weave_resolve weave_temporal weave_samplepatterns weave_io weave_render_shaders
    PRIVATE weave_compile_options)
