// Running the real weave-demo binary for tests: in an Xvfb server (optionally with a window
// manager), as-is, or with no display; and reading back what it wrote.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "weave/io/image.hpp"

namespace weave::demotest {

struct Run {
    int status = -1;
    std::string out, err;
};

enum class Display {
    AsIs,    // the caller's environment
    Xvfb,    // a fresh Xvfb server, no window manager (as CI has)
    XvfbTwm, // a fresh Xvfb server with twm (tests/demo/twmrc) managing the window
    None,    // no display variables at all
};

// A fresh empty folder under the temp directory, named after `tag` and this process.
std::filesystem::path tempDir(const std::string& tag);

// The demo with `arguments` (shell-quoted as needed; under XvfbTwm without single quotes,
// which the twm wrapper uses). Under Xvfb the demo runs with `timeout` inside xvfb-run, so
// that xvfb-run cleans its server (and twm) up whatever the demo does.
Run runDemo(const std::string& arguments, Display display);

bool haveXvfb();
bool haveTwm();

struct Rgb8 {
    int width = 0, height = 0;
    std::vector<unsigned char> pixels; // RGB
    const unsigned char* at(int x, int y) const {
        return &pixels[3 * (std::size_t(y) * width + x)];
    }
};

// Catch REQUIREs that the file loads.
Rgb8 readPng(const std::string& path);

// 8-bit sRGB encoding of a linear value, as the demo writes pane pixels to the swapchain.
int encode(float linear);

// Fraction of the pixels of rows [y0, y1), columns [x0, x1) where the screenshot equals the
// pane's sRGB encoding to within one step of 8-bit rounding.
double matchFraction(const Rgb8& shot, const io::Image& pane, int x0, int x1, int y0, int y1);

// Catch CHECKs for a two-pane screenshot of a size-matched pair of pane images: not blank,
// the panes differ, and each half (between the labels and the HUD) is its pane's image and
// not the other's.
void checkTwoPaneScreenshot(const Rgb8& shot, const io::Image& left, const io::Image& right);

} // namespace weave::demotest
