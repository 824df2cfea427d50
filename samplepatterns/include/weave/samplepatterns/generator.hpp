// Generators of interleaved tables: N = spp * Tw * Th samples over a Tw x Th tile, on the
// 1/K sub-pixel lattice, with optional extra dimensions (DESIGN.md section 1).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "weave/samplepatterns/table.hpp"

namespace weave::sp {

enum class Method {
    BlueNoise, // toroidal relaxation over the whole tile (seamless when tiled)
    Jitter,    // one jittered sample per stratum of an a x b grid per pixel, a * b = spp
    Halton,    // Halton bases 2, 3 over the whole tile; extra dimensions on 5, 7, 11, 13...
    Random,    // white noise over the tile
    Regular,   // sqrt(spp) x sqrt(spp) stratum centres in every pixel (spp must be square)
};

// "bluenoise", "jitter", "halton", "random", "regular"; anything else throws TableError
// "unknown method 'x' (expected bluenoise, jitter, halton, random, regular)".
Method parseMethod(const std::string& name);
std::string methodName(Method method);

struct GeneratorOptions {
    int tileWidth = 1; // pixels, [1, InterleavedTable::kMaxTileSize]
    int tileHeight = 1;
    int spp = 1; // samples per pixel, >= 1; N = spp * Tw * Th <= kMaxSamples
    Method method = Method::BlueNoise;
    DimSet dims; // xy always; t, lens, light, slice optional
    std::uint64_t seed = 1;
    // Exactly spp samples in every pixel cell. Jitter and regular are always stratified;
    // random, halton and bluenoise let per-cell counts vary unless this is set.
    bool stratified = false;
    std::optional<int> subPixelBits; // [0, 16]; default defaultSubPixelBits(spp): 4 up to 64 spp
    // The table name to record; empty: "<method>-<Tw>x<Th>-<spp>", plus
    // "-<dims.shortName()>" when there are extra dims ("bluenoise-2x2-4-xyt").
    std::string name;
};

inline constexpr std::size_t kMaxSamples = std::size_t(1) << 20;

// Generates a table that passes validate(): samples ordered by cell (row-major y*Tw + x),
// then by y, then by x inside the cell; extra dimensions in [0,1), stratified per cell
// (and over the whole table when every cell has the same count) and decorrelated from xy
// by random permutations. `generator` records the method, the seed and every parameter
// needed to regenerate the table (see regenerationOptions). Deterministic: the same
// options give the same table, bit for bit, on every run and platform.
//
// Bluenoise relaxes the samples on the tile torus (soft-disk repulsion), then chooses lattice
// points directly by a discrete relaxation when the lattice is coarse (at most
// kDiscreteCandidatesPerSample lattice points per sample: on the default 1/16 lattice, 4 spp
// and more) or snaps them to the nearest free lattice point otherwise (1 and 2 spp). Tiles
// of at most 1024 samples, which tend to crystallise into strong harmonics, then have the
// peaks of their periodogram flattened, trading spacing down to delta 0.78 (0.6 on lattices
// of fewer than 16 points per sample: 32 and 64 spp at 1/16 px) for a flatter tiled
// spectrum. Expect delta >= 0.78 and lowFrequencyEnergy < 0.1 on fine lattices, delta >= 0.6
// (no 4-neighbouring samples) on coarse ones and on larger tiles.
//
// Throws TableError naming the option: tile outside [1, kMaxTileSize], spp < 1, more than
// kMaxSamples samples, subPixelBits outside [0, 16], spp larger than the K^2 lattice points
// of a pixel, regular with a spp that is not a square.
InterleavedTable generateTable(const GeneratorOptions& options);

inline constexpr double kDiscreteCandidatesPerSample = 64.0;

// The options that regenerate `table` (from its generator record and name); throws
// TableError when the record is not one of generateTable's ("fixed" tables, missing or
// malformed parameters).
GeneratorOptions regenerationOptions(const InterleavedTable& table);

} // namespace weave::sp
