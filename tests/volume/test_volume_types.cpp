// The voxel types real volumes use (int8, int16, float32 beside uint8 and uint16) and how
// their values map to [0, 1] (raw_volume.hpp); volume scenes framed without a camera, and
// fitted near and far around the volume's box.
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "volume_test_util.hpp"
#include "weave/scene/scene.hpp"
#include "weave/scene/scene_json.hpp"
#include "weave/volume/marschner_lobb.hpp"
#include "weave/volume/raw_volume.hpp"

using namespace weave;
using namespace weave::volume;
using Catch::Matchers::Contains;

namespace {

std::vector<std::uint8_t> int16Bytes(std::initializer_list<int> values) {
    std::vector<std::uint8_t> bytes;
    for (const int v : values) {
        const auto u = static_cast<std::uint16_t>(static_cast<std::int16_t>(v));
        bytes.push_back(std::uint8_t(u & 0xff));
        bytes.push_back(std::uint8_t(u >> 8));
    }
    return bytes;
}

std::vector<std::uint8_t> float32Bytes(std::initializer_list<float> values) {
    std::vector<std::uint8_t> bytes;
    for (const float v : values) {
        const auto u = std::bit_cast<std::uint32_t>(v);
        for (int b = 0; b < 4; ++b) bytes.push_back(std::uint8_t(u >> (8 * b))); // little endian
    }
    return bytes;
}

std::string volumeScene(const std::string& camera, const std::string& source) {
    return std::string("{") + camera + R"("objects": [{"type": "volume", "source": )" + source +
           R"(, "transfer": {"points": [{"value": 0, "color": [1, 1, 1], "opacity": 0},
               {"value": 1, "color": [1, 1, 1], "opacity": 1}]}}]})";
}

} // namespace

TEST_CASE("signed and float voxels map their file's own range to [0, 1]", "[volume]") {
    const auto dir = test::tempDir("types");
    // int8 two's complement: -128 is the minimum (0), 127 the maximum (1), -1 is 127/255.
    test::writeBytes(dir / "i8.raw", {0x80, 0xff, 0x00, 0x7f});
    const VoxelGrid i8 = loadRawVolume(dir / "i8.raw", {4, 1, 1}, VoxelType::Int8);
    CHECK(i8.at(0, 0, 0) == 0.0f);
    CHECK(i8.at(1, 0, 0) == Approx(127.0 / 255.0));
    CHECK(i8.at(2, 0, 0) == Approx(128.0 / 255.0));
    CHECK(i8.at(3, 0, 0) == 1.0f);
    // int16 Hounsfield units: air -1024 is 0, bone 3071 is 1, water 0 lies at 1024/4095.
    test::writeBytes(dir / "i16.raw", int16Bytes({-1024, 0, 3071}));
    const VoxelGrid i16 = loadRawVolume(dir / "i16.raw", {3, 1, 1}, VoxelType::Int16);
    CHECK(i16.at(0, 0, 0) == 0.0f);
    CHECK(i16.at(1, 0, 0) == Approx(1024.0 / 4095.0));
    CHECK(i16.at(2, 0, 0) == 1.0f);
    // float32: (v - (-2)) / 8.
    test::writeBytes(dir / "f32.raw", float32Bytes({-2.0f, 0.0f, 2.0f, 6.0f}));
    const VoxelGrid f32 = loadRawVolume(dir / "f32.raw", {2, 2, 1}, VoxelType::Float32);
    CHECK(f32.at(0, 0, 0) == 0.0f);
    CHECK(f32.at(1, 0, 0) == Approx(0.25));
    CHECK(f32.at(0, 1, 0) == Approx(0.5));
    CHECK(f32.at(1, 1, 0) == 1.0f);
    // The float extremes span more than a float: still [0, 1], no overflow.
    const float big = std::numeric_limits<float>::max();
    test::writeBytes(dir / "wide.raw", float32Bytes({-big, 0.0f, big}));
    const VoxelGrid wide = loadRawVolume(dir / "wide.raw", {3, 1, 1}, VoxelType::Float32);
    CHECK(wide.at(1, 0, 0) == Approx(0.5));
    CHECK_NOTHROW(validateGrid(wide, "wide"));
    // A constant file has no range: 0 everywhere, as an all-zero uint16 file.
    test::writeBytes(dir / "flat.raw", int16Bytes({-5, -5}));
    const VoxelGrid flat = loadRawVolume(dir / "flat.raw", {2, 1, 1}, VoxelType::Int16);
    CHECK(flat.values == std::vector<float>{0.0f, 0.0f});
    for (const VoxelGrid* g : {&i8, &i16, &f32, &flat}) CHECK_NOTHROW(validateGrid(*g, "grid"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("a window maps [lo, hi] to [0, 1] for any voxel type, clamped", "[volume]") {
    const auto dir = test::tempDir("window");
    test::writeBytes(dir / "ct.raw", int16Bytes({-1024, 500, 3071}));
    const VoxelGrid ct =
        loadRawVolume(dir / "ct.raw", {3, 1, 1}, VoxelType::Int16, VoxelWindow{-1000, 2000});
    CHECK(ct.at(0, 0, 0) == 0.0f); // below the window
    CHECK(ct.at(1, 0, 0) == Approx(0.5));
    CHECK(ct.at(2, 0, 0) == 1.0f); // above it
    test::writeBytes(dir / "u8.raw", {50, 255});
    const VoxelGrid u8 =
        loadRawVolume(dir / "u8.raw", {2, 1, 1}, VoxelType::Uint8, VoxelWindow{0, 100});
    CHECK(u8.at(0, 0, 0) == Approx(0.5));
    CHECK(u8.at(1, 0, 0) == 1.0f);
    CHECK_THROWS_WITH(loadRawVolume(dir / "u8.raw", {2, 1, 1}, VoxelType::Uint8, VoxelWindow{3, 3}),
                      Contains("u8.raw: window [3, 3]") && Contains("first below the second"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("bad voxels and sizes of the new types are one-line errors naming the culprit",
          "[volume]") {
    const auto dir = test::tempDir("badtypes");
    test::writeBytes(dir / "nan.raw", float32Bytes({0.0f, std::nanf(""), 1.0f, 2.0f}));
    CHECK_THROWS_WITH(loadRawVolume(dir / "nan.raw", {2, 2, 1}, VoxelType::Float32),
                      Contains("nan.raw: voxel (1, 0, 0) is nan"));
    test::writeBytes(dir / "inf.raw",
                     float32Bytes({0.0f, 1.0f, std::numeric_limits<float>::infinity()}));
    CHECK_THROWS_WITH(loadRawVolume(dir / "inf.raw", {1, 1, 3}, VoxelType::Float32),
                      Contains("voxel (0, 0, 2) is inf"));
    // 3 int16 voxels are 6 bytes; as float32 they would need 12.
    test::writeBytes(dir / "short.raw", int16Bytes({1, 2, 3}));
    CHECK_THROWS_WITH(loadRawVolume(dir / "short.raw", {3, 1, 1}, VoxelType::Float32),
                      Contains("3x1x1 of float32 need 12 bytes, the file has 6"));
    CHECK(bytesPerVoxel(VoxelType::Int8) == 1);
    CHECK(bytesPerVoxel(VoxelType::Int16) == 2);
    CHECK(bytesPerVoxel(VoxelType::Float32) == 4);
    for (const VoxelType t : allVoxelTypes()) CHECK(parseVoxelType(toString(t)) == t);
    // Found by fuzz_scene_json: a procedural resolution of 1500 asked for 13.5 GB. Every grid
    // holds at most 2^28 voxels (1 GiB of floats), files and procedural alike.
    CHECK_THROWS_WITH(sampleMarschnerLobb(1500),
                      Contains("marschner-lobb: resolution 1500: dims 1500x1500x1500 are "
                               "3375000000 voxels, more than the 268435456"));
    CHECK_NOTHROW(checkGridDims({2048, 2048, 64}, "flat")); // exactly 2^28
    CHECK_THROWS_WITH(checkGridDims({2048, 2048, 65}, "big"), Contains("big: dims 2048x2048x65"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("volume scenes: int16 with a window from JSON, framed without a camera", "[volume]") {
    const auto dir = test::tempDir("scene-types");
    test::writeBytes(dir / "ct.raw", int16Bytes({-1024, 500, 3071, 0, 0, 0, 0, 0}));
    const std::string source =
        R"({"file": "ct.raw", "dims": [2, 2, 2], "type": "int16", "spacing": [1, 2, 3], "window": [-1000, 2000]})";
    const scene::Scene framed =
        scene::parseSceneJson(volumeScene("", source), "v.json", dir, 64, 48);
    REQUIRE(framed.volume);
    CHECK(framed.volume->grid.at(1, 0, 0) == Approx(0.5));
    // Framed as a glTF file is: a perspective camera at the box's centre, whose near and far
    // bracket the box (half extent 1 x 2 x 3, its bounding sphere radius sqrt(14)).
    CHECK(framed.camera.type == scene::CameraType::perspective);
    CHECK(framed.camera.target.z == Approx(0.0));
    const double distance = glm::length(framed.camera.eye - framed.camera.target);
    CHECK(framed.camera.nearPlane < distance - std::sqrt(14.0));
    CHECK(framed.camera.farPlane > distance + std::sqrt(14.0));
    // A perspective camera without near and far gets them from the volume's box: the nearest
    // corner region is 4 - 3 = 1 away along z, the farthest corner beyond 4 + 3.
    const scene::Scene fitted = scene::parseSceneJson(
        volumeScene(R"("camera": {"type": "perspective", "eye": [0, 0, 4], "target": [0, 0, 0]},)",
                    source),
        "v.json", dir, 64, 48);
    CHECK(fitted.camera.nearPlane == Approx(0.9));
    CHECK(fitted.camera.farPlane > 7.0);
    CHECK(fitted.camera.farPlane < 8.0);
    // Bad types and windows name the field.
    const auto fails = [&](const std::string& src, const char* fragment) {
        CHECK_THROWS_WITH(scene::parseSceneJson(volumeScene("", src), "v.json", dir, 64, 48),
                          Contains(fragment));
    };
    fails(R"({"file": "ct.raw", "dims": [2, 2, 2], "type": "float64"})",
          "objects[0].source.type: unknown voxel type \"float64\" (known: uint8, int8");
    fails(R"({"file": "ct.raw", "dims": [2, 2, 2], "type": "int16", "window": [2, 1]})",
          "objects[0].source.window: lo must be below hi");
    fails(R"({"file": "ct.raw", "dims": [2, 2, 2], "type": "int16", "window": [1]})",
          "objects[0].source.window: expected 2 numbers");
    fails(R"({"file": "ct.raw", "dims": [2, 2, 2], "type": "float32"})",
          "need 32 bytes, the file has 16");
    std::filesystem::remove_all(dir);
}
