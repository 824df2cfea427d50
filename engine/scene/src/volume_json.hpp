// The scene JSON's volume object (private to weave_scene):
//   {"type": "volume", "name": "...",
//    "source": "marschner-lobb" | {"file": "f.raw", "dims": [x, y, z], "type": "uint8"|"uint16",
//                                  "spacing": [sx, sy, sz]},
//    "resolution": n,            (marschner-lobb only: the n^3 grid; default 64)
//    "center": [x, y, z],        (world centre of the box; default the origin)
//    "transfer": {"points": [{"value": v, "color": [r, g, b], "opacity": a}, ...],
//                 "unit_length": L}}
// Marschner-Lobb fills the box [-1, 1]^3 + center; a raw file the box of dims * spacing world
// units (default spacing 1) around center. The file is relative to the scene file's folder and
// is read now: a size that does not match dims and type is an error naming the source.
#pragma once

#include <filesystem>

#include "json_reader.hpp"
#include "weave/volume/volume.hpp"

namespace weave::scene::detail {

volume::Volume parseVolumeObject(const JsonField& field, const std::filesystem::path& base);
volume::TransferFunction parseTransferFunction(const JsonField& field);

} // namespace weave::scene::detail
