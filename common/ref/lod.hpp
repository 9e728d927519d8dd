// Level of detail (GL 2.1 section 3.8.8, eq. 3.17-3.18; GL 4.6 compatibility 8.14.1): the
// scale factor rho from the texel-space derivatives, the approximations the spec allows, the
// slide's area formula d = log2 sqrt(A), and lambda with bias and clamps.
#pragma once

#include "sampling.hpp"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace gt::ref {

// Derivatives of (u, v, w) = (s * width, t * height, r * depth) of the base level, along window
// x and y. Unused dimensions are 0.
struct TexelDerivatives {
    glm::dvec3 dx{0.0}, dy{0.0};
};

// From the derivatives of (s, t, r), dims of them counted, and the level_base image's size.
TexelDerivatives texel_derivatives(glm::dvec3 dstr_dx, glm::dvec3 dstr_dy, int dims,
                                   glm::ivec3 base_size);

// A pixel's derivative candidates, in base-level texels: the exact (dx, dy) first, then the
// four finite differences an implementation may take across the pixel's 2x2 quad (x: bottom
// or top row; y: left or right column) of the coordinates at the quad's centres, quad[0..3] =
// (x0, y0), (x0 + 1, y0), (x0, y0 + 1), (x0 + 1, y0 + 1). Returns the count, 5.
int quad_derivative_candidates(glm::dvec3 dx, glm::dvec3 dy, const glm::dvec3 quad[4], int dims,
                               glm::ivec3 base_size, TexelDerivatives out[5]);

// How far N / q may be from the exact quotient when N and q are each off by dn and dq:
// (dn + |N / q| dq) / |q|, plus the division's own rounding (precision.hpp kDivision).
glm::dvec3 quotient_error(glm::dvec3 n_over_q, glm::dvec3 dn, double dq, double q);

// GL's rho: max(|(du/dx, dv/dx, dw/dx)|, |(du/dy, dv/dy, dw/dy)|) (Euclidean lengths).
double rho_exact(const TexelDerivatives &d);
// The bounds any conforming approximation f of rho obeys (GL 4.6 8.14.1): with
// m_u = max(|du/dx|, |du/dy|) and likewise m_v, m_w, max(m_u, m_v, m_w) <= f <= m_u + m_v + m_w.
// Inline: lambda_range takes both for each of a pixel's 5 candidates.
inline double rho_lower(const TexelDerivatives &d) {
    const glm::dvec3 m = glm::max(glm::abs(d.dx), glm::abs(d.dy));
    // std::max({m.x, m.y, m.z}) (the first of the greatest: max_element's (r < next) ? next :
    // r), written out so that it compiles to maxsd instead of branches.
    double r = m.x;
    r = r < m.y ? m.y : r;
    return r < m.z ? m.z : r;
}
inline double rho_upper(const TexelDerivatives &d) {
    const glm::dvec3 m = glm::max(glm::abs(d.dx), glm::abs(d.dy));
    return m.x + m.y + m.z;
}

// The slide's formula: A = area of the pixel's footprint in texel space (the parallelogram
// spanned by the x and y derivatives), b = sqrt(A), d = log2 b.
double lod_area(const TexelDerivatives &d);

// lambda_base = log2(rho); lambda' = lambda_base + clamp(bias, -max_bias, max_bias); lambda is
// lambda' clamped to [min_lod, max_lod] (GL 2.1 eq. 3.17).
inline double bias_and_clamp(double lambda_base, const Sampler &smp) {
    const double lambda =
        lambda_base + std::clamp(smp.lod_bias, -smp.max_lod_bias, smp.max_lod_bias);
    return std::clamp(lambda, smp.min_lod, smp.max_lod);
}
double lambda_from_rho(double rho, const Sampler &smp);

// log2(x) within 1e-12 of std::log2 (a series on the mantissa; libm's log2 took a third of the
// fast ideal's time). Zero, negative, subnormal, infinite and NaN x go to std::log2.
inline double log2_series(double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    const int biased = static_cast<int>(bits >> 52); // the sign bit makes negatives >= 2048
    if (biased <= 0 || biased >= 2047) return std::log2(x);
    bits = (bits & 0x000fffffffffffffu) | 0x3ff0000000000000u; // mantissa m in [1, 2)
    double m;
    std::memcpy(&m, &bits, sizeof m);
    int e = biased - 1023;
    if (m > 1.4142135623730951) {
        m *= 0.5;
        ++e;
    }
    // ln m = 2 atanh z = 2 (z + z^3/3 + ... + z^13/13 + ...), z = (m - 1)/(m + 1), |z| <= 3 - 2
    // sqrt 2 = 0.1716: the first term left out, 2 z^15 / 15 / ln 2, is below 6.4e-13.
    const double z = (m - 1) / (m + 1), z2 = z * z;
    const double series =
        1 +
        z2 * (1.0 / 3 +
              z2 * (1.0 / 5 + z2 * (1.0 / 7 + z2 * (1.0 / 9 + z2 * (1.0 / 11 + z2 * (1.0 / 13))))));
    return e + z * series * 2.8853900817779268; // 2 / ln 2
}

// lambda from rho^2 (log2(rho) = log2(rho^2) / 2, one square root fewer), log2 by
// log2_series: it runs once per pixel of every projective ideal.
inline double lambda_from_rho_squared(double rho2, const Sampler &smp) {
    return bias_and_clamp(0.5 * log2_series(rho2), smp);
}
// lambda[k] = lambda_from_rho_squared(rho2[k], smp) for k < n, bit for bit; four at a time
// where the CPU has AVX2.
void lambda_from_rho_squared_n(const double *rho2, int n, const Sampler &smp, double *lambda);

// How far lambda_from_rho_squared_fast_n's lambdas may lie from lambda_from_rho_squared's
// (derived in lod_simd.cpp).
constexpr double kFastLambdaError = 1.0 / 4194304; // 2^-22
// lambda_from_rho_squared for k < n within kFastLambdaError: eight at a time with log2 of the
// mantissa in float where the CPU has AVX2 (twice as fast as the double series), exactly where
// not or where a rho^2 is out of float's normal range. For an ideal that is continuous in
// lambda (FastTexture2D::continuous_in_lambda), where an error e in lambda moves the colour by
// at most 255 e.
void lambda_from_rho_squared_fast_n(const double *rho2, int n, const Sampler &smp, double *lambda);

struct LodRange {
    double lo, hi;
};

// The lambdas a conforming implementation may use at a pixel whose derivatives may be any of
// candidates (the exact ones and a 2x2 quad's finite differences): rho anywhere within
// [rho_lower, rho_upper] of some candidate, log2 within kLodPrecision, then bias and clamps,
// then kMipWeightPrecision for the weight between levels.
LodRange lambda_range(const TexelDerivatives *candidates, int count, const Sampler &smp);

} // namespace gt::ref
