// compare with tables of one's own (issue 17, part 3): a table file goes through the sweep's
// one path to a table (render::requestTable) and scores exactly as the same table under its
// shipped name, through every backend that takes a table; the rows carry the hardware cost.
#include <cstring>
#include <sstream>

#include <catch2/catch.hpp>

#include "compare_test_util.hpp"
#include "weave/samplepatterns/generator.hpp"
#include "weave/samplepatterns/table_io.hpp"

using namespace weave;
using namespace weave::compare;
using namespace weave::compare::testing;

namespace {

const SweepRow* findPatternRow(const SweepResult& result, const std::string& pattern,
                               const std::string& backend) {
    for (const SweepRow& row : result.rows)
        if (row.pattern == pattern && row.backend == backend) return &row;
    return nullptr;
}

bool sameImage(const io::Image& a, const io::Image& b) {
    return a.width() == b.width() && a.height() == b.height() &&
           std::memcmp(a.data(), b.data(), a.pixelCount() * sizeof(io::Rgba)) == 0;
}

} // namespace

TEST_CASE("compare scores table files through mask, grids and multipass as their shipped twins",
          "[sweep]") {
    const std::filesystem::path out = freshOutDir("own-table");
    sp::InterleavedTable copy = sp::loadTable("il-4x4-4");
    copy.name = "il-copy";
    sp::writeTableFile(copy, (out / "copy.json").string());
    sp::GeneratorOptions generator;
    generator.tileWidth = generator.tileHeight = 4;
    generator.spp = 4;
    generator.seed = 5;
    generator.name = "generated";
    sp::writeTableFile(sp::generateTable(generator), (out / "generated.json").string());

    SweepRequest r = smallRequest("triangles", 32);
    r.schemes = {Scheme::Interleaved};
    r.backends = {render::BackendKind::Mask, render::BackendKind::Grids,
                  render::BackendKind::Multipass};
    r.spp = {4};
    r.tables = {render::requestTable((out / "copy.json").string()),
                render::requestTable((out / "generated.json").string())};
    const SweepResult result = runSweep(r, out);
    CHECK(result.validationMessages == 0);
    CHECK(result.skipped.empty());
    REQUIRE(result.rows.size() == 9); // 3 backends x (interleaved, copy, generated)
    for (const char* backend : {"mask", "grids", "multipass"}) {
        INFO(backend);
        const SweepRow* shipped = findPatternRow(result, "il-4x4-4", backend);
        const SweepRow* file = findPatternRow(result, "il-copy", backend);
        const SweepRow* generated = findPatternRow(result, "generated", backend);
        REQUIRE(shipped);
        REQUIRE(file);
        REQUIRE(generated);
        CHECK(file->scheme == "table");
        CHECK(file->spp == 4);
        // The same samples, the same reference: the same image and error, exactly.
        CHECK(sameImage(shipped->rendered, file->rendered));
        CHECK(file->metrics.rmse == shipped->metrics.rmse);
        CHECK(file->metrics.lowpassRmse == shipped->metrics.lowpassRmse);
        CHECK_FALSE(sameImage(shipped->rendered, generated->rendered)); // other samples
        CHECK(generated->metrics.rmse > 0);
        CHECK(file->hardwareCost.coverageTests == 32u * 32u * 4u); // 4 in every cell
        CHECK(file->hardwareCost.tableBits == shipped->hardwareCost.tableBits);
        CHECK(file->hardwareCost.samplesShaded.has_value() == (std::string(backend) == "mask"));
    }
    std::ostringstream csv;
    writeResultsCsv(result, csv);
    const std::string header = csv.str().substr(0, csv.str().find('\n'));
    // The hardware's cost beside the emulator's counters.
    CHECK_THAT(header, Catch::Contains(",modelled_samples_shaded,hw_primitives,hw_coverage_tests,"
                                       "hw_samples_shaded,hw_resolve_bytes,hw_table_bits,"));
    std::filesystem::remove_all(out);
}

TEST_CASE("compare refuses a table request that is not a table", "[sweep]") {
    SweepRequest r = smallRequest("triangles", 16);
    r.tables = {render::TableRequest::random()};
    CHECK_THROWS_WITH(validate(r), Catch::Contains("tables: 'random' is not a table"));
}
