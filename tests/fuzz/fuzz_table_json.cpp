// Table JSON as `weave` reads a table file (tableFromJsonText, what readTableFile calls).
// Bad input must be a TableError; a table that parses must survive its own round trip
// (serializeTable gives the same bytes again) and give its cell masks.
#include "fuzz_target.hpp"
#include "weave/samplepatterns/table.hpp"
#include "weave/samplepatterns/table_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace weave::sp;
    InterleavedTable table;
    try {
        table = tableFromJsonText(std::string(weave::fuzz::asText(data, size)), "fuzz.json");
    } catch (const TableError&) {
        return 0;
    }
    const std::string text = serializeTable(table);
    try {
        if (serializeTable(tableFromJsonText(text, "round trip")) != text)
            weave::fuzz::invariantBroken("a table's canonical text changed on a round trip");
    } catch (const TableError& e) {
        weave::fuzz::invariantBroken(std::string("a serialised table does not parse: ") + e.what());
    }
    const CellMasks masks = buildCellMasks(table);
    (void)masks;
    return 0;
}
