#include "random_scheme.hpp"

#include <unistd.h>

#include "weave/samplepatterns/generator.hpp"
#include "weave/samplepatterns/table_io.hpp"

namespace weave::compare {

namespace {

const char* const kRandomVolumeReason =
    "random needs a per-pixel random slice offset; the slicing pass offsets planes per grid";
const char* const kRandomLensReason =
    "random needs every sample of every pixel to have its own lens point; grids and multipass "
    "share one lens point per grid and mask rasterises once, through the pinhole";
const char* const kRandomLightReason =
    "random needs every sample of every pixel to have its own light point, each a shadow map "
    "of its own; grids and multipass share one light point (one shadow map) per grid and mask "
    "serves xy tables only";

} // namespace

const char* randomSkipReason(SceneKind kind) {
    switch (kind) {
    case SceneKind::Volume:
        return kRandomVolumeReason;
    case SceneKind::Lens:
        return kRandomLensReason;
    case SceneKind::Lit:
        return kRandomLightReason;
    case SceneKind::Flat:
    case SceneKind::Moving:
        break;
    }
    return "";
}

sp::InterleavedTable randomMotionTable(int spp, int seed, const std::filesystem::path& outDir,
                                       std::string& name) {
    sp::GeneratorOptions options;
    options.tileWidth = options.tileHeight = kRandomMotionTile;
    options.spp = spp;
    options.method = sp::Method::Jitter;
    options.dims.t = true;
    options.seed = std::uint64_t(seed);
    name = "random-" + std::to_string(kRandomMotionTile) + "x" + std::to_string(kRandomMotionTile) +
           "-" + std::to_string(spp) + "-xyt";
    options.name = name + "-seed" + std::to_string(seed);
    std::filesystem::create_directories(outDir / "tables");
    const std::filesystem::path file = outDir / "tables" / (options.name + ".json");
    sp::InterleavedTable table = sp::generateTable(options);
    std::filesystem::path temporary = file; // jobs of other backends write the same table
    temporary += ".partial-" + std::to_string(::getpid());
    sp::writeTableFile(table, temporary.string());
    std::filesystem::rename(temporary, file);
    return table;
}

} // namespace weave::compare
