// The built-in volume scenes (paper section 3.3, Figures 5 and 6), perspective camera, black
// background, no meshes:
//  marschner-lobb  the Marschner-Lobb signal (volume/marschner_lobb.hpp) sampled on the
//                  classic 41^3 grid over [-1, 1]^3 (z up), seen from 4.4 units at 20 degrees
//                  elevation; the transfer function is a thin orange shell around the
//                  iso-value 0.5 (opacity 0.7 per 0.1 units), thin against the slice spacing
//                  of 20-128 planes, so that depth aliasing shows as rings.
//  walnut          the CT walnut of ../shared/data/volume/walnut (128 x 96 x 114 uint16,
//                  spacing 1/64: a 2 x 1.5 x 1.78 box), shell and kernel made visible.
// walnut reads volume::sharedDataDir(); a missing file is a SceneError naming it.
#pragma once

#include "weave/scene/scene.hpp"

namespace weave::scene {

Scene marschnerLobbScene();
Scene walnutScene();

} // namespace weave::scene
