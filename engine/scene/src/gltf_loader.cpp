#include "weave/scene/gltf_loader.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <utility>

#include <glm/gtc/quaternion.hpp>

#include "gltf_accessor.hpp"
#include "gltf_animation.hpp"
#include "gltf_material.hpp"
#include "weave/scene/camera.hpp"

namespace weave::scene {

namespace {

using detail::readAccessor;

glm::dmat4 localTransform(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) {
        glm::dmat4 m;
        for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = node.matrix[std::size_t(i)]; // column-major
        return m;
    }
    glm::dmat4 t(1.0), r(1.0), s(1.0);
    if (node.translation.size() == 3)
        t[3] = glm::dvec4(node.translation[0], node.translation[1], node.translation[2], 1.0);
    if (node.rotation.size() == 4) {
        const glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
        if (glm::length(q) > 0.0) r = glm::mat4_cast(glm::normalize(q));
    }
    if (node.scale.size() == 3) {
        s[0][0] = node.scale[0];
        s[1][1] = node.scale[1];
        s[2][2] = node.scale[2];
    }
    return t * r * s;
}

// Triangle-list indices for a primitive's mode, or false for modes weave does not draw.
bool triangulate(int mode, std::vector<std::uint32_t>& indices) {
    if (mode == TINYGLTF_MODE_TRIANGLES || mode == -1) {
        indices.resize(indices.size() - indices.size() % 3);
        return true;
    }
    if (mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) return false;
    std::vector<std::uint32_t> list;
    for (std::size_t i = 0; i + 2 < indices.size(); ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_FAN)
            list.insert(list.end(), {indices[0], indices[i + 1], indices[i + 2]});
        else if (i % 2 == 0)
            list.insert(list.end(), {indices[i], indices[i + 1], indices[i + 2]});
        else // keep the strip's winding on odd triangles
            list.insert(list.end(), {indices[i + 1], indices[i], indices[i + 2]});
    }
    indices = std::move(list);
    return true;
}

class Loader {
public:
    Loader(const tinygltf::Model& model, Scene& scene, std::string file)
        : model_(model), scene_(scene), file_(std::move(file)), materials_(model, scene, file_) {}

    std::size_t run(const glm::dmat4& root) {
        noteFileLevelFeatures();
        scene_.rigs.push_back(detail::readRig(model_, file_, root, warnings_));
        rig_ = int(scene_.rigs.size()) - 1;
        std::vector<int> roots;
        if (!model_.scenes.empty()) {
            const int chosen =
                model_.defaultScene >= 0 && std::size_t(model_.defaultScene) < model_.scenes.size()
                    ? model_.defaultScene
                    : 0;
            roots = model_.scenes[std::size_t(chosen)].nodes;
        } else {
            std::vector<bool> isChild(model_.nodes.size(), false);
            for (const auto& node : model_.nodes)
                for (int c : node.children)
                    if (c >= 0 && std::size_t(c) < isChild.size()) isChild[std::size_t(c)] = true;
            for (std::size_t i = 0; i < model_.nodes.size(); ++i)
                if (!isChild[i]) roots.push_back(int(i));
        }
        const std::size_t before = scene_.objects.size();
        for (int node : roots) visit(node, root, 0);
        materials_.flushWarnings(warnings_);
        for (const auto& w : warnings_) scene_.warnings.push_back(file_ + ": " + w);
        if (scene_.objects.size() == before)
            throw SceneError(file_ + ": no triangle geometry in its scene");
        return scene_.objects.size() - before;
    }

private:
    void warnOnce(const std::string& message) {
        if (std::find(warnings_.begin(), warnings_.end(), message) == warnings_.end())
            warnings_.push_back(message);
    }

    void noteFileLevelFeatures() {
        for (const std::string& e : model_.extensionsRequired)
            if (e == "KHR_draco_mesh_compression" || e == "EXT_meshopt_compression")
                throw SceneError(file_ + ": requires " + e +
                                 ", which weave cannot decode (decompress the file first)");
        if (!model_.cameras.empty())
            warnOnce(std::to_string(model_.cameras.size()) +
                     " camera(s) ignored: the scene's camera is used");
        std::string ignored;
        for (const std::string& e : model_.extensionsUsed) {
            if (e == "KHR_mesh_quantization") continue; // its accessor types are read as any other
            const bool required =
                std::find(model_.extensionsRequired.begin(), model_.extensionsRequired.end(), e) !=
                model_.extensionsRequired.end();
            ignored += (ignored.empty() ? "" : ", ") + e + (required ? " (required)" : "");
        }
        if (!ignored.empty()) warnOnce("extensions ignored: " + ignored);
    }

    void visit(int index, const glm::dmat4& parent, int depth) {
        if (index < 0 || std::size_t(index) >= model_.nodes.size())
            throw SceneError(file_ + ": node " + std::to_string(index) + " does not exist");
        // The spec makes nodes a forest; guard against cycles and exponential re-sharing.
        if (onPath_.empty()) onPath_.assign(model_.nodes.size(), false);
        if (onPath_[std::size_t(index)])
            throw SceneError(file_ + ": node " + std::to_string(index) + " is its own ancestor");
        if (depth > 1024 || ++visits_ > 1000000)
            throw SceneError(file_ + ": node hierarchy too deep or too widely shared");
        onPath_[std::size_t(index)] = true;
        const tinygltf::Node& node = model_.nodes[std::size_t(index)];
        const glm::dmat4 world = parent * localTransform(node);
        if (node.mesh >= 0) {
            if (std::size_t(node.mesh) >= model_.meshes.size())
                throw SceneError(file_ + ": nodes[" + std::to_string(index) +
                                 "].mesh does not exist");
            const auto& primitives = model_.meshes[std::size_t(node.mesh)].primitives;
            for (std::size_t p = 0; p < primitives.size(); ++p) {
                const int mesh = primitiveMesh(node.mesh, int(p));
                if (mesh < 0) continue;
                Object object;
                object.name = node.name;
                object.mesh = mesh;
                object.transform = world;
                object.rig = rig_;
                object.node = index;
                object.skin = skinOf(index, mesh);
                scene_.objects.push_back(std::move(object));
            }
        }
        for (int child : node.children) visit(child, world, depth + 1);
        onPath_[std::size_t(index)] = false;
    }

    // The skin posing node `index`'s primitive `mesh` (-1: none), its joints checked against
    // the skin's.
    int skinOf(int index, int mesh) {
        const tinygltf::Node& node = model_.nodes[std::size_t(index)];
        if (node.skin < 0) return -1;
        const std::string where = "nodes[" + std::to_string(index) + "]";
        if (std::size_t(node.skin) >= model_.skins.size())
            throw SceneError(file_ + ": " + where + ".skin: " + std::to_string(node.skin) +
                             " does not exist");
        const Mesh& m = scene_.meshes[std::size_t(mesh)];
        if (m.joints.empty())
            throw SceneError(file_ + ": " + where + ": skinned mesh " + m.name +
                             " has no JOINTS_0/WEIGHTS_0");
        const std::size_t joints = model_.skins[std::size_t(node.skin)].joints.size();
        for (const glm::uvec4& j : m.joints)
            for (int i = 0; i < 4; ++i)
                if (j[i] >= joints)
                    throw SceneError(file_ + ": " + where + ": mesh " + m.name +
                                     " JOINTS_0 names joint " + std::to_string(j[i]) +
                                     " of a skin with " + std::to_string(joints) + " joints");
        return node.skin;
    }

    // The scene mesh of a primitive (built once, shared by every node instancing it), -1 if
    // skipped.
    int primitiveMesh(int meshIndex, int primitiveIndex) {
        const auto key = std::make_pair(meshIndex, primitiveIndex);
        if (const auto it = meshes_.find(key); it != meshes_.end()) return it->second;
        const int built = buildMesh(meshIndex, primitiveIndex);
        meshes_[key] = built;
        return built;
    }

    int buildMesh(int meshIndex, int primitiveIndex) {
        const tinygltf::Mesh& source = model_.meshes[std::size_t(meshIndex)];
        const tinygltf::Primitive& prim = source.primitives[std::size_t(primitiveIndex)];
        const std::string where = "meshes[" + std::to_string(meshIndex) + "].primitives[" +
                                  std::to_string(primitiveIndex) + "]";
        const auto position = prim.attributes.find("POSITION");
        if (position == prim.attributes.end()) {
            warnOnce("primitives without POSITION skipped");
            return -1;
        }
        if (!prim.targets.empty()) warnOnce("morph targets ignored");
        const detail::AccessorData positions = readAccessor(
            model_, position->second, {TINYGLTF_TYPE_VEC3}, file_, where + " POSITION");

        std::vector<std::uint32_t> indices;
        if (prim.indices >= 0) {
            indices = detail::readIndices(model_, prim.indices, file_);
        } else {
            indices.resize(positions.count);
            for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = std::uint32_t(i);
        }
        if ((prim.mode == TINYGLTF_MODE_TRIANGLES || prim.mode == -1) && indices.size() % 3 != 0)
            warnOnce(
                "triangle lists whose index count is not a multiple of 3: extra indices dropped");
        if (!triangulate(prim.mode, indices)) {
            warnOnce("primitives of mode " + std::to_string(prim.mode) +
                     " (points or lines) skipped");
            return -1;
        }
        for (std::size_t i = 0; i < indices.size(); ++i)
            if (indices[i] >= positions.count)
                throw SceneError(file_ + ": " + where + ": index " + std::to_string(indices[i]) +
                                 " out of range (" + std::to_string(positions.count) +
                                 " vertices)");
        if (indices.empty()) {
            warnOnce("primitives without triangles skipped");
            return -1;
        }

        Mesh mesh;
        mesh.name = source.name + "#" + std::to_string(primitiveIndex);
        mesh.indices = std::move(indices);
        mesh.material = materials_.material(prim.material);
        for (std::size_t i = 0; i < positions.count; ++i)
            mesh.positions.emplace_back(positions.at(i, 0), positions.at(i, 1), positions.at(i, 2));
        readAttributes(prim, where, positions.count, mesh);
        scene_.meshes.push_back(std::move(mesh));
        return int(scene_.meshes.size()) - 1;
    }

    void readAttributes(const tinygltf::Primitive& prim, const std::string& where,
                        std::size_t count, Mesh& mesh) {
        auto attribute = [&](const std::string& name, std::initializer_list<int> types) {
            const auto it = prim.attributes.find(name);
            if (it == prim.attributes.end()) return detail::AccessorData{};
            detail::AccessorData data =
                readAccessor(model_, it->second, types, file_, where + " " + name);
            if (data.count != count)
                throw SceneError(file_ + ": " + where + " " + name + ": " +
                                 std::to_string(data.count) + " elements for " +
                                 std::to_string(count) + " positions");
            return data;
        };
        const detail::AccessorData normals = attribute("NORMAL", {TINYGLTF_TYPE_VEC3});
        for (std::size_t i = 0; i < normals.count; ++i)
            mesh.normals.emplace_back(normals.at(i, 0), normals.at(i, 1), normals.at(i, 2));
        const int set = materials_.texCoordSet(prim.material);
        const detail::AccessorData uvs =
            attribute("TEXCOORD_" + std::to_string(set), {TINYGLTF_TYPE_VEC2});
        for (std::size_t i = 0; i < uvs.count; ++i)
            mesh.uvs.emplace_back(uvs.at(i, 0), uvs.at(i, 1));
        const detail::AccessorData colors =
            attribute("COLOR_0", {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4});
        for (std::size_t i = 0; i < colors.count; ++i)
            mesh.colors.emplace_back(colors.at(i, 0), colors.at(i, 1), colors.at(i, 2),
                                     colors.components == 4 ? colors.at(i, 3) : 1.0);
        readSkinning(where, count, mesh, attribute);
        for (const auto& [name, accessor] : prim.attributes)
            if (name != "JOINTS_0" && name != "WEIGHTS_0" && name != "POSITION" &&
                name != "NORMAL" && name != "COLOR_0" && name.rfind("TEXCOORD_", 0) != 0 &&
                name != "TANGENT")
                warnOnce("vertex attribute " + name + " ignored" +
                         (name.rfind("JOINTS_", 0) == 0 || name.rfind("WEIGHTS_", 0) == 0
                              ? " (4 joint influences per vertex are used)"
                              : ""));
    }

    // JOINTS_0 and WEIGHTS_0, together or not at all; weights finite, >= 0, not all zero, and
    // renormalised to sum 1 (glTF requires the sum to be 1 up to quantisation).
    template <typename Attribute>
    void readSkinning(const std::string& where, std::size_t count, Mesh& mesh,
                      const Attribute& attribute) {
        const detail::AccessorData joints = attribute("JOINTS_0", {TINYGLTF_TYPE_VEC4});
        const detail::AccessorData weights = attribute("WEIGHTS_0", {TINYGLTF_TYPE_VEC4});
        if ((joints.count == 0) != (weights.count == 0) && count > 0)
            throw SceneError(file_ + ": " + where + ": JOINTS_0 and WEIGHTS_0 come together");
        for (std::size_t i = 0; i < joints.count; ++i) {
            glm::uvec4 j;
            glm::dvec4 w;
            for (int c = 0; c < 4; ++c) {
                j[c] = unsigned(joints.at(i, c));
                w[c] = weights.at(i, c);
                if (!std::isfinite(w[c]) || w[c] < 0.0)
                    throw SceneError(file_ + ": " + where + " WEIGHTS_0: vertex " +
                                     std::to_string(i) + ": weights must be finite and >= 0");
            }
            const double sum = w.x + w.y + w.z + w.w;
            if (!(sum > 0.0))
                throw SceneError(file_ + ": " + where + " WEIGHTS_0: vertex " + std::to_string(i) +
                                 ": all weights are zero");
            mesh.joints.push_back(j);
            mesh.weights.push_back(glm::vec4(w / sum));
        }
    }

    const tinygltf::Model& model_;
    Scene& scene_;
    std::string file_;
    detail::GltfMaterials materials_;
    std::map<std::pair<int, int>, int> meshes_;
    std::vector<bool> onPath_;
    std::size_t visits_ = 0;
    std::vector<std::string> warnings_;
    int rig_ = -1; // this file's Scene::rigs entry
};

std::string oneLine(const std::string& text) {
    std::istringstream lines(text);
    std::string line, joined;
    while (std::getline(lines, line))
        if (!line.empty()) joined += (joined.empty() ? "" : "; ") + line;
    return joined;
}

} // namespace

std::size_t appendGltf(Scene& scene, const std::filesystem::path& file,
                       const glm::dmat4& transform) {
    const std::string name = file.string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) throw SceneError(name + ": no such file");
    std::string extension = file.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (extension != ".gltf" && extension != ".glb")
        throw SceneError(name + ": not a glTF file (expected .gltf or .glb)");

    tinygltf::Model model;
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(detail::deferImageDecoding, nullptr);
    std::string error, warning;
    const bool ok = extension == ".glb" ? loader.LoadBinaryFromFile(&model, &error, &warning, name)
                                        : loader.LoadASCIIFromFile(&model, &error, &warning, name);
    if (!ok || !error.empty())
        throw SceneError(name + ": " +
                         (error.empty() ? std::string("cannot be loaded") : oneLine(error)));
    if (!warning.empty()) scene.warnings.push_back(name + ": " + oneLine(warning));
    return Loader(model, scene, name).run(transform);
}

Scene loadGltfScene(const std::filesystem::path& file, int width, int height) {
    Scene scene;
    scene.name = file.string();
    scene.background = glm::vec3(0.2f);
    appendGltf(scene, file);
    Rig& rig = scene.rigs.back();
    if (!rig.animations.empty()) {
        rig.active = 0;
        scene.shutter = {0.0, kGltfDefaultShutter};
    }
    validateScene(scene);
    scene.camera = fitCamera(scene.bounds(), width, height);
    return scene;
}

} // namespace weave::scene
