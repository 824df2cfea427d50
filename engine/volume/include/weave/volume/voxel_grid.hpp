// Voxel grids and their reconstruction, the one both the GPU slicing and the CPU reference
// use (so that the reference is the exact limit of the slicing).
//
// A grid of dims.x x dims.y x dims.z scalar values in [0, 1], x varying fastest, occupies the
// world box [min, max]. Voxel (i, j, k) is the value at the box point
// min + ((i, j, k) + 0.5) / dims * (max - min), as a 3D texture's texel centres: trilinear
// reconstruction with clamp-to-edge, exactly what a Vulkan sampler with LINEAR filtering and
// CLAMP_TO_EDGE addressing computes (up to the device's filtering precision).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace weave::volume {

// Every bad input (files, sizes, transfer functions) with a one-line message naming the
// culprit, e.g. "walnut.raw: dims 128x96x114 of uint16 need 2801664 bytes, the file has 100".
class VolumeError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The largest grid side weave accepts (the 3D image limit of lavapipe and most GPUs).
inline constexpr int kMaxVolumeSide = 2048;
// The most voxels weave accepts in one grid: 2^28, 1 GiB of float values (and as much again for
// the R32F 3D texture); 2048^3 would be 32 GiB.
inline constexpr std::size_t kMaxVolumeVoxels = std::size_t(1) << 28;

struct VoxelGrid {
    glm::ivec3 dims{0};
    std::vector<float> values; // dims.x * dims.y * dims.z, each in [0, 1]

    std::size_t voxelCount() const {
        return std::size_t(dims.x) * std::size_t(dims.y) * std::size_t(dims.z);
    }
    float at(int i, int j, int k) const {
        return values[(std::size_t(k) * std::size_t(dims.y) + std::size_t(j)) *
                          std::size_t(dims.x) +
                      std::size_t(i)];
    }
};

// Throws VolumeError "what: dims AxBxC ..." unless every side is in [1, kMaxVolumeSide] and
// there are at most kMaxVolumeVoxels voxels in all.
void checkGridDims(glm::ivec3 dims, const std::string& what);

// Throws VolumeError (prefixed with `what`) unless checkGridDims passes and values has one
// finite entry in [0, 1] per voxel.
void validateGrid(const VoxelGrid& grid, const std::string& what);

// Trilinear reconstruction at texture coordinates uvw (the box mapped to [0, 1]^3), clamped
// to the edge voxels; precondition: a valid grid.
double sampleTrilinear(const VoxelGrid& grid, const glm::dvec3& uvw);

} // namespace weave::volume
