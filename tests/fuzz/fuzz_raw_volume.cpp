// Raw volume files as a scene's {"source": {"file", "dims", "type"}} loads them
// (loadRawVolume). Byte 0 picks the voxel type, bytes 1 and 2 the x and y dims (1 to 8); z
// is what the rest of the input holds (so most inputs have the right size), and the rest is
// the file. Bad input must be a VolumeError; a grid that loads must be valid: every value
// finite and in [0, 1] (validateGrid), as the renderer and the reference assume.
#include "fuzz_target.hpp"
#include "weave/volume/raw_volume.hpp"
#include "weave/volume/voxel_grid.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace weave::volume;
    if (size < 3) return 0;
    const std::vector<VoxelType>& types = allVoxelTypes();
    const VoxelType type = types[data[0] % types.size()];
    const int x = data[1] % 8 + 1, y = data[2] % 8 + 1;
    const std::string_view file = weave::fuzz::asText(data + 3, size - 3);
    const int z = int(file.size() / (std::size_t(x * y) * std::size_t(bytesPerVoxel(type))));
    const auto path = weave::fuzz::writeScratchFile("fuzz.raw", file);
    VoxelGrid grid;
    try {
        grid = loadRawVolume(path, glm::ivec3(x, y, z), type);
    } catch (const VolumeError&) {
        return 0;
    }
    try {
        validateGrid(grid, "loaded grid");
    } catch (const VolumeError& e) {
        weave::fuzz::invariantBroken(e.what());
    }
    return 0;
}
