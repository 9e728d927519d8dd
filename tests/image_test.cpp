// image.cpp's failure paths: a full disk, a directory in the way, long names and stale
// temporaries leave every existing file as it was; PNG headers are judged before any pixel
// memory is taken (a forged size, another format, grayscale or 16-bit); alpha survives a round
// trip byte for byte; the memory left is bounded by the process's limits.
#include "image.hpp"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace gt;
namespace fs = std::filesystem;

namespace {

// A fresh directory per test (ctest runs each test in its own process, maybe in parallel).
struct TempDir {
    fs::path path;
    TempDir() {
        const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
        path = fs::temp_directory_path() /
               ("gltexlab_image_test_" + std::to_string(getpid()) + "_" + info->name());
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    std::string operator/(const std::string &name) const { return (path / name).string(); }
};

std::string slurp(const std::string &path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}
void spit(const std::string &path, const std::string &bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}
std::vector<std::string> names(const fs::path &dir) {
    std::vector<std::string> n;
    for (const auto &e : fs::directory_iterator(dir))
        n.push_back(e.path().filename().string());
    std::sort(n.begin(), n.end());
    return n;
}

// Throws? Then its message, else "".
template <class F> std::string error_of(F &&f) {
    try {
        f();
    } catch (const std::exception &e) {
        return e.what();
    }
    return "";
}

Image gradient(int w, int h, std::uint8_t alpha) {
    Image img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t *p = img.pixel(x, y);
            p[0] = static_cast<std::uint8_t>(x * 7 + y);
            p[1] = static_cast<std::uint8_t>(200 + x);
            p[2] = static_cast<std::uint8_t>(y * 13);
            p[3] = alpha;
        }
    return img;
}

// PNG files made byte by byte (stored deflate blocks), so a test can state any header.
std::uint32_t crc32(const std::string &bytes) {
    std::uint32_t c = 0xffffffffu;
    for (unsigned char b : bytes) {
        c ^= b;
        for (int k = 0; k < 8; ++k)
            c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return ~c;
}
std::string be32(std::uint32_t v) {
    return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
            static_cast<char>(v)};
}
std::string chunk(const std::string &type, const std::string &data) {
    return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32(type + data));
}
std::string zlib_stored(const std::string &raw) {
    std::string z = "\x78\x01";
    std::uint32_t a = 1, b = 0;
    for (unsigned char c : raw) {
        a = (a + c) % 65521;
        b = (b + a) % 65521;
    }
    for (size_t at = 0;;) {
        const size_t n = std::min<size_t>(65535, raw.size() - at);
        const bool last = at + n == raw.size();
        z += static_cast<char>(last);
        z += static_cast<char>(n & 0xff);
        z += static_cast<char>(n >> 8);
        z += static_cast<char>(~n & 0xff);
        z += static_cast<char>((~n >> 8) & 0xff);
        z += raw.substr(at, n);
        at += n;
        if (last) break;
    }
    return z + be32(b << 16 | a);
}
// width x height, bit depth, color type; pixel data all `fill` (filter byte 0 per row), or
// only the first idat_bytes of it when that is given.
std::string png(std::uint32_t w, std::uint32_t h, int depth, int type, size_t raw_bytes) {
    const std::string ihdr = be32(w) + be32(h) + static_cast<char>(depth) +
                             static_cast<char>(type) + std::string(3, '\0');
    return "\x89PNG\r\n\x1a\n" + chunk("IHDR", ihdr) +
           chunk("IDAT", zlib_stored(std::string(raw_bytes, '\0'))) + chunk("IEND", "");
}
std::string png(std::uint32_t w, std::uint32_t h, int depth, int type) {
    const int channels[] = {1, 0, 3, 1, 2, 0, 4};
    const size_t row = 1 + (static_cast<size_t>(w) * channels[type] * depth + 7) / 8;
    return png(w, h, depth, type, row * h);
}

} // namespace

TEST(ImageWrite, RoundTripKeepsEveryByteAlphaIncluded) {
    // OpenImageIO premultiplies on reading and divides by alpha on writing unless told not
    // to; GL's bytes must come back as they were.
    TempDir dir;
    for (int alpha : {0, 1, 77, 128, 254, 255}) {
        const Image img = gradient(5, 3, static_cast<std::uint8_t>(alpha));
        write_png(dir / "a.png", img);
        const Image back = read_png(dir / "a.png");
        EXPECT_EQ(back.width, 5);
        EXPECT_EQ(back.height, 3);
        EXPECT_EQ(back.rgba, img.rgba) << "alpha " << alpha;
    }
}

TEST(ImageWrite, BothEncodingsKeepEveryByteAndTheKeptOneIsSmaller) {
    // PngEncoding::fast (outputs) and ::small (golden images) differ in zlib level and row
    // filter only: the same bytes come back from both, and small is smaller on a smooth image
    // (row filters are what make a gradient compress).
    Image img(256, 64);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            for (int c = 0; c < 4; ++c)
                img.pixel(x, y)[c] = static_cast<std::uint8_t>((x * (c + 1) + y * 3) & 255);
    const std::vector<std::uint8_t> fast = encode_png(img, PngEncoding::fast);
    const std::vector<std::uint8_t> small = encode_png(img, PngEncoding::small);
    EXPECT_EQ(decode_png("fast", fast.data(), fast.size(), img.width, img.height).rgba, img.rgba);
    EXPECT_EQ(decode_png("small", small.data(), small.size(), img.width, img.height).rgba,
              img.rgba);
    EXPECT_LT(small.size(), fast.size());
}

TEST(ImageWrite, FullDiskLeavesTheOldFileAndNamesTheNewOne) {
    TempDir dir;
    const std::string path = dir / "golden.png";
    write_png(path, gradient(16, 16, 255));
    const std::string before = slurp(path);
    // A file-size limit makes write() fail with EFBIG, as a full disk fails with ENOSPC.
    struct rlimit old {};
    ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
    const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit small = old;
    small.rlim_cur = 16;
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
    const std::string png_error = error_of([&] { write_png(path, gradient(64, 64, 255)); });
    const std::string csv_error =
        error_of([&] { write_file(dir / "report.csv", std::string(100, 'x')); });
    setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, old_handler);
    EXPECT_NE(png_error.find(path + ": cannot write: File too large"), std::string::npos)
        << png_error;
    EXPECT_NE(csv_error.find("report.csv: cannot write: File too large"), std::string::npos)
        << csv_error;
    EXPECT_EQ(slurp(path), before);
    EXPECT_EQ(names(dir.path), std::vector<std::string>{"golden.png"}); // no temporary left
}

TEST(ImageWrite, ADirectoryInTheWayGivesTheRealReason) {
    TempDir dir;
    fs::create_directories(dir / "x.png");
    const std::string e = error_of([&] { write_png(dir / "x.png", gradient(2, 2, 255)); });
    EXPECT_EQ(e, (dir / "x.png") + ": cannot replace: Is a directory");
    EXPECT_EQ(names(dir.path), std::vector<std::string>{"x.png"});
}

TEST(ImageWrite, MissingDirectoryIsNamed) {
    const std::string e = error_of([] { write_png("/nonexistent-dir/x.png", Image(1, 1)); });
    EXPECT_NE(
        e.find("/nonexistent-dir/x.png: cannot write: directory /nonexistent-dir does not exist"),
        std::string::npos)
        << e;
}

TEST(ImageWrite, TheLongestLegalNameWorks) {
    TempDir dir;
    const std::string name = std::string(251, 'a') + ".png"; // NAME_MAX is 255
    write_png(dir / name, gradient(3, 3, 255));
    EXPECT_EQ(names(dir.path), std::vector<std::string>{name});
}

TEST(ImageWrite, NewFilesGetTheUmasksPermissions) {
    TempDir dir;
    const mode_t mask = umask(022);
    umask(mask);
    write_png(dir / "a.png", gradient(2, 2, 255));
    struct stat st {};
    ASSERT_EQ(stat((dir / "a.png").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask); // not mkstemp's 0600
}

TEST(ImageWrite, StaleTemporariesOfOursAreRemovedOthersKept) {
    TempDir dir;
    const auto hour_ago = fs::file_time_type::clock::now() - std::chrono::hours(1);
    const auto later = fs::file_time_type::clock::now() + std::chrono::hours(1);
    const std::string dead = "99999999"; // above any pid_max: no such process
    auto make = [&](const std::string &name, fs::file_time_type t) {
        spit(dir / name, "partial");
        fs::last_write_time(dir / name, t);
    };
    make(".gt-" + dead + "-a1B2c3.tmp", hour_ago);                      // stale: removed
    make("wrap-repeat.png.tmp" + dead, hour_ago);                       // old naming: removed
    make(".gt-" + std::to_string(getppid()) + "-a1B2c3.tmp", hour_ago); // writer alive: kept
    make(".gt-" + dead + "-zzzzzz.tmp", later);                         // newer than us: kept
    make("notes.tmp", hour_ago);                                        // not ours: kept
    make(".gt-abc-a1B2c3.tmp", hour_ago);                               // not our pattern: kept
    write_png(dir / "a.png", gradient(2, 2, 255));
    std::vector<std::string> kept{".gt-" + dead + "-zzzzzz.tmp",
                                  ".gt-" + std::to_string(getppid()) + "-a1B2c3.tmp",
                                  ".gt-abc-a1B2c3.tmp", "a.png", "notes.tmp"};
    std::sort(kept.begin(), kept.end());
    EXPECT_EQ(names(dir.path), kept);
}

TEST(ImageRead, TheFileOfAnyFailureIsNamed) {
    TempDir dir;
    const std::string p = dir / "g.png";
    auto read_error = [&](const std::string &bytes) {
        spit(p, bytes);
        return error_of([&] { read_png(p); });
    };
    EXPECT_EQ(read_error(""), p + ": is empty (0 bytes)");
    EXPECT_EQ(read_error("not a png\n"),
              p + ": is not a PNG file (it does not start with the PNG signature)");
    EXPECT_EQ(read_error("\x89PNG"), p + ": is a truncated PNG (4 bytes)");
    EXPECT_EQ(read_error(png(4, 4, 8, 6).substr(0, 20)),
              p + ": is a truncated PNG (20 bytes, no complete header)");
    EXPECT_EQ(read_error("GIF89a....."), p + ": is a GIF file, not a PNG");
    EXPECT_EQ(read_error(png(0, 4, 8, 6)), p + ": is a corrupt PNG (its header claims 0x4 pixels)");
    std::string interlace7 = png(4, 4, 8, 6);
    interlace7[28] = 7;
    interlace7.replace(29, 4, be32(crc32(interlace7.substr(12, 17))));
    EXPECT_EQ(read_error(interlace7),
              p + ": is a corrupt PNG (compression method 0, filter method 0, interlace method 7)");
    EXPECT_EQ(read_error(png(4, 4, 5, 6, 10)),
              p + ": is a corrupt PNG (bit depth 5 with color type 6)");
    const std::string whole = png(64, 64, 8, 6);
    EXPECT_EQ(read_error(whole.substr(0, 1000)),
              p + ": is a truncated PNG (1000 bytes, its IDAT chunk at byte 33 runs past the end)");
    EXPECT_EQ(read_error(whole.substr(0, whole.size() - 12)),
              p + ": is a truncated PNG (" + std::to_string(whole.size() - 12) +
                  " bytes, no IEND chunk)");
    std::string damaged = whole;
    damaged[500] ^= 0x20;
    EXPECT_EQ(read_error(damaged),
              p + ": is a corrupt PNG (its IDAT chunk at byte 33 fails its CRC)");
    // Damage inside the compressed data, each with a CRC to match: named by the reader itself,
    // one line, and nothing from libpng on stderr.
    auto with_idat = [&](const std::string &zdata) {
        const std::string ihdr = be32(64) + be32(64) + '\x08' + '\x06' + std::string(3, '\0');
        return "\x89PNG\r\n\x1a\n" + chunk("IHDR", ihdr) + chunk("IDAT", zdata) + chunk("IEND", "");
    };
    const std::string raw(64 * (1 + 64 * 4), '\0');
    const std::string good = zlib_stored(raw);
    const std::string corrupt = p + ": is a corrupt PNG (its compressed image data ";
    std::string bad_header = good;
    bad_header[1] = 0x7f; // zlib header check bits fail
    std::string bad_block = good;
    bad_block[2] = 0x06; // block type 3, reserved
    std::string bad_adler = good;
    bad_adler[bad_adler.size() - 1] ^= 1;
    const std::string short_raw(raw.size() - 1, '\0');
    ::testing::internal::CaptureStderr();
    EXPECT_EQ(read_error(with_idat(bad_header)), corrupt + "is damaged (zlib: incorrect header check))");
    EXPECT_EQ(read_error(with_idat(bad_block)), corrupt + "is damaged (zlib: invalid block type))");
    EXPECT_EQ(read_error(with_idat(bad_adler)),
              corrupt + "is damaged (zlib: incorrect data check))");
    // Cut 100 bytes: the 4-byte Adler-32 and the last 96 stored bytes.
    EXPECT_EQ(read_error(with_idat(good.substr(0, good.size() - 100))),
              corrupt + "ends early (16352 of 16448 bytes))");
    EXPECT_EQ(read_error(with_idat(zlib_stored(short_raw))),
              corrupt + "holds 16447 of the 16448 bytes its header describes)");
    EXPECT_EQ(read_error(with_idat(zlib_stored(raw + "x"))),
              corrupt + "holds more than the 16448 bytes its header describes)");
    EXPECT_EQ(read_error(with_idat(good + "junk")), corrupt + "has bytes after its end)");
    EXPECT_EQ(read_error(with_idat(good)), ""); // the same stream whole reads
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
    EXPECT_EQ(error_of([&] { read_png(dir / "missing.png"); }),
              (dir / "missing.png") + ": cannot open: No such file or directory");
    EXPECT_EQ(error_of([&] { read_png(dir.path.string()); }),
              dir.path.string() + ": is a directory, not a PNG file");
}

TEST(ImageRead, SaysWhatAGoldenImageThatIsNotRgba8Is) {
    TempDir dir;
    const std::string p = dir / "g.png";
    const std::string hint =
        " PNG; golden images are 8-bit RGBA PNGs written by --update-references";
    const struct {
        int depth, type;
        const char *kind;
    } cases[] = {{16, 0, "16-bit grayscale"},     {8, 0, "8-bit grayscale"},
                 {1, 0, "1-bit grayscale"},       {8, 3, "8-bit palette"},
                 {8, 4, "8-bit grayscale+alpha"}, {16, 2, "16-bit RGB"},
                 {16, 6, "16-bit RGBA"}};
    for (const auto &c : cases) {
        spit(p, png(8, 8, c.depth, c.type));
        EXPECT_EQ(error_of([&] { read_png(p); }), p + ": " + c.kind + hint);
    }
    spit(p, png(8, 8, 8, 2));
    const Image rgb = read_png(p); // 8-bit RGB is fine: alpha 255
    EXPECT_EQ(rgb.rgba[3], 255);
    // A JPEG named .png, as OpenImageIO writes one.
    const std::string jpeg = dir / "photo.png";
    {
        auto out = OIIO::ImageOutput::create("jpeg");
        ASSERT_TRUE(out);
        const Image img = gradient(8, 8, 255);
        ASSERT_TRUE(out->open(jpeg, OIIO::ImageSpec(8, 8, 4, OIIO::TypeDesc::UINT8)));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, img.rgba.data()));
        ASSERT_TRUE(out->close());
    }
    EXPECT_EQ(error_of([&] { read_png(jpeg); }), jpeg + ": is a JPEG file, not a PNG");
}

TEST(ImageRead, AForgedSizeIsRefusedFromTheHeaderAlone) {
    TempDir dir;
    const std::string p = dir / "g.png";
    const auto t0 = std::chrono::steady_clock::now();
    spit(p, png(30000, 30000, 8, 6, 16)); // a 70-byte file
    EXPECT_EQ(error_of([&] { read_png(p); }),
              p + ": claims 30000x30000 pixels, more than any render (at most 16384x16384)");
    spit(p, png(16384, 16384, 8, 6, 16));
    EXPECT_EQ(error_of([&] { read_png(p); }),
              p + ": claims 16384x16384 pixels (1.0 GiB) but holds 27 bytes of image data: "
                  "truncated or corrupt");
    spit(p, png(8, 8, 8, 6));
    EXPECT_EQ(error_of([&] { read_png(p, 4, 4); }), p + ": is 8x8, expected 4x4");
    EXPECT_EQ(read_png(p, 8, 8).width, 8);
    // The header is enough: no pixel memory, so well under a second.
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(1));
}

TEST(ImageRead, DecodesFromMemoryUnderItsName) {
    const std::string bytes = png(3, 2, 8, 6);
    const Image img =
        decode_png("buffer", reinterpret_cast<const std::uint8_t *>(bytes.data()), bytes.size());
    EXPECT_EQ(img.width, 3);
    EXPECT_EQ(img.height, 2);
    EXPECT_EQ(error_of([] { decode_png("buffer", nullptr, 0); }), "buffer: is empty (0 bytes)");
}

TEST(Memory, TheTightestLimitIsNamed) {
    const MemoryAvailable free = available_memory();
    EXPECT_GT(free.bytes, 0u);
    EXPECT_FALSE(free.limit.empty());
    struct rlimit old {};
    ASSERT_EQ(getrlimit(RLIMIT_DATA, &old), 0);
    // 64 MiB above what the process has now.
    std::ifstream status("/proc/self/status");
    std::uint64_t data_kb = 0;
    for (std::string line; std::getline(status, line);)
        if (line.rfind("VmData:", 0) == 0) data_kb = std::stoull(line.substr(7));
    ASSERT_GT(data_kb, 0u);
    struct rlimit tight = old;
    tight.rlim_cur = data_kb * 1024 + (64u << 20);
    ASSERT_EQ(setrlimit(RLIMIT_DATA, &tight), 0);
    const MemoryAvailable limited = available_memory();
    setrlimit(RLIMIT_DATA, &old);
    EXPECT_EQ(limited.limit, "ulimit -d");
    EXPECT_LE(limited.bytes, 64u << 20);
    EXPECT_GT(limited.bytes, 32u << 20);
}
