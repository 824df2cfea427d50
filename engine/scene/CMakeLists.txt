# weave_scene: the CPU scene (types, scene JSON, built-in scenes, glTF) and its render-ready
# geometry. No Vulkan here.
find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
# Debian's libtinygltf is built with stb_image and stb_image_write from libstb (shared), so
# images decode through tinygltf's default loader; nothing else to link.
find_package(TinyGLTF REQUIRED)

add_library(weave_scene STATIC
    src/animation.cpp
    src/builtin_scenes.cpp
    src/camera.cpp
    src/gltf_accessor.cpp
    src/gltf_animation.cpp
    src/gltf_loader.cpp
    src/gltf_material.cpp
    src/json_reader.cpp
    src/light.cpp
    src/light_json.cpp
    src/motion.cpp
    src/render_geometry.cpp
    src/scene.cpp
    src/scene_json.cpp
    src/scene_json_parts.cpp
    src/scene_loader.cpp
    src/shapes.cpp
    src/texture.cpp
    src/volume_json.cpp
    src/volume_scenes.cpp
    src/wheel.cpp
)
target_include_directories(weave_scene PUBLIC include)
target_link_libraries(weave_scene
    PUBLIC glm::glm weave_volume
    PRIVATE nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF weave_compile_options)
