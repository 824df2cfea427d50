// The Marschner-Lobb test signal (Marschner & Lobb 1994), the classic volume whose fine
// radial ridges show reconstruction and depth-sampling artifacts:
//   rho(x, y, z) = [1 - sin(pi z / 2) + alpha (1 + rho_r(sqrt(x^2 + y^2)))] / (2 (1 + alpha)),
//   rho_r(r) = cos(2 pi f_M cos(pi r / 2)), f_M = 6, alpha = 0.25, on [-1, 1]^3.
// rho_r takes the radius in the xy plane only; rho lies in [0, 1].
#pragma once

#include "weave/volume/voxel_grid.hpp"

namespace weave::volume {

inline constexpr double kMarschnerLobbFm = 6.0;
inline constexpr double kMarschnerLobbAlpha = 0.25;

double marschnerLobb(double x, double y, double z);

// rho sampled at the voxel centres of an n^3 grid over [-1, 1]^3 (voxel i at
// -1 + (i + 0.5) 2 / n); VolumeError for n outside [1, kMaxVolumeSide].
VoxelGrid sampleMarschnerLobb(int n);

} // namespace weave::volume
