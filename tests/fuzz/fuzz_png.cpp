// Fuzz target: PNG bytes through decode_png, the path every golden image takes. Whatever the
// bytes, it returns an image of the size it says or throws std::runtime_error whose message is
// one line naming the input; anything else (another exception, a crash, a sanitizer report)
// is a finding. Each input is tried as it is and with its chunk CRCs made right.
#include "fuzz_check.hpp"
#include "image.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

std::uint32_t crc32(const std::uint8_t *p, size_t n) {
    std::uint32_t c = 0xffffffffu;
    for (size_t i = 0; i < n; ++i) {
        c ^= p[i];
        for (int k = 0; k < 8; ++k)
            c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return ~c;
}

// The input with every whole chunk's CRC made right, so that mutations get past the CRC check
// into OpenImageIO and libpng instead of all stopping there.
std::vector<std::uint8_t> with_crcs_fixed(const std::uint8_t *data, size_t size) {
    std::vector<std::uint8_t> b(data, data + size);
    for (size_t at = 8; at + 12 <= b.size();) {
        const std::uint32_t n =
            std::uint32_t{b[at]} << 24 | b[at + 1] << 16 | b[at + 2] << 8 | b[at + 3];
        if (n > b.size() - at - 12) break;
        const std::uint32_t c = crc32(&b[at + 4], 4 + n);
        for (int k = 0; k < 4; ++k)
            b[at + 8 + n + k] = static_cast<std::uint8_t>(c >> (24 - 8 * k));
        at += 12 + n;
    }
    return b;
}

void check(const std::uint8_t *data, size_t size) {
    try {
        const gt::Image image = gt::decode_png("input.png", data, size);
        FUZZ_CHECK(image.width > 0 && image.height > 0);
        FUZZ_CHECK(image.width <= gt::kMaxPngDimension && image.height <= gt::kMaxPngDimension);
        FUZZ_CHECK(image.rgba.size() == static_cast<size_t>(image.width) * image.height * 4);
    } catch (const std::runtime_error &e) {
        const std::string what = e.what();
        FUZZ_CHECK(what.rfind("input.png: ", 0) == 0);
        FUZZ_CHECK(what.find('\n') == std::string::npos);
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, size_t size) {
    check(data, size);
    const std::vector<std::uint8_t> fixed = with_crcs_fixed(data, size);
    check(fixed.data(), fixed.size());
    return 0;
}
