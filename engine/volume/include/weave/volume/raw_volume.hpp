// Raw volume files: no header, voxels x fastest, then y, then z; 8-bit or 16-bit little
// endian unsigned integers. Values become [0, 1]: uint8 divided by 255; uint16 divided by the
// file's maximum (the shared data README's rule: CT scans such as the walnut use a fraction of
// the 16-bit range), an all-zero uint16 file stays 0.
#pragma once

#include <filesystem>
#include <string>

#include "weave/volume/voxel_grid.hpp"

namespace weave::volume {

enum class VoxelType { Uint8, Uint16 };
// "uint8" / "uint16"; parse throws VolumeError naming the accepted ones.
std::string toString(VoxelType type);
VoxelType parseVoxelType(const std::string& name);
int bytesPerVoxel(VoxelType type);

// Throws VolumeError "file: ..." for a missing or unreadable file, dims outside
// [1, kMaxVolumeSide] and a file size other than dims.x dims.y dims.z bytesPerVoxel.
VoxelGrid loadRawVolume(const std::filesystem::path& file, glm::ivec3 dims, VoxelType type);

// The folder of weave's shared real assets: $WEAVE_SHARED_DATA_DIR when set, else the one
// the build was configured with (../shared/data next to the source tree).
std::filesystem::path sharedDataDir();

} // namespace weave::volume
