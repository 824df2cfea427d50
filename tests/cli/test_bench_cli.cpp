// weave bench through the real binary: the bandwidth columns and the size list.
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "run_command.hpp"

using weave::test::freshTempDir;
using weave::test::runWeave;

namespace {

std::vector<std::string> splitCsvLine(const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream stream(line);
    std::string field;
    while (std::getline(stream, field, ',')) fields.push_back(field);
    return fields;
}

// A bench CSV: its header's column indices and its rows, split at commas (the columns the
// tests read come before `device`, whose quoted value holds a comma).
struct BenchCsv {
    std::map<std::string, std::size_t> column;
    std::vector<std::vector<std::string>> rows;

    explicit BenchCsv(const std::string& path) {
        std::ifstream csv(path);
        std::string line;
        std::getline(csv, line);
        const std::vector<std::string> header = splitCsvLine(line);
        for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
        while (std::getline(csv, line)) rows.push_back(splitCsvLine(line));
    }
    const std::string& at(const std::vector<std::string>& row, const std::string& name) {
        return row.at(column.at(name));
    }
};

} // namespace

TEST_CASE("bench measures the resolve's bandwidth against a copy in the same run, at each size") {
    const std::string dir = freshTempDir("bench-bandwidth");
    const auto r = runWeave("bench --scenes triangles --backends grids,mask,ssaa --spp 4 "
                            "--size 32x32,48x40 --shading-cost cheap --repeat 1 --warmup 0 --csv " +
                            dir + "/b.csv");
    INFO(r.err);
    REQUIRE(r.status == 0);
    BenchCsv csv(dir + "/b.csv");
    for (const char* name :
         {"width", "height", "resolve_share", "resolve_gbps", "copy_gbps", "modelled_primitives"})
        REQUIRE(csv.column.count(name) == 1);
    int rows = 0, gridsRows = 0;
    for (const std::vector<std::string>& f : csv.rows) {
        ++rows;
        INFO(csv.at(f, "backend") << " " << csv.at(f, "width"));
        const double share = std::stod(csv.at(f, "resolve_share"));
        CHECK(share > 0.0);
        CHECK(share < 1.0);
        const double resolveGBps = std::stod(csv.at(f, "resolve_gbps"));
        const double copyGBps = std::stod(csv.at(f, "copy_gbps"));
        if (csv.at(f, "backend") == "grids") {
            ++gridsRows;
            CHECK(resolveGBps > 0.0); // grids' resolve pass is the gather resolve alone
            CHECK(copyGBps > 0.0);
        } else {
            CHECK(resolveGBps == 0.0); // mask's pass also shades; ssaa has no gather resolve
            CHECK(copyGBps == 0.0);
        }
    }
    CHECK(rows == 6); // 3 backends x 2 sizes
    CHECK(gridsRows == 2);
    std::filesystem::remove_all(dir);

    const auto bad = runWeave("bench --size 32x32,0x4");
    CHECK(bad.status != 0);
    CHECK_THAT(bad.err, Catch::Contains("--size"));
}

TEST_CASE("bench runs mask with both resolves side by side when asked") {
    const std::string dir = freshTempDir("bench-mask-resolve");
    const auto r = runWeave("bench --scenes triangles --backends mask,ssaa --spp 4 --size 32x32 "
                            "--shading-cost cheap --mask-resolve auto,sample-buffer --repeat 1 "
                            "--warmup 0 --csv " +
                            dir + "/b.csv");
    INFO(r.err);
    REQUIRE(r.status == 0);
    BenchCsv csv(dir + "/b.csv");
    REQUIRE(csv.column.count("mask_resolve") == 1);
    std::map<std::string, int> resolves; // backend:mask_resolve -> rows
    for (const std::vector<std::string>& f : csv.rows)
        ++resolves[csv.at(f, "backend") + ":" + csv.at(f, "mask_resolve")];
    // The box filter: auto resolves in the shade pass; ssaa runs once.
    CHECK(resolves == std::map<std::string, int>{
                          {"mask:in-shade", 1}, {"mask:sample-buffer", 1}, {"ssaa:", 1}});
    std::filesystem::remove_all(dir);

    const auto bad = runWeave("bench --mask-resolve auto,nowhere");
    CHECK(bad.status != 0);
    CHECK_THAT(bad.err, Catch::Contains("--mask-resolve: 'nowhere'"));
}
