#include "weave/volume/raw_volume.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <vector>

namespace weave::volume {

std::string toString(VoxelType type) { return type == VoxelType::Uint8 ? "uint8" : "uint16"; }

VoxelType parseVoxelType(const std::string& name) {
    if (name == "uint8") return VoxelType::Uint8;
    if (name == "uint16") return VoxelType::Uint16;
    throw VolumeError("unknown voxel type \"" + name + "\" (known: uint8, uint16)");
}

int bytesPerVoxel(VoxelType type) { return type == VoxelType::Uint8 ? 1 : 2; }

VoxelGrid loadRawVolume(const std::filesystem::path& file, glm::ivec3 dims, VoxelType type) {
    const std::string name = file.string();
    VoxelGrid grid;
    grid.dims = dims;
    for (int axis = 0; axis < 3; ++axis)
        if (dims[axis] < 1 || dims[axis] > kMaxVolumeSide)
            throw VolumeError(name + ": dims " + std::to_string(dims.x) + "x" + std::to_string(dims.y) +
                              "x" + std::to_string(dims.z) + " must lie in [1, " +
                              std::to_string(kMaxVolumeSide) + "] per side");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) throw VolumeError(name + ": no such file");
    const std::uintmax_t size = std::filesystem::file_size(file, ec);
    const std::uintmax_t expected = std::uintmax_t(grid.voxelCount()) * std::uintmax_t(bytesPerVoxel(type));
    if (ec || size != expected)
        throw VolumeError(name + ": dims " + std::to_string(dims.x) + "x" + std::to_string(dims.y) + "x" +
                          std::to_string(dims.z) + " of " + toString(type) + " need " +
                          std::to_string(expected) + " bytes, the file has " +
                          (ec ? std::string("an unknown size") : std::to_string(size)));
    std::vector<unsigned char> bytes(static_cast<std::size_t>(expected));
    std::ifstream in(file, std::ios::binary);
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!in) throw VolumeError(name + ": cannot be read");

    grid.values.resize(grid.voxelCount());
    if (type == VoxelType::Uint8) {
        std::transform(bytes.begin(), bytes.end(), grid.values.begin(),
                       [](unsigned char b) { return float(b) / 255.0f; });
        return grid;
    }
    std::vector<std::uint16_t> raw(grid.voxelCount());
    for (std::size_t i = 0; i < raw.size(); ++i) // little endian, whatever the host is
        raw[i] = std::uint16_t(bytes[2 * i] | (bytes[2 * i + 1] << 8));
    const std::uint16_t maximum = *std::max_element(raw.begin(), raw.end());
    const float scale = maximum > 0 ? 1.0f / float(maximum) : 0.0f;
    std::transform(raw.begin(), raw.end(), grid.values.begin(),
                   [scale](std::uint16_t v) { return std::min(1.0f, float(v) * scale); });
    return grid;
}

std::filesystem::path sharedDataDir() {
    if (const char* dir = std::getenv("WEAVE_SHARED_DATA_DIR"); dir && *dir) return dir;
    return WEAVE_DEFAULT_SHARED_DATA_DIR;
}

} // namespace weave::volume
