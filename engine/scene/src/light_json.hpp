// The scene JSON's area light object (private to weave_scene; the format is in light.hpp).
#pragma once

#include "json_reader.hpp"
#include "weave/scene/light.hpp"

namespace weave::scene::detail {

// Reads and checks every field, failing with the field named (e.g. "objects[3].edge_v:
// parallel to edge_u (a degenerate light)").
AreaLight parseAreaLight(const JsonField& field);

} // namespace weave::scene::detail
