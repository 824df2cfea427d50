// Per-frame variation of the samples (DESIGN.md section 6, "over frames"): what changes from
// one frame to the next so that a temporal history converges to more than one frame's worth
// of samples. Every variation is a table (or a seed) per frame, so any backend that takes a
// table renders it unchanged:
//   static    the same samples every frame (nothing to gain from a history on a still scene)
//   offset    the table's cell index offset per frame, pixel (x, y) sampling the patterns of
//             cell ((x + dx) mod Tw, (y + dy) mod Th): the proposed hardware's one adder on
//             the cell index; (dx, dy) runs through every cell of the tile (cellOffsetOf)
//   sequence  a per-frame sequence of tables: the table's generator rerun with seed + f
//   taa8      today's temporal anti-aliasing: one pattern everywhere (a 1x1 table), the whole
//   taa16     pattern jittered per frame along Halton (2, 3) with 8 or 16 phases, on the
//             table's sub-pixel lattice (4 bits for the shipped tables)
//   reseed    the random scheme with a new seed per frame (seed + f)
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "weave/samplepatterns/table.hpp"

namespace weave::temporal {

enum class Variation { Static, Offset, Sequence, Taa8, Taa16, Reseed };
// "static", "offset", "sequence", "taa8", "taa16", "reseed"; parse throws TemporalError
// listing them.
std::string toString(Variation variation);
Variation parseVariation(const std::string& name);

// Whether `variation` applies to a table of tile tw x th (random: isRandom, no table), and if
// not, why (empty when it does): offset needs a tile larger than 1x1, taa a 1x1 table, reseed
// the random scheme, sequence a table with a generator record (not a fixed one).
std::string variationProblem(Variation variation, const sp::InterleavedTable* table);

// The cell offset of frame f (0-based) over a tw x th tile: a permutation of the tile's cells
// repeating every tw th frames, (0, 0) first, each next offset moving in both axes where the
// tile allows (bit-reversed along each axis when its size is a power of two).
std::array<int, 2> cellOffsetOf(std::uint64_t frame, int tileWidth, int tileHeight);

// The table whose pixel (x, y) samples exactly what `table`'s pixel (x + dx, y + dy) does,
// moved by (-dx, -dy): each sample goes to cell (c - d) mod T at the same place inside its
// cell. Offsets are taken mod the tile. Named "<name>+o<dx>.<dy>".
sp::InterleavedTable offsetTable(const sp::InterleavedTable& table, int dx, int dy);

// The Halton (2, 3) jitter of frame f with `phases` phases: (h2(i), h3(i)) - 0.5 for
// i = 1 + f mod phases, in pixels, in [-0.5, 0.5)^2.
std::array<double, 2> haltonJitter(std::uint64_t frame, int phases);

// A 1x1 table with every sample moved by haltonJitter(frame, phases), rounded to the table's
// lattice and wrapped into the pixel. TemporalError for a tile other than 1x1. Named
// "<name>+j<i>of<phases>".
sp::InterleavedTable jitteredTable(const sp::InterleavedTable& table, std::uint64_t frame,
                                   int phases);

// The table's generator rerun with its seed + frame (frame 0: the table itself). TemporalError
// for a table without a generator record to rerun.
sp::InterleavedTable sequenceTable(const sp::InterleavedTable& table, std::uint64_t frame);

// The table of frame f under `variation` (static and reseed: the table itself).
sp::InterleavedTable tableOfFrame(const sp::InterleavedTable& table, Variation variation,
                                  std::uint64_t frame);

} // namespace weave::temporal
