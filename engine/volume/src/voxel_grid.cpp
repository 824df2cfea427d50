#include "weave/volume/voxel_grid.hpp"

#include <algorithm>
#include <cmath>

namespace weave::volume {

void checkGridDims(glm::ivec3 dims, const std::string& what) {
    const std::string text = what + ": dims " + std::to_string(dims.x) + "x" +
                             std::to_string(dims.y) + "x" + std::to_string(dims.z);
    for (int axis = 0; axis < 3; ++axis)
        if (dims[axis] < 1 || dims[axis] > kMaxVolumeSide)
            throw VolumeError(text + " must lie in [1, " + std::to_string(kMaxVolumeSide) +
                              "] per side");
    const std::size_t voxels = std::size_t(dims.x) * std::size_t(dims.y) * std::size_t(dims.z);
    if (voxels > kMaxVolumeVoxels)
        throw VolumeError(text + " are " + std::to_string(voxels) + " voxels, more than the " +
                          std::to_string(kMaxVolumeVoxels) + " (1 GiB of floats) weave takes");
}

void validateGrid(const VoxelGrid& grid, const std::string& what) {
    checkGridDims(grid.dims, what);
    if (grid.values.size() != grid.voxelCount())
        throw VolumeError(what + ": " + std::to_string(grid.values.size()) + " values for " +
                          std::to_string(grid.voxelCount()) + " voxels");
    for (const float v : grid.values)
        if (!(v >= 0.0f && v <= 1.0f))
            throw VolumeError(what + ": a voxel value " + std::to_string(v) +
                              " is not a finite number in [0, 1]");
}

double sampleTrilinear(const VoxelGrid& grid, const glm::dvec3& uvw) {
    // Texel space: voxel centres at integers after the half-texel shift.
    int i0[3], i1[3];
    double f[3];
    for (int a = 0; a < 3; ++a) {
        const int n = grid.dims[a];
        const double x = std::clamp(uvw[a], 0.0, 1.0) * n - 0.5;
        const double lo = std::floor(x);
        f[a] = x - lo;
        i0[a] = std::clamp(int(lo), 0, n - 1);
        i1[a] = std::clamp(int(lo) + 1, 0, n - 1);
    }
    const auto lerp = [](double a, double b, double t) { return a + (b - a) * t; };
    const auto row = [&](int j, int k) {
        return lerp(grid.at(i0[0], j, k), grid.at(i1[0], j, k), f[0]);
    };
    const double c0 = lerp(row(i0[1], i0[2]), row(i1[1], i0[2]), f[1]);
    const double c1 = lerp(row(i0[1], i1[2]), row(i1[1], i1[2]), f[1]);
    return lerp(c0, c1, f[2]);
}

} // namespace weave::volume
