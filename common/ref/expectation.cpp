#include "expectation.hpp"

#include "cpu.hpp"
#include "filter.hpp"
#include "gl_tokens.hpp"
#include "precision.hpp"
#include "row_pool.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <new>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include <sys/mman.h>

#if GT_REF_AVX2_KERNELS
#include <immintrin.h>
#endif

namespace gt::ref {

namespace {
std::atomic<int> g_ideal_threads{0};
}

void set_ideal_threads(int threads) {
    g_ideal_threads = std::clamp(threads, 0, 8);
}

namespace {
constexpr size_t kIdealAlignment = 64;        // a cache line
constexpr size_t kHugePage = size_t(2) << 20; // x86-64's transparent huge page
constexpr size_t kPooledBlocks = 4;           // freed large ideals kept for the next ones

static_assert(std::is_trivially_default_constructible_v<Color> &&
                  std::is_trivially_destructible_v<Color>,
              "the ideal image is raw, unwritten storage (see ideal_)");

// Large ideals (from 4 MiB: a 512x512 image is 8 MiB) live in huge pages, asked for with
// MADV_HUGEPAGE, and a freed one is kept for the next expectation of its size. In 4 KiB pages
// a frame's 2048 pages each cost a TLB miss, whose page walk under virtualisation (two levels
// of page tables) made the trilinear ideal twice as slow (10.3 against 4.9 ms a 512x512 frame,
// one thread, on the 2-core VM of docs/benchmark.md), by which physical pages a process got.
// Kept, a block's pages are faulted in once per process, not once per variant.
struct LargeBlocks {
    std::mutex mutex;
    std::vector<std::pair<void *, size_t>> free; // block, bytes
};
LargeBlocks &large_blocks() {
    static LargeBlocks *blocks = new LargeBlocks; // never destroyed: freed during exit
    return *blocks;
}

size_t ideal_bytes(int width, int height) {
    if (width < 0 || height < 0) throw std::invalid_argument("reference: negative image size");
    const size_t pixels = static_cast<size_t>(width) * static_cast<size_t>(height);
    if (pixels > (SIZE_MAX - kHugePage) / sizeof(Color)) throw std::bad_alloc();
    const size_t bytes = pixels * sizeof(Color);
    const size_t unit = bytes >= 2 * kHugePage ? kHugePage : kIdealAlignment;
    // aligned_alloc wants a multiple of the alignment; at least one line for an empty image.
    return std::max(unit, (bytes + unit - 1) / unit * unit);
}

Color *allocate_ideal(size_t bytes) {
    const bool large = bytes >= 2 * kHugePage;
    if (large) {
        LargeBlocks &blocks = large_blocks();
        const std::lock_guard<std::mutex> lock(blocks.mutex);
        for (auto it = blocks.free.begin(); it != blocks.free.end(); ++it)
            if (it->second == bytes) {
                void *p = it->first;
                blocks.free.erase(it);
                return static_cast<Color *>(p);
            }
    }
    void *p = std::aligned_alloc(large ? kHugePage : kIdealAlignment, bytes);
    if (!p) throw std::bad_alloc();
#if defined(MADV_HUGEPAGE)
    if (large) madvise(p, bytes, MADV_HUGEPAGE); // advice: without it, 4 KiB pages still work
#endif
    return static_cast<Color *>(p);
}
} // namespace

void Expectation::FreeAligned::operator()(Color *p) const {
    if (bytes >= 2 * kHugePage) {
        LargeBlocks &blocks = large_blocks();
        const std::lock_guard<std::mutex> lock(blocks.mutex);
        if (blocks.free.size() < kPooledBlocks) {
            blocks.free.emplace_back(p, bytes);
            return;
        }
    }
    std::free(p);
}

Expectation::Expectation(int width, int height)
    : width_(width), height_(height), ideal_(nullptr, FreeAligned{ideal_bytes(width, height)}),
      source_(static_cast<size_t>(width) * static_cast<size_t>(height)) {
    ideal_.reset(allocate_ideal(ideal_.get_deleter().bytes));
}

void Expectation::check(int x, int y) const {
    if (x < 0 || y < 0 || x >= width_ || y >= height_)
        throw std::out_of_range("reference: pixel (" + std::to_string(x) + ", " +
                                std::to_string(y) + ") is outside the image");
}

void Expectation::set_color(int x, int y, const Color &c, const std::string &source) {
    check(x, y);
    ideal_[index(x, y)] = c;
    // Callers give one source for many pixels in a row: compare with the newest first.
    std::uint32_t label = 0;
    if (!source.empty()) {
        auto it = std::find(labels_.rbegin(), labels_.rend(), source);
        if (it == labels_.rend()) {
            if (labels_.size() >= Source::kIndexLimit)
                throw std::length_error("reference: too many colour sources in one image");
            labels_.push_back(source);
            label = static_cast<std::uint32_t>(labels_.size() - 1);
        } else {
            label = static_cast<std::uint32_t>(labels_.rend() - it - 1);
        }
    }
    source_[index(x, y)] = Source{Kind::color, label};
}

std::string describe_color(const Color &c) {
    char s[96];
    std::snprintf(s, sizeof s, "(%.6g, %.6g, %.6g, %.6g)", c.r / 255, c.g / 255, c.b / 255,
                  c.a / 255);
    return s;
}

std::string describe_texture(const Texture &tex, const Sampler &smp) {
    std::string d = token_name(tex.target);
    if (tex.level_count() > 0) {
        const Level &l = tex.level(std::min(smp.base_level, tex.level_count() - 1));
        const int dims = tex.dimensions();
        d += " " + std::to_string(l.width);
        if (dims >= 2) d += "x" + std::to_string(l.height);
        if (dims == 3) d += "x" + std::to_string(l.depth);
    }
    d += " " + token_name(tex.base_format);
    if (tex.level_count() > 1) d += " (" + std::to_string(tex.level_count()) + " levels)";
    d += ", min " + token_name(smp.min_filter) + ", mag " + token_name(smp.mag_filter) + ", wrap";
    const int wraps[3] = {smp.wrap_s, smp.wrap_t, smp.wrap_r};
    bool border = false;
    for (int a = 0; a < std::max(1, tex.dimensions()); ++a) {
        d += " " + token_name(wraps[a]);
        border = border || wraps[a] == GL_CLAMP_TO_BORDER || wraps[a] == GL_CLAMP;
    }
    if (border) d += ", border " + describe_color(smp.border);
    if (smp.max_anisotropy > 1) {
        char a[32];
        std::snprintf(a, sizeof a, ", anisotropy %g", smp.max_anisotropy);
        d += a;
    }
    if (smp.lod_bias != 0) {
        char b[32];
        std::snprintf(b, sizeof b, ", LOD bias %g", smp.lod_bias);
        d += b;
    }
    return d;
}

namespace {
// One texture lookup at one pixel, with its lambda range and coordinate error given.
class TextureLookupModel : public PixelModel {
  public:
    explicit TextureLookupModel(const TextureLookup &l) : l_(l) {}
    Color ideal(int, int) const override {
        return sample_lod(*l_.texture, l_.sampler, l_.face, l_.str, l_.lambda);
    }
    std::string describe(int, int) const override {
        char at[96];
        std::snprintf(at, sizeof at, " at (%.6g, %.6g, %.6g)", l_.str.x, l_.str.y, l_.str.z);
        return "texture (" + describe_texture(*l_.texture, l_.sampler) + ")" + at + ", GL_REPLACE";
    }
    ColorRange bounds(int, int) const override {
        return sample_lod_range(*l_.texture, l_.sampler, l_.face, l_.str, l_.lambda_range.lo,
                                l_.lambda_range.hi, l_.coord_error);
    }

  private:
    TextureLookup l_;
};
} // namespace

void Expectation::set_texture_lookup(int x, int y, const TextureLookup &in) {
    if (!in.texture || in.texture->level_count() == 0)
        throw std::invalid_argument("reference: texture has no image");
    if (in.sampler.max_anisotropy > 1)
        throw std::invalid_argument("reference: an anisotropic lookup needs its footprint: "
                                    "describe the pixels with a projective map or a scene");
    check_complete(*in.texture, in.sampler);
    set_model(x, y, 1, 1, std::make_shared<TextureLookupModel>(in));
}

void Expectation::set_texture_sample(int x, int y, const std::shared_ptr<const Texture> &tex,
                                     const Sampler &smp, glm::dvec3 str,
                                     const TexelDerivatives *candidates, int count,
                                     glm::dvec3 coord_error) {
    TextureLookup l{tex,
                    smp,
                    str,
                    0,
                    lambda_from_rho(rho_exact(candidates[0]), smp),
                    lambda_range(candidates, count, smp),
                    coord_error};
    set_texture_lookup(x, y, l);
}

void Expectation::set_model(int x0, int y0, int w, int h, std::shared_ptr<const PixelModel> model) {
    if (w <= 0 || h <= 0) return;
    check(x0, y0);
    check(x0 + w - 1, y0 + h - 1);
    if (models_.size() >= Source::kIndexLimit)
        throw std::length_error("reference: too many pixel models in one image");
    const Source src{Kind::model, static_cast<std::uint32_t>(models_.size())};
    models_.push_back(model);
    // Threads pay off from about a 128x128 region; each row is written by one of them, as one
    // thread computes it.
    const int chosen = g_ideal_threads;
    const int threads =
        static_cast<long>(w) * h < 16384 ? 1
        : chosen > 0
            ? chosen
            : static_cast<int>(std::max(1u, std::min(8u, std::thread::hardware_concurrency())));
    run_rows(h, threads, [&](int row) {
        const int y = y0 + row;
        model->ideal_row(y, x0, x0 + w, &ideal_[index(x0, y)]);
        std::fill(source_.begin() + static_cast<std::ptrdiff_t>(index(x0, y)),
                  source_.begin() + static_cast<std::ptrdiff_t>(index(x0 + w, y)), src);
    });
}

std::string Expectation::describe(int x, int y) const {
    check(x, y);
    const Source &src = source_[index(x, y)];
    switch (src.kind()) {
    case Kind::color: {
        const std::string &label = labels_[src.model()];
        return (label.empty() ? std::string("plain colour") : label) + " " +
               describe_color(ideal_[index(x, y)]);
    }
    case Kind::model:
        return models_[src.model()]->describe(x, y);
    default:
        return "nothing (the reference does not describe this pixel)";
    }
}

namespace {
#if GT_REF_AVX2_KERNELS
// byte_bounds' rounding, four channels at once: ceil (floor), then clamp(v, 0, 255) as
// max(v, 0) then min(v, 255) (equal for every v but NaN, up to the sign of a zero, which the
// conversion drops), converted exactly (integers in [0, 255]). A NaN takes the scalar loop.
// The halves are loaded as they are stored (128 bits each), for store forwarding.
__attribute__((target("avx2"))) bool round_bytes_avx2(const ColorRange &r, glm::u8vec4 &lo,
                                                      glm::u8vec4 &hi) {
    const __m256d l = _mm256_set_m128d(_mm_loadu_pd(&r.lo[2]), _mm_loadu_pd(&r.lo[0]));
    const __m256d h = _mm256_set_m128d(_mm_loadu_pd(&r.hi[2]), _mm_loadu_pd(&r.hi[0]));
    if (_mm256_movemask_pd(_mm256_cmp_pd(l, h, _CMP_UNORD_Q)) != 0) return false;
    const __m256d zero = _mm256_setzero_pd(), top = _mm256_set1_pd(255.0);
    const __m256d cl = _mm256_min_pd(
        _mm256_max_pd(_mm256_round_pd(l, _MM_FROUND_TO_POS_INF | _MM_FROUND_NO_EXC), zero), top);
    const __m256d fh = _mm256_min_pd(
        _mm256_max_pd(_mm256_round_pd(h, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC), zero), top);
    const __m128i both = _mm_packus_epi32(_mm256_cvttpd_epi32(cl), _mm256_cvttpd_epi32(fh));
    const std::uint64_t bytes =
        static_cast<std::uint64_t>(_mm_cvtsi128_si64(_mm_packus_epi16(both, _mm_setzero_si128())));
    std::memcpy(&lo, &bytes, 4);
    std::memcpy(&hi, reinterpret_cast<const unsigned char *>(&bytes) + 4, 4);
    return true;
}
#endif
} // namespace

void Expectation::byte_bounds(int x, int y, glm::u8vec4 &lo, glm::u8vec4 &hi) const {
    const Source &src = source_[index(x, y)];
    ColorRange r;
    if (src.kind() == Kind::model) {
        r = models_[src.model()]->bounds(x, y);
    } else if (src.kind() == Kind::color) {
        // A float colour: the framebuffer's rounding of the float GL computes for it.
        const Color &c = ideal_[index(x, y)];
        for (int k = 0; k < 4; ++k) {
            const double slack = kFramebufferRounding + float_color_latitude(c[k]);
            r.lo[k] = c[k] - slack;
            r.hi[k] = c[k] + slack;
        }
    } else {
        lo = glm::u8vec4(255); // an unset pixel accepts nothing
        hi = glm::u8vec4(0);
        return;
    }
#if GT_REF_AVX2_KERNELS
    if (cpu_has_avx2() && round_bytes_avx2(r, lo, hi)) return;
#endif
    for (int c = 0; c < 4; ++c) {
        lo[c] = static_cast<std::uint8_t>(std::clamp(std::ceil(r.lo[c]), 0.0, 255.0));
        hi[c] = static_cast<std::uint8_t>(std::clamp(std::floor(r.hi[c]), 0.0, 255.0));
    }
}

} // namespace gt::ref
