#include "image.hpp"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

namespace gt {

namespace fs = std::filesystem;
OIIO_NAMESPACE_USING

void write_png(const std::string &path, const Image &image) {
    const fs::path parent = fs::path(path).parent_path();
    if (!parent.empty() && !fs::is_directory(parent))
        throw std::runtime_error(path + ": cannot write: directory " + parent.string() +
                                 " does not exist");
    const std::string tmp = path + ".tmp" + std::to_string(getpid());
    auto out = ImageOutput::create("png");
    if (!out) throw std::runtime_error(path + ": OpenImageIO has no PNG writer");
    ImageSpec spec(image.width, image.height, 4, TypeDesc::UINT8);
    if (!out->open(tmp, spec)) throw std::runtime_error(path + ": " + out->geterror());
    // GL rows are bottom-up; start at the last row and step backwards.
    const auto stride = static_cast<stride_t>(image.width) * 4;
    const std::uint8_t *last_row = image.rgba.data() + stride * (image.height - 1);
    const bool ok = out->write_image(TypeDesc::UINT8, last_row, AutoStride, -stride);
    const bool closed = out->close();
    std::error_code ec;
    if (!ok || !closed) {
        fs::remove(tmp, ec);
        throw std::runtime_error(path + ": " + out->geterror());
    }
    fs::rename(tmp, path, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw std::runtime_error(path + ": cannot replace: " + ec.message());
    }
}

Image read_png(const std::string &path) {
    auto in = ImageInput::open(path);
    if (!in) throw std::runtime_error(path + ": " + OIIO::geterror());
    const ImageSpec &spec = in->spec();
    Image image(spec.width, spec.height);
    std::vector<std::uint8_t> pixels(static_cast<size_t>(spec.width) * spec.height *
                                     spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, TypeDesc::UINT8, pixels.data()))
        throw std::runtime_error(path + ": " + in->geterror());
    for (int y = 0; y < spec.height; ++y) {
        for (int x = 0; x < spec.width; ++x) {
            const std::uint8_t *src =
                &pixels[(static_cast<size_t>(spec.height - 1 - y) * spec.width + x) *
                        spec.nchannels];
            std::uint8_t *dst = image.pixel(x, y);
            const int n = spec.nchannels;
            const bool gray = n < 3; // gray (and gray + alpha) widens to RGB
            for (int c = 0; c < 3; ++c)
                dst[c] = src[gray ? 0 : c];
            dst[3] = n == 4 ? src[3] : n == 2 ? src[1] : 255;
        }
    }
    return image;
}

bool file_exists(const std::string &path) {
    return fs::exists(path);
}

void make_directories(const std::string &path) {
    std::error_code ec;
    fs::create_directories(path, ec);
    if (ec) throw std::runtime_error(path + ": cannot create directory: " + ec.message());
}

} // namespace gt
