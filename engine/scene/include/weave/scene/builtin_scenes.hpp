// Built-in scenes: the classic aliasing cases (DESIGN.md section 5), made for a framebuffer size
// so that pixel-scale features hold at any resolution.
//
//  zoneplate        pixel camera; one quad over the whole frame with the zone plate centred on
//                   the frame, R = max(W,H)/2: the local frequency r/R crosses Nyquist (0.5
//                   cycles/pixel) at r = R/2 and reaches 1 cycle/pixel at the midpoints of the
//                   longer side's edges (about 1.41 in the corners of a square frame).
//  checker-horizon  perspective camera 1 unit above a 2e4 x 2e4 checkerboard plane (unit squares,
//                   turned 20 degrees about y) pitched 12 degrees down, fov 50: the squares
//                   shrink to far below a pixel towards the horizon (moire).
//  fence            the same camera and (dimmer) plane with posts and wires in front of it at view
//                   depth 1: vertical posts and families of parallel wires at 0, 3, 15, 30, 45,
//                   60, 75, -10, -45 and -80 degrees on screen, each 0.11, 0.15, 0.2, 0.25 or
//                   0.29 pixels wide as projected at this resolution (flat strips facing the
//                   camera at constant depth, so the width is the same along them; the margin
//                   keeps float-rounded vertices within 0.1-0.3 px).
//  depth-of-field   fence through a thin lens focused on the fence (aperture 0.04, focus
//                   distance 1): the posts and wires sharp, the ground blurring with distance
//                   to a circle of 0.043 H at the horizon (depth of field, a lens dimension).
//  triangles        pixel camera; flat triangles at distinct z (smaller nearer): three large
//                   overlapping ones, a fan of 24 wedges with edges every 7.5 degrees, a nearly
//                   horizontal edge (slope 1/64), long slivers 0.1-0.5 px wide and a grid of
//                   sub-pixel triangles (0.2-0.9 px), each group its own flat colour.
//  wheel            pixel camera; the spinning wheel of the paper's Figure 4 (wheel.hpp,
//                   builtinWheel): 16 spokes of duty 0.5 between 0.15 and 0.45 min(W, H) around
//                   the frame's centre, 0.04 turns over the shutter [0, 1] (motion blur).
//  soft-shadows     perspective camera; a ground plane with a post, boxes and a floating slab
//                   under an area light (light.hpp, softShadowsScene): soft shadows.
//  marschner-lobb   volumes (volume_scenes.hpp): the Marschner-Lobb signal and the CT walnut,
//  walnut           rendered by texture-based slicing (--planes, --framebuffer).
#pragma once

#include <string>
#include <vector>

#include "weave/scene/scene.hpp"

namespace weave::scene {

// The names, sorted.
std::vector<std::string> builtinSceneNames();
bool isBuiltinScene(const std::string& name);

// The scene `name` for a width x height framebuffer (each >= 1). Throws SceneError for an
// unknown name (listing the known ones) or a bad size.
Scene makeBuiltinScene(const std::string& name, int width, int height);

// The camera shared by checker-horizon and fence (eye (0, 1, 0), looking along -z pitched 12
// degrees down, fov 50, near 0.05, far 1.5e4).
Camera horizonCamera();
// The fence's target projected widths, in pixels, one per strip in object order after the plane.
std::vector<double> fenceStripWidths();

} // namespace weave::scene
