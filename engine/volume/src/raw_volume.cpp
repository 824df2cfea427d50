#include "weave/volume/raw_volume.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

namespace weave::volume {

namespace {

struct VoxelTypeInfo {
    VoxelType type;
    const char* name;
    int bytes;
};

constexpr VoxelTypeInfo kVoxelTypes[] = {
    {VoxelType::Uint8, "uint8", 1},     {VoxelType::Int8, "int8", 1},
    {VoxelType::Uint16, "uint16", 2},   {VoxelType::Int16, "int16", 2},
    {VoxelType::Float32, "float32", 4},
};

const VoxelTypeInfo& infoOf(VoxelType type) {
    for (const VoxelTypeInfo& info : kVoxelTypes)
        if (info.type == type) return info;
    throw VolumeError("unknown voxel type");
}

// Voxel i of the file as a number, little endian whatever the host is.
double voxelValue(const std::vector<unsigned char>& bytes, std::size_t i, VoxelType type) {
    switch (type) {
    case VoxelType::Uint8:
        return bytes[i];
    case VoxelType::Int8:
        return static_cast<std::int8_t>(bytes[i]);
    case VoxelType::Uint16:
    case VoxelType::Int16: {
        const auto u = static_cast<std::uint16_t>(bytes[2 * i] | (bytes[2 * i + 1] << 8));
        return type == VoxelType::Uint16 ? double(u) : double(static_cast<std::int16_t>(u));
    }
    case VoxelType::Float32: {
        std::uint32_t u = 0;
        for (int b = 3; b >= 0; --b) u = (u << 8) | bytes[4 * i + std::size_t(b)];
        return double(std::bit_cast<float>(u));
    }
    }
    return 0.0;
}

std::string voxelName(const VoxelGrid& grid, std::size_t i) {
    const std::size_t x = i % std::size_t(grid.dims.x);
    const std::size_t y = i / std::size_t(grid.dims.x) % std::size_t(grid.dims.y);
    const std::size_t z = i / (std::size_t(grid.dims.x) * std::size_t(grid.dims.y));
    return "voxel (" + std::to_string(x) + ", " + std::to_string(y) + ", " + std::to_string(z) +
           ")";
}

std::string number(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

} // namespace

std::string toString(VoxelType type) {
    return infoOf(type).name;
}

VoxelType parseVoxelType(const std::string& name) {
    for (const VoxelTypeInfo& info : kVoxelTypes)
        if (name == info.name) return info.type;
    throw VolumeError("unknown voxel type \"" + name +
                      "\" (known: uint8, int8, uint16, int16, float32)");
}

int bytesPerVoxel(VoxelType type) {
    return infoOf(type).bytes;
}

const std::vector<VoxelType>& allVoxelTypes() {
    static const std::vector<VoxelType> types = [] {
        std::vector<VoxelType> all;
        for (const VoxelTypeInfo& info : kVoxelTypes) all.push_back(info.type);
        return all;
    }();
    return types;
}

VoxelGrid loadRawVolume(const std::filesystem::path& file, glm::ivec3 dims, VoxelType type,
                        const std::optional<VoxelWindow>& window) {
    const std::string name = file.string();
    VoxelGrid grid;
    grid.dims = dims;
    checkGridDims(dims, name);
    if (window &&
        !(std::isfinite(window->lo) && std::isfinite(window->hi) && window->lo < window->hi))
        throw VolumeError(name + ": window [" + number(window->lo) + ", " + number(window->hi) +
                          "] must be two finite numbers, the first below the second");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) throw VolumeError(name + ": no such file");
    const std::uintmax_t size = std::filesystem::file_size(file, ec);
    const std::uintmax_t expected =
        std::uintmax_t(grid.voxelCount()) * std::uintmax_t(bytesPerVoxel(type));
    if (ec || size != expected)
        throw VolumeError(name + ": dims " + std::to_string(dims.x) + "x" + std::to_string(dims.y) +
                          "x" + std::to_string(dims.z) + " of " + toString(type) + " need " +
                          std::to_string(expected) + " bytes, the file has " +
                          (ec ? std::string("an unknown size") : std::to_string(size)));
    std::vector<unsigned char> bytes(static_cast<std::size_t>(expected));
    std::ifstream in(file, std::ios::binary);
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!in) throw VolumeError(name + ": cannot be read");

    grid.values.resize(grid.voxelCount());
    if (type == VoxelType::Uint8 && !window) { // the original rule, bit for bit
        std::transform(bytes.begin(), bytes.end(), grid.values.begin(),
                       [](unsigned char b) { return float(b) / 255.0f; });
        return grid;
    }
    const std::size_t count = grid.voxelCount();
    double lowest = voxelValue(bytes, 0, type), highest = lowest;
    for (std::size_t i = 0; i < count; ++i) {
        const double v = voxelValue(bytes, i, type);
        if (!std::isfinite(v))
            throw VolumeError(name + ": " + voxelName(grid, i) + " is " + number(v) +
                              " (float32 voxels must be finite)");
        lowest = std::min(lowest, v);
        highest = std::max(highest, v);
    }
    if (type == VoxelType::Uint16 && !window) { // the original rule, bit for bit
        const auto maximum = static_cast<std::uint16_t>(highest);
        const float scale = maximum > 0 ? 1.0f / float(maximum) : 0.0f;
        for (std::size_t i = 0; i < count; ++i)
            grid.values[i] = std::min(
                1.0f, float(static_cast<std::uint16_t>(voxelValue(bytes, i, type))) * scale);
        return grid;
    }
    const double lo = window ? window->lo : lowest;
    const double hi = window ? window->hi : highest;
    // (v - lo) / (hi - lo) overflows for float32 extremes; halve both first.
    const double range = hi / 2 - lo / 2;
    for (std::size_t i = 0; i < count; ++i)
        grid.values[i] =
            range > 0
                ? float(std::clamp((voxelValue(bytes, i, type) / 2 - lo / 2) / range, 0.0, 1.0))
                : 0.0f;
    return grid;
}

std::filesystem::path sharedDataDir() {
    if (const char* dir = std::getenv("WEAVE_SHARED_DATA_DIR"); dir && *dir) return dir;
    return WEAVE_DEFAULT_SHARED_DATA_DIR;
}

} // namespace weave::volume
