// Reading a glTF file's node hierarchy, skins and animations into a Rig (animation.hpp),
// private to weave_scene. Malformed data throws SceneError "<file>: <where>: <what>"; what
// weave does not evaluate (morph-weight channels, channels without a target node, unknown
// paths of extensions) is one warning each.
#pragma once

#include <tiny_gltf.h>

#include <string>
#include <vector>

#include "weave/scene/animation.hpp"

namespace weave::scene::detail {

// Nodes (with parents), skins (joints in range, inverse bind matrices: MAT4, one per joint,
// finite) and animations (samplers: SCALAR float times, finite, >= 0, strictly increasing;
// outputs of the channel's type, as many as the keys, three times that for CUBICSPLINE;
// channels on existing nodes without a matrix). The rig plays nothing (active = -1).
Rig readRig(const tinygltf::Model& model, const std::string& file, const glm::dmat4& root,
            std::vector<std::string>& warnings);

} // namespace weave::scene::detail
