// Table files: round trip, canonical bytes, and an error naming the field for every
// malformed case (DESIGN.md sections 5 and 7).
#include <filesystem>
#include <fstream>
#include <limits>

#include <catch2/catch.hpp>

#include "weave/samplepatterns/table_io.hpp"

using namespace weave::sp;
using Json = nlohmann::json;

namespace {

Json validDocument() {
    return Json::parse(R"({
        "format": "weave-table", "version": 1, "name": "tiny", "tile": [2, 1],
        "subPixelBits": 2, "dims": ["x", "y", "t"],
        "generator": {"method": "random", "seed": 7, "parameters": {"spp": 1}},
        "samples": [{"pos": [0.25, 0.5], "t": 0.125}, {"pos": [1.5, 0.75], "t": 0.625}]})");
}

std::string errorOf(const Json& document) {
    try {
        tableFromJson(document, "bad.json");
    } catch (const TableError& e) {
        return e.what();
    }
    return "no error";
}

} // namespace

TEST_CASE("a table survives a write and a read unchanged, byte for byte") {
    const InterleavedTable table = tableFromJson(validDocument(), "doc");
    CHECK(table.samples.size() == 2);
    CHECK(table.dims.t);
    CHECK(table.generator.seed == 7);
    const std::string text = serializeTable(table);
    const InterleavedTable again = tableFromJson(Json::parse(text), "again");
    // Serialising the parsed copy gives identical bytes: the text is canonical.
    CHECK(serializeTable(again) == text);
    CHECK(again.samples[1].pos == std::array{1.5, 0.75});
    CHECK(again.samples[1].t == 0.625);

    const auto path = std::filesystem::temp_directory_path() / "weave_test_table.json";
    writeTableFile(table, path.string());
    CHECK(serializeTable(readTableFile(path.string())) == text);
    std::filesystem::remove(path);
}

TEST_CASE("malformed tables give one error naming the file and the field") {
    Json d = validDocument();
    SECTION("unknown top-level key") {
        d["colour"] = 1;
        CHECK_THAT(errorOf(d), Catch::Contains("bad.json: colour: unknown key"));
    }
    SECTION("unknown sample key") {
        d["samples"][1]["weight"] = 1;
        CHECK_THAT(errorOf(d), Catch::Contains("samples[1].weight"));
    }
    SECTION("a dimension the table does not list") {
        d["samples"][0]["lens"] = {0.5, 0.5};
        CHECK_THAT(errorOf(d), Catch::Contains("samples[0].lens: not a dimension"));
    }
    SECTION("a listed dimension missing from a sample") {
        d["samples"][1].erase("t");
        CHECK_THAT(errorOf(d), Catch::Contains("samples[1].t: missing"));
    }
    SECTION("wrong format") {
        d["format"] = "other";
        CHECK_THAT(errorOf(d), Catch::Contains("format: expected \"weave-table\""));
    }
    SECTION("sample outside the tile") {
        d["samples"][0]["pos"] = {2.0, 0.5};
        CHECK_THAT(errorOf(d), Catch::Contains("samples[0].pos[0] = 2 is outside the tile"));
    }
    SECTION("infinite number") {
        d["samples"][0]["pos"][1] = std::numeric_limits<double>::infinity();
        CHECK_THAT(errorOf(d), Catch::Contains("samples[0].pos[1]: is not finite"));
    }
    SECTION("duplicate quantised position") {
        d["samples"][1]["pos"] = {0.25, 0.5};
        CHECK_THAT(errorOf(d), Catch::Contains("duplicates"));
    }
    SECTION("wrong dims") {
        d["dims"] = {"y", "x"};
        CHECK_THAT(errorOf(d), Catch::Contains("dims: expected"));
    }
    SECTION("unknown dimension") {
        d["dims"] = {"x", "y", "z"};
        CHECK_THAT(errorOf(d), Catch::Contains("dims[2]: unknown dimension 'z'"));
    }
    SECTION("empty table") {
        d["samples"] = Json::array();
        CHECK_THAT(errorOf(d), Catch::Contains("no samples"));
    }
    SECTION("pos of the wrong shape") {
        d["samples"][0]["pos"] = {0.25};
        CHECK_THAT(errorOf(d), Catch::Contains("samples[0].pos: expected an array of 2 numbers"));
    }
    SECTION("tile of the wrong type") {
        d["tile"] = {2.5, 1};
        CHECK_THAT(errorOf(d), Catch::Contains("tile[0]: expected an integer"));
    }
    SECTION("negative seed") {
        d["generator"]["seed"] = -3;
        CHECK_THAT(errorOf(d), Catch::Contains("generator.seed"));
    }
}

TEST_CASE("files that cannot be read or parsed are named") {
    CHECK_THROWS_WITH(readTableFile("/nonexistent/t.json"),
                      Catch::Contains("/nonexistent/t.json: cannot open"));
    const auto path = std::filesystem::temp_directory_path() / "weave_test_broken.json";
    std::ofstream(path) << "{\"format\": ";
    CHECK_THROWS_WITH(readTableFile(path.string()), Catch::Contains("malformed JSON"));
    // JSON has no infinity; 1e400 overflows while parsing and is reported, not clamped.
    std::ofstream(path) << "{\"format\": \"weave-table\", \"tile\": [1e400, 1]}";
    CHECK_THROWS_WITH(readTableFile(path.string()),
                      Catch::Contains("malformed JSON") && Catch::Contains("1e400"));
    std::filesystem::remove(path);
    CHECK_THROWS_WITH(loadTable("no-such-table"), Catch::Contains("unknown table 'no-such-table'"));
}
