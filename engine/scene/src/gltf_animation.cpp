#include "gltf_animation.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "gltf_accessor.hpp"
#include "weave/scene/scene.hpp"

namespace weave::scene::detail {

namespace {

class RigReader {
public:
    RigReader(const tinygltf::Model& model, const std::string& file,
              std::vector<std::string>& warnings)
        : model_(model), file_(file), warnings_(warnings) {}

    Rig read(const glm::dmat4& root) {
        Rig rig;
        rig.name = file_;
        rig.root = root;
        readNodes(rig);
        for (std::size_t s = 0; s < model_.skins.size(); ++s) rig.skins.push_back(readSkin(rig, s));
        for (std::size_t a = 0; a < model_.animations.size(); ++a)
            rig.animations.push_back(readAnimation(rig, a));
        return rig;
    }

private:
    [[noreturn]] void fail(const std::string& where, const std::string& what) const {
        throw SceneError(file_ + ": " + where + ": " + what);
    }

    void warnOnce(const std::string& message) {
        if (std::find(warnings_.begin(), warnings_.end(), message) == warnings_.end())
            warnings_.push_back(message);
    }

    void readNodes(Rig& rig) const {
        rig.nodes.resize(model_.nodes.size());
        for (std::size_t n = 0; n < model_.nodes.size(); ++n) {
            const tinygltf::Node& source = model_.nodes[n];
            RigNode& node = rig.nodes[n];
            node.name = source.name;
            if (source.matrix.size() == 16) {
                node.hasMatrix = true;
                for (int i = 0; i < 16; ++i)
                    node.matrix[i / 4][i % 4] = source.matrix[std::size_t(i)];
            }
            if (source.translation.size() == 3)
                node.translation = {source.translation[0], source.translation[1],
                                    source.translation[2]};
            if (source.rotation.size() == 4) {
                const glm::dquat q(source.rotation[3], source.rotation[0], source.rotation[1],
                                   source.rotation[2]);
                if (glm::length(q) > 0.0) node.rotation = glm::normalize(q);
            }
            if (source.scale.size() == 3)
                node.scale = {source.scale[0], source.scale[1], source.scale[2]};
            for (int child : source.children) {
                const std::string where = "nodes[" + std::to_string(n) + "].children";
                if (child < 0 || std::size_t(child) >= model_.nodes.size())
                    fail(where, "node " + std::to_string(child) + " does not exist");
                if (rig.nodes[std::size_t(child)].parent >= 0)
                    fail(where, "node " + std::to_string(child) + " has two parents");
                rig.nodes[std::size_t(child)].parent = int(n);
            }
        }
        // A cycle would make every pose evaluation loop: refuse it here once.
        for (std::size_t n = 0; n < rig.nodes.size(); ++n) {
            std::size_t steps = 0;
            for (int p = rig.nodes[n].parent; p >= 0; p = rig.nodes[std::size_t(p)].parent)
                if (++steps > rig.nodes.size())
                    throw SceneError(file_ + ": node " + std::to_string(n) +
                                     " is its own ancestor");
        }
    }

    Skin readSkin(const Rig& rig, std::size_t index) const {
        const tinygltf::Skin& source = model_.skins[index];
        const std::string where = "skins[" + std::to_string(index) + "]";
        Skin skin;
        skin.name = source.name;
        if (source.joints.empty()) fail(where + ".joints", "empty");
        for (int joint : source.joints) {
            if (joint < 0 || std::size_t(joint) >= rig.nodes.size())
                fail(where + ".joints", "node " + std::to_string(joint) + " does not exist");
            skin.joints.push_back(joint);
        }
        skin.inverseBind.assign(skin.joints.size(), glm::dmat4(1.0));
        if (source.inverseBindMatrices >= 0) {
            const AccessorData m =
                readAccessor(model_, source.inverseBindMatrices, {TINYGLTF_TYPE_MAT4}, file_,
                             where + " inverseBindMatrices");
            if (m.count < skin.joints.size())
                fail(where + ".inverseBindMatrices", std::to_string(m.count) + " matrices for " +
                                                         std::to_string(skin.joints.size()) +
                                                         " joints");
            for (std::size_t j = 0; j < skin.joints.size(); ++j)
                for (int i = 0; i < 16; ++i) {
                    const double v = m.at(j, i);
                    if (!std::isfinite(v)) fail(where + ".inverseBindMatrices", "not finite");
                    skin.inverseBind[j][i / 4][i % 4] = v; // column-major
                }
        }
        return skin;
    }

    Animation readAnimation(const Rig& rig, std::size_t index) {
        const tinygltf::Animation& source = model_.animations[index];
        const std::string where = "animations[" + std::to_string(index) + "]";
        Animation animation;
        animation.name = source.name.empty() ? "animation " + std::to_string(index) : source.name;
        std::map<int, int> samplerOf; // glTF sampler -> Animation::samplers (read once)
        bool any = false;
        for (std::size_t c = 0; c < source.channels.size(); ++c) {
            const tinygltf::AnimationChannel& channel = source.channels[c];
            const std::string at = where + ".channels[" + std::to_string(c) + "]";
            if (channel.sampler < 0 || std::size_t(channel.sampler) >= source.samplers.size())
                fail(at + ".sampler", std::to_string(channel.sampler) + " does not exist");
            if (channel.target_node < 0) {
                warnOnce("animation channels without a target node ignored");
                continue;
            }
            if (std::size_t(channel.target_node) >= rig.nodes.size())
                fail(at + ".target.node", std::to_string(channel.target_node) + " does not exist");
            AnimationChannel out;
            out.node = channel.target_node;
            if (channel.target_path == "translation")
                out.path = AnimatedPath::translation;
            else if (channel.target_path == "rotation")
                out.path = AnimatedPath::rotation;
            else if (channel.target_path == "scale")
                out.path = AnimatedPath::scale;
            else if (channel.target_path == "weights") {
                warnOnce("morph target weight animation ignored");
                continue;
            } else
                fail(at + ".target.path", "unknown path \"" + channel.target_path + "\"");
            if (rig.nodes[std::size_t(out.node)].hasMatrix)
                fail(at + ".target.node", "node " + std::to_string(out.node) +
                                              " has a matrix, which glTF forbids animating");
            const int components = out.path == AnimatedPath::rotation ? 4 : 3;
            const auto known = samplerOf.find(channel.sampler);
            if (known == samplerOf.end()) {
                animation.samplers.push_back(
                    readSampler(source, channel.sampler, components,
                                where + ".samplers[" + std::to_string(channel.sampler) + "]"));
                samplerOf[channel.sampler] = int(animation.samplers.size()) - 1;
            } else if (animation.samplers[std::size_t(known->second)].components != components) {
                fail(at, "shares a sampler with a channel of another type");
            }
            out.sampler = samplerOf[channel.sampler];
            const AnimationSampler& s = animation.samplers[std::size_t(out.sampler)];
            animation.start = any ? std::min(animation.start, s.times.front()) : s.times.front();
            animation.end = any ? std::max(animation.end, s.times.back()) : s.times.back();
            any = true;
            animation.channels.push_back(out);
        }
        return animation;
    }

    AnimationSampler readSampler(const tinygltf::Animation& animation, int index, int components,
                                 const std::string& where) const {
        const tinygltf::AnimationSampler& source = animation.samplers[std::size_t(index)];
        AnimationSampler s;
        s.components = components;
        if (source.interpolation == "LINEAR" || source.interpolation.empty())
            s.interpolation = Interpolation::linear;
        else if (source.interpolation == "STEP")
            s.interpolation = Interpolation::step;
        else if (source.interpolation == "CUBICSPLINE")
            s.interpolation = Interpolation::cubicSpline;
        else
            fail(where + ".interpolation",
                 "unknown \"" + source.interpolation + "\" (expected LINEAR, STEP or CUBICSPLINE)");
        const AccessorData input =
            readAccessor(model_, source.input, {TINYGLTF_TYPE_SCALAR}, file_, where + " input");
        if (input.count == 0) fail(where + ".input", "no keys");
        for (std::size_t i = 0; i < input.count; ++i) {
            const double t = input.at(i, 0);
            if (!std::isfinite(t) || t < 0.0)
                fail(where + ".input", "key times must be finite and >= 0");
            if (i > 0 && !(t > s.times.back()))
                fail(where + ".input", "key times must increase (key " + std::to_string(i) + ")");
            s.times.push_back(t);
        }
        const bool cubic = s.interpolation == Interpolation::cubicSpline;
        if (cubic && input.count < 2) fail(where, "CUBICSPLINE needs at least two keys");
        const AccessorData output = readAccessor(
            model_, source.output, {components == 4 ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3},
            file_, where + " output");
        const std::size_t expected = input.count * (cubic ? 3 : 1);
        if (output.count != expected)
            fail(where + ".output", std::to_string(output.count) + " values for " +
                                        std::to_string(input.count) + " keys (expected " +
                                        std::to_string(expected) + ")");
        for (double v : output.values)
            if (!std::isfinite(v)) fail(where + ".output", "not finite");
        s.values = output.values;
        return s;
    }

    const tinygltf::Model& model_;
    const std::string& file_;
    std::vector<std::string>& warnings_;
};

} // namespace

Rig readRig(const tinygltf::Model& model, const std::string& file, const glm::dmat4& root,
            std::vector<std::string>& warnings) {
    return RigReader(model, file, warnings).read(root);
}

} // namespace weave::scene::detail
