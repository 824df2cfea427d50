// Shared helpers of the render tests: the validated context, images to and from the GPU,
// and image comparisons that leave actual / expected / diff images (EXR + PNG) in
// <working dir>/test-output/ (ctest runs in the build folder; WEAVE_TEST_OUTPUT overrides).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include "../vk/vk_test_context.hpp"
#include "weave/io/image.hpp"
#include "weave/io/image_io.hpp"
#include "weave/resolve/sample_buffer.hpp"
#include "weave/vk/memory.hpp"
#include "weave/vk/transfer.hpp"

namespace weave::render::testing {

using ValidatedContext = vulkan::testing::ValidatedContext;

inline std::filesystem::path testOutputDir() {
    const char* env = std::getenv("WEAVE_TEST_OUTPUT");
    std::filesystem::path dir =
        env && *env ? std::filesystem::path(env) : std::filesystem::current_path() / "test-output";
    std::filesystem::create_directories(dir);
    return dir;
}

inline io::Image toImage(const resolve::RgbaImage& src) {
    io::Image out(src.width, src.height);
    for (int y = 0; y < src.height; ++y) {
        for (int x = 0; x < src.width; ++x) {
            const auto c = src.at(x, y);
            out.at(x, y) = {c[0], c[1], c[2], c[3]};
        }
    }
    return out;
}

// The sample buffer contract's image (frame.hpp) holding `samples`, in GENERAL, ready for a
// compute read after the upload's own barriers.
inline vulkan::Image uploadSampleBuffer(const vulkan::Context& ctx, const resolve::SampleBuffer& s,
                                        vk::ImageUsageFlags extraUsage = {}) {
    vulkan::Image image = vulkan::createImage(
        ctx,
        {.format = vk::Format::eR32G32B32A32Sfloat,
         .extent = {static_cast<uint32_t>(s.texelsX), static_cast<uint32_t>(s.texelsY)},
         .layers = static_cast<uint32_t>(s.layers),
         .usage =
             vk::ImageUsageFlagBits::eStorage | vk::ImageUsageFlagBits::eTransferDst | extraUsage,
         .arrayView = true},
        "test sample buffer");
    vulkan::uploadImage(ctx, image, std::as_bytes(std::span(s.rgba)), vk::ImageLayout::eGeneral);
    return image;
}

struct ImageDifference {
    bool sameSize = false;
    std::size_t badValues = 0; // channels outside the tolerance (NaN counts as bad)
    double maxAbs = 0;
    double maxRel = 0; // |a - e| / max(|e|, tiny)
    std::string where; // the first bad value
    std::string files; // where the images went, when written

    bool ok() const { return sameSize && badValues == 0; }
    std::string describe() const {
        std::ostringstream s;
        s << (sameSize ? "" : "size differs; ") << badValues << " bad values, max abs " << maxAbs
          << ", max rel " << maxRel << (where.empty() ? "" : ", first at " + where)
          << (files.empty() ? "" : "; images: " + files);
        return s.str();
    }
};

// Per channel: |actual - expected| <= absTolerance + relTolerance |expected|. On failure
// writes <name>_{actual,expected,diff}.{exr,png}; diff = |actual - expected| per channel.
inline ImageDifference compareImages(const io::Image& actual, const io::Image& expected,
                                     double absTolerance, double relTolerance,
                                     const std::string& name) {
    ImageDifference d;
    d.sameSize = actual.width() == expected.width() && actual.height() == expected.height();
    if (d.sameSize) {
        for (int y = 0; y < actual.height(); ++y) {
            for (int x = 0; x < actual.width(); ++x) {
                const io::Rgba& a = actual.at(x, y);
                const io::Rgba& e = expected.at(x, y);
                const float av[4] = {a.r, a.g, a.b, a.a}, ev[4] = {e.r, e.g, e.b, e.a};
                for (int c = 0; c < 4; ++c) {
                    const double diff = std::abs(double(av[c]) - double(ev[c]));
                    const bool bad =
                        !(diff <= absTolerance + relTolerance * std::abs(double(ev[c])));
                    if (std::isfinite(diff)) {
                        d.maxAbs = std::max(d.maxAbs, diff);
                        d.maxRel =
                            std::max(d.maxRel, diff / std::max(std::abs(double(ev[c])), 1e-30));
                    }
                    if (bad && d.badValues++ == 0) {
                        std::ostringstream w;
                        w << "(" << x << "," << y << ") channel " << c << ": " << av[c] << " vs "
                          << ev[c];
                        d.where = w.str();
                    }
                }
            }
        }
    }
    if (!d.ok()) {
        const std::filesystem::path dir = testOutputDir();
        const auto write = [&](const io::Image& image, const std::string& suffix) {
            io::writeExr(image, (dir / (name + "_" + suffix + ".exr")).string());
            io::writePng(image, (dir / (name + "_" + suffix + ".png")).string());
        };
        if (!actual.empty()) write(actual, "actual");
        if (!expected.empty()) write(expected, "expected");
        if (d.sameSize && !actual.empty()) {
            io::Image diff(actual.width(), actual.height());
            for (int y = 0; y < actual.height(); ++y) {
                for (int x = 0; x < actual.width(); ++x) {
                    const io::Rgba& a = actual.at(x, y);
                    const io::Rgba& e = expected.at(x, y);
                    diff.at(x, y) = {std::abs(a.r - e.r), std::abs(a.g - e.g), std::abs(a.b - e.b),
                                     std::abs(a.a - e.a)};
                }
            }
            write(diff, "diff");
        }
        d.files = (dir / (name + "_*.{exr,png}")).string();
    }
    return d;
}

} // namespace weave::render::testing
