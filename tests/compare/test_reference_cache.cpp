// The reference cache (reference.hpp): keyed by every input, validated before it is used.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include <catch2/catch.hpp>

#include "weave/compare/reference.hpp"

using namespace weave;
using namespace weave::compare;

namespace {

std::filesystem::path freshDir(const std::string& tag) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("weave-compare-" + tag + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

Reference sampleReference(const std::string& key) {
    Reference r;
    r.image = io::Image(5, 3);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x) r.image.at(x, y) = {0.1f * float(x), 0.2f * float(y), 0.5f, 1};
    r.filter = "box";
    r.spp = 256;
    r.passes = 4;
    r.passSpp = 64;
    r.seeds = {1000001, 1000002, 1000003, 1000004};
    r.rmseEstimate = 0.001;
    r.lowpassRmseEstimate = 0.0002;
    r.key = key;
    return r;
}

} // namespace

TEST_CASE("the reference key changes with every input and only with them", "[reference]") {
    const resolve::Filter box = resolve::parseFilter("box");
    const ReferenceOptions options;
    const std::string key = referenceKey("fence", 64, 64, box, options);
    CHECK(key.size() == 16);
    CHECK(referenceKey("fence", 64, 64, box, options) == key);
    CHECK(referenceKey("zoneplate", 64, 64, box, options) != key);
    CHECK(referenceKey("fence", 64, 32, box, options) != key);
    CHECK(referenceKey("fence", 32, 64, box, options) != key);
    CHECK(referenceKey("fence", 64, 64, resolve::parseFilter("tent"), options) != key);
    ReferenceOptions more = options;
    more.spp = 512;
    CHECK(referenceKey("fence", 64, 64, box, more) != key);
    ReferenceOptions otherSeeds = options;
    otherSeeds.firstSeed += 1;
    CHECK(referenceKey("fence", 64, 64, box, otherSeeds) != key);

    // A scene file is hashed by its bytes: editing it changes the key.
    const std::filesystem::path dir = freshDir("key");
    const std::filesystem::path scene = dir / "scene.json";
    std::ofstream(scene) << R"({"camera": {"type": "pixel"}, "objects": []})";
    const std::string fileKey = referenceKey(scene.string(), 64, 64, box, options);
    std::ofstream(scene)
        << R"({"camera": {"type": "pixel"}, "background": [1, 0, 0], "objects": []})";
    CHECK(referenceKey(scene.string(), 64, 64, box, options) != fileKey);
    CHECK_THROWS_WITH(referenceKey((dir / "missing.json").string(), 64, 64, box, options),
                      Catch::Contains("missing.json"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("a cached reference reads back exactly, and a damaged one is refused with a reason",
          "[reference]") {
    const std::filesystem::path dir = freshDir("cache");
    const std::filesystem::path file = dir / "ref.bin";
    const Reference written = sampleReference("0123456789abcdef");
    writeReferenceCache(written, file);
    // Renamed into place: only the file is left (its temporary carried the process id).
    CHECK(std::distance(std::filesystem::directory_iterator(dir), {}) == 1);

    std::string why;
    std::optional<Reference> read = readReferenceCache(file, written.key, 5, 3, why);
    REQUIRE(read);
    CHECK(read->fromCache);
    CHECK(read->seeds == written.seeds);
    CHECK(read->rmseEstimate == written.rmseEstimate);
    CHECK(read->lowpassRmseEstimate == written.lowpassRmseEstimate);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x) CHECK(read->image.at(x, y).g == written.image.at(x, y).g);

    CHECK_FALSE(readReferenceCache(file, "fedcba9876543210", 5, 3, why));
    CHECK_THAT(why, Catch::Contains("key"));
    CHECK_FALSE(readReferenceCache(file, written.key, 6, 3, why));
    CHECK_THAT(why, Catch::Contains("size"));
    CHECK_FALSE(readReferenceCache(dir / "none.bin", written.key, 5, 3, why));
    CHECK(why == "missing");

    // One flipped pixel byte: the checksum catches it.
    {
        std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
        f.seekg(-7, std::ios::end);
        const char c = char(f.get());
        f.seekp(-7, std::ios::end);
        f.put(char(c ^ 0x10));
    }
    CHECK_FALSE(readReferenceCache(file, written.key, 5, 3, why));
    CHECK_THAT(why, Catch::Contains("checksum"));

    // Truncated: the pixel data is short.
    writeReferenceCache(written, file);
    std::filesystem::resize_file(file, std::filesystem::file_size(file) - 16);
    CHECK_FALSE(readReferenceCache(file, written.key, 5, 3, why));
    CHECK_THAT(why, Catch::Contains("bytes"));

    // Not a cache file at all.
    std::ofstream(file) << "hello\n";
    CHECK_FALSE(readReferenceCache(file, written.key, 5, 3, why));
    CHECK_THAT(why, Catch::Contains("header"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("reference options need an even number of passes", "[reference]") {
    ReferenceOptions o;
    CHECK_NOTHROW(validate(o)); // 256 = 4 x 64
    o.spp = 64;                 // one pass: no halves to estimate its error from
    CHECK_THROWS_WITH(validate(o), Catch::Contains("--reference-spp 64"));
    o.spp = 192; // three passes
    CHECK_THROWS(validate(o));
    o.spp = 128;
    CHECK_NOTHROW(validate(o));
}
