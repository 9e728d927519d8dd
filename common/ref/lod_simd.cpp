// lambda_from_rho_squared_n (lod.hpp): the fast ideal's lambdas four at a time where the CPU
// has AVX2, bit-identical to lambda_from_rho_squared one at a time. Kept apart from lod.cpp,
// whose functions are the spec's steps.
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
} // namespace
#endif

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
