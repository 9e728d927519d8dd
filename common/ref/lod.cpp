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
    // texel_derivatives of (dx, dy) and of the four (row, column) differences, written one
    // component at a time: the same products as texel_derivatives, without passing 48-byte
    // values through the stack (copies of dvec3s in unaligned halves stall the loads that
    // read them back, which cost more than the arithmetic).
    double size[3] = {0, 0, 0};
    for (int a = 0; a < dims; ++a)
        size[a] = base_size[a];
    double row[2][3], col[2][3];
    for (int a = 0; a < 3; ++a) {
        row[0][a] = quad[1][a] - quad[0][a];
        row[1][a] = quad[3][a] - quad[2][a];
        col[0][a] = quad[2][a] - quad[0][a];
        col[1][a] = quad[3][a] - quad[1][a];
    }
    for (int k = 0; k < 5; ++k)
        out[k] = TexelDerivatives{};
    for (int a = 0; a < dims; ++a) {
        out[0].dx[a] = dx[a] * size[a];
        out[0].dy[a] = dy[a] * size[a];
        for (int r = 0; r < 2; ++r)
            for (int c = 0; c < 2; ++c) {
                out[1 + 2 * r + c].dx[a] = row[r][a] * size[a];
                out[1 + 2 * r + c].dy[a] = col[c][a] * size[a];
            }
    }
    return 5;
}

glm::dvec3 quotient_error(glm::dvec3 n_over_q, glm::dvec3 dn, double dq, double q) {
    return (dn + glm::abs(n_over_q) * dq) / std::abs(q) + glm::abs(n_over_q) * kDivision;
}

double rho_exact(const TexelDerivatives &d) {
    return std::max(glm::length(d.dx), glm::length(d.dy));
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
    // The least log2(rho_lower) and the greatest log2(rho_upper) over the candidates, with
    // log2 taken only where it can decide: log2 is monotone, and libm's is within a few ulps
    // of it (glibc: 1 ulp; at most 1e-13 for any finite argument's log2, |log2| < 1075). A
    // candidate more than a factor 1 + 2^-20 above the least rho_lower (below the greatest
    // rho_upper) has an exact log2 at least log2(1 + 2^-20) = 1.4e-6 above (below) that
    // candidate's, so its computed log2 cannot be the least (greatest): skipping it leaves
    // the same value, bit for bit. Below 2^-1000 the factor is not representable in every
    // case (subnormals): every candidate's log2 is taken. NaN is skipped by std::min/max as
    // before (neither comparison holds).
    // A candidate whose bound equals one whose log2 was already taken has the same log2 (log2
    // is a function of the value; +0 and -0 both give -inf) and std::min/max of a value with
    // itself changes nothing: it is skipped too. The quad's candidates share their rows and
    // columns, so such ties are the common case (2 of a pixel's 4 log2 on a plane).
    constexpr double kDecides = 1.0 / (1 << 20);
    double least = HUGE_VAL, greatest = -HUGE_VAL;
    double lower[8], upper[8];
    const bool few = count <= 8;
    for (int k = 0; k < count && few; ++k) {
        // rho_lower and rho_upper, their common m computed once.
        const TexelDerivatives &d = candidates[k];
        const glm::dvec3 m = glm::max(glm::abs(d.dx), glm::abs(d.dy));
        double r = m.x;
        r = r < m.y ? m.y : r;
        lower[k] = r < m.z ? m.z : r;
        upper[k] = m.x + m.y + m.z;
        least = std::min(least, lower[k]);
        greatest = std::max(greatest, upper[k]);
    }
    const bool tiny = !(least >= 0x1p-1000);
    const double lower_cut = least * (1 + kDecides), upper_cut = greatest * (1 - kDecides);
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    if (!few) {
        for (int k = 0; k < count; ++k) {
            lo = std::min(lo, std::log2(rho_lower(candidates[k])));
            hi = std::max(hi, std::log2(rho_upper(candidates[k])));
        }
    } else {
        const bool tiny_upper = !(greatest >= 0x1p-1000);
        double taken_lo[8], taken_hi[8];
        int n_lo = 0, n_hi = 0;
        for (int k = 0; k < count; ++k) {
            const double a = lower[k], b = upper[k];
            if (tiny || a <= lower_cut) {
                bool seen = false;
                for (int j = 0; j < n_lo; ++j)
                    seen = seen || taken_lo[j] == a;
                if (!seen) {
                    lo = std::min(lo, std::log2(a));
                    taken_lo[n_lo++] = a;
                }
            }
            if (tiny_upper || b >= upper_cut) {
                bool seen = false;
                for (int j = 0; j < n_hi; ++j)
                    seen = seen || taken_hi[j] == b;
                if (!seen) {
                    hi = std::max(hi, std::log2(b));
                    taken_hi[n_hi++] = b;
                }
            }
        }
    }
    // bias_and_clamp is monotone, so the ends map to the ends.
    return {bias_and_clamp(lo - kLodPrecision, smp) - kMipWeightPrecision,
            bias_and_clamp(hi + kLodPrecision, smp) + kMipWeightPrecision};
}

} // namespace gt::ref
