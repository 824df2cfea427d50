// Generator specs (table_spec.hpp): a table named by how to make it, resolved by the one
// place that turns words into tables (requestTable). CPU only, no device.
#include <catch2/catch.hpp>

#include "weave/render/table_request.hpp"
#include "weave/render/table_spec.hpp"
#include "weave/samplepatterns/generator.hpp"
#include "weave/samplepatterns/table_io.hpp"

using namespace weave;
using namespace weave::render;
using Catch::Contains;

TEST_CASE("a generator spec gives the generator's table, named after every choice") {
    const TableRequest request = requestTable("bluenoise:4x4:4:bits=4:seed=1");
    REQUIRE(request.hasTable());
    const sp::InterleavedTable& table = *request.table;
    CHECK(table.name == "bluenoise-4x4-4-b4-s1");
    CHECK(table.tileWidth == 4);
    CHECK(table.tileHeight == 4);
    CHECK(table.samplesPerPixel() == 4);
    CHECK(table.subPixelBits == 4);
    // The same generator options by hand: the same samples (generation is deterministic).
    sp::GeneratorOptions options;
    options.tileWidth = options.tileHeight = 4;
    options.spp = 4;
    options.seed = 1;
    options.stratified = true;
    options.subPixelBits = 4;
    options.name = table.name;
    CHECK(sp::serializeTable(sp::generateTable(options)) == sp::serializeTable(table));
    CHECK(request.source == "bluenoise:4x4:4:bits=4:seed=1");
}

TEST_CASE("a spec's defaults are the shipped tables' choices: 4 bits, stratified, seed 1") {
    const sp::InterleavedTable table = generateFromSpec("jitter:2x2:8");
    CHECK(table.name == "jitter-2x2-8-b4-s1");
    CHECK(table.subPixelBits == sp::kHardwareSubPixelBits);
    const sp::CellMasks masks = sp::buildCellMasks(table);
    CHECK(masks.minCount() == 8); // stratified: 8 in every pixel of the tile
    CHECK(masks.maxCount() == 8);
    // Other precision, seed, stratification and dims show in the name.
    CHECK(generateFromSpec("random:2x2:4:bits=2:seed=7:stratified=0").name ==
          "random-2x2-4-b2-s7-u");
    const sp::InterleavedTable xyt = generateFromSpec("bluenoise:2x2:4:dims=xy+t");
    CHECK(xyt.dims.t);
    CHECK(xyt.name == "bluenoise-2x2-4-b4-s1-xyt");
}

TEST_CASE("bad specs are one line naming the spec and the culprit") {
    CHECK_THROWS_WITH(requestTable("sobol:4x4:4"), Contains("table spec 'sobol:4x4:4'") &&
                                                       Contains("unknown method 'sobol'") &&
                                                       Contains("bluenoise"));
    CHECK_THROWS_WITH(requestTable("bluenoise:4x4:4:size=3"),
                      Contains("unknown option 'size'") && Contains("bits, seed"));
    CHECK_THROWS_WITH(requestTable("bluenoise:4x4:4:bits"), Contains("'bits' must be NAME=VALUE"));
    CHECK_THROWS_WITH(requestTable("bluenoise:4x4:4:bits=9"),
                      Contains("bits '9' must be an integer from 2 to 8"));
    CHECK_THROWS_WITH(requestTable("bluenoise:4x4:4:seed=1:seed=2"), Contains("given twice"));
    CHECK_THROWS_WITH(requestTable("bluenoise:4by4:4"), Contains("tile '4by4' must be WxH"));
    CHECK_THROWS_WITH(requestTable("bluenoise:4x4:zero"), Contains("spp 'zero'"));
    CHECK_THROWS_WITH(requestTable("bluenoise:4x4"), Contains("expected METHOD:WxH:SPP"));
    CHECK_THROWS_WITH(requestTable("regular:1x1:3"), Contains("table spec 'regular:1x1:3'"));
    CHECK_THROWS_AS(requestTable("bluenoise:4x4:4:dims=xy+q"), sp::TableError);
}

TEST_CASE("paths and names are not specs") {
    CHECK(looksLikeTableSpec("bluenoise:4x4:4"));
    CHECK_FALSE(looksLikeTableSpec("il-4x4-4"));
    CHECK_FALSE(looksLikeTableSpec("./dir:x/table.json"));
    CHECK_FALSE(looksLikeTableSpec("a:b.json"));
    CHECK(requestTable("il-4x4-4").table->name == "il-4x4-4");
}
