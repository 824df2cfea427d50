#include "volume_json.hpp"

#include <optional>

#include "weave/scene/scene.hpp"
#include "weave/volume/marschner_lobb.hpp"
#include "weave/volume/raw_volume.hpp"

namespace weave::scene::detail {

namespace {

glm::ivec3 parseDims(const JsonField& field) {
    if (field.arraySize() != 3) field.fail("expected 3 integers [x, y, z]");
    glm::ivec3 dims;
    for (std::size_t a = 0; a < 3; ++a) dims[int(a)] = field[a].integer(1, volume::kMaxVolumeSide);
    return dims;
}

} // namespace

volume::TransferFunction parseTransferFunction(const JsonField& field) {
    field.requireObject();
    field.allowOnly({"points", "unit_length"});
    volume::TransferFunction tf;
    if (const auto unit = field.find("unit_length")) tf.unitLength = unit->positive();
    const JsonField points = field.at("points");
    for (std::size_t i = 0; i < points.arraySize(); ++i) {
        const JsonField p = points[i];
        p.requireObject();
        p.allowOnly({"value", "color", "opacity"});
        volume::TransferPoint point;
        point.value = p.at("value").number();
        point.color = glm::dvec3(p.at("color").colour());
        point.opacity = p.at("opacity").nonNegative();
        tf.points.push_back(point);
    }
    try {
        volume::validateTransferFunction(tf, "transfer");
    } catch (const volume::VolumeError& e) {
        // e names transfer.points[i].key; report it under this field's path.
        const std::string message = e.what();
        field.fail(message.substr(message.find('.') + 1));
    }
    return tf;
}

volume::Volume parseVolumeObject(const JsonField& field, const std::filesystem::path& base) {
    field.allowOnly({"type", "name", "source", "resolution", "center", "transfer"});
    volume::Volume v;
    const auto center = field.find("center");
    const glm::dvec3 c = center ? center->vec3() : glm::dvec3(0.0);
    const JsonField source = field.at("source");
    try {
        if (source.json().is_string()) {
            const std::string name = source.string();
            if (name != "marschner-lobb")
                source.fail("unknown procedural volume \"" + name +
                            "\" (known: marschner-lobb; or {\"file\": ...})");
            const auto resolution = field.find("resolution");
            v.source = name;
            v.grid = volume::sampleMarschnerLobb(
                resolution ? resolution->integer(1, volume::kMaxVolumeSide) : 64);
            v.boxMin = c - 1.0;
            v.boxMax = c + 1.0;
        } else {
            source.requireObject();
            source.allowOnly({"file", "dims", "type", "spacing", "window"});
            if (const auto resolution = field.find("resolution"))
                resolution->fail("only for the marschner-lobb source (a file has its dims)");
            const JsonField fileField = source.at("file");
            const std::filesystem::path path = base / fileField.string();
            const glm::ivec3 dims = parseDims(source.at("dims"));
            const JsonField typeField = source.at("type");
            volume::VoxelType type;
            try {
                type = volume::parseVoxelType(typeField.string());
            } catch (const volume::VolumeError& e) {
                typeField.fail(e.what());
            }
            glm::dvec3 spacing(1.0);
            if (const auto s = source.find("spacing")) {
                spacing = s->vec3();
                if (!(spacing.x > 0 && spacing.y > 0 && spacing.z > 0)) s->fail("must be > 0");
            }
            std::optional<volume::VoxelWindow> window;
            if (const auto w = source.find("window")) {
                if (w->arraySize() != 2) w->fail("expected 2 numbers [lo, hi]");
                window = volume::VoxelWindow{(*w)[0].number(), (*w)[1].number()};
                if (!(window->lo < window->hi)) w->fail("lo must be below hi");
            }
            try {
                v.grid = volume::loadRawVolume(path, dims, type, window);
            } catch (const volume::VolumeError& e) {
                fileField.fail(e.what());
            }
            v.source = path.string();
            const glm::dvec3 half = glm::dvec3(dims) * spacing * 0.5;
            v.boxMin = c - half;
            v.boxMax = c + half;
        }
    } catch (const volume::VolumeError& e) {
        source.fail(e.what());
    }
    v.transfer = parseTransferFunction(field.at("transfer"));
    return v;
}

} // namespace weave::scene::detail
