// An RGBA8 image as GL reads it back (rows bottom-up), and PNG files through OpenImageIO.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gt {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba; // 4 bytes a pixel, row 0 at the bottom

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgba(static_cast<size_t>(w) * h * 4, 0) {}
    std::uint8_t *pixel(int x, int y) { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
    const std::uint8_t *pixel(int x, int y) const {
        return &rgba[(static_cast<size_t>(y) * width + x) * 4];
    }
};

// Writes a PNG (top row first, as image files are), through a temporary file and a rename, so
// a crash or a full disk never leaves a half-written file where a good one stood.
// Throws std::runtime_error naming the file and the reason.
void write_png(const std::string &path, const Image &image);

// Reads an RGBA8 PNG (any channel count is widened to RGBA). Throws on failure.
Image read_png(const std::string &path);

bool file_exists(const std::string &path);
void make_directories(const std::string &path);

} // namespace gt
