#include "weave/scene/scene_json.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "json_reader.hpp"
#include "light_json.hpp"
#include "scene_json_parts.hpp"
#include "volume_json.hpp"
#include "weave/scene/camera.hpp"
#include "weave/scene/gltf_loader.hpp"
#include "weave/scene/shapes.hpp"
#include "weave/scene/wheel.hpp"

namespace weave::scene {

namespace {

using detail::JsonField;

class SceneParser {
public:
    SceneParser(std::string file, std::filesystem::path base, int width, int height)
        : file_(std::move(file)), base_(std::move(base)), width_(width), height_(height) {}

    Scene parse(const detail::Json& json) {
        const JsonField root(json, file_, "");
        root.allowOnly({"description", "camera", "background", "shutter", "objects"});
        if (const auto f = root.find("description")) f->string();
        scene_.name = file_;
        // The camera first: its errors come before any (possibly large) glTF is loaded.
        // Without one the scene is framed as a glTF file is (fitCamera over its bounds).
        bool fit = false;
        const auto camera = root.find("camera");
        if (camera) scene_.camera = detail::parseCamera(*camera, fit);
        if (const auto f = root.find("background")) scene_.background = f->colour();
        if (const auto f = root.find("shutter")) scene_.shutter = detail::parseShutter(*f);

        const JsonField objects = root.at("objects");
        if (objects.arraySize() == 0) objects.fail("empty (a scene needs at least one object)");
        for (std::size_t i = 0; i < objects.arraySize(); ++i) parseObject(objects[i]);
        const Bounds framing = scene_.framingBounds();
        if ((fit || !camera) && framing.empty())
            (camera ? *camera : root)
                .fail("nothing to frame (the scene has no geometry): give a camera with near and "
                      "far");
        if (!camera) scene_.camera = fitCamera(framing, width_, height_);
        if (fit) detail::fitNearFar(scene_.camera, framing);
        validateScene(scene_);
        return std::move(scene_);
    }

private:
    void parseObject(const JsonField& field) {
        field.requireObject();
        const std::string type = field.at("type").string();
        if (const auto motion = field.find("motion"); motion && (type == "gltf" || type == "wheel"))
            motion->fail("not for " + type +
                         " objects (a wheel turns by turns_per_shutter; glTF "
                         "objects move by their \"animation\")");
        const std::size_t firstObject = scene_.objects.size();
        if (type == "mesh") {
            field.allowOnly({"type", "name", "positions", "indices", "normals", "uvs", "colors",
                             "material", "transform", "matrix", "motion"});
            addShape(field, parseMesh(field));
        } else if (type == "quad") {
            field.allowOnly(
                {"type", "name", "min", "max", "z", "material", "transform", "matrix", "motion"});
            const glm::dvec2 lo = coordinates(field.at("min")), hi = coordinates(field.at("max"));
            if (!(hi.x > lo.x && hi.y > lo.y)) field.at("max").fail("must exceed min in x and y");
            const auto z = field.find("z");
            addShape(field, makeQuad(lo, hi, z ? coordinate(*z) : 0.0));
        } else if (type == "plane") {
            field.allowOnly({"type", "name", "center", "size", "divisions", "material", "transform",
                             "matrix", "motion"});
            const auto center = field.find("center");
            const JsonField size = field.at("size");
            const glm::dvec2 extent = coordinates(size);
            if (!(extent.x > 0.0 && extent.y > 0.0)) size.fail("sizes must be > 0");
            const auto divisions = field.find("divisions");
            addShape(field, makePlane(center ? center->vec3() : glm::dvec3(0.0), extent,
                                      divisions ? divisions->integer(1, 1024) : 1));
        } else if (type == "gltf") {
            field.allowOnly({"type", "name", "file", "transform", "matrix", "animation"});
            const JsonField fileField = field.at("file");
            const std::filesystem::path path = base_ / fileField.string();
            std::error_code ec;
            if (!std::filesystem::is_regular_file(path, ec))
                fileField.fail("no such file: " + path.string());
            try {
                appendGltf(scene_, path, detail::parseObjectTransform(field));
            } catch (const SceneError& e) {
                fileField.fail(e.what());
            }
            if (const auto animation = field.find("animation")) playAnimation(*animation, path);
        } else if (type == "wheel") {
            field.allowOnly({"type", "name", "center", "radius_in", "radius_out", "spokes", "duty",
                             "turns_per_shutter", "color"});
            const auto name = field.find("name");
            addWheel(scene_, detail::parseWheel(field), name ? name->string() : "wheel");
        } else if (type == "area_light") {
            if (scene_.areaLight) field.fail("a scene holds at most one area light");
            scene_.areaLight = detail::parseAreaLight(field);
        } else if (type == "volume") {
            if (scene_.volume) field.fail("a scene holds at most one volume");
            scene_.volume = detail::parseVolumeObject(field, base_);
        } else {
            field.at("type").fail("unknown object type \"" + type +
                                  "\" (known: mesh, quad, plane, gltf, wheel, volume, area_light)");
        }
        checkPlaced(field, firstObject);
    }

    // "animation": a name or an index of the glTF file's animations (animation.hpp plays it
    // over the scene's shutter, in seconds).
    void playAnimation(const JsonField& field, const std::filesystem::path& path) {
        Rig& rig = scene_.rigs.back();
        const std::string choice = field.json().is_number_integer()
                                       ? std::to_string(field.integer(0, 1 << 30))
                                       : field.string();
        rig.active = findAnimation(rig, choice);
        if (rig.active < 0)
            field.fail("no animation \"" + choice + "\" in " + path.filename().string() +
                       " (it has: " + animationNames(rig) + ")");
    }

    // World positions of the objects made from `field` must be finite and of sane magnitude.
    void checkPlaced(const JsonField& field, std::size_t firstObject) {
        for (std::size_t o = firstObject; o < scene_.objects.size(); ++o) {
            const Object& object = scene_.objects[o];
            if (const auto name = field.find("name"))
                scene_.objects[o].name =
                    object.name.empty() ? name->string() : name->string() + "/" + object.name;
            for (const glm::dvec3& p : scene_.meshes[std::size_t(object.mesh)].positions) {
                const glm::dvec3 w(object.transform * glm::dvec4(p, 1.0));
                for (int k = 0; k < 3; ++k)
                    if (!std::isfinite(w[k]) || std::abs(w[k]) > kMaxCoordinate)
                        field.fail("world position " + detail::formatNumber(w[k]) +
                                   " not finite or beyond 1e12 units");
            }
        }
    }

    void addShape(const JsonField& field, Mesh mesh) {
        const auto material = field.find("material");
        if (!material && mesh.colors.empty())
            field.failKey("material", "missing (required unless colors are given)");
        Material m;
        if (material) {
            m = detail::parseMaterial(*material, width_, height_);
        } else {
            m.kind = MaterialKind::vertexColor;
            m.name = "vertex_color";
            m.color = glm::vec3(1.0f);
        }
        if (!mesh.colors.empty() && m.kind != MaterialKind::vertexColor)
            scene_.warnings.push_back(field.file() + ": " + field.path() +
                                      ".colors: ignored by the " + toString(m.kind) + " material");
        mesh.material = addMaterial(scene_, std::move(m));
        const int object = addObject(scene_, std::move(mesh), detail::parseObjectTransform(field));
        if (const auto motion = field.find("motion"))
            scene_.objects[std::size_t(object)].motion = detail::parseMotion(*motion);
    }

    static double coordinate(const JsonField& field) {
        const double v = field.number();
        if (std::abs(v) > kMaxCoordinate) field.fail("beyond 1e12 units");
        return v;
    }
    static glm::dvec2 coordinates(const JsonField& field) {
        field.numbers(2);
        return {coordinate(field[0]), coordinate(field[1])};
    }

    // `count` rows of `width` numbers each ([[x,y,z], ...]).
    template <typename Row>
    static std::vector<Row> rows(const JsonField& field, int width, bool coordinates) {
        std::vector<Row> result;
        for (std::size_t i = 0; i < field.arraySize(); ++i) {
            const JsonField row = field[i];
            row.numbers(std::size_t(width));
            Row r{};
            for (int k = 0; k < width; ++k)
                r[k] = static_cast<typename Row::value_type>(
                    coordinates ? coordinate(row[std::size_t(k)]) : row[std::size_t(k)].number());
            result.push_back(r);
        }
        return result;
    }

    static Mesh parseMesh(const JsonField& field) {
        Mesh mesh;
        mesh.name = "mesh";
        const JsonField positions = field.at("positions");
        mesh.positions = rows<glm::dvec3>(positions, 3, true);
        const std::size_t n = mesh.positions.size();
        if (n < 3) positions.fail("needs at least 3 positions");
        if (const auto indices = field.find("indices")) {
            if (indices->arraySize() == 0) indices->fail("empty (omit it for consecutive triples)");
            for (std::size_t t = 0; t < indices->arraySize(); ++t) {
                const JsonField triangle = (*indices)[t];
                if (triangle.arraySize() != 3) triangle.fail("expected 3 indices");
                for (std::size_t k = 0; k < 3; ++k) {
                    const std::uint32_t index = triangle[k].index();
                    if (index >= n)
                        triangle[k].fail("index " + std::to_string(index) + " out of range (" +
                                         std::to_string(n) + " positions)");
                    mesh.indices.push_back(index);
                }
            }
        } else {
            if (n % 3 != 0) positions.fail("without indices, the count must be a multiple of 3");
            for (std::size_t i = 0; i < n; ++i) mesh.indices.push_back(std::uint32_t(i));
        }
        auto sameCount = [&](const char* key, std::size_t count) {
            if (count != n)
                field.failKey(key, std::to_string(count) + " entries for " + std::to_string(n) +
                                       " positions");
        };
        if (const auto f = field.find("normals")) {
            mesh.normals = rows<glm::vec3>(*f, 3, false);
            sameCount("normals", mesh.normals.size());
        }
        if (const auto f = field.find("uvs")) {
            mesh.uvs = rows<glm::vec2>(*f, 2, false);
            sameCount("uvs", mesh.uvs.size());
        } else {
            for (const auto& p : mesh.positions) mesh.uvs.emplace_back(float(p.x), float(p.y));
        }
        if (const auto f = field.find("colors")) {
            for (std::size_t i = 0; i < f->arraySize(); ++i) {
                const JsonField row = (*f)[i];
                const std::size_t size = row.arraySize();
                if (size != 3 && size != 4) row.fail("expected 3 or 4 numbers (r, g, b[, a])");
                glm::vec4 c(1.0f);
                for (std::size_t k = 0; k < size; ++k) {
                    c[int(k)] = float(row[k].nonNegative());
                    if (k == 3 && c.a > 1.0f) row[k].fail("alpha must lie in [0, 1]");
                }
                mesh.colors.push_back(c);
            }
            sameCount("colors", mesh.colors.size());
        }
        return mesh;
    }

    std::string file_;
    std::filesystem::path base_;
    int width_, height_;
    Scene scene_;
};

} // namespace

Scene parseSceneJson(const std::string& text, const std::string& file,
                     const std::filesystem::path& baseDirectory, int width, int height) {
    if (width < 1 || height < 1)
        throw SceneError(file + ": framebuffer size " + std::to_string(width) + "x" +
                         std::to_string(height) + " must be at least 1x1");
    const detail::Json json = detail::parseJsonText(text, file);
    return SceneParser(file, baseDirectory, width, height).parse(json);
}

Scene loadSceneJson(const std::filesystem::path& file, int width, int height) {
    const std::string name = file.string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) throw SceneError(name + ": no such file");
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in && !in.eof()) throw SceneError(name + ": cannot be read");
    return parseSceneJson(text.str(), name, file.parent_path(), width, height);
}

} // namespace weave::scene
