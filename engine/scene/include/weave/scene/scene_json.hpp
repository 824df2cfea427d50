// The scene file format (DESIGN.md section 7, "Scene (JSON)"). Every key is checked: unknown
// keys, wrong shapes, non-finite or absurd numbers are one-line SceneErrors naming the file and
// the JSON path ("scene.json: objects[2].material.color: expected 3 numbers").
//
// {
//   "description": "free text",                                        optional
//   "camera": {"type": "pixel", "depth_range": [near_z, far_z]}        depth_range optional;
//                                  no camera: a perspective one framing the scene's bounds, a
//                                  volume's box included, as for a glTF file (fitCamera)
//           | {"type": "perspective", "eye": [x,y,z], "target": [x,y,z],
//              "up": [0,1,0], "fov": 45 (vertical degrees, in (0,180)),
//              "near": n, "far": f            (default: fitted to the scene's bounds, volume
//              included), "aperture": 0 (lens diameter, world units), "focus_distance": |target -
//              eye|},
//   "background": [r, g, b],                                            linear, default black
//   "objects": [ at least one of
//     {"type": "mesh", "positions": [[x,y,z], ...], "indices": [[i,j,k], ...] (default:
//      consecutive triples), "normals": [[x,y,z], ...], "uvs": [[u,v], ...] (default: (x, y)),
//      "colors": [[r,g,b] or [r,g,b,a], ...], "material": {...} (default with colors:
//      vertex_color)},
//     {"type": "quad", "min": [x,y], "max": [x,y], "z": 0, "material": {...}},   xy rectangle
//     {"type": "plane", "center": [x,y,z], "size": [sx, sz], "divisions": 1, "material": ...},
//                                                   horizontal (normal +y), uv = (x, z)
//     {"type": "gltf", "file": "relative/to/this/file.gltf"}               materials from the file
//   ]   each object may also have "name" and either "transform" or "matrix":
//       "transform": {"translate": [x,y,z], "rotate_deg": [rx,ry,rz] (about x, then y, then z)
//                     or {"axis": [x,y,z], "angle": degrees}, "scale": s or [sx,sy,sz]},
//                     composed as translate * rotate * scale;
//       "matrix": 16 numbers, column-major as in glTF, affine (last row 0 0 0 1).
// }
// Materials: {"type": "flat", "color": [r,g,b]}
//            {"type": "vertex_color", "color": [1,1,1] (factor)}
//            {"type": "checker", "colors": [[r,g,b], [r,g,b]] (default black, white),
//             "scale": 1 (side of a square, uv units)}
//            {"type": "zoneplate", "center": [x,y] (default framebuffer centre), "radius": R
//             (default max(W,H)/2: 1 cycle/pixel at the edge midpoints of the longer side),
//             "colors": [dark, bright] (default black, white)}
#pragma once

#include <filesystem>
#include <string>

#include "weave/scene/scene.hpp"

namespace weave::scene {

// Parses scene JSON text. `file` names the source in messages; relative glTF paths are resolved
// against `baseDirectory`. width x height (>= 1) is the framebuffer, for size-dependent defaults.
Scene parseSceneJson(const std::string& text, const std::string& file,
                     const std::filesystem::path& baseDirectory, int width, int height);

// Reads and parses a scene file; a missing or unreadable file is a SceneError naming it.
Scene loadSceneJson(const std::filesystem::path& file, int width, int height);

} // namespace weave::scene
