#include "weave/scene/scene_loader.hpp"

#include <algorithm>
#include <cctype>

#include "weave/scene/builtin_scenes.hpp"
#include "weave/scene/gltf_loader.hpp"
#include "weave/scene/scene_json.hpp"

namespace weave::scene {

Scene loadSceneFile(const std::filesystem::path& file, int width, int height) {
    std::string extension = file.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (extension == ".json") return loadSceneJson(file, width, height);
    if (extension == ".gltf" || extension == ".glb") return loadGltfScene(file, width, height);
    throw SceneError(file.string() + ": unknown scene file type \"" + extension +
                     "\" (expected .json, .gltf or .glb)");
}

Scene loadScene(const std::string& nameOrPath, int width, int height) {
    if (isBuiltinScene(nameOrPath)) return makeBuiltinScene(nameOrPath, width, height);
    const std::filesystem::path path(nameOrPath);
    std::error_code ec;
    if (!path.has_extension() && !std::filesystem::exists(path, ec))
        return makeBuiltinScene(nameOrPath, width, height); // the error lists the built-in names
    return loadSceneFile(path, width, height);
}

} // namespace weave::scene
