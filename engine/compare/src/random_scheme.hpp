// The random scheme where it cannot hash a pattern per pixel (sweep.hpp): why it is skipped
// on volume, lens and lit scenes, and the fresh jittered xyt tables it renders on moving ones.
#pragma once

#include <filesystem>
#include <string>

#include "weave/compare/sweep.hpp"
#include "weave/samplepatterns/table.hpp"

namespace weave::compare {

// Why random is skipped on a scene of `kind` ("" where it renders: flat and moving).
const char* randomSkipReason(SceneKind kind);

// `random` on a moving scene (sweep.hpp): a fresh table per seed, kRandomMotionTile^2 pixels
// of independent jittered xyt patterns, written under outDir/tables (atomically: jobs of other
// backends write the same table) so that the row can be rerun; returns it, and its name in
// `name`.
inline constexpr int kRandomMotionTile = 8;
sp::InterleavedTable randomMotionTable(int spp, int seed, const std::filesystem::path& outDir,
                                       std::string& name);

} // namespace weave::compare
