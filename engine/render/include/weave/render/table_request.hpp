// What a caller asks a frame to sample with, and the one place that turns the words a user
// gives (a shipped table name, a table file, `random`) into it (DESIGN.md section 7: "TABLE
// is a shipped table name or a file, everywhere a table is taken; one place in the code
// resolves it"). render, plan, bench, compare and the demo all call requestTable; a request
// then carries the loaded table itself, so nothing downstream looks a table up by name again.
#pragma once

#include <optional>
#include <string>

#include "weave/samplepatterns/table.hpp"

namespace weave::render {

// The sub-pixel precision a table must have to be rendered from a name or a file (the
// validator, sp::validate, accepts 0 to InterleavedTable::kMaxSubPixelBits). Vulkan drivers
// report 4 bits and lavapipe snaps vertices to 8 (the mask backend tests samples on that
// vertex grid, so a finer lattice is out of its reach); 2 is the coarsest the study compares.
inline constexpr int kMinRenderSubPixelBits = 2;
inline constexpr int kMaxRenderSubPixelBits = 8;

struct TableRequest {
    enum class Kind {
        Default, // the shipped table that fits the scene and spp (renderer.hpp, defaultTableFor)
        Random,  // the random scheme: a hashed pattern per pixel (mask only), no table
        Table,   // `table`
    };
    Kind kind = Kind::Default;
    std::optional<sp::InterleavedTable> table; // set exactly when kind == Table
    // What was asked for, for messages: the name or the path as given ("" for the default,
    // "random").
    std::string source;

    static TableRequest random();
    // A table already in hand (a generated one, or one a caller loaded); `source` names it in
    // messages (default: the table's name).
    static TableRequest of(sp::InterleavedTable table, std::string source = {});

    bool isDefault() const { return kind == Kind::Default; }
    bool isRandom() const { return kind == Kind::Random; }
    bool hasTable() const { return kind == Kind::Table; }
};

// "" -> Default; "random" -> Random; a generator spec (METHOD:WxH:SPP[:OPT=VALUE...],
// table_spec.hpp: text with a ':' and no '/', not ending in ".json") -> the table it generates;
// anything else a shipped table name or a table file, as sp::loadTable reads them: text with a '/'
// or ending in ".json" is a path and is read from that file whatever name the table inside carries
// (a file named like a shipped table is still the file's table); a bare word is a shipped name
// first, else a file by that name. Throws sp::TableError with one line naming the file (or name, or
// spec) and the culprit: a file that is not a table, a field out of range, a position off the
// lattice, and a subPixelBits outside [kMinRenderSubPixelBits, kMaxRenderSubPixelBits].
TableRequest requestTable(const std::string& nameOrPath);

// The same check on a table in hand (requestTable applies it); `where` starts the message.
void checkRenderable(const sp::InterleavedTable& table, const std::string& where);

} // namespace weave::render
