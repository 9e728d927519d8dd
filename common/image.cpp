#include "image.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <new>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

namespace gt {

namespace fs = std::filesystem;
OIIO_NAMESPACE_USING

namespace {

// Taken before main(): a temporary of ours older than this is not being written by a process
// started after us.
const fs::file_time_type process_start = fs::file_time_type::clock::now();

std::string errno_text(int err) {
    return std::strerror(err);
}

std::string one_line(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r'))
        s.pop_back();
    for (size_t p; (p = s.find('\n')) != std::string::npos;)
        s.replace(p, 1, "; ");
    return s;
}

std::string megabytes(double bytes) {
    char text[32];
    if (bytes >= 1024.0 * 1024 * 1024)
        snprintf(text, sizeof text, "%.1f GiB", bytes / (1024.0 * 1024 * 1024));
    else if (bytes >= 1024.0 * 1024)
        snprintf(text, sizeof text, "%.1f MiB", bytes / (1024.0 * 1024));
    else
        snprintf(text, sizeof text, "%.0f bytes", bytes);
    return text;
}

bool all_digits(const std::string &s) {
    return !s.empty() &&
           std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// The process id in a temporary's name if it is one of ours: ".gt-PID-XXXXXX.tmp", or
// "NAME.png.tmpPID" as versions before it wrote them. 0 otherwise.
long temporary_owner(const std::string &name) {
    const std::string prefix = ".gt-", suffix = ".tmp";
    std::string pid;
    if (name.size() > prefix.size() + 8 + suffix.size() &&
        name.compare(0, prefix.size(), prefix) == 0 &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
        const std::string middle =
            name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
        if (middle[middle.size() - 7] == '-') pid = middle.substr(0, middle.size() - 7);
    } else {
        const auto at = name.rfind(".png.tmp");
        if (at != std::string::npos && at > 0) pid = name.substr(at + 8);
    }
    if (!all_digits(pid) || pid.size() > 9) return 0;
    return std::stol(pid);
}

// Removes our temporaries that a process which has gone left behind (an interrupted write):
// older than this process, and their writer no longer running. Once a directory a process.
void remove_stale_temporaries(const fs::path &dir) {
    static std::mutex lock;
    static std::set<std::string> done;
    {
        const std::lock_guard<std::mutex> guard(lock);
        if (!done.insert(dir.string()).second) return;
    }
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const long pid = temporary_owner(it->path().filename().string());
        if (pid <= 0 || pid == getpid()) continue;
        if (kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM) continue; // still running
        std::error_code ec2;
        if (!it->is_regular_file(ec2) || it->last_write_time(ec2) >= process_start || ec2) continue;
        fs::remove(it->path(), ec2); // best effort: a leftover we cannot remove is harmless
    }
}

mode_t new_file_mode() {
    // What open(O_CREAT, 0666) would give; mkstemp makes 0600. The umask from /proc (Linux
    // 4.7 on), as setting and restoring it would race with other threads creating files.
    static const mode_t mode = [] {
        std::ifstream status("/proc/self/status");
        for (std::string line; std::getline(status, line);) {
            if (line.compare(0, 6, "Umask:") != 0) continue;
            const unsigned long mask = std::strtoul(line.c_str() + 6, nullptr, 8);
            return static_cast<mode_t>(0666 & ~mask);
        }
        const mode_t mask = umask(022);
        umask(mask);
        return static_cast<mode_t>(0666 & ~mask);
    }();
    return mode;
}

std::uint32_t be32(const std::uint8_t *p) {
    return static_cast<std::uint32_t>(p[0]) << 24 | static_cast<std::uint32_t>(p[1]) << 16 |
           static_cast<std::uint32_t>(p[2]) << 8 | p[3];
}

// PNG's CRC-32 (ISO 3309), as each chunk stores it over its type and data.
std::uint32_t crc32(const std::uint8_t *p, size_t n) {
    static const auto table = [] {
        std::array<std::uint32_t, 256> t{};
        for (std::uint32_t i = 0; i < 256; ++i) {
            std::uint32_t c = i;
            for (int k = 0; k < 8; ++k)
                c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
            t[i] = c;
        }
        return t;
    }();
    std::uint32_t c = 0xffffffffu;
    for (size_t i = 0; i < n; ++i)
        c = table[(c ^ p[i]) & 0xff] ^ (c >> 8);
    return c ^ 0xffffffffu;
}

const std::uint8_t kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

bool starts_with(const std::uint8_t *data, size_t size, const char *magic, size_t n) {
    return size >= n && std::memcmp(data, magic, n) == 0;
}

// What a file that is not a PNG is, from its first bytes.
std::string not_png(const std::uint8_t *data, size_t size) {
    if (size == 0) return "is empty (0 bytes)";
    if (size < 8 && std::memcmp(data, kPngSignature, size) == 0)
        return "is a truncated PNG (" + std::to_string(size) + " bytes)";
    if (starts_with(data, size, "\xff\xd8\xff", 3)) return "is a JPEG file, not a PNG";
    if (starts_with(data, size, "GIF8", 4)) return "is a GIF file, not a PNG";
    if (starts_with(data, size, "II*\0", 4) || starts_with(data, size, "MM\0*", 4))
        return "is a TIFF file, not a PNG";
    if (starts_with(data, size, "RIFF", 4) && size >= 12 && std::memcmp(data + 8, "WEBP", 4) == 0)
        return "is a WebP file, not a PNG";
    if (starts_with(data, size, "v/1\x01", 4)) return "is an OpenEXR file, not a PNG";
    if (starts_with(data, size, "BM", 2) && size >= 26) return "is a BMP file, not a PNG";
    return "is not a PNG file (it does not start with the PNG signature)";
}

// A chunk's four-byte type for a message: letters as they are, anything else as \xNN (a
// damaged file may have a line break there), so the message stays one line.
std::string chunk_type(const std::uint8_t *p) {
    std::string t;
    for (int i = 0; i < 4; ++i) {
        if ((p[i] >= 'A' && p[i] <= 'Z') || (p[i] >= 'a' && p[i] <= 'z')) {
            t += static_cast<char>(p[i]);
        } else {
            char hex[8];
            snprintf(hex, sizeof hex, "\\x%02x", p[i]);
            t += hex;
        }
    }
    return t;
}

// Inflates the IDAT stream into a small scratch buffer and counts the bytes: "" when it is one
// complete zlib stream of exactly `raw` bytes, else what is wrong with it. Done here so that a
// damaged stream is named in our one line, never in libpng's own message on stderr.
std::string inflate_check(const std::vector<std::pair<const std::uint8_t *, std::uint32_t>> &chunks,
                          double raw) {
    z_stream z{};
    if (inflateInit(&z) != Z_OK) return "cannot be checked (zlib: inflateInit failed)";
    std::uint8_t scratch[1 << 14];
    double produced = 0;
    size_t next = 0; // the next chunk to feed
    std::string why;
    for (;;) {
        if (z.avail_in == 0 && next < chunks.size()) {
            z.next_in = const_cast<std::uint8_t *>(chunks[next].first);
            z.avail_in = chunks[next++].second;
        }
        z.next_out = scratch;
        z.avail_out = sizeof scratch;
        const int rc = inflate(&z, Z_NO_FLUSH);
        produced += static_cast<double>(sizeof scratch - z.avail_out);
        char text[160];
        if (produced > raw) {
            snprintf(text, sizeof text, "holds more than the %.0f bytes its header describes", raw);
            why = text;
        } else if (rc == Z_STREAM_END) {
            bool trailing = z.avail_in > 0;
            for (size_t c = next; c < chunks.size(); ++c) trailing = trailing || chunks[c].second > 0;
            if (trailing) {
                why = "has bytes after its end";
            } else if (produced < raw) {
                snprintf(text, sizeof text, "holds %.0f of the %.0f bytes its header describes",
                         produced, raw);
                why = text;
            }
        } else if (rc == Z_BUF_ERROR || (rc == Z_OK && z.avail_in == 0 && next == chunks.size() &&
                                         z.avail_out != 0)) {
            if (z.avail_in == 0 && next == chunks.size()) {
                snprintf(text, sizeof text, "ends early (%.0f of %.0f bytes)", produced, raw);
                why = text;
            } else {
                continue; // zlib wants more input or more room: feed it
            }
        } else if (rc != Z_OK) {
            why = std::string("is damaged (zlib: ") +
                  (z.msg ? z.msg : "error " + std::to_string(rc)) + ")";
        } else {
            continue;
        }
        break;
    }
    inflateEnd(&z);
    return why;
}

struct PngHeader {
    int width, height, channels;
};

// Everything read_png refuses that the file's header shows, before any pixel is decoded.
PngHeader check_png_header(const std::string &name, const std::uint8_t *data, size_t size,
                           int expect_width, int expect_height) {
    auto fail = [&](const std::string &what) { throw std::runtime_error(name + ": " + what); };
    if (size < 8 || std::memcmp(data, kPngSignature, 8) != 0) fail(not_png(data, size));
    // The IHDR chunk must come first: length 13, "IHDR", width, height, depth, color type,
    // compression, filter, interlace, CRC.
    if (size < 33)
        fail("is a truncated PNG (" + std::to_string(size) + " bytes, no complete header)");
    if (be32(data + 8) != 13 || std::memcmp(data + 12, "IHDR", 4) != 0)
        fail("is a corrupt PNG (its first chunk is not an IHDR header)");
    const std::uint32_t w = be32(data + 16), h = be32(data + 20);
    const int depth = data[24], type = data[25];
    if (w == 0 || h == 0 || w > 0x7fffffffu || h > 0x7fffffffu)
        fail("is a corrupt PNG (its header claims " + std::to_string(w) + "x" + std::to_string(h) +
             " pixels)");
    const char *kind = nullptr;
    bool valid_depth = false;
    switch (type) {
    case 0:
        kind = "grayscale";
        valid_depth = depth == 1 || depth == 2 || depth == 4 || depth == 8 || depth == 16;
        break;
    case 2:
        kind = "RGB";
        valid_depth = depth == 8 || depth == 16;
        break;
    case 3:
        kind = "palette";
        valid_depth = depth == 1 || depth == 2 || depth == 4 || depth == 8;
        break;
    case 4:
        kind = "grayscale+alpha";
        valid_depth = depth == 8 || depth == 16;
        break;
    case 6:
        kind = "RGBA";
        valid_depth = depth == 8 || depth == 16;
        break;
    }
    if (data[26] != 0 || data[27] != 0 || data[28] > 1)
        fail("is a corrupt PNG (compression method " + std::to_string(data[26]) +
             ", filter method " + std::to_string(data[27]) + ", interlace method " +
             std::to_string(data[28]) + ")");
    if (!kind || !valid_depth)
        fail("is a corrupt PNG (bit depth " + std::to_string(depth) + " with color type " +
             std::to_string(type) + ")");
    if (depth != 8 || (type != 2 && type != 6))
        fail(std::to_string(depth) + "-bit " + kind +
             " PNG; golden images are 8-bit RGBA PNGs written by --update-references");
    const std::string claimed = std::to_string(w) + "x" + std::to_string(h);
    if (expect_width > 0 && expect_height > 0) {
        if (w != static_cast<std::uint32_t>(expect_width) ||
            h != static_cast<std::uint32_t>(expect_height))
            fail("is " + claimed + ", expected " + std::to_string(expect_width) + "x" +
                 std::to_string(expect_height));
    } else if (w > static_cast<std::uint32_t>(kMaxPngDimension) ||
               h > static_cast<std::uint32_t>(kMaxPngDimension)) {
        fail("claims " + claimed + " pixels, more than any render (at most " +
             std::to_string(kMaxPngDimension) + "x" + std::to_string(kMaxPngDimension) + ")");
    }
    // Every chunk whole and its CRC right, up to IEND: a cut or damaged file is said to be
    // one here rather than by libpng (which prints its own line on stderr).
    double idat = 0;
    std::vector<std::pair<const std::uint8_t *, std::uint32_t>> idat_chunks;
    size_t at = 8;
    for (bool end = false; !end;) {
        if (at + 12 > size)
            fail("is a truncated PNG (" + std::to_string(size) + " bytes, no IEND chunk)");
        const std::uint32_t length = be32(data + at);
        if (length > 0x7fffffffu || length > size - at - 12)
            fail("is a truncated PNG (" + std::to_string(size) + " bytes, its " +
                 chunk_type(data + at + 4) + " chunk at byte " + std::to_string(at) +
                 " runs past the end)");
        if (crc32(data + at + 4, 4 + length) != be32(data + at + 8 + length))
            fail("is a corrupt PNG (its " + chunk_type(data + at + 4) + " chunk at byte " +
                 std::to_string(at) + " fails its CRC)");
        if (std::memcmp(data + at + 4, "IDAT", 4) == 0) {
            idat += length;
            idat_chunks.push_back({data + at + 8, length});
        }
        end = std::memcmp(data + at + 4, "IEND", 4) == 0;
        at += 12 + static_cast<size_t>(length);
    }
    // Deflate expands at most 1032-fold, so the IDAT bytes bound what the file can hold: a
    // header claiming more is a forged or broken file, refused before allocating for it.
    const int channels = type == 6 ? 4 : 3;
    const double raw = static_cast<double>(h) * (1.0 + static_cast<double>(w) * channels);
    if (raw > 1032.0 * idat + 1032.0)
        fail("claims " + claimed + " pixels (" + megabytes(raw) + ") but holds " + megabytes(idat) +
             " of image data: truncated or corrupt");
    if (const std::string why = inflate_check(idat_chunks, raw); !why.empty())
        fail("is a corrupt PNG (its compressed image data " + why + ")");
    return {static_cast<int>(w), static_cast<int>(h), channels};
}

} // namespace

void write_file(const std::string &path, const void *data, size_t size) {
    const fs::path target(path);
    const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    std::error_code ec;
    if (!fs::is_directory(parent, ec))
        throw std::runtime_error(path + ": cannot write: directory " + parent.string() +
                                 " does not exist");
    remove_stale_temporaries(parent);
    std::string tmp = (parent / (".gt-" + std::to_string(getpid()) + "-XXXXXX.tmp")).string();
    const int fd = mkostemps(tmp.data(), 4, O_CLOEXEC);
    if (fd < 0) {
        const int err = errno;
        throw std::runtime_error(path + ": cannot create a temporary file in " + parent.string() +
                                 ": " + errno_text(err));
    }
    // Every failure below keeps its errno before the cleanup can overwrite it.
    auto fail = [&](const char *what, int err) {
        if (fd >= 0) close(fd);
        unlink(tmp.c_str());
        throw std::runtime_error(path + ": " + what + ": " + errno_text(err));
    };
    if (fchmod(fd, new_file_mode()) != 0) fail("cannot set permissions", errno);
    const char *p = static_cast<const char *>(data);
    for (size_t left = size; left > 0;) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) fail("cannot write", errno);
        if (n == 0) fail("cannot write", EIO); // a regular file never takes nothing
        p += n;
        left -= static_cast<size_t>(n);
    }
    if (fsync(fd) != 0) fail("cannot write (fsync)", errno);
    const int closed = close(fd);
    const int close_err = errno;
    if (closed != 0) {
        unlink(tmp.c_str());
        throw std::runtime_error(path + ": cannot write (close): " + errno_text(close_err));
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const int err = errno;
        unlink(tmp.c_str());
        throw std::runtime_error(path + ": cannot replace: " + errno_text(err));
    }
}

std::vector<std::uint8_t> encode_png(const Image &image, PngEncoding encoding) {
    // In memory, so that every byte reaches the file through write_file's checked calls:
    // OpenImageIO's own PNG file writer reports success on a full disk.
    std::vector<std::uint8_t> bytes;
    Filesystem::IOVecOutput proxy(bytes);
    auto out = ImageOutput::create("png");
    if (!out) throw std::runtime_error("OpenImageIO has no PNG writer");
    ImageSpec spec(image.width, image.height, 4, TypeDesc::UINT8);
    Filesystem::IOProxy *proxy_ptr = &proxy;
    spec.attribute("oiio:ioproxy", TypeDesc::PTR, &proxy_ptr);
    // GL's bytes as they are: otherwise OpenImageIO divides color by alpha on the way out.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (encoding == PngEncoding::fast) {
        spec.attribute("png:compressionLevel", 1);
        spec.attribute("png:filter", 0x08); // libpng's PNG_FILTER_NONE
    }
    if (!out->open("memory.png", spec))
        throw std::runtime_error("cannot encode PNG: " + one_line(out->geterror()));
    // GL rows are bottom-up; start at the last row and step backwards.
    const auto stride = static_cast<stride_t>(image.width) * 4;
    const std::uint8_t *last_row = image.rgba.data() + stride * (image.height - 1);
    const bool ok = out->write_image(TypeDesc::UINT8, last_row, AutoStride, -stride);
    const bool closed = out->close();
    if (!ok || !closed) throw std::runtime_error("cannot encode PNG: " + one_line(out->geterror()));
    return bytes;
}

void write_png(const std::string &path, const Image &image, PngEncoding encoding) {
    std::vector<std::uint8_t> bytes;
    try {
        bytes = encode_png(image, encoding);
    } catch (const std::bad_alloc &) {
        throw std::runtime_error(path + ": not enough memory to encode a " +
                                 std::to_string(image.width) + "x" + std::to_string(image.height) +
                                 " PNG");
    } catch (const std::runtime_error &e) {
        throw std::runtime_error(path + ": " + e.what());
    }
    write_file(path, bytes.data(), bytes.size());
}

Image decode_png(const std::string &name, const std::uint8_t *data, size_t size, int expect_width,
                 int expect_height) {
    const PngHeader header = check_png_header(name, data, size, expect_width, expect_height);
    try {
        auto in = ImageInput::create("png");
        if (!in) throw std::runtime_error(name + ": OpenImageIO has no PNG reader");
        Filesystem::IOMemReader proxy(const_cast<std::uint8_t *>(data), size);
        Filesystem::IOProxy *proxy_ptr = &proxy;
        ImageSpec config, spec;
        config.attribute("oiio:ioproxy", TypeDesc::PTR, &proxy_ptr);
        config.attribute("oiio:UnassociatedAlpha", 1); // the stored bytes, not premultiplied
        if (!in->open(name, spec, config))
            throw std::runtime_error(name + ": " + one_line(in->geterror()));
        // A tRNS chunk makes an RGB file four channels; anything else is not what the header
        // promised.
        if (spec.width != header.width || spec.height != header.height ||
            (spec.nchannels != 3 && spec.nchannels != 4) || spec.format != TypeDesc::UINT8)
            throw std::runtime_error(
                name + ": decodes as " + std::to_string(spec.width) + "x" +
                std::to_string(spec.height) + " with " + std::to_string(spec.nchannels) +
                " channels of " + spec.format.c_str() + ", not the 8-bit " +
                std::to_string(header.channels) + "-channel image its header describes");
        Image image(spec.width, spec.height);
        // Straight into the image, bottom row last as GL has it; RGB leaves every fourth byte.
        const auto stride = static_cast<stride_t>(image.width) * 4;
        std::uint8_t *last_row = image.rgba.data() + stride * (image.height - 1);
        if (!in->read_image(0, 0, 0, spec.nchannels, TypeDesc::UINT8, last_row, 4, -stride))
            throw std::runtime_error(name + ": " + one_line(in->geterror()));
        if (spec.nchannels == 3)
            for (size_t i = 3; i < image.rgba.size(); i += 4)
                image.rgba[i] = 255;
        return image;
    } catch (const std::bad_alloc &) {
        throw std::runtime_error(name + ": not enough memory to read a " +
                                 std::to_string(header.width) + "x" +
                                 std::to_string(header.height) + " PNG");
    }
}

Image read_png(const std::string &path, int expect_width, int expect_height) {
    const int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        const int err = errno;
        throw std::runtime_error(path + ": cannot open: " + errno_text(err));
    }
    struct FdCloser {
        int fd;
        ~FdCloser() { close(fd); }
    } closer{fd};
    struct stat st {};
    if (fstat(fd, &st) != 0) {
        const int err = errno;
        throw std::runtime_error(path + ": cannot read: " + errno_text(err));
    }
    if (S_ISDIR(st.st_mode)) throw std::runtime_error(path + ": is a directory, not a PNG file");
    // No PNG of at most kMaxPngDimension squared RGBA is near this even uncompressed.
    const off_t max_size = off_t{2} << 30;
    if (st.st_size > max_size)
        throw std::runtime_error(path + ": is " + megabytes(static_cast<double>(st.st_size)) +
                                 ", larger than any PNG a render writes");
    std::vector<std::uint8_t> bytes;
    try {
        bytes.resize(static_cast<size_t>(st.st_size));
    } catch (const std::bad_alloc &) {
        throw std::runtime_error(path + ": not enough memory to read its " +
                                 megabytes(static_cast<double>(st.st_size)));
    }
    size_t got = 0;
    while (got < bytes.size()) {
        const ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            const int err = errno;
            throw std::runtime_error(path + ": cannot read: " + errno_text(err));
        }
        if (n == 0) break; // shrank while we read: decode what there is
        got += static_cast<size_t>(n);
    }
    bytes.resize(got);
    return decode_png(path, bytes.data(), bytes.size(), expect_width, expect_height);
}

bool file_exists(const std::string &path) {
    return fs::exists(path);
}

void make_directories(const std::string &path) {
    std::error_code ec;
    fs::create_directories(path, ec);
    if (ec) throw std::runtime_error(path + ": cannot create directory: " + ec.message());
}

namespace {

// "Key: 123 kB" from a /proc file, in bytes; false if absent.
bool proc_kb(const char *file, const char *key, std::uint64_t &bytes) {
    std::ifstream in(file);
    const std::string prefix = std::string(key) + ":";
    for (std::string line; std::getline(in, line);) {
        if (line.compare(0, prefix.size(), prefix) != 0) continue;
        std::istringstream value(line.substr(prefix.size()));
        std::uint64_t kb = 0;
        if (!(value >> kb)) return false;
        bytes = kb * 1024;
        return true;
    }
    return false;
}

bool read_number(const fs::path &file, std::uint64_t &value) {
    std::ifstream in(file);
    return static_cast<bool>(in >> value); // "max" fails: no limit
}

} // namespace

MemoryAvailable available_memory() {
    MemoryAvailable m{std::numeric_limits<std::uint64_t>::max(), ""};
    auto consider = [&](std::uint64_t bytes, const char *limit) {
        if (bytes < m.bytes) m = {bytes, limit};
    };
    std::uint64_t v = 0;
    if (proc_kb("/proc/meminfo", "MemAvailable", v)) consider(v, "MemAvailable");
    // cgroup v2: this process's group and every group above it may cap memory.
    std::ifstream groups("/proc/self/cgroup");
    for (std::string line; std::getline(groups, line);) {
        if (line.compare(0, 3, "0::") != 0) continue;
        const fs::path root = "/sys/fs/cgroup";
        for (fs::path dir = root / fs::path(line.substr(3)).relative_path();;
             dir = dir.parent_path()) {
            std::uint64_t max = 0, current = 0;
            if (read_number(dir / "memory.max", max) &&
                read_number(dir / "memory.current", current)) {
                // Page cache the kernel can drop does not count against what is left.
                std::uint64_t reclaimable = 0;
                std::ifstream stat(dir / "memory.stat");
                for (std::string s; std::getline(stat, s);)
                    if (s.compare(0, 14, "inactive_file ") == 0)
                        reclaimable = std::stoull(s.substr(14));
                const std::uint64_t used = current > reclaimable ? current - reclaimable : 0;
                consider(max > used ? max - used : 0, "cgroup memory.max");
            }
            if (dir == root || !dir.has_relative_path() || dir.parent_path() == dir) break;
        }
    }
    struct rlimit r {};
    if (getrlimit(RLIMIT_AS, &r) == 0 && r.rlim_cur != RLIM_INFINITY &&
        proc_kb("/proc/self/status", "VmSize", v))
        consider(r.rlim_cur > v ? r.rlim_cur - v : 0, "ulimit -v");
    if (getrlimit(RLIMIT_DATA, &r) == 0 && r.rlim_cur != RLIM_INFINITY &&
        proc_kb("/proc/self/status", "VmData", v))
        consider(r.rlim_cur > v ? r.rlim_cur - v : 0, "ulimit -d");
    return m;
}

} // namespace gt
