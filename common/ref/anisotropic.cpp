// Anisotropic filtering: the EWA ideal and the footprint-hull criterion (anisotropic.hpp;
// EXT_texture_filter_anisotropic, GL 4.6 compatibility section 8.14.1).
#include "anisotropic.hpp"

#include "cpu.hpp"
#include "filter.hpp"
#include "gl_tokens.hpp"
#include "precision.hpp"
#include "wrap.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <utility>

#if GT_REF_AVX2_KERNELS
#include <immintrin.h>
#endif

namespace gt::ref {

const double kEwaCutoffScale = std::sqrt(1024.0 / 1023.0);

namespace {

void require_2d(const Texture &tex) {
    if (tex.dimensions() != 2 || tex.faces.size() != 1)
        throw std::invalid_argument("anisotropic filtering: the reference handles 2D textures");
}

// A symmetric 2x2 matrix M (an ellipse d^T M^-1 d <= 1) by its entries, and its determinant.
struct Ellipse {
    double m00, m01, m11, det;
};

// One EWA lookup: a level, the position in its texels, J in its texels.
struct EwaJob {
    const Level *level;
    glm::dvec2 p;
    glm::dmat2 J;
};

Ellipse ellipse_of(const glm::dmat2 &J, double scale, double add) {
    // M = scale^2 J J^T + add I; J's columns are d/dx and d/dy, its rows u and v.
    const double a = J[0][0], b = J[1][0], c = J[0][1], d = J[1][1];
    Ellipse e;
    e.m00 = scale * scale * (a * a + b * b) + add;
    e.m01 = scale * scale * (a * c + b * d);
    e.m11 = scale * scale * (c * c + d * d) + add;
    e.det = e.m00 * e.m11 - e.m01 * e.m01;
    return e;
}

// The u offsets of the ellipse's chord at v offset dv: (m01 dv -+ sqrt(det (m11 - dv^2))) / m11,
// from m11 du^2 - 2 m01 du dv + m00 dv^2 <= det (the ellipse times det).
void chord(const Ellipse &e, double dv, double &du_lo, double &du_hi) {
    const double root = std::sqrt(std::max(0.0, e.det * (e.m11 - dv * dv)));
    du_lo = (e.m01 * dv - root) / e.m11;
    du_hi = (e.m01 * dv + root) / e.m11;
}

// The largest u offset of the ellipse within v offsets [dv_lo, dv_hi] (which meet it): at the
// rightmost point (sqrt(m00), m01 / sqrt(m00)) if the slab holds it, else (u on the chord is
// concave in dv) at the slab's end nearest to it.
// Inlined into footprint_hull as it was while ewa_level_exact also called chord (the bounds take
// it twice per row and ellipse).
[[gnu::always_inline]] inline double max_u_in_slab(const Ellipse &e, double dv_lo, double dv_hi) {
    const double dv_star = e.m01 / std::sqrt(e.m00);
    if (dv_star >= dv_lo && dv_star <= dv_hi) return std::sqrt(e.m00);
    double lo, hi;
    chord(e, std::clamp(dv_star, dv_lo, dv_hi), lo, hi);
    return hi;
}

bool inside(const ColorRange &r, const Color &c) {
    return glm::all(glm::greaterThanEqual(c, r.lo)) && glm::all(glm::lessThanEqual(c, r.hi));
}
bool saturated(const ColorRange &r) {
    return glm::all(glm::lessThanEqual(r.lo, Color(0.0))) &&
           glm::all(glm::greaterThanEqual(r.hi, Color(255.0)));
}

glm::dvec2 texel_position(const Level &level, glm::dvec2 st) {
    return {st.x * level.width, st.y * level.height};
}

// Texel index range whose centers i + 1/2 lie in [lo, hi].
// Clamped in double before the conversion: a footprint may reach far beyond any int.
constexpr double kIndexLimit = 1 << 30;
int first_index(double lo) {
    return static_cast<int>(std::clamp(std::ceil(lo - 0.5), -kIndexLimit, kIndexLimit));
}
int last_index(double hi) {
    return static_cast<int>(std::clamp(std::floor(hi - 0.5), -kIndexLimit, kIndexLimit));
}

} // namespace

Footprint footprint(const TexelDerivatives &d) {
    Footprint f;
    f.px = std::hypot(d.dx.x, d.dx.y);
    f.py = std::hypot(d.dy.x, d.dy.y);
    f.p_max = std::max(f.px, f.py);
    f.p_min = std::min(f.px, f.py);
    // Singular values of J = [[du/dx, du/dy], [dv/dx, dv/dy]]: with S = |J|_F^2 and
    // D = det J, s^2 = (S +- sqrt(S^2 - 4 D^2)) / 2.
    const double s = f.px * f.px + f.py * f.py;
    const double det = d.dx.x * d.dy.y - d.dy.x * d.dx.y;
    const double root = std::sqrt(std::max(0.0, s * s - 4 * det * det));
    f.major = std::sqrt((s + root) / 2);
    f.minor = std::sqrt(std::max(0.0, (s - root) / 2));
    return f;
}

double anisotropic_samples(const Footprint &f, double max_anisotropy) {
    if (max_anisotropy <= 1) return 1;
    if (f.p_min == 0) return max_anisotropy;
    return std::max(1.0, std::min(std::ceil(f.p_max / f.p_min), max_anisotropy));
}

double anisotropic_rho(const TexelDerivatives &d, const Sampler &smp) {
    // footprint(d)'s Px and Py, without the axes (which only the criterion reads): the ideal
    // takes this per pixel.
    // hypot(x, +-0) is |x| (C11 F.10.4.3, glibc follows it), the same bits without the call:
    // one derivative is axis-aligned wherever a plane's s or t does not vary along x or y.
    auto length = [](double x, double y) {
        return y == 0 ? std::abs(x) : x == 0 ? std::abs(y) : std::hypot(x, y);
    };
    Footprint f;
    f.px = length(d.dx.x, d.dx.y);
    f.py = length(d.dy.x, d.dy.y);
    f.p_max = std::max(f.px, f.py);
    f.p_min = std::min(f.px, f.py);
    return f.p_max / anisotropic_samples(f, smp.max_anisotropy);
}

double anisotropic_lambda(const TexelDerivatives &d, const Sampler &smp) {
    return lambda_from_rho(anisotropic_rho(d, smp), smp);
}

bool anisotropic_continuous_in_lambda(const Sampler &smp) {
    // choose_levels (filter.cpp): one level whatever lambda without mipmaps; with a LINEAR mip
    // filter the blend weight x - d1 of levels d1, d1 + 1 (x = base + lambda) goes to 1 as x
    // rises to d1 + 1, where level d1 + 1 takes over with weight 0: continuous across levels,
    // constant past the last one and both LOD clamps, and from the magnification switch c = 0
    // (weight x - base = lambda -> 0) down the base level alone. With c = 0.5 (LINEAR mag,
    // NEAREST_MIPMAP_LINEAR) it jumps from the base level alone to weight 1/2 at 0.5; a
    // NEAREST mip filter jumps at each level's edge. EWA ignores the filter choose_levels names.
    if (!is_mipmapped(smp.min_filter)) return true;
    return linear_between_levels(smp.min_filter) && magnification_switch(smp) == 0;
}

glm::dmat2 level_jacobian(const TexelDerivatives &d, const Level &base, const Level &level) {
    const double su = static_cast<double>(level.width) / base.width;
    const double sv = static_cast<double>(level.height) / base.height;
    // glm is column-major: J[column][row]; column 0 = d/dx, column 1 = d/dy.
    return glm::dmat2(d.dx.x * su, d.dx.y * sv, d.dy.x * su, d.dy.y * sv);
}

Color ewa_level_exact(const Level &level, const Sampler &smp, glm::dvec2 p, const glm::dmat2 &J) {
    // M = J J^T + I: the footprint blurred by Heckbert's unit reconstruction filter. The texels
    // of the ellipse's bounding box (half-widths sqrt(m00), sqrt(m11)) that pass r^2 <= 1.
    const Ellipse e = ellipse_of(J, 1.0, 1.0);
    const double extent_u = std::sqrt(e.m00), extent_v = std::sqrt(e.m11);
    const int i_lo = first_index(p.x - extent_u), i_hi = last_index(p.x + extent_u);
    Color sum(0.0);
    double weights = 0;
    for (int j = first_index(p.y - extent_v); j <= last_index(p.y + extent_v); ++j) {
        const double dv = j + 0.5 - p.y;
        // fetch(level, smp, 2, {i, j, 0}, false) with the row wrapped once: the same texel.
        const int row = wrap_index(smp.wrap_t, j, level.height, false);
        const Texel *texels = row == kBorderTexel
                                  ? nullptr
                                  : level.texels.data() + static_cast<size_t>(row) * level.width;
        const double v_term = e.m00 * dv * dv;
        for (int i = i_lo; i <= i_hi; ++i) {
            const double du = i + 0.5 - p.x;
            const double r2 = (e.m11 * du * du - 2 * e.m01 * du * dv + v_term) / e.det;
            if (r2 > 1) continue;
            const double w = std::exp(-2 * r2); // Heckbert's Gaussian, alpha = 2
            const int column =
                texels ? wrap_index(smp.wrap_s, i, level.width, false) : kBorderTexel;
            sum += w * (column == kBorderTexel ? smp.border : Color(texels[column]));
            weights += w;
        }
    }
    // The texel nearest to p is within 1/sqrt(2) texel and M >= I, so r^2 <= 1/2 there (and
    // it lies in the box, whose half-widths are at least 1): weights > 0 always.
    return sum / weights;
}

#if GT_REF_AVX2_KERNELS
namespace {
// exp(x) for x in [-2, 0] on four lanes (ewa_level's weights), within kEwaExpError of e^x
// (relative, anisotropic.hpp). x = k ln2 + r with k = round(x / ln2) in {-3 .. 0} and
// |r| <= ln2 / 2 (Cody and Waite's split ln2 = C1 + C2: C1 = 22713/32768 has 15 significant
// bits, so k C1 is exact and x - k C1 exact by Sterbenz, fused or not; k C2 and the
// difference round once, fused, 2 u |r| in r, 2 u relative in e^r). e^r by Taylor's series
// to r^7: the remainder is below |r|^8 / 8! e^|r| < 7.30e-9 (|r| <= 0.34658), 1.033e-8
// relative to e^r >= 1/sqrt(2). Estrin's scheme, fused (one rounding per multiply-add),
// passes each term c_i r^i through at most 16 roundings, so the sum is within
// 16 u sum |c_i r^i| <= 16 u e^|r|, 3.6e-15 relative to e^r >= e^-|r| (u = 2^-53). 2^k is
// exact.
// In all below 1.034e-8 < 2^-26 (1.49e-8); ref_stress_tests measures it against std::exp.
// (Degree 7, not more: the weights need far less than double precision, see kEwaIdealError;
// degree 8 took one squaring and one multiply-add more on the chain of every four texels,
// and the ideal 2-3% longer on bench_throughput's plane.)
#define GT_EWA_TARGET __attribute__((target("avx2,fma")))
#define GT_EWA_INLINE __attribute__((target("avx2,fma"), always_inline)) inline
GT_EWA_TARGET inline __m256d pair(double a, double b, __m256d r) { // a + b r, fused
    return _mm256_fmadd_pd(_mm256_set1_pd(b), r, _mm256_set1_pd(a));
}

GT_EWA_TARGET inline __m256d exp_ewa4(__m256d x) {
    const __m256d k = _mm256_round_pd(_mm256_mul_pd(x, _mm256_set1_pd(1.4426950408889634)),
                                      _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
    const __m256d c1 = _mm256_set1_pd(0.693145751953125),
                  c2 = _mm256_set1_pd(1.4286068203094173e-6);
    const __m256d r = _mm256_fnmadd_pd(k, c2, _mm256_fnmadd_pd(k, c1, x));
    // Estrin's scheme (short dependency chains): c0 + c1 r + ... + c7 r^7, c_i = 1 / i!.
    const __m256d r2 = _mm256_mul_pd(r, r), r4 = _mm256_mul_pd(r2, r2);
    const __m256d s0 = _mm256_fmadd_pd(pair(1.0 / 2, 1.0 / 6, r), r2, pair(1, 1, r));
    const __m256d s1 =
        _mm256_fmadd_pd(pair(1.0 / 720, 1.0 / 5040, r), r2, pair(1.0 / 24, 1.0 / 120, r));
    const __m256d p = _mm256_fmadd_pd(s1, r4, s0);
    // 2^k: k + 1023 in the exponent field (k >= -3 for x in [-2, 0]; lanes outside it are
    // masked off by the caller, whatever this makes of them).
    const __m256i biased =
        _mm256_add_epi64(_mm256_cvtepi32_epi64(_mm256_cvtpd_epi32(k)), _mm256_set1_epi64x(1023));
    return _mm256_mul_pd(p, _mm256_castsi256_pd(_mm256_slli_epi64(biased, 52)));
}

GT_EWA_TARGET void exp_ewa4_store(const double *x, double *out) {
    _mm256_storeu_pd(out, exp_ewa4(_mm256_loadu_pd(x)));
}

// static_cast<int>(std::clamp(x, -kIndexLimit, kIndexLimit)) on four integral values.
GT_EWA_TARGET inline __m128i clamped_index4(__m256d x) {
    const __m256d limit = _mm256_set1_pd(kIndexLimit);
    return _mm256_cvttpd_epi32(_mm256_min_pd(_mm256_max_pd(x, -limit), limit));
}

// ewa_level_avx2's state: the ellipse, the box, the sums.
struct EwaRow {
    const Texel *texels; // the row's texels (nullptr: the border)
    __m256d dv, v_term;  // dv and m00 dv dv on every lane
};
struct EwaKernel {
    const Level &level;
    const Sampler &smp;
    glm::dvec2 p;
    Ellipse e;
    int i_lo, i_end, j_first, j_last, groups, shift, row_shift;
    bool direct;
    __m256d m11, two_m01, det, px, det_ulp, minus_two_inv_det, half, end, fi0;
    __m256d border_r, border_g, border_b, border_a;
    __m256d sum_r, sum_g, sum_b, sum_a, weights;

    GT_EWA_TARGET EwaKernel(const Level &lv, const Sampler &sampler, glm::dvec2 at,
                            const glm::dmat2 &J)
        : level(lv), smp(sampler), p(at), e(ellipse_of(J, 1.0, 1.0)) {
        const double extent_u = std::sqrt(e.m00), extent_v = std::sqrt(e.m11);
        i_lo = first_index(p.x - extent_u);
        i_end = last_index(p.x + extent_u) + 1;
        j_first = first_index(p.y - extent_v);
        j_last = last_index(p.y + extent_v);
        m11 = _mm256_set1_pd(e.m11);
        two_m01 = _mm256_set1_pd(2 * e.m01);
        det = _mm256_set1_pd(e.det);
        px = _mm256_set1_pd(p.x);
        det_ulp = _mm256_set1_pd(e.det * 0x1p-53);
        // q * (-2 / det) is exactly -2 fl(q * (1 / det)): scaling by 2 is exact.
        minus_two_inv_det = _mm256_set1_pd(-2 * (1 / e.det));
        half = _mm256_set1_pd(0.5);
        end = _mm256_set1_pd(i_end);
        border_r = _mm256_set1_pd(smp.border.r);
        border_g = _mm256_set1_pd(smp.border.g);
        border_b = _mm256_set1_pd(smp.border.b);
        border_a = _mm256_set1_pd(smp.border.a);
        // Columns: i_lo + 4 g + k for group g and lane k. Under GL_REPEAT column i is i - shift
        // (a multiple of the width) until the box crosses the seam; in the other modes the
        // identity on [0, width). The groups read four texels at once where every lane's
        // column is inside.
        groups = (i_end - i_lo + 3) / 4;
        shift = smp.wrap_s == GL_REPEAT && (i_lo < 0 || i_lo >= level.width)
                    ? i_lo - positive_mod(i_lo, level.width)
                    : 0;
        direct = i_lo - shift >= 0 && i_lo - shift + 4 * groups <= level.width;
        fi0 = _mm256_add_pd(_mm256_set1_pd(i_lo), _mm256_setr_pd(0, 1, 2, 3));
        // Rows: wrap_index is the identity on [0, size) in every mode; under GL_REPEAT row j
        // is j - row_shift until the box crosses the seam.
        row_shift = smp.wrap_t == GL_REPEAT && (j_first < 0 || j_first >= level.height)
                        ? j_first - positive_mod(j_first, level.height)
                        : 0;
        sum_r = sum_g = sum_b = sum_a = weights = _mm256_setzero_pd();
    }

    GT_EWA_INLINE EwaRow row_at(int j) const {
        const double dv = j + 0.5 - p.y;
        const int shifted = j - row_shift;
        const int row = shifted >= 0 && shifted < level.height
                            ? shifted
                            : wrap_index(smp.wrap_t, j, level.height, false);
        return EwaRow{row == kBorderTexel
                          ? nullptr
                          : level.texels.data() + static_cast<size_t>(row) * level.width,
                      _mm256_set1_pd(dv), _mm256_set1_pd(e.m00 * dv * dv)};
    }

    // Columns i_lo + 4 g .. + 3 of a row.
    GT_EWA_INLINE void group(const EwaRow &row, int g) {
        const __m256d fi = _mm256_add_pd(fi0, _mm256_set1_pd(4 * g)); // i + k, exact
        const __m256d du = _mm256_sub_pd(_mm256_add_pd(fi, half), px);
        // q = m11 du du - 2 m01 du dv + v_term, as ewa_level_exact groups it; its r^2 is
        // q / det.
        const __m256d q =
            _mm256_add_pd(_mm256_sub_pd(_mm256_mul_pd(_mm256_mul_pd(m11, du), du),
                                        _mm256_mul_pd(_mm256_mul_pd(two_m01, du), row.dv)),
                          row.v_term);
        // ewa_level_exact skips a texel where fl(q / det) > 1, that is (round to nearest
        // even) where q / det > 1 + 2^-53, that is where fl(q - det) > det 2^-53
        // (ewa_outside): exact for q in [det / 2, 2 det] (Sterbenz; det >= 1 scales exactly),
        // and right beyond it, where fl(q - det) is negative or at least det; NaN (degenerate
        // footprints) reads the texel, as there. So the same texels, without a division.
        const __m256d use =
            _mm256_and_pd(_mm256_cmp_pd(fi, end, _CMP_LT_OQ),
                          _mm256_cmp_pd(_mm256_sub_pd(q, det), det_ulp, _CMP_NGT_UQ));
        // r^2 by the reciprocal: within 2 u of q / det, so e^(-2 r^2) within 4 u (r^2 <= 1),
        // relative (anisotropic.hpp counts it). Lanes not used may hold anything: the mask
        // zeroes them.
        if (_mm256_testz_pd(use, use)) return; // no texel: adding zero weights changes no bit
        const __m256d w = _mm256_and_pd(use, exp_ewa4(_mm256_mul_pd(q, minus_two_inv_det)));
        weights = _mm256_add_pd(weights, w);
        const int i = i_lo + 4 * g;
        if (row.texels && direct) { // one load of four
            accumulate(w,
                       _mm_loadu_si128(reinterpret_cast<const __m128i *>(row.texels + (i - shift))),
                       nullptr);
            return;
        }
        const int used = _mm256_movemask_pd(use);
        alignas(16) std::uint32_t word[4] = {0, 0, 0, 0};
        alignas(32) std::uint64_t border_lane[4] = {0, 0, 0, 0};
        for (int k = 0; k < 4; ++k) {
            const int column = !row.texels ? kBorderTexel
                               : i + k >= 0 && i + k < level.width
                                   ? i + k
                                   : wrap_index(smp.wrap_s, i + k, level.width, false);
            if (column == kBorderTexel)
                border_lane[k] = ~std::uint64_t{0};
            else if (used >> k & 1)
                std::memcpy(&word[k], row.texels + column, sizeof word[k]);
        }
        const __m256d on_border = _mm256_load_pd(reinterpret_cast<const double *>(border_lane));
        accumulate(w, _mm_load_si128(reinterpret_cast<const __m128i *>(word)), &on_border);
    }

    // Texel bytes r, g, b, a (glm::u8vec4 in memory order) as doubles, exact, weighed by w; the
    // border colour on the lanes of *on_border. Unused lanes weigh 0 (their values are finite):
    // they add nothing.
    GT_EWA_INLINE void accumulate(__m256d w, __m128i words, const __m256d *on_border) {
        const __m128i low_byte = _mm_set1_epi32(0xff);
        __m256d r = _mm256_cvtepi32_pd(_mm_and_si128(words, low_byte));
        __m256d gr = _mm256_cvtepi32_pd(_mm_and_si128(_mm_srli_epi32(words, 8), low_byte));
        __m256d b = _mm256_cvtepi32_pd(_mm_and_si128(_mm_srli_epi32(words, 16), low_byte));
        __m256d a = _mm256_cvtepi32_pd(_mm_srli_epi32(words, 24));
        if (on_border) {
            r = _mm256_blendv_pd(r, border_r, *on_border);
            gr = _mm256_blendv_pd(gr, border_g, *on_border);
            b = _mm256_blendv_pd(b, border_b, *on_border);
            a = _mm256_blendv_pd(a, border_a, *on_border);
        }
        sum_r = _mm256_fmadd_pd(w, r, sum_r);
        sum_g = _mm256_fmadd_pd(w, gr, sum_g);
        sum_b = _mm256_fmadd_pd(w, b, sum_b);
        sum_a = _mm256_fmadd_pd(w, a, sum_a);
    }

    // Row j of the box: one or two groups (the usual boxes) without an inner loop's branches.
    GT_EWA_INLINE void row(int j) {
        const EwaRow r = row_at(j);
        group(r, 0);
        if (groups == 1) return;
        group(r, 1);
        for (int g = 2; g < groups; ++g)
            group(r, g);
    }

    GT_EWA_TARGET Color finish() const {
        // Each channel's lanes summed as (s0 + s1) + (s2 + s3), all four channels at once.
        const __m256d rg = _mm256_hadd_pd(sum_r, sum_g), ba = _mm256_hadd_pd(sum_b, sum_a);
        const __m256d channels = _mm256_add_pd(_mm256_permute2f128_pd(rg, ba, 0x20),
                                               _mm256_permute2f128_pd(rg, ba, 0x31));
        alignas(32) double wsum[4], s[4];
        _mm256_store_pd(wsum, weights);
        const double total = (wsum[0] + wsum[1]) + (wsum[2] + wsum[3]);
        _mm256_store_pd(s, _mm256_div_pd(channels, _mm256_set1_pd(total)));
        return Color(s[0], s[1], s[2], s[3]);
    }
};

// ewa_level on AVX2 with FMA, four texels of a row at a time over the box's columns. The same
// box, rows and r^2 numerator q as ewa_level_exact (the same operations in the same order,
// none fused), so the same texels pass r^2 <= 1; the weights by exp_ewa4, and the sums fused
// and in another order (four partial sums per channel): see ewa_level.
GT_EWA_TARGET Color ewa_level_avx2(const Level &level, const Sampler &smp, glm::dvec2 p,
                                   const glm::dmat2 &J) {
    EwaKernel kernel(level, smp, p, J);
    for (int j = kernel.j_first; j <= kernel.j_last; ++j)
        kernel.row(j);
    return kernel.finish();
}

// Two of them at once, row by row in turn: the same results as one at a time (each kernel's
// operations are the same), with two independent dependency chains for the CPU to overlap
// (each lookup alone is mostly latency: a few rows of one or two groups).
GT_EWA_TARGET void ewa_level_avx2_pair(const EwaJob *jobs, const Sampler &smp, Color *out) {
    EwaKernel a(*jobs[0].level, smp, jobs[0].p, jobs[0].J);
    EwaKernel b(*jobs[1].level, smp, jobs[1].p, jobs[1].J);
    const int rows_a = a.j_last - a.j_first + 1, rows_b = b.j_last - b.j_first + 1;
    const int rows = std::max(rows_a, rows_b);
    for (int n = 0; n < rows; ++n) {
        if (n < rows_a) a.row(a.j_first + n);
        if (n < rows_b) b.row(b.j_first + n);
    }
    out[0] = a.finish();
    out[1] = b.finish();
}
#undef GT_EWA_TARGET
#undef GT_EWA_INLINE
} // namespace
#endif

bool ewa_exp4(const double *x, double *out) {
#if GT_REF_AVX2_KERNELS
    if (!cpu_has_avx2() || !cpu_has_fma()) return false;
    exp_ewa4_store(x, out);
    return true;
#else
    (void)x, (void)out;
    return false;
#endif
}

Color ewa_level(const Level &level, const Sampler &smp, glm::dvec2 p, const glm::dmat2 &J) {
#if GT_REF_AVX2_KERNELS
    if (cpu_has_avx2() && cpu_has_fma()) return ewa_level_avx2(level, smp, p, J);
#endif
    return ewa_level_exact(level, smp, p, J);
}

Color sample_anisotropic(const Texture &tex, const Sampler &sampler, glm::dvec3 str,
                         const TexelDerivatives &d) {
    require_2d(tex);
    if (sampler.max_anisotropy <= 1)
        return sample_lod(tex, sampler, 0, str, lambda_from_rho(rho_exact(d), sampler));
    return sample_anisotropic_bordered(tex, with_texel_border(tex, sampler), str, d);
}

namespace {
// Two lookups: the AVX2 kernels interleaved where the CPU has them, the same values as one at
// a time.
void ewa_levels_pair(const EwaJob *jobs, const Sampler &smp, Color *out) {
#if GT_REF_AVX2_KERNELS
    if (cpu_has_avx2() && cpu_has_fma()) return ewa_level_avx2_pair(jobs, smp, out);
#endif
    for (int k = 0; k < 2; ++k)
        out[k] = ewa_level(*jobs[k].level, smp, jobs[k].p, jobs[k].J);
}
} // namespace

Color sample_anisotropic_bordered(const Texture &tex, const Sampler &smp, glm::dvec3 str,
                                  const TexelDerivatives &d) {
    // sample_anisotropic_bordered_n's steps for one pixel, without its batch (scenes look up
    // one pixel at a time).
    const LevelChoice c = choose_levels(tex, smp, anisotropic_lambda(d, smp));
    const Level &base = tex.level(smp.base_level);
    // GL_CLAMP clamps the coordinate before it becomes a texel position (GL 2.1 3.8.8).
    const glm::dvec2 st(wrap_coordinate(smp.wrap_s, str.x), wrap_coordinate(smp.wrap_t, str.y));
    auto job = [&](int l) {
        const Level &level = tex.level(l);
        return EwaJob{&level, texel_position(level, st), level_jacobian(d, base, level)};
    };
    const EwaJob a = job(c.level_a);
    if (c.weight_b == 0) return ewa_level(*a.level, smp, a.p, a.J);
    const EwaJob jobs[2] = {a, job(c.level_b)};
    Color r[2];
    ewa_levels_pair(jobs, smp, r);
    return (1 - c.weight_b) * r[0] + c.weight_b * r[1];
}

void sample_anisotropic_bordered_n(const Texture &tex, const Sampler &smp, const glm::dvec2 *str,
                                   const TexelDerivatives *d, int n, Color *out) {
    const Level &base = tex.level(smp.base_level);
    // level_jacobian's scale factors per level, each computed once when first needed (the
    // same quotients, so the same products).
    constexpr int kScaled = 16;
    glm::dvec2 scale[kScaled];
    unsigned scaled = 0;
    auto jacobian = [&](const TexelDerivatives &dk, int l) {
        if (l >= kScaled) return level_jacobian(dk, base, tex.level(l));
        if (!(scaled >> l & 1)) {
            scale[l] = {static_cast<double>(tex.level(l).width) / base.width,
                        static_cast<double>(tex.level(l).height) / base.height};
            scaled |= 1u << l;
        }
        const glm::dvec2 f = scale[l]; // level_jacobian's products
        return glm::dmat2(dk.dx.x * f.x, dk.dx.y * f.y, dk.dy.x * f.x, dk.dy.y * f.y);
    };
    constexpr int kBatch = 32;
    EwaJob jobs[2 * kBatch];
    Color results[2 * kBatch];
    double weight_b[kBatch], rho2[kBatch], lambda[kBatch];
    // lambda' by lambda_from_rho_squared_fast_n (log2 in float, eight at a time) where the
    // ideal is continuous in it: within kFastLambdaError of lambda_from_rho's, so the colour
    // within 255 kFastLambdaError (kAnisotropicRowError, anisotropic.hpp). rho' in
    // [2^-60, 2^60] only, so that rho'^2 is a normal float; elsewhere (and NaN) libm's, as the
    // one-pixel path takes it.
    const bool fast_lambda = anisotropic_continuous_in_lambda(smp);
    constexpr double kSquarable = 0x1p60;
    for (int c0 = 0; c0 < n; c0 += kBatch) {
        const int m = std::min(kBatch, n - c0);
        for (int k = 0; k < m; ++k) {
            const double rho = anisotropic_rho(d[c0 + k], smp);
            rho2[k] = rho * rho;
            if (!fast_lambda || !(rho >= 1 / kSquarable && rho <= kSquarable)) {
                lambda[k] = lambda_from_rho(rho, smp);
                rho2[k] = -1; // libm's lambda, kept below
            }
        }
        if (fast_lambda) {
            double fast[kBatch];
            lambda_from_rho_squared_fast_n(rho2, m, smp, fast);
            for (int k = 0; k < m; ++k)
                if (rho2[k] >= 0) lambda[k] = fast[k];
        }
        int count = 0;
        for (int k = 0; k < m; ++k) {
            const TexelDerivatives &dk = d[c0 + k];
            const LevelChoice c = choose_levels(tex, smp, lambda[k]);
            // GL_CLAMP clamps the coordinate before it becomes a texel position (GL 2.1 3.8.8).
            const glm::dvec2 st(wrap_coordinate(smp.wrap_s, str[c0 + k].x),
                                wrap_coordinate(smp.wrap_t, str[c0 + k].y));
            auto job = [&](int l) {
                const Level &level = tex.level(l);
                jobs[count++] = {&level, texel_position(level, st), jacobian(dk, l)};
            };
            job(c.level_a);
            weight_b[k] = c.weight_b;
            if (c.weight_b != 0) job(c.level_b);
        }
        // The lookups are independent: two at a time where the kernel takes pairs.
        int done = 0;
        for (; done + 2 <= count; done += 2)
            ewa_levels_pair(jobs + done, smp, results + done);
        if (done < count)
            results[done] = ewa_level(*jobs[done].level, smp, jobs[done].p, jobs[done].J);
        int next = 0;
        for (int k = 0; k < m; ++k) {
            const Color a = results[next++];
            out[c0 + k] =
                weight_b[k] == 0 ? a : (1 - weight_b[k]) * a + weight_b[k] * results[next++];
        }
    }
}

LodRange anisotropic_lambda_range(const TexelDerivatives *candidates, int count,
                                  const Sampler &smp) {
    const double n_hi = smp.max_anisotropy, n_lo = std::max(1.0, std::floor(n_hi));
    double rho_lo = HUGE_VAL, rho_hi = 0;
    for (int k = 0; k < count; ++k) {
        const TexelDerivatives &d = candidates[k];
        // Px, Py within the spec's latitude for rho: max |component| .. sum of |components|.
        const double px_lo = std::max(std::abs(d.dx.x), std::abs(d.dx.y));
        const double py_lo = std::max(std::abs(d.dy.x), std::abs(d.dy.y));
        const double px_hi = std::abs(d.dx.x) + std::abs(d.dx.y);
        const double py_hi = std::abs(d.dy.x) + std::abs(d.dy.y);
        // Both ends are non-decreasing in Px and Py, so the box's corners give the extremes.
        // Low: Pmax / min(ceil(r), N) >= max(Pmax / N, Pmax / (r + 1)), r = Pmax / Pmin, and
        // Pmax / (r + 1) = Pmax Pmin / (Pmax + Pmin).
        const double sum = px_lo + py_lo;
        const double harmonic = sum > 0 ? px_lo * py_lo / sum : 0;
        rho_lo = std::min(rho_lo, std::max(std::max(px_lo, py_lo) / n_hi, harmonic));
        // High: Pmax / min(r, floor N) = max(Pmin, Pmax / floor N).
        rho_hi = std::max(rho_hi, std::max(std::min(px_hi, py_hi), std::max(px_hi, py_hi) / n_lo));
    }
    // log2 within kLodPrecision: log2(rho * 2^-p) = log2(rho) - p.
    const double precision = std::exp2(kLodPrecision);
    return {lambda_from_rho(rho_lo / precision, smp) - kMipWeightPrecision,
            lambda_from_rho(rho_hi * precision, smp) + kMipWeightPrecision};
}

LevelSpan anisotropic_levels(const Texture &tex, const Sampler &smp, LodRange r) {
    const int base = smp.base_level;
    if (!is_mipmapped(smp.min_filter)) return {base, base};
    const int q = last_mip_level(tex, smp);
    auto level_at = [&](double lambda, bool up) {
        const double x = std::max(lambda, 0.0);
        const double l = base + (up ? std::ceil(x) : std::floor(x));
        return static_cast<int>(std::clamp(l, static_cast<double>(base), static_cast<double>(q)));
    };
    return {level_at(r.lo, false), level_at(r.hi, true)};
}

ColorRange footprint_hull(const Level &level, const Sampler &smp, glm::dvec2 p,
                          const glm::dmat2 *jacobians, int count, glm::dvec2 radius) {
    if (count > kMaxCandidates) throw std::invalid_argument("footprint_hull: too many ellipses");
    // kappa J disc, regularized by 1e-12 texel^2 so a degenerate footprint (a segment or a
    // point) stays an ellipse; that only enlarges it.
    Ellipse ellipses[kMaxCandidates];
    int j_first = INT_MAX, j_last = INT_MIN;
    for (int k = 0; k < count; ++k) {
        ellipses[k] = ellipse_of(jacobians[k], kEwaCutoffScale, 1e-12);
        const double extent_v = std::sqrt(ellipses[k].m11);
        j_first = std::min(j_first, first_index(p.y - extent_v - radius.y));
        j_last = std::max(j_last, last_index(p.y + extent_v + radius.y));
    }
    // GL_CLAMP wraps an index differently for NEAREST and LINEAR; the other modes do not.
    const bool both_wraps = smp.wrap_s == GL_CLAMP || smp.wrap_t == GL_CLAMP;
    ColorRange r{Color(HUGE_VAL), Color(-HUGE_VAL)};
    for (int j = j_first; j <= j_last; ++j) {
        // Texel centers c in this row whose box [c - radius, c + radius] meets ellipse k: the
        // slab |v - c_v| <= radius.y cuts a convex piece out of it, whose u extent widened by
        // radius.x is the row's exact interval. The union over k, merged.
        const double dv = j + 0.5 - p.y;
        std::pair<int, int> spans[kMaxCandidates];
        int n = 0;
        for (int k = 0; k < count; ++k) {
            const Ellipse &e = ellipses[k];
            const double extent_v = std::sqrt(e.m11);
            const double dv_lo = std::max(dv - radius.y, -extent_v);
            const double dv_hi = std::min(dv + radius.y, extent_v);
            if (dv_lo > dv_hi) continue; // this row's slab misses ellipse k
            const double u_hi = max_u_in_slab(e, dv_lo, dv_hi);
            const double u_lo = -max_u_in_slab(e, -dv_hi, -dv_lo); // point symmetry
            const int i_lo = first_index(p.x + u_lo - radius.x);
            const int i_hi = last_index(p.x + u_hi + radius.x);
            if (i_lo <= i_hi) spans[n++] = {i_lo, i_hi};
        }
        for (int m = 1; m < n; ++m) // insertion sort by first index: n <= kMaxCandidates
            for (int a = m; a > 0 && spans[a].first < spans[a - 1].first; --a)
                std::swap(spans[a], spans[a - 1]);
        int next = INT_MIN; // first index not yet visited in this row
        // fetch(level, smp, 2, {i, j, 0}, false) with the row wrapped once: the same texel.
        const int row = wrap_index(smp.wrap_t, j, level.height, false);
        const Texel *texels = row == kBorderTexel
                                  ? nullptr
                                  : level.texels.data() + static_cast<size_t>(row) * level.width;
        for (int m = 0; m < n; ++m) {
            for (int i = std::max(spans[m].first, next); i <= spans[m].second; ++i) {
                const int column =
                    texels ? wrap_index(smp.wrap_s, i, level.width, false) : kBorderTexel;
                const Color c = column == kBorderTexel ? smp.border : Color(texels[column]);
                if (!inside(r, c)) include(r, c);
                if (!both_wraps) continue;
                const Color c_linear = fetch(level, smp, 2, {i, j, 0}, true);
                if (!inside(r, c_linear)) include(r, c_linear);
            }
            next = std::max(next, spans[m].second + 1);
        }
        if (saturated(r)) return r; // 8-bit texels and border: nothing lies beyond
    }
    return r;
}

ColorRange sample_anisotropic_range(const Texture &tex, const Sampler &sampler, glm::dvec3 str,
                                    const TexelDerivatives *candidates, int count,
                                    glm::dvec3 coord_error) {
    require_2d(tex);
    if (sampler.max_anisotropy <= 1) {
        const LodRange l = lambda_range(candidates, count, sampler);
        return sample_lod_range(tex, sampler, 0, str, l.lo, l.hi, coord_error);
    }
    const Sampler smp = with_texel_border(tex, sampler);
    const LevelSpan span =
        anisotropic_levels(tex, smp, anisotropic_lambda_range(candidates, count, smp));
    const Level &base = tex.level(smp.base_level);
    // Mesa places the footprint at the unclamped coordinate even for GL_CLAMP; the spec's
    // filters at the clamped one. Both are accepted.
    const glm::dvec2 raw(str.x, str.y);
    const glm::dvec2 clamped(wrap_coordinate(smp.wrap_s, str.x),
                             wrap_coordinate(smp.wrap_t, str.y));
    ColorRange r{Color(HUGE_VAL), Color(-HUGE_VAL)};
    glm::dmat2 jacobians[kMaxCandidates];
    if (count > kMaxCandidates)
        throw std::invalid_argument("anisotropic filtering: too many derivative candidates");
    for (int l = span.first; l <= span.last; ++l) {
        const Level &level = tex.level(l);
        for (int k = 0; k < count; ++k)
            jacobians[k] = level_jacobian(candidates[k], base, level);
        const double reach = kReconstructionRadius * kEwaCutoffScale + kSubTexel;
        const glm::dvec2 radius(reach + 4 * coord_error.x * level.width,
                                reach + 4 * coord_error.y * level.height);
        include(r,
                footprint_hull(level, smp, texel_position(level, raw), jacobians, count, radius));
        if (clamped != raw)
            include(r, footprint_hull(level, smp, texel_position(level, clamped), jacobians, count,
                                      radius));
    }
    r = widened(r, kLinearArithmetic + kMipLerpArithmetic + kFramebufferRounding);
    if (sampler.max_anisotropy < 2) {
        // N rounds to 1 (Mesa truncates it): the isotropic filter is honoring it too.
        const LodRange l = lambda_range(candidates, count, sampler);
        include(r, sample_lod_range(tex, sampler, 0, str, l.lo, l.hi, coord_error));
    }
    return r;
}

} // namespace gt::ref
