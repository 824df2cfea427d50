#include "weave/io/image_io.hpp"

#include <ImfArray.h>
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace weave::io {

namespace {

// Writes to a temporary name first and renames, so a failed write never leaves a
// truncated file under the requested name.
template <typename Write>
void writeAtomically(const std::string& path, Write&& write) {
    const std::string temporary = path + ".partial";
    try {
        write(temporary);
    } catch (...) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw;
    }
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec) {
        std::filesystem::remove(temporary, ec);
        throw ImageIoError(path + ": cannot write: " + ec.message());
    }
}

} // namespace

void writeExr(const Image& image, const std::string& path) {
    if (image.empty()) throw ImageIoError(path + ": refusing to write an empty image");
    writeAtomically(path, [&](const std::string& target) {
        try {
            Imf::Header header(image.width(), image.height());
            header.compression() = Imf::ZIP_COMPRESSION;
            for (const char* name : {"R", "G", "B", "A"})
                header.channels().insert(name, Imf::Channel(Imf::FLOAT));
            Imf::OutputFile file(target.c_str(), header);
            Imf::FrameBuffer frame;
            auto* base = const_cast<char*>(reinterpret_cast<const char*>(image.data()));
            const std::size_t xStride = sizeof(Rgba);
            const std::size_t yStride = sizeof(Rgba) * std::size_t(image.width());
            frame.insert("R", Imf::Slice(Imf::FLOAT, base + 0 * sizeof(float), xStride, yStride));
            frame.insert("G", Imf::Slice(Imf::FLOAT, base + 1 * sizeof(float), xStride, yStride));
            frame.insert("B", Imf::Slice(Imf::FLOAT, base + 2 * sizeof(float), xStride, yStride));
            frame.insert("A", Imf::Slice(Imf::FLOAT, base + 3 * sizeof(float), xStride, yStride));
            file.setFrameBuffer(frame);
            file.writePixels(image.height());
        } catch (const std::exception& e) {
            throw ImageIoError(path + ": cannot write OpenEXR: " + e.what());
        }
    });
}

Image readExr(const std::string& path) {
    try {
        Imf::InputFile file(path.c_str());
        const Imath::Box2i window = file.header().dataWindow();
        const int width = window.max.x - window.min.x + 1;
        const int height = window.max.y - window.min.y + 1;
        Image image(width, height, Rgba{0, 0, 0, 1});
        char* base = reinterpret_cast<char*>(image.data()) -
                     (std::ptrdiff_t(window.min.x) + std::ptrdiff_t(window.min.y) * width) *
                         std::ptrdiff_t(sizeof(Rgba));
        const std::size_t xStride = sizeof(Rgba);
        const std::size_t yStride = sizeof(Rgba) * std::size_t(width);
        Imf::FrameBuffer frame;
        const char* names[] = {"R", "G", "B", "A"};
        for (int c = 0; c < 4; ++c)
            frame.insert(names[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), xStride,
                                              yStride, 1, 1, c == 3 ? 1.0 : 0.0));
        file.setFrameBuffer(frame);
        file.readPixels(window.min.y, window.max.y);
        return image;
    } catch (const ImageIoError&) {
        throw;
    } catch (const std::exception& e) {
        throw ImageIoError(path + ": cannot read OpenEXR: " + e.what());
    }
}

void writePng8(const std::vector<std::uint8_t>& pixels, int width, int height, int channels,
               const std::string& path) {
    if (width < 1 || height < 1 || (channels != 1 && channels != 3 && channels != 4) ||
        pixels.size() != std::size_t(width) * std::size_t(height) * std::size_t(channels))
        throw ImageIoError(path + ": PNG pixel buffer does not match its size");
    writeAtomically(path, [&](const std::string& target) {
        if (stbi_write_png(target.c_str(), width, height, channels, pixels.data(),
                           width * channels) == 0)
            throw ImageIoError(path + ": cannot write PNG");
    });
}

void writePng(const Image& image, const std::string& path) {
    std::vector<std::uint8_t> bytes(image.pixelCount() * 4);
    for (std::size_t i = 0; i < image.pixelCount(); ++i) {
        const Rgba& p = image.data()[i];
        const float alpha = std::isfinite(p.a) ? std::clamp(p.a, 0.0f, 1.0f) : 0.0f;
        const float channels[4] = {linearToSrgb(p.r), linearToSrgb(p.g), linearToSrgb(p.b), alpha};
        for (int c = 0; c < 4; ++c)
            bytes[i * 4 + std::size_t(c)] =
                static_cast<std::uint8_t>(std::lround(channels[c] * 255.0f));
    }
    writePng8(bytes, image.width(), image.height(), 4, path);
}

void writeImage(const Image& image, const std::string& path) {
    const std::string ext = std::filesystem::path(path).extension().string();
    if (ext == ".exr") return writeExr(image, path);
    if (ext == ".png") return writePng(image, path);
    throw ImageIoError(path + ": unknown image extension '" + ext + "' (expected .exr or .png)");
}

} // namespace weave::io
