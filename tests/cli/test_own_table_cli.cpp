// Bring your own table (issue 17, part 3): a table file renders, plans and benches through
// every backend that takes a table, exactly as the same table under a shipped name, and a
// bad table file is one line naming the file and the culprit. The real binary, validated.
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "weave/io/image_io.hpp"
#include "weave/samplepatterns/table_io.hpp"

using weave::test::freshTempDir;
using weave::test::runWeave;

namespace {

const char* const kTableBackends[] = {"mask", "grids", "multipass"};

// 42x30 is not a multiple of the 4x4 tile: the partial tiles at the edges render too.
const std::string kRender = "render --scene fence --size 42x30 --validate --json ";

bool sameImage(const std::string& a, const std::string& b) {
    const weave::io::Image x = weave::io::readExr(a), y = weave::io::readExr(b);
    return x.width() == y.width() && x.height() == y.height() &&
           std::memcmp(x.data(), y.data(), x.pixelCount() * sizeof(weave::io::Rgba)) == 0;
}

// Renders and checks the run: exit 0, no validation message; returns the JSON.
nlohmann::json render(const std::string& arguments) {
    const auto r = runWeave(kRender + arguments);
    INFO(arguments << "\n" << r.err);
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["validation_messages"] == 0);
    return j;
}

// `table` under another name in `path`.
void writeRenamed(weave::sp::InterleavedTable table, const std::string& name,
                  const std::string& path) {
    table.name = name;
    weave::sp::writeTableFile(table, path);
}

std::string shippedFile(const std::string& name) {
    return std::string(WEAVE_SOURCE_DIR) + "/samplepatterns/tables/" + name + ".json";
}

// WEAVE_TABLES_DIR for the commands run while it lives (the child inherits the environment).
class TablesDirOverride {
public:
    explicit TablesDirOverride(const std::string& dir) {
        ::setenv("WEAVE_TABLES_DIR", dir.c_str(), 1);
    }
    ~TablesDirOverride() { ::unsetenv("WEAVE_TABLES_DIR"); }
    TablesDirOverride(const TablesDirOverride&) = delete;
    TablesDirOverride& operator=(const TablesDirOverride&) = delete;
};

} // namespace

TEST_CASE("a generated table file renders and plans through mask, grids and multipass, as the "
          "same table installed under a shipped name") {
    const std::string dir = freshTempDir("byot-generated");
    const auto g = runWeave("pattern generate --tile 4x4 --spp 4 --method bluenoise --seed 5 -o " +
                            dir + "/t.json");
    INFO(g.err);
    REQUIRE(g.status == 0);
    const weave::sp::InterleavedTable table = weave::sp::readTableFile(dir + "/t.json");
    // hardware_cost.hpp: 2 x subPixelBits per sample, and a count per cell where they differ.
    const weave::sp::CellMasks masks = weave::sp::buildCellMasks(table);
    int countBits = 0;
    while ((1u << countBits) <= masks.maxCount()) ++countBits;
    const std::size_t expectedBits =
        table.sampleCount() * 2 * std::size_t(table.subPixelBits) +
        (masks.minCount() == masks.maxCount() ? 0 : std::size_t(masks.cellCount() * countBits));
    // 42 columns = 10 tiles + 2, 30 rows = 7 tiles + 2: cells x < 2 are 11 columns wide,
    // the others 10; cells y < 2 are 8 rows high, the others 7.
    std::uint64_t expectedTests = 0;
    for (int cy = 0; cy < 4; ++cy)
        for (int cx = 0; cx < 4; ++cx)
            expectedTests += masks.count(cy * 4 + cx) * std::uint64_t(cx < 2 ? 11 : 10) *
                             std::uint64_t(cy < 2 ? 8 : 7);
    std::filesystem::create_directories(dir + "/installed");
    writeRenamed(table, "il-4x4-4", dir + "/installed/il-4x4-4.json");
    for (const char* backend : kTableBackends) {
        INFO(backend);
        const std::string file = dir + "/" + backend + "-file.exr";
        const nlohmann::json j = render("--backend " + std::string(backend) + " --pattern " + dir +
                                        "/t.json -o " + file);
        CHECK(j["pattern"] == table.name); // the file's own table, not a lookup of its name
        CHECK(j["backend"] == backend);
        CHECK(j["hardware_cost"]["table_bits"] == expectedBits);
        CHECK(j["hardware_cost"]["coverage_tests"] == expectedTests);
        CHECK(j["hardware_cost"]["primitives"] ==
              j["modelled_cost"]["primitives"].get<std::uint64_t>() /
                  (std::string(backend) == "mask" ? 1 : table.sampleCount()));
        if (std::string(backend) == "mask") // the one backend that counts what it shades
            CHECK(j["hardware_cost"]["samples_shaded"] == j["modelled_cost"]["samples_shaded"]);
        else
            CHECK_FALSE(j["hardware_cost"].contains("samples_shaded"));
        const auto plan = runWeave("plan --scene fence --size 42x30 --backend " +
                                   std::string(backend) + " --pattern " + dir + "/t.json");
        INFO(plan.err);
        REQUIRE(plan.status == 0);
        const auto p = nlohmann::json::parse(plan.out);
        CHECK(p["pattern"] == table.name);
        // What is known before the frame, the same as the frame reports.
        for (const char* key : {"primitives", "coverage_tests", "resolve_bytes", "table_bits"})
            CHECK(p["hardware_cost"][key] == j["hardware_cost"][key]);
        CHECK_FALSE(p["hardware_cost"].contains("samples_shaded"));

        const std::string installed = dir + "/" + backend + "-installed.exr";
        {
            const TablesDirOverride tables(dir + "/installed");
            const nlohmann::json k =
                render("--backend " + std::string(backend) + " --pattern il-4x4-4 -o " + installed);
            CHECK(k["pattern"] == "il-4x4-4");
        }
        CHECK(sameImage(file, installed)); // same samples, same image, bit for bit
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("a shipped table copied to a file under another name gives the shipped name's image") {
    const std::string dir = freshTempDir("byot-copy");
    writeRenamed(weave::sp::readTableFile(shippedFile("il-4x4-4")), "my-copy", dir + "/copy.json");
    for (const char* backend : kTableBackends) {
        INFO(backend);
        const std::string b = std::string(" --backend ") + backend;
        const nlohmann::json j =
            render(b + " --pattern " + dir + "/copy.json -o " + dir + "/copy.exr");
        CHECK(j["pattern"] == "my-copy");
        render(b + " --pattern il-4x4-4 -o " + dir + "/shipped.exr");
        CHECK(sameImage(dir + "/copy.exr", dir + "/shipped.exr"));
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("a table file named like a shipped table is read from the file") {
    const std::string dir = freshTempDir("byot-collision");
    const auto g = runWeave("pattern generate --tile 4x4 --spp 4 --method bluenoise --seed 5 -o " +
                            dir + "/t.json");
    REQUIRE(g.status == 0);
    // Other samples under the shipped name, in a file of the shipped file's name.
    writeRenamed(weave::sp::readTableFile(dir + "/t.json"), "il-4x4-4", dir + "/il-4x4-4.json");
    for (const char* backend : kTableBackends) {
        INFO(backend);
        const std::string b = std::string(" --backend ") + backend;
        const nlohmann::json j =
            render(b + " --pattern " + dir + "/il-4x4-4.json -o " + dir + "/collide.exr");
        CHECK(j["pattern"] == "il-4x4-4");
        render(b + " --pattern il-4x4-4 -o " + dir + "/shipped.exr");
        render(b + " --pattern " + dir + "/t.json -o " + dir + "/generated.exr");
        CHECK_FALSE(sameImage(dir + "/collide.exr", dir + "/shipped.exr")); // not the shipped one
        CHECK(sameImage(dir + "/collide.exr", dir + "/generated.exr"));     // the file's samples
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("bench --patterns renders every table-taking backend with each table") {
    const std::string dir = freshTempDir("byot-bench");
    REQUIRE(runWeave("pattern generate --tile 4x4 --spp 4 --method bluenoise --seed 5 -o " + dir +
                     "/t.json")
                .status == 0);
    const std::string name = weave::sp::readTableFile(dir + "/t.json").name;
    const auto r = runWeave("bench --scenes fence --backends ssaa,mask,grids,multipass --spp 4 "
                            "--patterns " +
                            dir +
                            "/t.json,il-4x4-4 --size 24x20 --shading-cost "
                            "cheap --repeat 1 --warmup 0 --validate --csv " +
                            dir + "/b.csv");
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(r.err.find("validation message") == std::string::npos);
    std::ifstream csv(dir + "/b.csv");
    std::string header, line;
    std::getline(csv, header);
    CHECK(header.starts_with("scene,backend,pattern,spp,"));
    std::map<std::string, int> rows; // backend/pattern -> count
    while (std::getline(csv, line)) {
        const auto first = line.find(','), second = line.find(',', first + 1);
        const std::string backend = line.substr(first + 1, second - first - 1);
        const std::string pattern =
            line.substr(second + 1, line.find(',', second + 1) - second - 1);
        ++rows[backend + "/" + pattern];
    }
    // ssaa once (its own pattern), the three table backends once per table.
    CHECK(rows.size() == 7);
    CHECK(rows["ssaa/regular-2x2"] == 1);
    for (const char* backend : kTableBackends) {
        CHECK(rows[std::string(backend) + "/" + name] == 1);
        CHECK(rows[std::string(backend) + "/il-4x4-4"] == 1);
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("bad table files are one line naming the file and the culprit, for render, plan and "
          "bench") {
    const std::string dir = freshTempDir("byot-bad");
    const std::string good =
        R"("format": "weave-table", "version": 1, "name": "bad", "tile": [1, 1], )"
        R"("dims": ["x", "y"], )";
    std::ofstream(dir + "/scene.json") << R"({"camera": {"type": "pixel"}, "objects": []})";
    std::ofstream(dir + "/notjson.json") << "this is not a table";
    std::ofstream(dir + "/scene-as-table.json")
        << R"({"camera": {"type": "pixel"}, "objects": []})";
    std::ofstream(dir + "/bits-validator.json")
        << "{" << good << R"("subPixelBits": 20, "samples": [{"pos": [0.5, 0.5]}]})";
    std::ofstream(dir + "/bits-render.json")
        << "{" << good << R"("subPixelBits": 12, "samples": [{"pos": [0.5, 0.5]}]})";
    std::ofstream(dir + "/bits-zero.json")
        << "{" << good << R"("subPixelBits": 0, "samples": [{"pos": [0, 0]}]})";
    std::ofstream(dir + "/bits-one.json")
        << "{" << good << R"("subPixelBits": 1, "samples": [{"pos": [0.5, 0.5]}]})";
    std::ofstream(dir + "/offlattice.json")
        << "{" << good << R"("subPixelBits": 2, "samples": [{"pos": [0.3, 0.5]}]})";
    struct Case {
        std::string file;
        std::string culprit;
    };
    const Case cases[] = {
        {"notjson.json", "malformed JSON"},
        {"scene-as-table.json", "camera: unknown key"},
        {"bits-validator.json", "subPixelBits 20 must be between 0 and 16"},
        {"bits-render.json", "subPixelBits 12 is out of range for rendering (2 to 8"},
        {"bits-zero.json", "subPixelBits 0 is out of range for rendering"},
        {"bits-one.json", "subPixelBits 1 is out of range for rendering (2 to 8"},
        {"offlattice.json", "samples[0].pos[0] = 0.3 is not on the 1/4 lattice"},
        {"missing.json", "cannot open the table file"},
    };
    for (const Case& c : cases) {
        const std::string path = dir + "/" + c.file;
        for (const std::string& command :
             {"render --scene fence --size 16x16 --pattern " + path + " -o " + dir + "/x.png",
              "plan --scene fence --pattern " + path,
              "bench --scenes fence --size 16x16 --repeat 1 --warmup 0 --patterns il-4x4-4," +
                  path}) {
            const auto r = runWeave(command);
            INFO(command << "\n" << r.err);
            CHECK(r.status != 0);
            CHECK(r.err.find(path) != std::string::npos);
            CHECK(r.err.find(c.culprit) != std::string::npos);
            CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
            CHECK(r.out.empty());
        }
    }
    std::filesystem::remove_all(dir);
}
