// Image files: the EXR is the measured output, so it must round-trip exactly.
#include <cmath>
#include <filesystem>
#include <limits>

#include <catch2/catch.hpp>

#include "weave/io/image_io.hpp"

using namespace weave::io;

namespace {
std::string tempPath(const char* name) {
    return (std::filesystem::temp_directory_path() / name).string();
}
} // namespace

TEST_CASE("EXR round trip keeps every float bit, NaN, Inf and 1e30 included") {
    Image image(5, 3);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x)
            image.at(x, y) = {float(x) / 7.0f, float(y) * 1e-7f, 1e30f, 0.5f};
    image.at(2, 1).r = std::numeric_limits<float>::quiet_NaN();
    image.at(3, 2).g = std::numeric_limits<float>::infinity();
    const std::string path = tempPath("weave_io_test.exr");
    writeExr(image, path);
    const Image back = readExr(path);
    REQUIRE(back.width() == 5);
    REQUIRE(back.height() == 3);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 5; ++x) {
            const Rgba a = image.at(x, y), b = back.at(x, y);
            if (x == 2 && y == 1) {
                CHECK(std::isnan(b.r));
            } else {
                CHECK(a.r == b.r);
            }
            CHECK(a.g == b.g); // FLOAT channels: exact, infinity too
            CHECK(a.b == b.b);
            CHECK(a.a == b.a);
        }
    std::filesystem::remove(path);
}

TEST_CASE("PNG encodes sRGB and failures name the path, leaving no file behind") {
    CHECK(linearToSrgb(0.0f) == 0.0f);
    CHECK(linearToSrgb(1.0f) == Approx(1.0f));
    CHECK(linearToSrgb(0.214041f) == Approx(0.5f).margin(1e-4)); // sRGB 0.5 is linear 0.2140
    CHECK(linearToSrgb(std::numeric_limits<float>::quiet_NaN()) == 0.0f);
    CHECK(srgbToLinear(linearToSrgb(0.3f)) == Approx(0.3f).margin(1e-6));

    const std::string path = tempPath("weave_io_test.png");
    writeImage(Image(4, 4, {0.5f, 0.5f, 0.5f, 1.0f}), path);
    CHECK(std::filesystem::file_size(path) > 0);
    std::filesystem::remove(path);

    CHECK_THROWS_WITH(writeImage(Image(2, 2), "/nonexistent-dir/x.png"),
                      Catch::Contains("/nonexistent-dir/x.png"));
    CHECK_FALSE(std::filesystem::exists("/nonexistent-dir/x.png.partial"));
    CHECK_THROWS_WITH(writeImage(Image(2, 2), tempPath("x.tiff")), Catch::Contains("'.tiff'"));
    CHECK_THROWS_WITH(readExr("/nonexistent.exr"), Catch::Contains("/nonexistent.exr"));
    CHECK_THROWS_AS(Image(0, 4), std::invalid_argument);
}
