// lambda_from_rho_squared_n (lod.hpp): the fast ideal's lambdas four at a time where the CPU
// has AVX2, bit-identical to lambda_from_rho_squared one at a time; and
// lambda_from_rho_squared_fast_n, eight at a time with log2 of the mantissa in float, within
// kFastLambdaError. Kept apart from lod.cpp, whose functions are the spec's steps.
#include "lod.hpp"

#include "cpu.hpp"

#include <algorithm>

#if GT_REF_AVX2_KERNELS
#include <immintrin.h>
#endif

namespace gt::ref {

#if GT_REF_AVX2_KERNELS
namespace {
// lambda_from_rho_squared on four lanes with the same operations in the same order (no FMA:
// the target is AVX2 alone), so bit-identical; false if a lane needs std::log2 (see
// log2_series).
__attribute__((target("avx2"))) bool lambda4(const double *x, const Sampler &smp, double *out) {
    const __m256i bits = _mm256_loadu_si256(reinterpret_cast<const __m256i *>(x));
    const __m256i biased = _mm256_srli_epi64(bits, 52);
    const __m256i special = _mm256_or_si256(_mm256_cmpeq_epi64(biased, _mm256_setzero_si256()),
                                            _mm256_cmpgt_epi64(biased, _mm256_set1_epi64x(2046)));
    if (!_mm256_testz_si256(special, special)) return false;
    // e = biased - 1023 as a double: the integer in the mantissa of 2^52, minus 2^52 (exact).
    const __m256d two52 = _mm256_set1_pd(4503599627370496.0);
    __m256d e = _mm256_sub_pd(
        _mm256_sub_pd(_mm256_castsi256_pd(_mm256_or_si256(biased, _mm256_castpd_si256(two52))),
                      two52),
        _mm256_set1_pd(1023));
    __m256d m = _mm256_castsi256_pd(
        _mm256_or_si256(_mm256_and_si256(bits, _mm256_set1_epi64x(0x000fffffffffffff)),
                        _mm256_set1_epi64x(0x3ff0000000000000)));
    const __m256d big = _mm256_cmp_pd(m, _mm256_set1_pd(1.4142135623730951), _CMP_GT_OQ);
    m = _mm256_blendv_pd(m, _mm256_mul_pd(m, _mm256_set1_pd(0.5)), big);
    e = _mm256_blendv_pd(e, _mm256_add_pd(e, _mm256_set1_pd(1)), big);
    const __m256d one = _mm256_set1_pd(1);
    const __m256d z = _mm256_div_pd(_mm256_sub_pd(m, one), _mm256_add_pd(m, one));
    const __m256d z2 = _mm256_mul_pd(z, z);
    // The series in log2_series' order: 1/13, then c + z2 * (...) for c = 1/11 ... 1/3.
    __m256d series = _mm256_mul_pd(z2, _mm256_set1_pd(1.0 / 13));
    for (const double c : {1.0 / 11, 1.0 / 9, 1.0 / 7, 1.0 / 5, 1.0 / 3})
        series = _mm256_mul_pd(z2, _mm256_add_pd(_mm256_set1_pd(c), series));
    series = _mm256_add_pd(one, series);
    const __m256d log2x = _mm256_add_pd(
        e, _mm256_mul_pd(_mm256_mul_pd(z, series), _mm256_set1_pd(2.8853900817779268)));
    const __m256d lambda = _mm256_add_pd(
        _mm256_mul_pd(_mm256_set1_pd(0.5), log2x),
        _mm256_set1_pd(std::clamp(smp.lod_bias, -smp.max_lod_bias, smp.max_lod_bias)));
    // max_pd(a, b) = a > b ? a : b, min_pd(a, b) = a < b ? a : b: std::clamp's choices exactly.
    _mm256_storeu_pd(out, _mm256_min_pd(_mm256_set1_pd(smp.max_lod),
                                        _mm256_max_pd(_mm256_set1_pd(smp.min_lod), lambda)));
    return true;
}
// Eight lambdas with log2 in float, the rest (exponent, bias, clamps) in double; false if a
// rho^2 is not a normal float after rounding (zero, below 2^-126, at least 2^128, NaN).
//
// Why it is within kFastLambdaError = 2^-22 of lambda_from_rho_squared (u = 2^-24, float's
// unit roundoff; every step rounds to nearest):
// - x = fl(rho^2) = rho^2 (1 + d), |d| <= u: log2 x is within log2(1 + u) <= 1.4427 u of
//   log2 rho^2. Then x = 2^e m exactly, m in [sqrt(1/2), sqrt 2] after the split.
// - z = (m - 1) / (m + 1): m - 1 is exact (Sterbenz), m + 1 and the quotient round, so z is
//   within 2u (relative), |z| <= 3 - 2 sqrt 2 = 0.1716.
// - ln m = 2 z (1 + z^2/3 + z^4/5 + z^6/7 + ...). The terms left out, from 2 z^9 / 9 on, are
//   below 2 |z|^9 / 9 / (1 - z^2) = 2.9e-8 in ln m, 4.2e-8 in log2 m.
// - S = 1 + z2 (1/3 + z2 (1/5 + z2 / 7)) with z2 = fl(z z) (within 5u): every rounding inside
//   the bracket is scaled by z2 <= 0.0295, so S is within u + 0.0295 * 14 u < 1.5 u of its
//   exact value (the coefficients rounded to float count among the 14).
// - log2 m = z S c with c = fl(2 / ln 2): z (2u), S (1.5u), c (u) and two products (2u):
//   6.5 u relative, and |log2 m| <= 0.5, so 1.94e-7 absolute.
// - The exponent, the sum e + log2 m, the halving, bias and clamps are in double (2^-53).
// In all, log2 rho^2 within 1.4427 u + 1.94e-7 + 4.2e-8 = 3.22e-7, lambda (its half) within
// 1.61e-7 < 2^-22 = 2.38e-7. Lod.FastLambdaWithinItsDerivedError measures it.
__attribute__((target("avx2"))) bool lambda8_float(const double *x, const Sampler &smp,
                                                   double *out) {
    const __m256 v = _mm256_set_m128(_mm256_cvtpd_ps(_mm256_loadu_pd(x + 4)),
                                     _mm256_cvtpd_ps(_mm256_loadu_pd(x)));
    const __m256i bits = _mm256_castps_si256(v);
    // The biased exponent (the sign bit set makes it >= 256: negative zero and NaNs fall back).
    const __m256i biased = _mm256_srli_epi32(bits, 23);
    const __m256i special = _mm256_or_si256(_mm256_cmpeq_epi32(biased, _mm256_setzero_si256()),
                                            _mm256_cmpgt_epi32(biased, _mm256_set1_epi32(254)));
    if (!_mm256_testz_si256(special, special)) return false;
    __m256 m = _mm256_castsi256_ps(_mm256_or_si256(
        _mm256_and_si256(bits, _mm256_set1_epi32(0x007fffff)), _mm256_set1_epi32(0x3f800000)));
    __m256 e = _mm256_cvtepi32_ps(_mm256_sub_epi32(biased, _mm256_set1_epi32(127)));
    const __m256 big = _mm256_cmp_ps(m, _mm256_set1_ps(1.41421356f), _CMP_GT_OQ);
    m = _mm256_blendv_ps(m, _mm256_mul_ps(m, _mm256_set1_ps(0.5f)), big);
    e = _mm256_blendv_ps(e, _mm256_add_ps(e, _mm256_set1_ps(1)), big);
    const __m256 one = _mm256_set1_ps(1);
    const __m256 z = _mm256_div_ps(_mm256_sub_ps(m, one), _mm256_add_ps(m, one));
    const __m256 z2 = _mm256_mul_ps(z, z);
    __m256 series = _mm256_mul_ps(z2, _mm256_set1_ps(1.0f / 7));
    series = _mm256_mul_ps(z2, _mm256_add_ps(_mm256_set1_ps(1.0f / 5), series));
    series = _mm256_mul_ps(z2, _mm256_add_ps(_mm256_set1_ps(1.0f / 3), series));
    series = _mm256_add_ps(one, series);
    const __m256 log2m =
        _mm256_mul_ps(_mm256_mul_ps(z, series), _mm256_set1_ps(2.88539008f)); // 2 / ln 2
    const __m256d bias =
        _mm256_set1_pd(std::clamp(smp.lod_bias, -smp.max_lod_bias, smp.max_lod_bias));
    const __m256d half = _mm256_set1_pd(0.5), lo = _mm256_set1_pd(smp.min_lod),
                  hi = _mm256_set1_pd(smp.max_lod);
    for (int k = 0; k < 2; ++k) {
        const __m128 lm = k ? _mm256_extractf128_ps(log2m, 1) : _mm256_castps256_ps128(log2m);
        const __m128 le = k ? _mm256_extractf128_ps(e, 1) : _mm256_castps256_ps128(e);
        const __m256d log2x = _mm256_add_pd(_mm256_cvtps_pd(le), _mm256_cvtps_pd(lm));
        const __m256d lambda = _mm256_add_pd(_mm256_mul_pd(half, log2x), bias);
        _mm256_storeu_pd(out + 4 * k, _mm256_min_pd(hi, _mm256_max_pd(lo, lambda)));
    }
    return true;
}
} // namespace
#endif

void lambda_from_rho_squared_fast_n(const double *rho2, int n, const Sampler &smp, double *lambda) {
    int k = 0;
#if GT_REF_AVX2_KERNELS
    if (cpu_has_avx2())
        for (; k + 8 <= n; k += 8)
            if (!lambda8_float(rho2 + k, smp, lambda + k))
                lambda_from_rho_squared_n(rho2 + k, 8, smp, lambda + k);
#endif
    lambda_from_rho_squared_n(rho2 + k, n - k, smp, lambda + k);
}

void lambda_from_rho_squared_n(const double *rho2, int n, const Sampler &smp, double *lambda) {
    int k = 0;
#if GT_REF_AVX2_KERNELS
    if (cpu_has_avx2()) {
        for (; k + 4 <= n; k += 4) {
            if (lambda4(rho2 + k, smp, lambda + k)) continue;
            for (int m = 0; m < 4; ++m)
                lambda[k + m] = lambda_from_rho_squared(rho2[k + m], smp);
        }
    }
#endif
    for (; k < n; ++k)
        lambda[k] = lambda_from_rho_squared(rho2[k], smp);
}

} // namespace gt::ref
