#include "filter.hpp"

#include "cpu.hpp"
#include "gl_tokens.hpp"
#include "one_cell_avx2.hpp"
#include "precision.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace gt::ref {

bool is_mipmapped(int min_filter) {
    return min_filter != GL_NEAREST && min_filter != GL_LINEAR;
}
int level_filter(int min_filter) {
    return (min_filter == GL_LINEAR || min_filter == GL_LINEAR_MIPMAP_NEAREST ||
            min_filter == GL_LINEAR_MIPMAP_LINEAR)
               ? GL_LINEAR
               : GL_NEAREST;
}
bool linear_between_levels(int min_filter) {
    return min_filter == GL_NEAREST_MIPMAP_LINEAR || min_filter == GL_LINEAR_MIPMAP_LINEAR;
}

namespace {
glm::ivec3 level_size(const Level &l) {
    return {l.width, l.height, l.depth};
}
std::string size_text(glm::ivec3 s, int dims) {
    std::string t = std::to_string(s.x);
    for (int a = 1; a < dims; ++a)
        t += "x" + std::to_string(a == 1 ? s.y : s.z);
    return t;
}
} // namespace

Color border_as_texel(int base_format, const Color &b) {
    switch (base_format) {
    case GL_LUMINANCE:
        return {b.r, b.r, b.r, 255};
    case GL_LUMINANCE_ALPHA:
        return {b.r, b.r, b.r, b.a};
    case GL_ALPHA:
        return {0, 0, 0, b.a};
    case GL_INTENSITY:
        return {b.r, b.r, b.r, b.r};
    case GL_RGB:
        return {b.r, b.g, b.b, 255};
    default:
        return b;
    }
}

Sampler with_texel_border(const Texture &tex, Sampler smp) {
    smp.border = border_as_texel(tex.base_format, smp.border);
    return smp;
}

namespace {
// with_texel_border's sampler without the copy where the border is already the texel's (every
// GL_RGBA texture): smp itself, else scratch holding the copy. The same values either way
// (bit for bit: compared as bytes). The bounds take it per pixel, and copying a sampler whose
// border was just written in unaligned halves stalls the loads that copy it.
const Sampler &texel_border_sampler(const Texture &tex, const Sampler &smp, Sampler &scratch) {
    const Color b = border_as_texel(tex.base_format, smp.border);
    if (std::memcmp(&b, &smp.border, sizeof b) == 0) return smp;
    scratch = smp;
    scratch.border = b;
    return scratch;
}
} // namespace

int last_mip_level(const Texture &tex, const Sampler &smp) {
    const glm::ivec3 size = level_size(tex.level(smp.base_level));
    const int largest = std::max({size.x, size.y, size.z});
    // floor(log2(largest)) for largest >= 2 (the halvings down to 1), else 0.
    const int p =
        smp.base_level + (largest > 1 ? 31 - __builtin_clz(static_cast<unsigned>(largest)) : 0);
    return std::min(p, smp.max_level);
}

void check_complete(const Texture &tex, const Sampler &smp) {
    const bool known_min =
        smp.min_filter == GL_NEAREST || smp.min_filter == GL_LINEAR ||
        smp.min_filter == GL_NEAREST_MIPMAP_NEAREST || smp.min_filter == GL_LINEAR_MIPMAP_NEAREST ||
        smp.min_filter == GL_NEAREST_MIPMAP_LINEAR || smp.min_filter == GL_LINEAR_MIPMAP_LINEAR;
    if (!known_min)
        throw std::invalid_argument("reference: min filter " + token_name(smp.min_filter) +
                                    " is not one of the six of GL_TEXTURE_MIN_FILTER");
    if (smp.mag_filter != GL_NEAREST && smp.mag_filter != GL_LINEAR)
        throw std::invalid_argument("reference: mag filter " + token_name(smp.mag_filter) +
                                    " is not GL_NEAREST or GL_LINEAR");
    if (smp.min_lod > smp.max_lod)
        throw std::invalid_argument("reference: GL_TEXTURE_MIN_LOD " + std::to_string(smp.min_lod) +
                                    " > GL_TEXTURE_MAX_LOD " + std::to_string(smp.max_lod) +
                                    ": GL leaves lambda undefined");
    // GL 2.1 section 3.8.10. GL itself draws an incomplete texture as if texturing were
    // disabled on its unit; the reference refuses it instead, naming the level: a demo that
    // meant to texture must not pass by drawing untextured geometry.
    bool base_image = smp.base_level >= 0 && smp.base_level < tex.level_count();
    for (const auto &face : tex.faces)
        base_image = base_image && face[smp.base_level].has_image();
    if (!base_image)
        throw std::invalid_argument("texture incomplete: no image at base level " +
                                    std::to_string(smp.base_level));
    if (!is_mipmapped(smp.min_filter)) return;
    const int dims = tex.dimensions();
    const glm::ivec3 base = level_size(tex.level(smp.base_level));
    for (int l = smp.base_level + 1; l <= last_mip_level(tex, smp); ++l) {
        const int shift = l - smp.base_level;
        const glm::ivec3 want = glm::max(glm::ivec3(1), base >> shift);
        if (l >= tex.level_count())
            throw std::invalid_argument(
                "texture incomplete: min filter " + token_name(smp.min_filter) + " needs level " +
                std::to_string(l) + " (" + size_text(want, dims) + "), the texture has " +
                std::to_string(tex.level_count()) + " levels");
        for (const auto &face : tex.faces)
            if (!face[l].has_image())
                throw std::invalid_argument("texture incomplete: min filter " +
                                            token_name(smp.min_filter) + " needs level " +
                                            std::to_string(l) + " (" + size_text(want, dims) +
                                            "), which has no image");
        for (const auto &face : tex.faces)
            if (level_size(face[l]) != want)
                throw std::invalid_argument("texture incomplete: level " + std::to_string(l) +
                                            " is " + size_text(level_size(face[l]), dims) +
                                            ", mipmapping needs " + size_text(want, dims));
    }
}

// Nearest level for x = level_base + lambda: ceil(x + 1/2) - 1 (GL 2.1 eq. 3.19), clamped to
// [level_base, q]. round_up picks the other rounding at exact .5, which the spec allows too.
static int nearest_level(double x, int base, int q, bool round_up) {
    const double d = round_up ? std::floor(x + 0.5) : std::ceil(x + 0.5) - 1;
    return static_cast<int>(std::clamp(d, static_cast<double>(base), static_cast<double>(q)));
}

LevelChoice choose_levels(const Texture &tex, const Sampler &smp, double lambda) {
    const int base = smp.base_level;
    if (lambda <= magnification_switch(smp)) return {smp.mag_filter, base, base, 0};
    const int filter = level_filter(smp.min_filter);
    if (!is_mipmapped(smp.min_filter)) return {filter, base, base, 0};
    const int q = last_mip_level(tex, smp);
    const double x = base + lambda;
    if (!linear_between_levels(smp.min_filter)) {
        const int d = nearest_level(x, base, q, false);
        return {filter, d, d, 0};
    }
    if (x >= q) return {filter, q, q, 0};
    const int d1 = static_cast<int>(std::floor(x));
    return {filter, d1, d1 + 1, x - d1};
}

namespace {
// A NaN coordinate or lambda: a cube map's r = 0 (every face ties, table 3.21 divides by 0) or
// a sphere map's singular reflection (texgen.hpp). GL 2.1 section 2.1.1 leaves a division by
// zero's result unspecified; Mesa turns it into some texel position. So any texel of any level
// the min and mag filters may read, or the border colour, conforms: their hull.
bool undefined_lookup(glm::dvec3 str, int dims, double lambda_lo, double lambda_hi) {
    bool nan = std::isnan(lambda_lo) || std::isnan(lambda_hi);
    for (int a = 0; a < dims; ++a)
        nan = nan || std::isnan(str[a]);
    return nan;
}
ColorRange hull_of_levels(const Texture &tex, const Sampler &smp, int face) {
    const int last = is_mipmapped(smp.min_filter) ? last_mip_level(tex, smp) : smp.base_level;
    ColorRange r{Color(HUGE_VAL), Color(-HUGE_VAL)};
    for (int l = smp.base_level; l <= last; ++l)
        for (const Texel &t : tex.level(l, face).texels)
            include(r, Color(t));
    const int wraps[3] = {smp.wrap_s, smp.wrap_t, smp.wrap_r};
    for (int a = 0; a < tex.dimensions(); ++a)
        if (wraps[a] == GL_CLAMP_TO_BORDER || wraps[a] == GL_CLAMP) {
            ColorRange b{smp.border, smp.border};
            for (int k = 0; k < 4; ++k) {
                b.lo[k] -= float_color_latitude(smp.border[k]);
                b.hi[k] += float_color_latitude(smp.border[k]);
            }
            include(r, b);
        }
    return r;
}
} // namespace

Color sample_lod(const Texture &tex, const Sampler &sampler, int face, glm::dvec3 str,
                 double lambda) {
    const Sampler smp = with_texel_border(tex, sampler);
    if (undefined_lookup(str, tex.dimensions(), lambda, lambda)) {
        // No value is the spec's: the middle of the conforming ones keeps the verifier's fast
        // path (a byte within 0.5 of the ideal passes) sound.
        const ColorRange h = hull_of_levels(tex, smp, face);
        return (h.lo + h.hi) * 0.5;
    }
    const LevelChoice c = choose_levels(tex, smp, lambda);
    const int dims = tex.dimensions();
    const Color a = filter_level(tex.level(c.level_a, face), smp, dims, c.filter, str);
    if (c.weight_b == 0) return a;
    const Color b = filter_level(tex.level(c.level_b, face), smp, dims, c.filter, str);
    return (1 - c.weight_b) * a + c.weight_b * b;
}

ColorRange sample_lod_range_unrounded_generic(const Texture &tex, const Sampler &sampler, int face,
                                              glm::dvec3 str, double lambda_lo, double lambda_hi,
                                              glm::dvec3 coord_error) {
    Sampler scratch;
    const Sampler &smp = texel_border_sampler(tex, sampler, scratch);
    const int dims = tex.dimensions(), base = smp.base_level;
    if (undefined_lookup(str, dims, lambda_lo, lambda_hi)) return hull_of_levels(tex, smp, face);
    const double c = magnification_switch(smp);
    ColorRange r{Color(HUGE_VAL), Color(-HUGE_VAL)};
    // Each (level, filter) once: the mag filter's level is often the first min level, and each
    // pair of levels shares one with the next pair. A copy of a computed value: the same bits.
    constexpr int kCached = 32;
    ColorRange cached[2][kCached];
    bool have[2][kCached] = {};
    auto level_range = [&](int level, int filter) {
        const int f = filter == GL_LINEAR;
        if (level < 0 || level >= kCached)
            return filter_level_range(tex.level(level, face), smp, dims, filter, str, coord_error);
        if (!have[f][level]) {
            cached[f][level] =
                filter_level_range(tex.level(level, face), smp, dims, filter, str, coord_error);
            have[f][level] = true;
        }
        return cached[f][level];
    };
    if (lambda_lo <= c) {
        include(r, widened(level_range(base, smp.mag_filter), filter_arithmetic(smp.mag_filter)));
    }
    // GL 2.1 switches to the min filter above c, 0.5 for LINEAR with NEAREST_MIPMAP_*; Mesa's
    // samplers (llvmpipe and softpipe, measured by the differential test) switch above 0 for
    // every pair. Either switch point is accepted: the min filter may apply above 0.
    const double min_switch = 0.0;
    if (lambda_hi <= min_switch) return r;
    const double lo = std::max(lambda_lo, min_switch); // minified: lambda in (0, lambda_hi]
    const int filter = level_filter(smp.min_filter);
    const double arithmetic = filter_arithmetic(filter);
    if (!is_mipmapped(smp.min_filter)) {
        include(r, widened(level_range(base, filter), arithmetic));
        return r;
    }
    const int q = last_mip_level(tex, smp);
    const double x_lo = base + lo, x_hi = base + lambda_hi;
    if (!linear_between_levels(smp.min_filter)) {
        const int d_lo = nearest_level(x_lo, base, q, false);
        const int d_hi = nearest_level(x_hi, base, q, true);
        for (int d = d_lo; d <= d_hi; ++d)
            include(r, widened(level_range(d, filter), arithmetic));
        return r;
    }
    // Between levels d and d + 1 the result is (1 - tau) a + tau b with tau = x - d: linear in
    // tau, a and b, so over tau in [tau0, tau1] its extremes lie at the ends with a and b at
    // their extremes. tau itself may be off by kLodPrecision, already inside [x_lo, x_hi].
    const double slack = arithmetic + kMipLerpArithmetic;
    for (int d = static_cast<int>(std::floor(x_lo)); d <= static_cast<int>(std::floor(x_hi)); ++d) {
        if (d >= q) {
            include(r, widened(level_range(q, filter), arithmetic));
            break;
        }
        const double tau0 = std::clamp(x_lo - d, 0.0, 1.0), tau1 = std::clamp(x_hi - d, 0.0, 1.0);
        const ColorRange a = level_range(d, filter), b = level_range(d + 1, filter);
        ColorRange seg{glm::min((1 - tau0) * a.lo + tau0 * b.lo, (1 - tau1) * a.lo + tau1 * b.lo),
                       glm::max((1 - tau0) * a.hi + tau0 * b.hi, (1 - tau1) * a.hi + tau1 * b.hi)};
        include(r, widened(seg, slack));
    }
    return r;
}

#if GT_REF_AVX2_KERNELS
namespace {
// The fused 2D path: sample_lod_range_unrounded_generic's steps for a 2D texture with each
// level's range, the cache, the blend between levels and the widenings in AVX2 registers (four
// channels a register), without the calls, copies and store-forwarding stalls of the generic
// per-level path. The same operations on the same values in the same order, no FMA: the same
// bits (ref_sampling_tests compares the two with memcmp).
struct Range4 {
    __m256d lo, hi;
};

// glm::min(x, y) is (y < x) ? y : x per component and glm::max(x, y) is (x < y) ? y : x;
// _mm256_min_pd(a, b) is (a < b) ? a : b and _mm256_max_pd(a, b) is (a > b) ? a : b. So
// min_pd(y, x) and max_pd(y, x) are glm's, ties of +0 and -0 and NaN included.
__attribute__((target("avx2"))) inline __m256d glm_min(__m256d x, __m256d y) {
    return _mm256_min_pd(y, x);
}
__attribute__((target("avx2"))) inline __m256d glm_max(__m256d x, __m256d y) {
    return _mm256_max_pd(y, x);
}
__attribute__((target("avx2"))) inline void include4(Range4 &r, const Range4 &add) {
    r.lo = glm_min(r.lo, add.lo);
    r.hi = glm_max(r.hi, add.hi);
}
__attribute__((target("avx2"))) inline Range4 widened4(const Range4 &r, double slack) {
    const __m256d s = _mm256_set1_pd(slack);
    return {_mm256_sub_pd(r.lo, s), _mm256_add_pd(r.hi, s)};
}

// Whether the filter may read the border colour on some axis of a 2D texture (sampling.cpp's
// reads_border: those levels take filter_level_range, which weighs the border's interval).
bool reads_border_2d(const Sampler &smp, bool linear) {
    for (int wrap : {smp.wrap_s, smp.wrap_t})
        if (wrap == GL_CLAMP_TO_BORDER || (wrap == GL_CLAMP && linear)) return true;
    return false;
}

// wrap_index(mode, i, size, true) for the modes that never give the border (GL_REPEAT,
// GL_MIRRORED_REPEAT, GL_CLAMP_TO_EDGE): GL_REPEAT on a power of two inline, as positive_mod
// takes it, the others through wrap_index.
inline int wrap_unbordered(int mode, int i, int size) {
    if (mode == GL_REPEAT && (size & (size - 1)) == 0) return i & (size - 1);
    return wrap_index(mode, i, size, true);
}

// detail::one_cell_linear_2d where the wrap modes cannot give the border (no GL_CLAMP or
// GL_CLAMP_TO_BORDER on either axis: Lookup2D's border[1] is false), with the same texels,
// weights and sums, without the border tests, each wrapped row's offset taken once, and without
// the sum's leading 0 +: every term W c is >= +0 (texels are bytes; the box lies in one cell,
// so f = lo - i0 and hi - i0 are in [0, 1], as are 1 - f, and so their products), and 0 + x is
// x for every such x (it differs only for x = -0). The same bits.
__attribute__((target("avx2"))) inline void
one_cell_linear_2d_unbordered(const Level &level, const Sampler &smp, glm::ivec3 i0,
                              const double lo[2], const double hi[2], __m256d &least,
                              __m256d &most) {
    const int i[2] = {wrap_unbordered(smp.wrap_s, i0.x, level.width),
                      wrap_unbordered(smp.wrap_s, i0.x + 1, level.width)};
    const Texel *rows[2] = {&level.at(0, wrap_unbordered(smp.wrap_t, i0.y, level.height)),
                            &level.at(0, wrap_unbordered(smp.wrap_t, i0.y + 1, level.height))};
    __m256d texel[4];
    for (int corner = 0; corner < 4; ++corner) {
        std::uint32_t bytes;
        std::memcpy(&bytes, rows[corner >> 1] + i[corner & 1], sizeof bytes);
        texel[corner] =
            _mm256_cvtepi32_pd(_mm_cvtepu8_epi32(_mm_cvtsi32_si128(static_cast<int>(bytes))));
    }
    double wx[2][2], wy[2][2]; // [box side][cell corner bit]
    detail::side_weights(lo, hi, i0, wx, wy);
    __m256d value[4];
    for (int box = 0; box < 4; ++box) {
        const double *x = wx[box & 1], *y = wy[box >> 1];
        __m256d sum = _mm256_mul_pd(_mm256_set1_pd(x[0] * y[0]), texel[0]);
        sum = _mm256_add_pd(sum, _mm256_mul_pd(_mm256_set1_pd(x[1] * y[0]), texel[1]));
        sum = _mm256_add_pd(sum, _mm256_mul_pd(_mm256_set1_pd(x[0] * y[1]), texel[2]));
        value[box] = _mm256_add_pd(sum, _mm256_mul_pd(_mm256_set1_pd(x[1] * y[1]), texel[3]));
    }
    least = _mm256_min_pd(_mm256_min_pd(value[0], value[1]), _mm256_min_pd(value[2], value[3]));
    most = _mm256_max_pd(_mm256_max_pd(value[0], value[1]), _mm256_max_pd(value[2], value[3]));
}

struct Lookup2D {
    Lookup2D(const Texture &t, const Sampler &s, int f, glm::dvec3 st, glm::dvec3 e)
        : tex(t), smp(s), face(f), str(st),
          coord_error(e), border{reads_border_2d(s, false), reads_border_2d(s, true)} {}

    const Texture &tex;
    const Sampler &smp; // its border already the texel's (texel_border_sampler)
    int face;
    glm::dvec3 str, coord_error;
    bool border[2]; // reads_border_2d for NEAREST (0) and LINEAR (1)
    // Each (level, filter) once, as the generic path's cache: levels come in increasing order,
    // so the last one per filter is all that is read again. A copy of a computed value: the
    // same bits. cached[f] is written before it is read (cached_level[f] says when).
    int cached_level[2] = {INT_MIN, INT_MIN};
    Range4 cached[2];

    // filter_level_range(level, smp, 2, filter, str, coord_error) in registers: its box
    // (texel_space<2> less 1/2 for LINEAR, plus or minus kSubTexel and the coordinate error)
    // with the same expressions; where the box holds no texel edge, the one-cell shortcut
    // (NEAREST: one texel; LINEAR: one_cell_linear_2d, as filter_level_range_d takes it),
    // else, and where the border is read, filter_level_range itself.
    // lo and hi written as whole registers: a range copied as a struct goes in 16-byte halves,
    // and the 32-byte loads that read it back then stall (store forwarding).
    __attribute__((target("avx2"), noinline)) void
    level_range_uncached(int level, int filter, __m256d &lo_out, __m256d &hi_out) const {
        const Level &l = tex.level(level, face);
        const bool linear = filter == GL_LINEAR;
        if (!border[linear]) {
            const double half = linear ? 0.5 : 0.0;
            const double u = wrap_coordinate(smp.wrap_s, str.x) * l.width - half;
            const double v = wrap_coordinate(smp.wrap_t, str.y) * l.height - half;
            const double du = kSubTexel + coord_error.x * l.width;
            const double dv = kSubTexel + coord_error.y * l.height;
            const double lo[2] = {u - du, v - dv}, hi[2] = {u + du, v + dv};
            if (std::ceil(lo[0]) > hi[0] && std::ceil(lo[1]) > hi[1]) {
                const glm::ivec3 i0(floor_to_int(lo[0]), floor_to_int(lo[1]), floor_to_int(0.0));
                if (linear) {
                    one_cell_linear_2d_unbordered(l, smp, i0, lo, hi, lo_out, hi_out);
                } else {
                    const Color t = fetch(l, smp, 2, i0, false);
                    lo_out = hi_out = _mm256_setr_pd(t.r, t.g, t.b, t.a);
                }
                return;
            }
        }
        const ColorRange r = filter_level_range(l, smp, 2, filter, str, coord_error);
        lo_out = _mm256_loadu_pd(&r.lo[0]);
        hi_out = _mm256_loadu_pd(&r.hi[0]);
    }
    __attribute__((target("avx2"), always_inline)) inline Range4 level_range(int level,
                                                                             int filter) {
        const int f = filter == GL_LINEAR;
        if (cached_level[f] != level) {
            level_range_uncached(level, filter, cached[f].lo, cached[f].hi);
            cached_level[f] = level;
        }
        Range4 r;
        r.lo = cached[f].lo;
        r.hi = cached[f].hi;
        return r;
    }
};

__attribute__((target("avx2"))) inline ColorRange finished(const Range4 &r, bool rounded) {
    ColorRange out;
    const Range4 w = rounded ? widened4(r, kFramebufferRounding) : r;
    detail::store_range(out, w.lo, w.hi);
    return out;
}

// sample_lod_range_unrounded_generic's body after its undefined-lookup test, for dims 2;
// rounded: widened by kFramebufferRounding, as sample_lod_range widens it. Its level choices
// repeat the generic body's on purpose: the generic body stays the oracle that
// SamplingRange.Fused2DPathEqualsTheGenericPathBitForBit compares this one with.
__attribute__((target("avx2"))) ColorRange
sample_lod_range_2d(const Texture &tex, const Sampler &smp, int face, glm::dvec3 str,
                    double lambda_lo, double lambda_hi, glm::dvec3 coord_error, bool rounded) {
    Lookup2D k(tex, smp, face, str, coord_error);
    const int base = smp.base_level;
    const double c = magnification_switch(smp);
    Range4 r{_mm256_set1_pd(HUGE_VAL), _mm256_set1_pd(-HUGE_VAL)};
    if (lambda_lo <= c)
        include4(r,
                 widened4(k.level_range(base, smp.mag_filter), filter_arithmetic(smp.mag_filter)));
    const double min_switch = 0.0;
    if (lambda_hi <= min_switch) return finished(r, rounded);
    const double lo = std::max(lambda_lo, min_switch);
    const int filter = level_filter(smp.min_filter);
    const double arithmetic = filter_arithmetic(filter);
    if (!is_mipmapped(smp.min_filter)) {
        include4(r, widened4(k.level_range(base, filter), arithmetic));
        return finished(r, rounded);
    }
    const int q = last_mip_level(tex, smp);
    const double x_lo = base + lo, x_hi = base + lambda_hi;
    if (!linear_between_levels(smp.min_filter)) {
        const int d_lo = nearest_level(x_lo, base, q, false);
        const int d_hi = nearest_level(x_hi, base, q, true);
        for (int d = d_lo; d <= d_hi; ++d)
            include4(r, widened4(k.level_range(d, filter), arithmetic));
        return finished(r, rounded);
    }
    const double slack = arithmetic + kMipLerpArithmetic;
    for (int d = static_cast<int>(std::floor(x_lo)); d <= static_cast<int>(std::floor(x_hi)); ++d) {
        if (d >= q) {
            include4(r, widened4(k.level_range(q, filter), arithmetic));
            break;
        }
        const double tau0 = std::clamp(x_lo - d, 0.0, 1.0), tau1 = std::clamp(x_hi - d, 0.0, 1.0);
        const Range4 a = k.level_range(d, filter), b = k.level_range(d + 1, filter);
        const __m256d s0 = _mm256_set1_pd(1 - tau0), t0 = _mm256_set1_pd(tau0);
        const __m256d s1 = _mm256_set1_pd(1 - tau1), t1 = _mm256_set1_pd(tau1);
        const Range4 seg{glm_min(_mm256_add_pd(_mm256_mul_pd(s0, a.lo), _mm256_mul_pd(t0, b.lo)),
                                 _mm256_add_pd(_mm256_mul_pd(s1, a.lo), _mm256_mul_pd(t1, b.lo))),
                         glm_max(_mm256_add_pd(_mm256_mul_pd(s0, a.hi), _mm256_mul_pd(t0, b.hi)),
                                 _mm256_add_pd(_mm256_mul_pd(s1, a.hi), _mm256_mul_pd(t1, b.hi)))};
        include4(r, widened4(seg, slack));
    }
    return finished(r, rounded);
}
} // namespace
#endif

#if GT_REF_AVX2_KERNELS
namespace {
// The fused 2D path where it applies (a 2D texture, AVX2, no NaN): true, with its range in r.
bool fused_2d_range(const Texture &tex, const Sampler &sampler, int face, glm::dvec3 str,
                    double lambda_lo, double lambda_hi, glm::dvec3 coord_error, bool rounded,
                    ColorRange &r) {
    if (tex.dimensions() != 2 || !cpu_has_avx2()) return false;
    Sampler scratch;
    const Sampler &smp = texel_border_sampler(tex, sampler, scratch);
    if (undefined_lookup(str, 2, lambda_lo, lambda_hi)) return false;
    r = sample_lod_range_2d(tex, smp, face, str, lambda_lo, lambda_hi, coord_error, rounded);
    return true;
}
} // namespace
#endif

ColorRange sample_lod_range_unrounded(const Texture &tex, const Sampler &sampler, int face,
                                      glm::dvec3 str, double lambda_lo, double lambda_hi,
                                      glm::dvec3 coord_error) {
#if GT_REF_AVX2_KERNELS
    ColorRange r;
    if (fused_2d_range(tex, sampler, face, str, lambda_lo, lambda_hi, coord_error, false, r))
        return r;
#endif
    return sample_lod_range_unrounded_generic(tex, sampler, face, str, lambda_lo, lambda_hi,
                                              coord_error);
}

ColorRange sample_lod_range_2d_bordered(const Texture &tex, const Sampler &bordered, int face,
                                        glm::dvec3 str, double lambda_lo, double lambda_hi,
                                        glm::dvec3 coord_error) {
#if GT_REF_AVX2_KERNELS
    if (cpu_has_avx2() && !undefined_lookup(str, 2, lambda_lo, lambda_hi))
        return sample_lod_range_2d(tex, bordered, face, str, lambda_lo, lambda_hi, coord_error,
                                   true);
#endif
    return sample_lod_range(tex, bordered, face, str, lambda_lo, lambda_hi, coord_error);
}

ColorRange sample_lod_range(const Texture &tex, const Sampler &sampler, int face, glm::dvec3 str,
                            double lambda_lo, double lambda_hi, glm::dvec3 coord_error) {
#if GT_REF_AVX2_KERNELS
    ColorRange r;
    if (fused_2d_range(tex, sampler, face, str, lambda_lo, lambda_hi, coord_error, true, r))
        return r;
#endif
    return widened(sample_lod_range_unrounded_generic(tex, sampler, face, str, lambda_lo, lambda_hi,
                                                      coord_error),
                   kFramebufferRounding);
}

} // namespace gt::ref
