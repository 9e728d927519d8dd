// An RGBA8 image as GL reads it back (rows bottom-up), PNG files through OpenImageIO, files
// replaced whole or not at all, and how much memory the process may still take.
#pragma once

#include <cstddef>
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

// The largest width or height a PNG may claim unless a caller expects a size: the largest
// --size a demo renders.
constexpr int kMaxPngDimension = 16384;

// Replaces path with bytes, or leaves whatever was there untouched: the bytes go to a
// temporary file in the same directory (.gt-PID-XXXXXX.tmp, short, so any legal name works),
// every write, fsync and close is checked, then a rename puts it in place. Stale temporaries
// of earlier processes of ours in that directory are removed first. Throws std::runtime_error
// "PATH: <what failed>: <the system's reason>".
void write_file(const std::string &path, const void *data, size_t size);
inline void write_file(const std::string &path, const std::string &bytes) {
    write_file(path, bytes.data(), bytes.size());
}

// How a PNG is compressed (the pixels are the same either way): fast for what a run writes
// again every time (renders, expected, difference and mask images: zlib level 1, no row
// filter, 2-3 ms a 512x512 image where the default took 7-9, 10-40% more bytes), small for
// what is kept in the repository (golden images: zlib level 6, libpng's adaptive filters).
enum class PngEncoding { fast, small };

// The image as PNG bytes (top row first, as image files are; alpha stored as it is).
std::vector<std::uint8_t> encode_png(const Image &image, PngEncoding encoding = PngEncoding::fast);

// encode_png, then write_file.
void write_png(const std::string &path, const Image &image,
               PngEncoding encoding = PngEncoding::fast);

// Reads an 8-bit RGB or RGBA PNG (RGB gets alpha 255), bytes exactly as stored. Anything else
// (another format, grayscale, palette, 16-bit, a size other than expect_width x expect_height
// when those are given, over kMaxPngDimension otherwise, a header claiming more pixels than
// the file can hold) is refused from its header, before any pixel memory is taken.
// Throws std::runtime_error "PATH: <what the file is>".
Image read_png(const std::string &path, int expect_width = 0, int expect_height = 0);

// read_png on bytes in memory; name stands for the file in messages.
Image decode_png(const std::string &name, const std::uint8_t *data, size_t size,
                 int expect_width = 0, int expect_height = 0);

bool file_exists(const std::string &path);
void make_directories(const std::string &path);

// The bytes this process may still allocate: the least of the kernel's MemAvailable, the
// cgroup's memory.max, and the address-space and data limits (ulimit -v, -d), each less what
// is in use. limit names the one that bounds it ("" and SIZE_MAX when none is known).
struct MemoryAvailable {
    std::uint64_t bytes;
    std::string limit;
};
MemoryAvailable available_memory();

} // namespace gt
