#include "weave/scene/animation.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "weave/scene/motion.hpp"
#include "weave/scene/scene.hpp"

namespace weave::scene {

namespace {

glm::dvec4 key(const AnimationSampler& s, std::size_t index, std::size_t group) {
    // cubicSpline keys are (in-tangent, value, out-tangent) groups; the others one group.
    const std::size_t groups = s.interpolation == Interpolation::cubicSpline ? 3 : 1;
    const std::size_t base = (index * groups + group) * std::size_t(s.components);
    glm::dvec4 v(0.0);
    for (int c = 0; c < s.components; ++c) v[c] = s.values[base + std::size_t(c)];
    return v;
}

glm::dquat quat(const glm::dvec4& v) {
    return glm::dquat(v.w, v.x, v.y, v.z);
}

glm::dvec4 normalisedRotation(const glm::dvec4& v) {
    const double length = glm::length(v);
    return length > 0.0 ? v / length : glm::dvec4(0.0, 0.0, 0.0, 1.0);
}

// Shortest-arc spherical interpolation of unit quaternions (glTF's slerp).
glm::dvec4 slerp(const glm::dvec4& a, glm::dvec4 b, double u) {
    double d = glm::dot(a, b);
    if (d < 0.0) {
        b = -b;
        d = -d;
    }
    if (d > 1.0 - 1e-12) return normalisedRotation(a + u * (b - a)); // sin(theta) ~ 0
    const double theta = std::acos(std::min(d, 1.0));
    const double s = std::sin(theta);
    return (std::sin((1.0 - u) * theta) / s) * a + (std::sin(u * theta) / s) * b;
}

glm::dmat4 trs(const glm::dvec3& t, const glm::dquat& r, const glm::dvec3& s) {
    glm::dmat4 m = glm::mat4_cast(r);
    m[0] *= s.x;
    m[1] *= s.y;
    m[2] *= s.z;
    m[3] = glm::dvec4(t, 1.0);
    return m;
}

} // namespace

const char* toString(Interpolation interpolation) {
    switch (interpolation) {
    case Interpolation::linear:
        return "LINEAR";
    case Interpolation::step:
        return "STEP";
    case Interpolation::cubicSpline:
        return "CUBICSPLINE";
    }
    return "?";
}

int findAnimation(const Rig& rig, const std::string& choice) {
    for (std::size_t a = 0; a < rig.animations.size(); ++a)
        if (rig.animations[a].name == choice) return int(a);
    if (!choice.empty() && choice.size() < 9 &&
        std::all_of(choice.begin(), choice.end(),
                    [](unsigned char c) { return std::isdigit(c); })) {
        const std::size_t index = std::stoul(choice);
        if (index < rig.animations.size()) return int(index);
    }
    return -1;
}

std::string animationNames(const Rig& rig) {
    std::string names;
    for (const Animation& a : rig.animations) names += (names.empty() ? "" : ", ") + a.name;
    return names.empty() ? "none" : names;
}

glm::dvec4 sampleAnimation(const AnimationSampler& s, AnimatedPath path, double time) {
    const std::size_t n = s.times.size();
    const bool cubic = s.interpolation == Interpolation::cubicSpline;
    const std::size_t value = cubic ? 1 : 0;
    if (n == 0) return glm::dvec4(0.0);
    if (n == 1 || !(time > s.times.front())) return key(s, 0, value);
    if (time >= s.times.back()) return key(s, n - 1, value);
    // The key interval [times[i], times[i + 1]) holding `time`.
    const std::size_t i =
        std::size_t(std::upper_bound(s.times.begin(), s.times.end(), time) - s.times.begin()) - 1;
    const double t0 = s.times[i], dt = s.times[i + 1] - t0, u = (time - t0) / dt;
    const bool rotation = path == AnimatedPath::rotation;
    switch (s.interpolation) {
    case Interpolation::step:
        return key(s, i, 0);
    case Interpolation::linear: {
        const glm::dvec4 a = key(s, i, 0), b = key(s, i + 1, 0);
        return rotation ? slerp(a, b, u) : a + u * (b - a);
    }
    case Interpolation::cubicSpline: {
        // Hermite basis on [0, 1] with tangents scaled by the interval (glTF appendix C).
        const glm::dvec4 p0 = key(s, i, 1), m0 = dt * key(s, i, 2);
        const glm::dvec4 p1 = key(s, i + 1, 1), m1 = dt * key(s, i + 1, 0);
        const double u2 = u * u, u3 = u2 * u;
        const glm::dvec4 v = (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 +
                             (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * m1;
        return rotation ? normalisedRotation(v) : v;
    }
    }
    return glm::dvec4(0.0);
}

double animationTime(const Animation& animation, double time) {
    const double length = animation.end - animation.start;
    if (!(length > 0.0) || (time >= animation.start && time <= animation.end)) return time;
    const double wrapped = std::fmod(time - animation.start, length);
    return animation.start + (wrapped < 0.0 ? wrapped + length : wrapped);
}

std::vector<glm::dmat4> nodeWorldTransforms(const Rig& rig, double time) {
    std::vector<glm::dvec3> t(rig.nodes.size()), s(rig.nodes.size());
    std::vector<glm::dquat> r(rig.nodes.size());
    for (std::size_t n = 0; n < rig.nodes.size(); ++n) {
        t[n] = rig.nodes[n].translation;
        r[n] = rig.nodes[n].rotation;
        s[n] = rig.nodes[n].scale;
    }
    if (rig.active >= 0) {
        const Animation& animation = rig.animations[std::size_t(rig.active)];
        const double local = animationTime(animation, time);
        for (const AnimationChannel& channel : animation.channels) {
            const glm::dvec4 v = sampleAnimation(animation.samplers[std::size_t(channel.sampler)],
                                                 channel.path, local);
            const auto n = std::size_t(channel.node);
            if (channel.path == AnimatedPath::translation)
                t[n] = glm::dvec3(v);
            else if (channel.path == AnimatedPath::scale)
                s[n] = glm::dvec3(v);
            else
                r[n] = quat(normalisedRotation(v));
        }
    }
    // Parents come before children in no particular order: resolve each node's chain once.
    std::vector<glm::dmat4> world(rig.nodes.size());
    std::vector<bool> done(rig.nodes.size(), false);
    for (std::size_t start = 0; start < rig.nodes.size(); ++start) {
        std::vector<std::size_t> chain;
        for (int n = int(start); n >= 0 && !done[std::size_t(n)];
             n = rig.nodes[std::size_t(n)].parent)
            chain.push_back(std::size_t(n));
        for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
            const RigNode& node = rig.nodes[*it];
            const glm::dmat4 local = node.hasMatrix ? node.matrix : trs(t[*it], r[*it], s[*it]);
            world[*it] = (node.parent >= 0 ? world[std::size_t(node.parent)] : rig.root) * local;
            done[*it] = true;
        }
    }
    return world;
}

bool nodeAnimated(const Rig& rig, int node) {
    if (rig.active < 0) return false;
    const Animation& animation = rig.animations[std::size_t(rig.active)];
    for (int n = node; n >= 0; n = rig.nodes[std::size_t(n)].parent)
        for (const AnimationChannel& channel : animation.channels)
            if (channel.node == n) return true;
    return false;
}

bool skinAnimated(const Rig& rig, int skin) {
    const Skin& s = rig.skins[std::size_t(skin)];
    return std::any_of(s.joints.begin(), s.joints.end(),
                       [&](int joint) { return nodeAnimated(rig, joint); });
}

bool objectMoves(const Scene& scene, const Object& object) {
    if (object.motion.moves()) return true;
    if (object.rig < 0) return false;
    const Rig& rig = scene.rigs[std::size_t(object.rig)];
    return object.skin >= 0 ? skinAnimated(rig, object.skin) : nodeAnimated(rig, object.node);
}

bool rigAnimationPlays(const Scene& scene) {
    if (!(scene.shutter.close > scene.shutter.open)) return false;
    return std::any_of(scene.objects.begin(), scene.objects.end(),
                       [&](const Object& o) { return o.rig >= 0 && objectMoves(scene, o); });
}

glm::dmat4 objectMotionBetween(const Scene& scene, const Object& object, double from, double to) {
    if (object.motion.moves()) return motionBetween(object.motion, from, to);
    return objectTransformAt(scene, object, to) *
           glm::inverse(objectTransformAt(scene, object, from));
}

glm::dmat4 objectTransformAt(const Scene& scene, const Object& object, double time) {
    if (object.skin >= 0) return glm::dmat4(1.0);
    if (object.rig >= 0 && nodeAnimated(scene.rigs[std::size_t(object.rig)], object.node))
        return nodeWorldTransforms(scene.rigs[std::size_t(object.rig)],
                                   time)[std::size_t(object.node)];
    if (object.motion.moves()) return motionBetween(object.motion, 0.0, time) * object.transform;
    return object.transform;
}

SkinnedVertices skinObject(const Scene& scene, const Object& object, double time) {
    const Rig& rig = scene.rigs[std::size_t(object.rig)];
    const Skin& skin = rig.skins[std::size_t(object.skin)];
    const Mesh& mesh = scene.meshes[std::size_t(object.mesh)];
    const std::vector<glm::dmat4> world = nodeWorldTransforms(rig, time);
    std::vector<glm::dmat4> joints(skin.joints.size());
    for (std::size_t j = 0; j < joints.size(); ++j)
        joints[j] = world[std::size_t(skin.joints[j])] * skin.inverseBind[j];
    SkinnedVertices out;
    out.positions.resize(mesh.positions.size());
    if (!mesh.normals.empty()) out.normals.resize(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        glm::dmat4 blended(0.0);
        for (int i = 0; i < 4; ++i)
            if (mesh.weights[v][i] != 0.0f)
                blended += double(mesh.weights[v][i]) * joints[mesh.joints[v][i]];
        out.positions[v] = glm::dvec3(blended * glm::dvec4(mesh.positions[v], 1.0));
        if (!mesh.normals.empty())
            out.normals[v] =
                glm::transpose(glm::inverse(glm::dmat3(blended))) * glm::dvec3(mesh.normals[v]);
    }
    return out;
}

} // namespace weave::scene
