// Reading and writing images. Every function throws ImageIoError with the path and the
// reason on failure; no partial file is left behind as if it were a result.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "weave/io/image.hpp"

namespace weave::io {

class ImageIoError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// OpenEXR with four FLOAT channels R, G, B, A (ZIP compression), values as they are
// (NaN and Inf are written unchanged: the EXR is the measured output).
void writeExr(const Image& image, const std::string& path);
Image readExr(const std::string& path); // any channel type; missing A reads as 1

// PNG, 8 bits per channel: linear values -> sRGB, clamped; NaN writes as 0.
void writePng(const Image& image, const std::string& path);
// PNG of already encoded 8-bit pixels (channels 1, 3 or 4), e.g. plots and spectra.
void writePng8(const std::vector<std::uint8_t>& pixels, int width, int height, int channels,
               const std::string& path);

// Writes by extension: .exr or .png; anything else is an error naming the extension.
void writeImage(const Image& image, const std::string& path);

} // namespace weave::io
