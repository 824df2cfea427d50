// glTF materials, textures and samplers -> weave materials (private to weave_scene).
#pragma once

#include <tiny_gltf.h>

#include <map>
#include <string>
#include <vector>

#include "weave/scene/scene.hpp"

namespace weave::scene::detail {

// A tinygltf image loader that keeps the encoded bytes (Image::as_is) so that only the images
// used as base colour are decoded, when GltfMaterials first needs them.
bool deferImageDecoding(tinygltf::Image* image, const int index, std::string* error,
                        std::string* warning, int width, int height, const unsigned char* bytes,
                        int size, void* user);

class GltfMaterials {
public:
    GltfMaterials(const tinygltf::Model& model, Scene& scene, std::string file)
        : model_(model), scene_(scene), file_(std::move(file)) {}

    // The scene material for glTF material `index` (-1: the spec's default material), made on
    // first use. Throws SceneError for an index that does not exist.
    int material(int index);
    // The TEXCOORD set the material's base colour texture reads (0 without a texture).
    int texCoordSet(int index) const;
    // Appends one line per kind of ignored input seen so far.
    void flushWarnings(std::vector<std::string>& warnings) const;

private:
    Material build(int index);
    int texture(int textureIndex, Sampler& sampler);
    int image(int imageIndex);

    const tinygltf::Model& model_;
    Scene& scene_;
    std::string file_;
    std::map<int, int> materials_;             // glTF material -> scene material
    std::map<int, int> images_;                // glTF image -> scene texture
    std::map<std::string, int> ignoredInputs_; // slot -> number of materials using it
    int blendMaterials_ = 0;
    int texturesWithoutImage_ = 0;
};

} // namespace weave::scene::detail
