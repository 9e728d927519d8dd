#include "lod.hpp"

#include "cpu.hpp"
#include "precision.hpp"

#include <algorithm>
#include <cmath>

#if GT_REF_AVX2_KERNELS
#include <immintrin.h>
#endif

namespace gt::ref {

TexelDerivatives texel_derivatives(glm::dvec3 dstr_dx, glm::dvec3 dstr_dy, int dims,
                                   glm::ivec3 base_size) {
    TexelDerivatives d;
    for (int a = 0; a < dims; ++a) {
        d.dx[a] = dstr_dx[a] * base_size[a];
        d.dy[a] = dstr_dy[a] * base_size[a];
    }
    return d;
}

int quad_derivative_candidates(glm::dvec3 dx, glm::dvec3 dy, const glm::dvec3 quad[4], int dims,
                               glm::ivec3 base_size, TexelDerivatives out[5]) {
    out[0] = texel_derivatives(dx, dy, dims, base_size);
    const glm::dvec3 rows[2] = {quad[1] - quad[0], quad[3] - quad[2]};
    const glm::dvec3 cols[2] = {quad[2] - quad[0], quad[3] - quad[1]};
    int n = 1;
    for (const auto &row : rows)
        for (const auto &col : cols)
            out[n++] = texel_derivatives(row, col, dims, base_size);
    return n;
}

glm::dvec3 quotient_error(glm::dvec3 n_over_q, glm::dvec3 dn, double dq, double q) {
    return (dn + glm::abs(n_over_q) * dq) / std::abs(q) + glm::abs(n_over_q) * kDivision;
}

double rho_exact(const TexelDerivatives &d) {
    return std::max(glm::length(d.dx), glm::length(d.dy));
}

double rho_lower(const TexelDerivatives &d) {
    const glm::dvec3 m = glm::max(glm::abs(d.dx), glm::abs(d.dy));
    return std::max({m.x, m.y, m.z});
}

double rho_upper(const TexelDerivatives &d) {
    const glm::dvec3 m = glm::max(glm::abs(d.dx), glm::abs(d.dy));
    return m.x + m.y + m.z;
}

double lod_area(const TexelDerivatives &d) {
    // |dx x dy| is the parallelogram's area for 2D footprints (w = 0) and in general.
    const double area = glm::length(glm::cross(d.dx, d.dy));
    return std::log2(std::sqrt(area));
}

double lambda_from_rho(double rho, const Sampler &smp) {
    return bias_and_clamp(std::log2(rho), smp); // log2(0) = -inf: clamps to min_lod
}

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

LodRange lambda_range(const TexelDerivatives *candidates, int count, const Sampler &smp) {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (int k = 0; k < count; ++k) {
        lo = std::min(lo, std::log2(rho_lower(candidates[k])));
        hi = std::max(hi, std::log2(rho_upper(candidates[k])));
    }
    // bias_and_clamp is monotone, so the ends map to the ends.
    return {bias_and_clamp(lo - kLodPrecision, smp) - kMipWeightPrecision,
            bias_and_clamp(hi + kLodPrecision, smp) + kMipWeightPrecision};
}

} // namespace gt::ref
