#include "fast_sampler.hpp"

#include "cpu.hpp"
#include "gl_tokens.hpp"
#include "wrap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#if GT_REF_AVX2_KERNELS
#include <immintrin.h>
#endif

namespace gt::ref {

namespace {
Float4 to_float4(const Texel &t) {
#if defined(__SSE2__)
    // Widen bytes to 32-bit lanes and convert: GCC turns __builtin_convertvector of bytes into
    // four scalar conversions.
    int bits;
    std::memcpy(&bits, &t, sizeof bits);
    const __m128i zero = _mm_setzero_si128();
    const __m128i lanes =
        _mm_unpacklo_epi16(_mm_unpacklo_epi8(_mm_cvtsi32_si128(bits), zero), zero);
    return reinterpret_cast<Float4>(_mm_cvtepi32_ps(lanes));
#else
    using Byte4 = std::uint8_t __attribute__((vector_size(4)));
    Byte4 b;
    std::memcpy(&b, &t, sizeof b);
    return __builtin_convertvector(b, Float4);
#endif
}

Float4 to_float4(const Color &c) {
    return Float4{static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b),
                  static_cast<float>(c.a)};
}

Color to_color(Float4 v) {
    return {v[0], v[1], v[2], v[3]};
}

// x + a (y - x): the slide's bilinear formula factored into lerps (fast_sampler.hpp says how
// far from the double result this lands).
Float4 lerp(Float4 x, Float4 y, float a) {
    return x + a * (y - x);
}

// wrap_index(mode, i + 1, size, true) without a second division under GL_REPEAT.
int next_index(int wrap_mode, int i, int size) {
    if (wrap_mode != GL_REPEAT) return wrap_index(wrap_mode, i + 1, size, true);
    const int w = positive_mod(i, size) + 1;
    return w == size ? 0 : w;
}

bool has_border(int wrap_mode) {
    return wrap_mode == GL_CLAMP || wrap_mode == GL_CLAMP_TO_BORDER;
}
bool power_of_two(int n) {
    return (n & (n - 1)) == 0;
}
} // namespace

FastTexture2D::FastTexture2D(const Texture &tex, const Sampler &smp)
    : tex_(tex), smp_(with_texel_border(tex, smp)), switch_(magnification_switch(smp)),
      base_(smp.base_level), last_(last_mip_level(tex, smp)) {
    mipmapped_ = is_mipmapped(smp.min_filter);
    between_levels_ = linear_between_levels(smp.min_filter);
    level_filter_ = level_filter(smp.min_filter);
    needs_lambda_ = mipmapped_ || level_filter_ != smp.mag_filter;
    any_border_ = has_border(smp.wrap_s) || has_border(smp.wrap_t);
    border4_ = to_float4(smp_.border);
    // sample_n's kernel: LINEAR on every level it may read, and wrap modes it does with
    // vector integer ops (a mask for GL_REPEAT on power-of-two levels, a clamp for
    // GL_CLAMP_TO_EDGE).
    kernel_applies_ = smp.mag_filter == GL_LINEAR && level_filter_ == GL_LINEAR;
    kernel_width_ = kernel_width_max();
    levels_.resize(static_cast<size_t>(tex.level_count()));
    for (int k = 0; k < tex.level_count(); ++k) {
        const Level &l = tex.level(k);
        FastLevel &f = levels_[static_cast<size_t>(k)];
        f.texels = l.texels.data();
        f.width = l.width;
        f.height = l.height;
        // GL_REPEAT on power-of-two sizes (most textures) wraps both neighbours with a mask.
        f.repeat_mask = smp.wrap_s == GL_REPEAT && smp.wrap_t == GL_REPEAT &&
                        power_of_two(l.width) && power_of_two(l.height);
        const bool s_ok =
            smp.wrap_s == GL_CLAMP_TO_EDGE || (smp.wrap_s == GL_REPEAT && power_of_two(l.width));
        const bool t_ok =
            smp.wrap_t == GL_CLAMP_TO_EDGE || (smp.wrap_t == GL_REPEAT && power_of_two(l.height));
        if (k >= base_ && k <= std::max(base_, last_)) kernel_applies_ &= s_ok && t_ok;
    }
}

__attribute__((always_inline)) inline Color FastTexture2D::level_nearest(int level, double s,
                                                                         double t) const {
    const FastLevel &l = levels_[static_cast<size_t>(level)];
    const double u = wrap_coordinate(smp_.wrap_s, s) * l.width;
    const double v = wrap_coordinate(smp_.wrap_t, t) * l.height;
    const int i = wrap_index(smp_.wrap_s, floor_to_int(u), l.width, false);
    const int j = wrap_index(smp_.wrap_t, floor_to_int(v), l.height, false);
    if (i == kBorderTexel || j == kBorderTexel) return smp_.border;
    return Color(l.texels[static_cast<size_t>(j) * l.width + i]);
}

__attribute__((always_inline)) inline Float4 FastTexture2D::level_linear(int level, double s,
                                                                         double t) const {
    const FastLevel &l = levels_[static_cast<size_t>(level)];
    const double pu = wrap_coordinate(smp_.wrap_s, s) * l.width - 0.5;
    const double pv = wrap_coordinate(smp_.wrap_t, t) * l.height - 0.5;
    const int i0 = floor_to_int(pu), j0 = floor_to_int(pv);
    const float a = static_cast<float>(pu - i0), b = static_cast<float>(pv - j0);
    int i[2], j[2];
    if (l.repeat_mask) {
        i[0] = i0 & (l.width - 1);
        i[1] = (i0 + 1) & (l.width - 1);
        j[0] = j0 & (l.height - 1);
        j[1] = (j0 + 1) & (l.height - 1);
    } else {
        i[0] = wrap_index(smp_.wrap_s, i0, l.width, true);
        i[1] = next_index(smp_.wrap_s, i0, l.width);
        j[0] = wrap_index(smp_.wrap_t, j0, l.height, true);
        j[1] = next_index(smp_.wrap_t, j0, l.height);
    }
    Float4 texel[2][2];
    for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di)
            texel[dj][di] = any_border_ && (i[di] == kBorderTexel || j[dj] == kBorderTexel)
                                ? border4_
                                : to_float4(l.texels[static_cast<size_t>(j[dj]) * l.width + i[di]]);
    return lerp(lerp(texel[0][0], texel[0][1], a), lerp(texel[1][0], texel[1][1], a), b);
}

inline Color FastTexture2D::level_sample(int level, int filter, double s, double t) const {
    return filter == GL_LINEAR ? to_color(level_linear(level, s, t)) : level_nearest(level, s, t);
}

FastTexture2D::LevelPick FastTexture2D::pick(double lambda) const {
    if (lambda <= switch_) return {smp_.mag_filter, base_, base_, 0};
    if (!mipmapped_) return {level_filter_, base_, base_, 0};
    const double x = base_ + lambda;
    if (!between_levels_) {
        // GL 2.1 eq. 3.19 as choose_levels: ceil(x + 1/2) - 1, with ceil(y) = -floor(-y).
        const int d = -floor_to_int(-(x + 0.5)) - 1;
        const int level = d <= base_ ? base_ : d >= last_ ? last_ : d;
        return {level_filter_, level, level, 0};
    }
    if (x >= last_) return {level_filter_, last_, last_, 0};
    const int d1 = floor_to_int(x);
    return {level_filter_, d1, d1 + 1, x - d1};
}

inline Color FastTexture2D::sample_inline(double s, double t, double lambda) const {
    const LevelPick p = pick(lambda);
    if (p.b == p.a) return level_sample(p.a, p.filter, s, t);
    if (p.filter == GL_LINEAR) // trilinear: the lerp between levels in float too
        return to_color(
            lerp(level_linear(p.a, s, t), level_linear(p.b, s, t), static_cast<float>(p.w)));
    return (1 - p.w) * level_nearest(p.a, s, t) + p.w * level_nearest(p.b, s, t);
}

Color FastTexture2D::sample(double s, double t, double lambda) const {
    return sample_inline(s, t, lambda);
}

namespace {
using Double4 = double __attribute__((vector_size(32)));
using Int4 = std::int32_t __attribute__((vector_size(16)));

// floor(x) per lane by truncation, as floor_to_int (the caller checked the range).
Int4 floor4(Double4 x) {
    const Int4 i = __builtin_convertvector(x, Int4);
    return i + __builtin_convertvector(__builtin_convertvector(i, Double4) > x, Int4);
}

// The pair of texel indices (i0, i0 + 1) under GL_REPEAT (size a power of two) or
// GL_CLAMP_TO_EDGE, as wrap_index and next_index give them.
void wrap4(int wrap_mode, Int4 i0, int size, Int4 &first, Int4 &second) {
    if (wrap_mode == GL_REPEAT) {
        first = i0 & (size - 1);
        second = (i0 + 1) & (size - 1);
        return;
    }
    const Int4 zero = {0, 0, 0, 0}, last = zero + (size - 1);
    const Int4 i1 = i0 + 1;
    first = i0 < zero ? zero : i0 > last ? last : i0;
    second = i1 < zero ? zero : i1 > last ? last : i1;
}
} // namespace

bool FastTexture2D::level_linear4(int level, const double *s, const double *t,
                                  Float4 out[4]) const {
    const FastLevel &l = levels_[static_cast<size_t>(level)];
    const Double4 s4 = {s[0], s[1], s[2], s[3]}, t4 = {t[0], t[1], t[2], t[3]};
    const Double4 pu = s4 * static_cast<double>(l.width) - 0.5;
    const Double4 pv = t4 * static_cast<double>(l.height) - 0.5;
    for (int k = 0; k < 4; ++k)
        if (!(std::abs(pu[k]) < 1073741824.0 && std::abs(pv[k]) < 1073741824.0)) return false;
    const Int4 i0 = floor4(pu), j0 = floor4(pv);
    const Float4 a = __builtin_convertvector(pu - __builtin_convertvector(i0, Double4), Float4);
    const Float4 b = __builtin_convertvector(pv - __builtin_convertvector(j0, Double4), Float4);
    Int4 i[2], j[2];
    wrap4(smp_.wrap_s, i0, l.width, i[0], i[1]);
    wrap4(smp_.wrap_t, j0, l.height, j[0], j[1]);
    const Int4 row[2] = {j[0] * l.width, j[1] * l.width};
    for (int k = 0; k < 4; ++k) {
        const Texel *r0 = l.texels + row[0][k], *r1 = l.texels + row[1][k];
        out[k] = lerp(lerp(to_float4(r0[i[0][k]]), to_float4(r0[i[1][k]]), a[k]),
                      lerp(to_float4(r1[i[0][k]]), to_float4(r1[i[1][k]]), a[k]), b[k]);
    }
    return true;
}

#if GT_REF_AVX2_KERNELS
// Eight points on one level, AVX2, channels in separate registers: level_linear4's math with
// the same roundings in the same order (floor by roundpd instead of truncation: equal in
// floor_to_int's range), so its results are bit-identical. The texel words come in 64-bit
// pairs where no point wraps between its two columns (load_pairs8), else by gathers.
// It comes in two halves, gather8 and filter8, so that sample8 issues both levels' loads
// before it waits for either (their latency is most of a level's time).
struct FastTexture2D::Linear8 {
    __m256 channel[4]; // R, G, B, A of points 0..7
};

namespace {
__attribute__((target("avx2"))) __m256i wrap8(int wrap_mode, __m256i i, int size) {
    if (wrap_mode == GL_REPEAT) return _mm256_and_si256(i, _mm256_set1_epi32(size - 1));
    return _mm256_min_epi32(_mm256_max_epi32(i, _mm256_setzero_si256()),
                            _mm256_set1_epi32(size - 1));
}

__attribute__((target("avx2"))) __m256 lerp8(__m256 x, __m256 y, __m256 a) {
    return _mm256_add_ps(x, _mm256_mul_ps(a, _mm256_sub_ps(y, x)));
}

// floor(s * size - 0.5) for eight doubles, its fraction as floats; false if out of range.
__attribute__((target("avx2"))) bool texel_position8(const double *s, int size, __m256i &index,
                                                     __m256 &fraction) {
    const __m256d scale = _mm256_set1_pd(size), half = _mm256_set1_pd(0.5);
    const __m256d p0 = _mm256_sub_pd(_mm256_mul_pd(_mm256_loadu_pd(s), scale), half);
    const __m256d p1 = _mm256_sub_pd(_mm256_mul_pd(_mm256_loadu_pd(s + 4), scale), half);
    const __m256d sign = _mm256_set1_pd(-0.0), limit = _mm256_set1_pd(1073741824.0);
    const int in0 =
        _mm256_movemask_pd(_mm256_cmp_pd(_mm256_andnot_pd(sign, p0), limit, _CMP_LT_OQ));
    const int in1 =
        _mm256_movemask_pd(_mm256_cmp_pd(_mm256_andnot_pd(sign, p1), limit, _CMP_LT_OQ));
    if ((in0 & in1) != 15) return false;
    const __m256d f0 = _mm256_floor_pd(p0), f1 = _mm256_floor_pd(p1);
    index = _mm256_set_m128i(_mm256_cvttpd_epi32(f1), _mm256_cvttpd_epi32(f0));
    fraction = _mm256_set_m128(_mm256_cvtpd_ps(_mm256_sub_pd(p1, f1)),
                               _mm256_cvtpd_ps(_mm256_sub_pd(p0, f0)));
    return true;
}
} // namespace

struct FastTexture2D::Gathered8 {
    __m256i word[4]; // texels (i, j), (i + 1, j), (i, j + 1), (i + 1, j + 1) of points 0..7
    __m256 a, b;     // the fractions along s and t
};

namespace {
// Where every point's texel i + 1 is the next word after texel i (no wrap between them), the
// two words of each point come in one 64-bit load: eight loads for sixteen words, where two
// gathers took sixteen. Point k's words are first[k] and second[k].
__attribute__((target("avx2"), always_inline)) inline void
load_pairs8(const int *texels, __m256i index, __m256i &first, __m256i &second) {
    alignas(32) int at[8];
    _mm256_store_si256(reinterpret_cast<__m256i *>(at), index);
    auto two = [&](int a, int b) { // [first a, second a, first b, second b]
        const __m128d lo =
            _mm_castsi128_pd(_mm_loadl_epi64(reinterpret_cast<const __m128i *>(texels + at[a])));
        return _mm_castpd_ps(_mm_loadh_pd(lo, reinterpret_cast<const double *>(texels + at[b])));
    };
    const __m256 x = _mm256_set_m128(two(4, 5), two(0, 1)); // points 0, 1 | 4, 5
    const __m256 y = _mm256_set_m128(two(6, 7), two(2, 3)); // points 2, 3 | 6, 7
    first = _mm256_castps_si256(_mm256_shuffle_ps(x, y, _MM_SHUFFLE(2, 0, 2, 0)));
    second = _mm256_castps_si256(_mm256_shuffle_ps(x, y, _MM_SHUFFLE(3, 1, 3, 1)));
}
} // namespace

__attribute__((target("avx2"), always_inline)) inline bool
FastTexture2D::gather8(int level, const double *s, const double *t, Gathered8 &out) const {
    const FastLevel &l = levels_[static_cast<size_t>(level)];
    __m256i i0, j0;
    if (!texel_position8(s, l.width, i0, out.a) || !texel_position8(t, l.height, j0, out.b))
        return false;
    const __m256i one = _mm256_set1_epi32(1), width = _mm256_set1_epi32(l.width);
    const __m256i ia = wrap8(smp_.wrap_s, i0, l.width);
    const __m256i ib = wrap8(smp_.wrap_s, _mm256_add_epi32(i0, one), l.width);
    const __m256i ra = _mm256_mullo_epi32(wrap8(smp_.wrap_t, j0, l.height), width);
    const __m256i rb =
        _mm256_mullo_epi32(wrap8(smp_.wrap_t, _mm256_add_epi32(j0, one), l.height), width);
    const int *texels = reinterpret_cast<const int *>(l.texels);
    if (_mm256_movemask_epi8(_mm256_cmpeq_epi32(ib, _mm256_add_epi32(ia, one))) == -1) {
        load_pairs8(texels, _mm256_add_epi32(ra, ia), out.word[0], out.word[1]);
        load_pairs8(texels, _mm256_add_epi32(rb, ia), out.word[2], out.word[3]);
        return true;
    }
    out.word[0] = _mm256_i32gather_epi32(texels, _mm256_add_epi32(ra, ia), 4);
    out.word[1] = _mm256_i32gather_epi32(texels, _mm256_add_epi32(ra, ib), 4);
    out.word[2] = _mm256_i32gather_epi32(texels, _mm256_add_epi32(rb, ia), 4);
    out.word[3] = _mm256_i32gather_epi32(texels, _mm256_add_epi32(rb, ib), 4);
    return true;
}

namespace {
// Byte c of each 32-bit texel word as an integer in [0, 255], converted: one shuffle, where a
// shift and a mask took two (the same integers, so the same floats).
__attribute__((target("avx2"), always_inline)) inline __m256 channel8(__m256i word, int c) {
    const __m256i pick = _mm256_setr_epi8(
        static_cast<char>(c), -1, -1, -1, static_cast<char>(4 + c), -1, -1, -1,
        static_cast<char>(8 + c), -1, -1, -1, static_cast<char>(12 + c), -1, -1, -1,
        static_cast<char>(c), -1, -1, -1, static_cast<char>(4 + c), -1, -1, -1,
        static_cast<char>(8 + c), -1, -1, -1, static_cast<char>(12 + c), -1, -1, -1);
    return _mm256_cvtepi32_ps(_mm256_shuffle_epi8(word, pick));
}
} // namespace

__attribute__((target("avx2"), always_inline)) inline void
FastTexture2D::filter8(const Gathered8 &g, Linear8 &out) const {
    for (int c = 0; c < 4; ++c) {
        __m256 v[4];
        for (int k = 0; k < 4; ++k)
            v[k] = channel8(g.word[k], c);
        out.channel[c] = lerp8(lerp8(v[0], v[1], g.a), lerp8(v[2], v[3], g.a), g.b);
    }
}

__attribute__((target("avx2"))) bool FastTexture2D::pick8(const double *lambda, int &a,
                                                          float *w) const {
    // pick() on eight lambdas between two levels (a LINEAR mip filter, not magnified, below
    // the last level), all with the same floor: x = base + lambda, a = floor(x), w = x - a,
    // the same operations (floor_to_int is floor in its range), so the same picks.
    const __m256d base = _mm256_set1_pd(base_), sw = _mm256_set1_pd(switch_);
    const __m256d last = _mm256_set1_pd(last_);
    const __m256d l0 = _mm256_loadu_pd(lambda), l1 = _mm256_loadu_pd(lambda + 4);
    const __m256d x0 = _mm256_add_pd(base, l0), x1 = _mm256_add_pd(base, l1);
    const __m256d f0 = _mm256_floor_pd(x0), f1 = _mm256_floor_pd(x1);
    const __m256d d = _mm256_permute4x64_pd(f0, 0); // lane 0's floor
    const __m256d ok0 = _mm256_and_pd(
        _mm256_and_pd(_mm256_cmp_pd(l0, sw, _CMP_GT_OQ), _mm256_cmp_pd(x0, last, _CMP_LT_OQ)),
        _mm256_cmp_pd(f0, d, _CMP_EQ_OQ));
    const __m256d ok1 = _mm256_and_pd(
        _mm256_and_pd(_mm256_cmp_pd(l1, sw, _CMP_GT_OQ), _mm256_cmp_pd(x1, last, _CMP_LT_OQ)),
        _mm256_cmp_pd(f1, d, _CMP_EQ_OQ));
    if ((_mm256_movemask_pd(ok0) & _mm256_movemask_pd(ok1)) != 15) return false;
    const double first = _mm256_cvtsd_f64(d);
    if (!(std::abs(first) < 1073741824.0)) return false;
    a = static_cast<int>(first);
    _mm_storeu_ps(w, _mm256_cvtpd_ps(_mm256_sub_pd(x0, d)));
    _mm_storeu_ps(w + 4, _mm256_cvtpd_ps(_mm256_sub_pd(x1, d)));
    return true;
}

__attribute__((target("avx2"))) inline bool FastTexture2D::sample8(const double *s, const double *t,
                                                                   int a, int b,
                                                                   const float *weights,
                                                                   Color *out) const {
    Gathered8 ga, gb;
    Linear8 va, vb;
    if (!gather8(a, s, t, ga)) return false;
    if (b != a) {
        if (!gather8(b, s, t, gb)) return false;
        filter8(ga, va);
        filter8(gb, vb);
        const __m256 w = _mm256_loadu_ps(weights);
        for (int c = 0; c < 4; ++c)
            va.channel[c] = lerp8(va.channel[c], vb.channel[c], w);
    } else {
        filter8(ga, va);
    }
    store8(va, out);
    return true;
}

__attribute__((target("avx2"), always_inline)) inline void FastTexture2D::store8(const Linear8 &v,
                                                                                 Color *out) const {
    for (int half = 0; half < 2; ++half) { // channel registers to Colors
        __m128 p[4];
        for (int c = 0; c < 4; ++c)
            p[c] = half ? _mm256_extractf128_ps(v.channel[c], 1)
                        : _mm256_castps256_ps128(v.channel[c]);
        _MM_TRANSPOSE4_PS(p[0], p[1], p[2], p[3]);
        for (int k = 0; k < 4; ++k)
            _mm256_storeu_pd(&out[4 * half + k][0], _mm256_cvtps_pd(p[k]));
    }
}

__attribute__((target("avx2"))) bool FastTexture2D::trilinear16(const double *s, const double *t,
                                                                const int *a, const float *w,
                                                                Color *out) const {
    Gathered8 g[4];
    for (int k = 0; k < 4; ++k)
        if (!gather8(a[k / 2] + k % 2, s + 8 * (k / 2), t + 8 * (k / 2), g[k])) return false;
    for (int h = 0; h < 2; ++h) {
        Linear8 va, vb;
        filter8(g[2 * h], va);
        filter8(g[2 * h + 1], vb);
        const __m256 weight = _mm256_loadu_ps(w + 8 * h);
        for (int c = 0; c < 4; ++c)
            va.channel[c] = lerp8(va.channel[c], vb.channel[c], weight);
        store8(va, out + 8 * h);
    }
    return true;
}

__attribute__((target("avx2"))) bool FastTexture2D::sample8(const double *s, const double *t,
                                                            const LevelPick *lv, Color *out) const {
    float w[8] = {};
    if (lv[0].b != lv[0].a)
        for (int m = 0; m < 8; ++m)
            w[m] = static_cast<float>(lv[m].w);
    return sample8(s, t, lv[0].a, lv[0].b, w, out);
}
#endif

bool FastTexture2D::sample4(const double *s, const double *t, const LevelPick *lv,
                            Color *out) const {
    Float4 va[4], vb[4];
    if (!level_linear4(lv[0].a, s, t, va)) return false;
    if (lv[0].b == lv[0].a) {
        for (int m = 0; m < 4; ++m)
            out[m] = to_color(va[m]);
        return true;
    }
    if (!level_linear4(lv[0].b, s, t, vb)) return false;
    for (int m = 0; m < 4; ++m)
        out[m] = to_color(lerp(va[m], vb[m], static_cast<float>(lv[m].w)));
    return true;
}

int FastTexture2D::kernel_width_max() {
    return cpu_has_avx2() ? 8 : 4;
}

void FastTexture2D::sample_n(const double *s, const double *t, const double *lambda, int n,
                             Color *out) const {
    int k = 0;
    if (!needs_lambda_ && smp_.mag_filter == GL_NEAREST) { // one level, a copy per point
        for (; k < n; ++k)
            out[k] = level_nearest(base_, s[k], t[k]);
        return;
    }
    if (kernel_applies_) {
        const int group = kernel_width_;
#if GT_REF_AVX2_KERNELS
        if (group == 8 && between_levels_)
            for (; k + 16 <= n; k += 16) {
                int a[2];
                float w[16];
                if (!pick8(lambda + k, a[0], w) || !pick8(lambda + k + 8, a[1], w + 8) ||
                    !trilinear16(s + k, t + k, a, w, out + k))
                    break; // the groups of 8 below take it
            }
#endif
        for (; k + group <= n; k += group) {
#if GT_REF_AVX2_KERNELS
            int a;
            float w[8];
            if (group == 8 && between_levels_ && pick8(lambda + k, a, w) &&
                sample8(s + k, t + k, a, a + 1, w, out + k))
                continue;
#endif
            LevelPick lv[8];
            bool same = true;
            for (int m = 0; m < group; ++m) {
                lv[m] = pick(lambda[k + m]);
                same = same && lv[m].a == lv[0].a && lv[m].b == lv[0].b;
            }
#if GT_REF_AVX2_KERNELS
            if (same && (group == 8 ? sample8(s + k, t + k, lv, out + k)
                                    : sample4(s + k, t + k, lv, out + k)))
                continue;
#else
            if (same && sample4(s + k, t + k, lv, out + k)) continue;
#endif
            // Levels differ within the group, or a coordinate is out of range (reported there).
            for (int m = 0; m < group; ++m)
                out[k + m] = sample_inline(s[k + m], t[k + m], lambda[k + m]);
        }
    }
    for (; k < n; ++k)
        out[k] = sample_inline(s[k], t[k], lambda[k]);
}

} // namespace gt::ref
