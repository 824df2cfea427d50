// Reading and writing interleaved tables as JSON (DESIGN.md section 7, "Table"):
// {"format": "weave-table", "version": 1, "name", "tile": [Tw, Th], "subPixelBits",
//  "dims": ["x", "y", ...], "samples": [{"pos": [x, y], "t", "lens", "light", "slice"}],
//  "generator": {"method", "seed", "parameters"}}
// Every reader validates fully and throws TableError naming the file and the field;
// nothing is silently fixed up or ignored (unknown keys are errors).
#pragma once

#include <string>
#include <vector>

#include "weave/samplepatterns/table.hpp"

namespace weave::sp {

// Parses and validates; `where` (usually the file name) starts every error message.
InterleavedTable tableFromJson(const nlohmann::json& document, const std::string& where);
// The same from JSON text, as read from a file: malformed JSON is a TableError too.
InterleavedTable tableFromJsonText(const std::string& text, const std::string& where);

// The canonical text of a table: fixed key order, one sample per line, shortest round-trip
// numbers, trailing newline. Same table, same bytes.
std::string serializeTable(const InterleavedTable& table);

InterleavedTable readTableFile(const std::string& path);
// Writes serializeTable(table); throws TableError naming the path when it cannot.
void writeTableFile(const InterleavedTable& table, const std::string& path);

// The shipped tables ("the fixed table of the hardware"), samplepatterns/tables/*.json.
// WEAVE_TABLES_DIR in the environment overrides the built-in location.
std::string shippedTablesDir();
std::vector<std::string> shippedTableNames(); // sorted
// A shipped table name (e.g. "il-4x4-4") or a path to a table file.
InterleavedTable loadTable(const std::string& nameOrPath);

} // namespace weave::sp
