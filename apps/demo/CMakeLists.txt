# weave-demo: the schemes side by side in a GLFW window (Vulkan swapchain + Dear ImGui HUD).
# Thin over the engine: the window, surface and swapchain live here; the engine only takes
# the instance / device extensions and the present-support hook (vulkan::ContextOptions).
# Debian's libimgui.a (1.86) already holds the GLFW and Vulkan backends, compiled.
find_package(glfw3 3.3 REQUIRED)
find_package(Vulkan REQUIRED)
find_library(WEAVE_IMGUI_LIBRARY imgui REQUIRED)
find_path(WEAVE_IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)

add_executable(weave-demo
    main.cpp
    demo_options.cpp
    window.cpp
    swapchain.cpp
    pane.cpp
    orbit_camera.cpp
    hud.cpp
    demo_app.cpp
    demo_composite.cpp
    demo_input.cpp
    demo_hud.cpp
    frame_stats.cpp
    device_page.cpp
    window_events.cpp
)
target_include_directories(weave-demo SYSTEM PRIVATE
    ${WEAVE_IMGUI_INCLUDE_DIR} ${WEAVE_IMGUI_INCLUDE_DIR}/backends)
target_link_libraries(weave-demo PRIVATE
    weave_render CLI11::CLI11 ${WEAVE_IMGUI_LIBRARY} glfw Vulkan::Vulkan weave_compile_options)
