// Materials and transforms of the scene JSON format (see scene_json.hpp).
#include "scene_json_parts.hpp"

#include <algorithm>
#include <cmath>

#include "weave/scene/shapes.hpp"

namespace weave::scene::detail {

namespace {

glm::vec3 optionalColour(const JsonField& object, const char* key, glm::vec3 fallback) {
    const auto field = object.find(key);
    return field ? field->colour() : fallback;
}

// "colors": [[r,g,b], [r,g,b]] -> the pair, defaults kept when absent.
void colourPair(const JsonField& object, glm::vec3 (&pair)[2]) {
    const auto field = object.find("colors");
    if (!field) return;
    if (field->arraySize() != 2) field->fail("expected 2 colours");
    pair[0] = (*field)[0].colour();
    pair[1] = (*field)[1].colour();
}

glm::dmat4 parseMatrix(const JsonField& field) {
    const std::vector<double> v = field.numbers(16);
    glm::dmat4 m;
    for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = v[std::size_t(i)];
    if (v[3] != 0.0 || v[7] != 0.0 || v[11] != 0.0 || v[15] != 1.0)
        field.fail("last row must be 0 0 0 1 (16 numbers, column-major as in glTF; a transposed "
                   "matrix has its translation there)");
    return m;
}

glm::dmat4 parseRotation(const JsonField& field) {
    if (field.json().is_array()) return rotationEuler(field.vec3());
    field.allowOnly({"axis", "angle"});
    const glm::dvec3 axis = field.at("axis").vec3();
    if (!(glm::length(axis) > 0.0) || !std::isfinite(glm::length(axis)))
        field.at("axis").fail("must be a non-zero, finite vector");
    return rotationAxisAngle(axis, field.at("angle").number());
}

glm::dmat4 parseTRS(const JsonField& field) {
    field.allowOnly({"translate", "rotate_deg", "scale"});
    glm::dmat4 t(1.0), r(1.0), s(1.0);
    if (const auto f = field.find("translate")) t = translation(f->vec3());
    if (const auto f = field.find("rotate_deg")) r = parseRotation(*f);
    if (const auto f = field.find("scale")) {
        const glm::dvec3 factors = f->json().is_number() ? glm::dvec3(f->number()) : f->vec3();
        if (factors.x == 0.0 || factors.y == 0.0 || factors.z == 0.0)
            f->fail("scale factors must be non-zero");
        s = scaling(factors);
    }
    return t * r * s;
}

} // namespace

glm::dmat4 parseObjectTransform(const JsonField& object) {
    const auto trs = object.find("transform");
    const auto matrix = object.find("matrix");
    if (trs && matrix) matrix->fail("give either transform or matrix, not both");
    if (!trs && !matrix) return glm::dmat4(1.0);
    const JsonField& field = trs ? *trs : *matrix;
    const glm::dmat4 m = trs ? parseTRS(field) : parseMatrix(field);
    const double det = glm::determinant(glm::dmat3(m));
    if (!std::isfinite(det)) field.fail("not finite (NaN or Inf after composing)");
    if (std::abs(det) < 1e-300) field.fail("singular (determinant " + formatNumber(det) + ")");
    return m;
}

Material parseMaterial(const JsonField& field, int width, int height) {
    field.requireObject();
    const std::string type = field.at("type").string();
    Material m;
    m.name = type;
    if (type == "flat") {
        field.allowOnly({"type", "name", "color"});
        m.kind = MaterialKind::flat;
        m.color = field.at("color").colour();
    } else if (type == "vertex_color") {
        field.allowOnly({"type", "name", "color"});
        m.kind = MaterialKind::vertexColor;
        m.color = optionalColour(field, "color", glm::vec3(1.0f));
    } else if (type == "checker") {
        field.allowOnly({"type", "name", "colors", "scale"});
        m.kind = MaterialKind::checker;
        colourPair(field, m.checker.colors);
        if (const auto f = field.find("scale")) m.checker.scale = f->positive();
    } else if (type == "zoneplate") {
        field.allowOnly({"type", "name", "center", "radius", "colors"});
        m.kind = MaterialKind::zoneplate;
        m.zoneplate.center = glm::dvec2(width, height) * 0.5;
        m.zoneplate.radius = std::max(width, height) * 0.5;
        if (const auto f = field.find("center")) m.zoneplate.center = f->vec2();
        if (const auto f = field.find("radius")) m.zoneplate.radius = f->positive();
        glm::vec3 pair[2] = {m.zoneplate.dark, m.zoneplate.bright};
        colourPair(field, pair);
        m.zoneplate.dark = pair[0];
        m.zoneplate.bright = pair[1];
    } else {
        field.at("type").fail("unknown material type \"" + type +
                              "\" (known: flat, vertex_color, checker, zoneplate)");
    }
    if (const auto f = field.find("name")) m.name = f->string();
    return m;
}

Camera parseCamera(const JsonField& field, bool& fitNearFar) {
    field.requireObject();
    const std::string type = field.at("type").string();
    Camera c;
    fitNearFar = false;
    if (type == "pixel") {
        field.allowOnly({"type", "depth_range"});
        c.type = CameraType::pixel;
        if (const auto f = field.find("depth_range")) {
            const glm::dvec2 range = f->vec2();
            if (!(range.y > range.x)) f->fail("far z must exceed near z");
            c.autoDepthRange = false;
            c.depthNear = range.x;
            c.depthFar = range.y;
        }
        return c;
    }
    if (type != "perspective")
        field.at("type").fail("unknown camera type \"" + type + "\" (known: pixel, perspective)");
    field.allowOnly(
        {"type", "eye", "target", "up", "fov", "near", "far", "aperture", "focus_distance"});
    c.type = CameraType::perspective;
    c.eye = field.at("eye").vec3();
    c.target = field.at("target").vec3();
    const glm::dvec3 view = c.target - c.eye;
    if (!(glm::length(view) > 0.0)) field.at("target").fail("must differ from eye");
    if (const auto f = field.find("up")) c.up = f->vec3();
    if (!(glm::length(glm::cross(glm::normalize(view), c.up)) > 1e-9))
        field.at(field.has("up") ? "up" : "target")
            .fail("up is zero or parallel to the view direction");
    if (const auto f = field.find("fov")) {
        c.fovYDegrees = f->number();
        if (!(c.fovYDegrees > 0.0 && c.fovYDegrees < 180.0))
            f->fail("vertical field of view must lie in (0, 180) degrees");
    }
    const auto near = field.find("near");
    const auto far = field.find("far");
    if (bool(near) != bool(far)) field.fail("give both near and far, or neither (fitted)");
    fitNearFar = !near;
    if (near) {
        c.nearPlane = near->positive();
        c.farPlane = far->number();
        if (!(c.farPlane > c.nearPlane)) far->fail("must be > near");
    }
    if (const auto f = field.find("aperture")) c.aperture = f->nonNegative();
    c.focusDistance = glm::length(view);
    if (const auto f = field.find("focus_distance")) c.focusDistance = f->positive();
    return c;
}

Shutter parseShutter(const JsonField& field) {
    field.numbers(2);
    Shutter shutter{field[0].number(), field[1].number()};
    if (shutter.close < shutter.open)
        field.fail("closes (" + formatNumber(shutter.close) + ") before it opens (" +
                   formatNumber(shutter.open) + ")");
    return shutter;
}

ObjectMotion parseMotion(const JsonField& field) {
    field.requireObject();
    field.allowOnly({"center", "axis", "turns", "velocity"});
    ObjectMotion motion;
    if (const auto f = field.find("center")) motion.center = f->vec3();
    if (const auto f = field.find("axis")) {
        motion.axis = f->vec3();
        if (!(glm::length(motion.axis) > 0.0)) f->fail("must be a non-zero vector");
    }
    if (const auto f = field.find("turns")) motion.turnsPerTime = f->number();
    if (const auto f = field.find("velocity")) motion.velocity = f->vec3();
    return motion;
}

WheelShape parseWheel(const JsonField& field) {
    WheelShape wheel;
    wheel.center = field.at("center").vec2();
    if (const auto f = field.find("radius_in")) wheel.radiusIn = f->nonNegative();
    const JsonField outer = field.at("radius_out");
    wheel.radiusOut = outer.positive();
    if (!(wheel.radiusOut > wheel.radiusIn)) outer.fail("must exceed radius_in");
    wheel.spokes = field.at("spokes").integer(1, 4096);
    const JsonField duty = field.at("duty");
    wheel.duty = duty.positive();
    if (wheel.duty > 1.0) duty.fail("must lie in (0, 1]");
    wheel.turnsPerTime = field.at("turns_per_shutter").number();
    wheel.color = field.at("color").colour();
    return wheel;
}

void fitNearFar(Camera& camera, const Bounds& bounds) {
    double farthest = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 p((corner & 1) ? bounds.max.x : bounds.min.x,
                           (corner & 2) ? bounds.max.y : bounds.min.y,
                           (corner & 4) ? bounds.max.z : bounds.min.z);
        farthest = std::max(farthest, glm::length(p - camera.eye));
    }
    const glm::dvec3 closest = glm::clamp(camera.eye, bounds.min, bounds.max);
    camera.farPlane = std::max(farthest * 1.01, 1e-6);
    camera.nearPlane = std::max(glm::length(closest - camera.eye) * 0.9, camera.farPlane * 1e-4);
}

} // namespace weave::scene::detail
