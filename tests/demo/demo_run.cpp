#include "demo_run.hpp"

#include <stb_image.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <catch2/catch.hpp>

#include "test_files.hpp"
#include "weave/io/image_io.hpp"

namespace weave::demotest {

namespace {

// Inside xvfb-run: twm in the background, the demo once twm's icon manager exists (so the
// demo's window is managed from its first map), then twm killed; the demo's status is kept.
std::string underTwm(const std::string& demo) {
    return "sh -c 'LC_ALL=C twm -f " WEAVE_DEMO_TWMRC " >/dev/null 2>&1 & wm=$!; "
           "for i in $(seq 50); do xwininfo -name \"TWM Icon Manager\" >/dev/null 2>&1 && "
           "break; sleep 0.1; done; " +
           demo + "; status=$?; kill $wm; exit $status'";
}

} // namespace

std::filesystem::path tempDir(const std::string& tag) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("weave_demo_" + tag + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

Run runDemo(const std::string& arguments, Display display) {
    static int counter = 0;
    const auto dir = tempDir("run" + std::to_string(counter++));
    std::string command = std::string(WEAVE_DEMO_BINARY) + " " + arguments;
    const std::string xvfb = "xvfb-run -a -s '-screen 0 1024x768x24' ";
    if (display == Display::Xvfb) command = xvfb + "timeout 120 " + command;
    if (display == Display::XvfbTwm) command = xvfb + underTwm("timeout 120 " + command);
    if (display == Display::None) command = "env -u DISPLAY -u WAYLAND_DISPLAY " + command;
    command += " >" + (dir / "out").string() + " 2>" + (dir / "err").string() + " </dev/null";
    const int raw = std::system(command.c_str());
    Run run;
    run.status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    run.out = weave::test::readWholeFile(dir / "out");
    run.err = weave::test::readWholeFile(dir / "err");
    std::filesystem::remove_all(dir);
    return run;
}

bool haveXvfb() {
    return std::system("command -v xvfb-run >/dev/null 2>&1") == 0;
}

bool haveTwm() {
    return std::system("command -v twm >/dev/null 2>&1 && command -v xwininfo >/dev/null 2>&1") ==
           0;
}

Rgb8 readPng(const std::string& path) {
    Rgb8 image;
    int channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &image.width, &image.height, &channels, 3);
    REQUIRE(data != nullptr);
    image.pixels.assign(data, data + std::size_t(image.width) * image.height * 3);
    stbi_image_free(data);
    return image;
}

int encode(float linear) {
    return static_cast<int>(std::lround(255.0f * io::linearToSrgb(linear)));
}

double matchFraction(const Rgb8& shot, const io::Image& pane, int x0, int x1, int y0, int y1) {
    int match = 0, total = 0;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            const unsigned char* s = shot.at(x, y);
            const io::Rgba& p = pane.at(x, y);
            const bool same = std::abs(s[0] - encode(p.r)) <= 1 &&
                              std::abs(s[1] - encode(p.g)) <= 1 &&
                              std::abs(s[2] - encode(p.b)) <= 1;
            match += same ? 1 : 0;
            ++total;
        }
    }
    return double(match) / total;
}

void checkTwoPaneScreenshot(const Rgb8& shot, const io::Image& left, const io::Image& right) {
    const int W = shot.width, H = shot.height;
    REQUIRE(left.width() == W);
    REQUIRE(left.height() == H);
    REQUIRE(right.width() == W);
    REQUIRE(right.height() == H);

    // Not blank: the fence over the checkerboard spans most of the byte range.
    int lo = 255, hi = 0;
    for (unsigned char v : shot.pixels) {
        lo = std::min<int>(lo, v);
        hi = std::max<int>(hi, v);
    }
    CHECK(hi - lo > 100);

    // The schemes differ: the Accumulation Buffer aliases the sub-pixel wires where
    // interleaving turns it into noise, so many pixels differ by more than a few bytes.
    int differing = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
            differing += std::abs(encode(left.at(x, y).g) - encode(right.at(x, y).g)) > 4 ? 1 : 0;
    CHECK(differing > W * H / 50);

    // Between the pane labels (top) and the HUD (bottom), the left strip is the left pane's
    // image and the right strip the right pane's, pixel for pixel; and not the other's.
    const int y0 = 28, y1 = H / 2;
    CHECK(matchFraction(shot, left, 4, W / 2 - 4, y0, y1) > 0.99);
    CHECK(matchFraction(shot, right, W / 2 + 4, W - 4, y0, y1) > 0.99);
    CHECK(matchFraction(shot, right, 4, W / 2 - 4, y0, y1) < 0.95);
    CHECK(matchFraction(shot, left, W / 2 + 4, W - 4, y0, y1) < 0.95);
}

} // namespace weave::demotest
