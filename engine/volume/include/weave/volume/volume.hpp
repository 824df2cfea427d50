// A volume object: a voxel grid placed in a world box, with its transfer function.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "weave/volume/transfer_function.hpp"
#include "weave/volume/voxel_grid.hpp"

namespace weave::volume {

struct Volume {
    std::string source; // "marschner-lobb" or the raw file, for messages and the plan
    VoxelGrid grid;
    glm::dvec3 boxMin{-1.0}; // world box the grid fills (see voxel_grid.hpp)
    glm::dvec3 boxMax{1.0};
    TransferFunction transfer;

    glm::dvec3 boxSize() const { return boxMax - boxMin; }
    // World point -> texture coordinates ([0, 1]^3 inside the box).
    glm::dvec3 textureCoordinates(const glm::dvec3& world) const {
        return (world - boxMin) / boxSize();
    }
};

// Grid, transfer function, and a finite box of positive size; VolumeError "what: ..." else.
void validateVolume(const Volume& volume, const std::string& what);

} // namespace weave::volume
