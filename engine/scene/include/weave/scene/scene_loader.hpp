// One entry point for `--scene NAME|FILE`.
#pragma once

#include <filesystem>
#include <string>

#include "weave/scene/scene.hpp"

namespace weave::scene {

// Loads a scene file by its extension (case-insensitive): .json -> scene JSON, .gltf / .glb ->
// the glTF with a fitted perspective camera (loadGltfScene). Other extensions and missing files
// are SceneErrors naming the path.
Scene loadSceneFile(const std::filesystem::path& file, int width, int height);

// A built-in scene name (see builtin_scenes.hpp) or else a file path.
Scene loadScene(const std::string& nameOrPath, int width, int height);

} // namespace weave::scene
