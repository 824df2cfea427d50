#include "gltf_material.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace weave::scene::detail {

namespace {

WrapMode wrap(int mode) {
    switch (mode) {
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
        return WrapMode::clampToEdge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
        return WrapMode::mirroredRepeat;
    default:
        return WrapMode::repeat;
    }
}

// glTF leaves undefined filters to the implementation: weave samples trilinearly.
Sampler convertSampler(const tinygltf::Sampler& s) {
    Sampler sampler;
    sampler.wrapU = wrap(s.wrapS);
    sampler.wrapV = wrap(s.wrapT);
    sampler.magFilter =
        s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST ? FilterMode::nearest : FilterMode::linear;
    switch (s.minFilter) {
    case TINYGLTF_TEXTURE_FILTER_NEAREST:
        sampler = {sampler.wrapU,       sampler.wrapV, sampler.magFilter,
                   FilterMode::nearest, false,         FilterMode::nearest};
        break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR:
        sampler = {sampler.wrapU,      sampler.wrapV, sampler.magFilter,
                   FilterMode::linear, false,         FilterMode::nearest};
        break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
        sampler.minFilter = FilterMode::nearest;
        sampler.mipmapMode = FilterMode::nearest;
        break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST:
        sampler.minFilter = FilterMode::linear;
        sampler.mipmapMode = FilterMode::nearest;
        break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
        sampler.minFilter = FilterMode::nearest;
        sampler.mipmapMode = FilterMode::linear;
        break;
    default:
        break; // LINEAR_MIPMAP_LINEAR or undefined
    }
    return sampler;
}

// tinygltf's stb loader gives 4 channels of 8 or 16 bits; anything else is expanded here.
std::vector<std::uint8_t> toRgba8(const tinygltf::Image& image, const std::string& where) {
    const std::size_t texels = std::size_t(image.width) * std::size_t(image.height);
    const int channels = image.component;
    const int bytes = image.bits / 8;
    if (image.width < 1 || image.height < 1 || channels < 1 || channels > 4 ||
        (bytes != 1 && bytes != 2) ||
        image.image.size() != texels * std::size_t(channels) * std::size_t(bytes))
        throw SceneError(where + ": undecodable image (" + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + ", " + std::to_string(channels) +
                         " channels of " + std::to_string(image.bits) + " bits)");
    std::vector<std::uint8_t> rgba(texels * 4);
    for (std::size_t t = 0; t < texels; ++t) {
        std::uint8_t c[4] = {0, 0, 0, 255};
        for (int k = 0; k < channels; ++k) {
            const std::size_t at =
                (t * std::size_t(channels) + std::size_t(k)) * std::size_t(bytes);
            if (bytes == 1) {
                c[k] = image.image[at];
            } else {
                std::uint16_t v;
                std::memcpy(&v, &image.image[at], 2);
                c[k] = std::uint8_t((v + 128u) / 257u);
            }
        }
        if (channels <= 2) { // grey, grey + alpha
            c[3] = channels == 2 ? c[1] : 255;
            c[1] = c[2] = c[0];
        }
        for (std::size_t k = 0; k < 4; ++k) rgba[t * 4 + k] = c[k];
    }
    return rgba;
}

} // namespace

int GltfMaterials::material(int index) {
    if (index < -1 || index >= int(model_.materials.size()))
        throw SceneError(file_ + ": material " + std::to_string(index) + " does not exist");
    if (const auto it = materials_.find(index); it != materials_.end()) return it->second;
    const int made = addMaterial(scene_, build(index));
    materials_[index] = made;
    return made;
}

int GltfMaterials::texCoordSet(int index) const {
    if (index < 0 || index >= int(model_.materials.size())) return 0;
    const auto& info = model_.materials[std::size_t(index)].pbrMetallicRoughness.baseColorTexture;
    return info.index >= 0 ? std::max(info.texCoord, 0) : 0;
}

Material GltfMaterials::build(int index) {
    Material m;
    m.kind = MaterialKind::texture;
    if (index < 0) {
        m.name = "glTF default";
        m.doubleSided = false;
        return m;
    }
    const tinygltf::Material& source = model_.materials[std::size_t(index)];
    const auto& pbr = source.pbrMetallicRoughness;
    m.name = source.name;
    m.doubleSided = source.doubleSided;
    for (std::size_t i = 0; i < 4 && i < pbr.baseColorFactor.size(); ++i)
        m.texture.baseColorFactor[int(i)] = float(pbr.baseColorFactor[i]);
    if (pbr.baseColorTexture.index >= 0)
        m.texture.baseColorTexture = texture(pbr.baseColorTexture.index, m.texture.sampler);
    m.texture.alphaCutoff = float(source.alphaCutoff);
    if (source.alphaMode == "MASK") {
        m.texture.alphaMode = AlphaMode::mask;
    } else if (source.alphaMode == "BLEND") {
        m.texture.alphaMode = AlphaMode::blend;
        m.texture.alphaCutoff = 0.5f;
        ++blendMaterials_;
    }
    if (source.normalTexture.index >= 0) ++ignoredInputs_["normalTexture"];
    if (source.occlusionTexture.index >= 0) ++ignoredInputs_["occlusionTexture"];
    if (source.emissiveTexture.index >= 0) ++ignoredInputs_["emissiveTexture"];
    if (pbr.metallicRoughnessTexture.index >= 0) ++ignoredInputs_["metallicRoughnessTexture"];
    for (double e : source.emissiveFactor)
        if (e != 0.0) {
            ++ignoredInputs_["emissiveFactor"];
            break;
        }
    return m;
}

int GltfMaterials::texture(int textureIndex, Sampler& sampler) {
    if (textureIndex >= int(model_.textures.size()))
        throw SceneError(file_ + ": texture " + std::to_string(textureIndex) + " does not exist");
    const tinygltf::Texture& t = model_.textures[std::size_t(textureIndex)];
    if (t.sampler >= int(model_.samplers.size()))
        throw SceneError(file_ + ": textures[" + std::to_string(textureIndex) +
                         "].sampler does not exist");
    if (t.sampler >= 0) sampler = convertSampler(model_.samplers[std::size_t(t.sampler)]);
    if (t.source < 0 || t.source >= int(model_.images.size())) {
        ++texturesWithoutImage_; // e.g. only an extension's image (KTX2, WebP)
        return -1;
    }
    return image(t.source);
}

int GltfMaterials::image(int imageIndex) {
    if (const auto it = images_.find(imageIndex); it != images_.end()) return it->second;
    const tinygltf::Image& source = model_.images[std::size_t(imageIndex)];
    const std::string name = !source.name.empty()  ? source.name
                             : !source.uri.empty() ? source.uri
                                                   : "image " + std::to_string(imageIndex);
    const std::string where = file_ + ": images[" + std::to_string(imageIndex) + "] (" + name + ")";
    if (source.image.empty()) throw SceneError(where + ": cannot be read (missing file?)");
    // Deferred by deferImageDecoding: decode now with tinygltf's default (stb_image) loader.
    tinygltf::Image decoded;
    decoded.name = source.name;
    std::string error, warning;
    if (!source.as_is ||
        !tinygltf::LoadImageData(&decoded, imageIndex, &error, &warning, 0, 0, source.image.data(),
                                 int(source.image.size()), nullptr))
        throw SceneError(where + ": cannot be decoded (stb_image reads PNG, JPEG, BMP, GIF...)");
    scene_.textures.push_back(
        makeTexture(name, decoded.width, decoded.height, toRgba8(decoded, where), true));
    const int made = int(scene_.textures.size()) - 1;
    images_[imageIndex] = made;
    return made;
}

bool deferImageDecoding(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                        const unsigned char* bytes, int size, void*) {
    image->image.assign(bytes, bytes + size);
    image->as_is = true;
    return true;
}

void GltfMaterials::flushWarnings(std::vector<std::string>& warnings) const {
    std::string ignored;
    for (const auto& [slot, count] : ignoredInputs_)
        ignored += (ignored.empty() ? "" : ", ") + slot + " (" + std::to_string(count) + ")";
    if (!ignored.empty())
        warnings.push_back("material inputs ignored (base colour only; materials using them): " +
                           ignored);
    if (blendMaterials_ > 0)
        warnings.push_back("alphaMode BLEND in " + std::to_string(blendMaterials_) +
                           " material(s): rendered as MASK at cutoff 0.5 (no blending)");
    if (texturesWithoutImage_ > 0)
        warnings.push_back(std::to_string(texturesWithoutImage_) +
                           " base colour texture(s) without a core image source: factor only");
}

} // namespace weave::scene::detail
