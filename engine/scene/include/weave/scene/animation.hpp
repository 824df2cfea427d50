// glTF node animation and skinning on the CPU (DESIGN.md section 5): a Rig is one glTF file's
// node hierarchy with its skins and animations; objects drawn from the file name their node
// and skin (ObjectAnimation in scene.hpp). Poses are evaluated at any scene time, so a backend
// with a time dimension poses every grid at its own moment (grids, multipass) and the others
// at shutter open.
//
// Time: scene time is glTF seconds. An animation plays from its first key time and repeats
// with its length as the period, so scene time tau samples the animation at
// start + (tau - start) mod (end - start) for tau past its end (and before its start: the same
// wrap). One-key animations hold that key.
//
// Interpolation follows the glTF 2.0 spec (section 3.11): STEP holds the earlier key, LINEAR
// lerps translation/scale and slerps rotation (shortest arc, unit quaternions), CUBICSPLINE is
// the cubic Hermite spline through (in-tangent, value, out-tangent) triples with tangents
// scaled by the key interval; its rotations are normalised afterwards. Before the first key
// and after the last the end values hold.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace weave::scene {

struct Scene;
struct Object;

enum class Interpolation { linear, step, cubicSpline };
enum class AnimatedPath { translation, rotation, scale };
const char* toString(Interpolation interpolation);

// Keys of one animated property. values holds components (3: translation, scale; 4: rotation
// as x, y, z, w) per key, three such groups per key for cubicSpline (in-tangent, value,
// out-tangent). times are finite, >= 0 and strictly increasing (validated when loaded).
struct AnimationSampler {
    Interpolation interpolation = Interpolation::linear;
    std::vector<double> times;
    int components = 3;
    std::vector<double> values;
};

struct AnimationChannel {
    int node = 0; // index into Rig::nodes
    AnimatedPath path = AnimatedPath::translation;
    int sampler = 0; // index into Animation::samplers
};

struct Animation {
    std::string name; // the glTF name, or "animation <i>" when it has none
    std::vector<AnimationSampler> samplers;
    std::vector<AnimationChannel> channels;
    double start = 0.0; // first and last key time over all samplers
    double end = 0.0;
};

// A node's rest transform: a matrix (then never animated, as glTF requires) or T * R * S.
struct RigNode {
    std::string name;
    int parent = -1;
    bool hasMatrix = false;
    glm::dmat4 matrix{1.0};
    glm::dvec3 translation{0.0};
    glm::dquat rotation{1.0, 0.0, 0.0, 0.0}; // w, x, y, z
    glm::dvec3 scale{1.0};
};

struct Skin {
    std::string name;
    std::vector<int> joints;             // indices into Rig::nodes
    std::vector<glm::dmat4> inverseBind; // one per joint (identity when the file has none)
};

struct Rig {
    std::string name;     // the file, for messages
    glm::dmat4 root{1.0}; // where the file is placed in the scene (appendGltf's transform)
    std::vector<RigNode> nodes;
    std::vector<Skin> skins;
    std::vector<Animation> animations;
    int active = -1; // the animation that plays, -1: the rest pose at every time
};

// The index of the rig's animation named `choice`, or with the decimal index `choice`; -1
// when there is none. animationNames lists them for messages: "Survey, Walk, Run".
int findAnimation(const Rig& rig, const std::string& choice);
std::string animationNames(const Rig& rig);

// The sampler's value at time `time` (key times in seconds), components 3 or 4 in xyz(w).
glm::dvec4 sampleAnimation(const AnimationSampler& sampler, AnimatedPath path, double time);

// The scene time `time` mapped into the animation's key range (the wrap described above).
double animationTime(const Animation& animation, double time);

// World transforms (root included) of every node of the rig at scene time `time`, with the
// active animation applied (none: the rest pose).
std::vector<glm::dmat4> nodeWorldTransforms(const Rig& rig, double time);

// Whether the active animation moves node `node` (a channel targets it or an ancestor); for a
// skin, whether it moves any of its joints.
bool nodeAnimated(const Rig& rig, int node);
bool skinAnimated(const Rig& rig, int skin);

// Whether the object's pose depends on time: rigid motion (ObjectMotion) or a playing rig
// that moves its node or its skin's joints.
bool objectMoves(const Scene& scene, const Object& object);

// Whether a playing rig moves an object of the scene over its open shutter (close > open).
bool rigAnimationPlays(const Scene& scene);

// The world-space transform carrying a rigidly moving object (ObjectMotion or an animated
// rig node) from its pose at scene time `from` to its pose at `to`. Not for skinned objects.
glm::dmat4 objectMotionBetween(const Scene& scene, const Object& object, double from, double to);

// The object's world transform at scene time `time` (ObjectMotion and rig animation
// included). For a skinned object this is the identity: its vertices are posed by the skin.
glm::dmat4 objectTransformAt(const Scene& scene, const Object& object, double time);

// A skinned object's world-space positions and (unnormalised, may be zero) normals at scene
// time `time`: each vertex is sum_i w_i J_i p with J_i = world(joint_i) inverseBind_i, the
// normal likewise with the inverse transpose of the blended matrix. The mesh must have
// joints and weights (validated when loaded); weights are used as stored (the glTF loader
// renormalises them to sum to one).
struct SkinnedVertices {
    std::vector<glm::dvec3> positions;
    std::vector<glm::dvec3> normals; // empty when the mesh has none
};
SkinnedVertices skinObject(const Scene& scene, const Object& object, double time);

} // namespace weave::scene
