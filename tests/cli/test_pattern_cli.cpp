// `weave pattern ...` through the real binary, as DESIGN.md section 7 specifies it.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "run_command.hpp"
#include "weave/samplepatterns/table_io.hpp"

using weave::test::freshTempDir;
using weave::test::runWeave;

TEST_CASE("pattern generate writes a valid table that info and spectrum read") {
    const std::string dir = freshTempDir("pattern");
    const std::string table = dir + "/t.json";
    auto r =
        runWeave("pattern generate --tile 4x2 --spp 4 --method bluenoise --seed 3 -o " + table);
    REQUIRE(r.status == 0);
    const auto parsed = weave::sp::readTableFile(table);
    CHECK(parsed.samples.size() == 32); // 4 spp x 4x2 pixels
    CHECK(parsed.tileWidth == 4);
    CHECK(parsed.subPixelBits == 4); // the default: the hardware's 1/16 px

    r = runWeave("pattern info " + table);
    REQUIRE(r.status == 0);
    const auto info = nlohmann::json::parse(r.out);
    CHECK(info["samples"] == 32);
    CHECK(info["tile"] == nlohmann::json::array({4, 2}));
    CHECK(info["subPixelBits"] == 4);
    for (const char* key :
         {"dims", "per_cell", "delta", "mean_nn_distance", "low_frequency_energy"})
        CHECK(info.contains(key));

    r = runWeave("pattern spectrum " + table + " -o " + dir + "/s.png --csv " + dir + "/raps.csv");
    REQUIRE(r.status == 0);
    CHECK(std::filesystem::file_size(dir + "/s.png") > 100);
    std::ifstream csv(dir + "/raps.csv");
    std::string header;
    std::getline(csv, header);
    CHECK(header == "frequency,power,anisotropy_db");
    std::filesystem::remove_all(dir);
}

TEST_CASE("pattern generate --subpixel-bits gives coarser and finer tables than the 1/16 px "
          "default") {
    const std::string dir = freshTempDir("pattern-bits");
    for (int bits : {2, 3, 5, 8}) {
        INFO(bits << " bits");
        const std::string table = dir + "/t" + std::to_string(bits) + ".json";
        const auto r =
            runWeave("pattern generate --tile 4x4 --spp 4 --stratified --subpixel-bits " +
                     std::to_string(bits) + " -o " + table);
        REQUIRE(r.status == 0);
        const auto parsed = weave::sp::readTableFile(table);
        CHECK(parsed.subPixelBits == bits);
        CHECK(parsed.generator.parameters.at("subPixelBits") == bits);
        // Every position on the 1/2^bits lattice (readTableFile validates it too).
        for (const auto& s : parsed.samples)
            for (double v : s.pos) CHECK(std::ldexp(v, bits) == std::floor(std::ldexp(v, bits)));
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("shipped tables are found by name") {
    const auto r = runWeave("pattern info msaa4-standard");
    REQUIRE(r.status == 0);
    CHECK(nlohmann::json::parse(r.out)["samples"] == 4);
}

TEST_CASE("bad flags and files give one clear line and a non-zero exit") {
    const std::string dir = freshTempDir("badflags");
    struct Case {
        std::string arguments;
        std::string expected; // a piece of the message that names the culprit
    };
    const std::string out = " -o " + dir + "/t.json";
    const Case cases[] = {
        {"pattern generate --tile 0x4 --spp 4" + out, "--tile: '0x4'"},
        {"pattern generate --tile 4 --spp 4" + out, "--tile: '4' is not of the form WxH"},
        {"pattern generate --tile 4x4 --spp -1" + out, "--spp: -1"},
        {"pattern generate --tile 4x4 --spp 0" + out, "--spp: 0"},
        {"pattern generate --tile 4x4 --method sobol" + out, "unknown method 'sobol'"},
        {"pattern generate --tile 4x4 --dims xy,z" + out, "unknown dimension 'z'"},
        {"pattern generate --tile 4x4 --subpixel-bits 40" + out, "--subpixel-bits: 40"},
        {"pattern generate --tile 4x4 -o /proc/weave-cannot/t.json", "/proc/weave-cannot"},
        {"pattern generate --tile 4x4", "--output is required"},
        {"pattern info no-such-table", "unknown table 'no-such-table'"},
        {"pattern info " + dir + "/missing.json", "missing.json: cannot open"},
        {"pattern frobnicate", "frobnicate"},
    };
    for (const Case& c : cases) {
        INFO(c.arguments);
        const auto r = runWeave(c.arguments);
        CHECK(r.status != 0);
        CHECK_THAT(r.err, Catch::Contains(c.expected));
    }
    // A table that validates badly names its file and the sample.
    std::ofstream(dir + "/bad.json")
        << R"({"format": "weave-table", "version": 1, "name": "b", "tile": [1, 1],
              "subPixelBits": 2, "dims": ["x", "y"], "samples": [{"pos": [1.5, 0]}]})";
    const auto r = runWeave("pattern info " + dir + "/bad.json");
    CHECK(r.status != 0);
    CHECK_THAT(r.err, Catch::Contains("bad.json: samples[0].pos[0] = 1.5 is outside the tile"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("--help works on every level") {
    for (const char* args : {"--help", "pattern --help", "pattern generate --help",
                             "pattern info --help", "pattern spectrum --help"}) {
        INFO(args);
        const auto r = runWeave(args);
        CHECK(r.status == 0);
        CHECK_THAT(r.out, Catch::Contains("Usage"));
    }
}
