// Level of detail, the spec's steps (lod.hpp). The fast ideal's SIMD lambdas are lod_simd.cpp.
#include "lod.hpp"

#include "precision.hpp"

#include <algorithm>
#include <cmath>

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
