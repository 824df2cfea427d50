// Pieces of the scene JSON format shared by scene_json.cpp (private to weave_scene).
#pragma once

#include "json_reader.hpp"
#include "weave/scene/scene.hpp"

namespace weave::scene::detail {

// The object's "transform" or "matrix" (identity when neither); fails for both, a bad shape,
// a non-affine matrix, zero scale or a singular or non-finite result.
glm::dmat4 parseObjectTransform(const JsonField& object);

// A "material" object; width x height give the zone plate's defaults.
Material parseMaterial(const JsonField& field, int width, int height);

// The "camera" object. fitNearFar is set when a perspective camera leaves near/far to fitNearFar.
Camera parseCamera(const JsonField& field, bool& fitNearFar);

// "shutter": [open, close], finite, close >= open (equal: a static image at that time).
Shutter parseShutter(const JsonField& field);

// An object's "motion": {"center": [x, y, z], "axis": [x, y, z], "turns": w, "velocity":
// [x, y, z]}, every key optional (centre 0, axis +z, no turn, no translation); turns are full
// turns and velocity world units per unit of scene time.
ObjectMotion parseMotion(const JsonField& field);

// A "wheel" object's shape (scene.hpp WheelShape): center, radius_in (default 0), radius_out,
// spokes, duty, turns_per_shutter, color; each checked with the field named.
WheelShape parseWheel(const JsonField& field);

// near/far bracketing `bounds` as seen from camera.eye (far: 1.01 x the farthest corner; near:
// 0.9 x the closest point, at least far / 1e4).
void fitNearFar(Camera& camera, const Bounds& bounds);

} // namespace weave::scene::detail
