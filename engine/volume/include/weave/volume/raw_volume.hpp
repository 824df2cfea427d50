// Raw volume files: no header, voxels x fastest, then y, then z, little endian. Voxel types
// and how their values become [0, 1] (the grid's range):
//   uint8   v / 255
//   uint16  v / (the file's maximum): CT scans such as the walnut use a fraction of the
//           16-bit range (the shared data README's rule); an all-zero file stays 0
//   int8, int16 (two's complement; a CT head in Hounsfield units is int16) and float32:
//           signed values have no natural zero, so the file's own range maps linearly,
//           (v - min) / (max - min): its minimum is 0, its maximum 1; a constant file is 0.
//           A float32 NaN or infinity is an error naming the voxel.
// A window [lo, hi] (a scene's "window") replaces that rule for every type: (v - lo) / (hi - lo)
// clamped to [0, 1], e.g. [-1000, 2000] Hounsfield units from air to bone.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "weave/volume/voxel_grid.hpp"

namespace weave::volume {

enum class VoxelType { Uint8, Int8, Uint16, Int16, Float32 };
// "uint8", "int8", "uint16", "int16", "float32"; parse throws VolumeError naming the
// accepted ones.
std::string toString(VoxelType type);
VoxelType parseVoxelType(const std::string& name);
int bytesPerVoxel(VoxelType type);
const std::vector<VoxelType>& allVoxelTypes();

// Values lo and hi map to 0 and 1 (lo < hi, both finite).
struct VoxelWindow {
    double lo = 0.0;
    double hi = 1.0;
};

// Throws VolumeError "file: ..." for a missing or unreadable file, dims outside
// [1, kMaxVolumeSide], a file size other than dims.x dims.y dims.z bytesPerVoxel, a bad
// window, and a non-finite float32 voxel.
VoxelGrid loadRawVolume(const std::filesystem::path& file, glm::ivec3 dims, VoxelType type,
                        const std::optional<VoxelWindow>& window = std::nullopt);

// The folder of weave's shared real assets: $WEAVE_SHARED_DATA_DIR when set, else the one
// the build was configured with (../shared/data next to the source tree).
std::filesystem::path sharedDataDir();

} // namespace weave::volume
