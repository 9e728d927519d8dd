// First-order running error analysis (Wilkinson): a value computed exactly (in double) together
// with a bound on how far an implementation that rounds every operation may be from it. The
// per-vertex computations GL does in floating point (lighting, texture coordinate generation)
// are written once on Bounded values, so the ideal and its latitude come from the same code.
//
// Each operation's result is rounded with relative error at most `delta` (the caller's model
// of the arithmetic): add, sub, mul, div, sqrt are one operation each. A dot product of n terms
// is one fused step with relative error n * delta of the sum of the absolute products, whatever
// order (or fused multiply-adds) the implementation uses (Higham, "Accuracy and Stability of
// Numerical Algorithms", 3.1: |fl(x.y) - x.y| <= gamma_n |x|.|y|, gamma_n = n u / (1 - n u);
// n u < 1e-5 here, so n * delta covers it with the 1 / (1 - n u) factor below 1 + 1e-5 folded
// into the next operation's rounding). Input errors propagate by the exact first-order terms plus
// their product, so the bounds are rigorous for the operations modelled, not estimates.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace gt::ref {

struct Bounded {
    double v = 0; // the exact value
    double e = 0; // |implementation's value - v| <= e
};

using BVec3 = std::array<Bounded, 3>;
using BVec4 = std::array<Bounded, 4>;

// A double handed to GL, which keeps it as a float: one rounding (delta = 2^-24 for float32).
// a * e with 0 * infinity = 0: an exact zero coefficient takes nothing from an unbounded term.
inline double times(double a, double e) {
    return a == 0 ? 0.0 : a * e;
}

inline Bounded as_float(double x, double delta) {
    return {x, std::abs(x) * delta};
}
inline Bounded exact(double x) {
    return {x, 0};
}

inline Bounded add(Bounded a, Bounded b, double delta) {
    const double v = a.v + b.v;
    return {v, a.e + b.e + delta * (std::abs(v) + a.e + b.e)};
}
inline Bounded sub(Bounded a, Bounded b, double delta) {
    return add(a, {-b.v, b.e}, delta);
}
inline Bounded mul(Bounded a, Bounded b, double delta) {
    const double v = a.v * b.v;
    const double e = times(std::abs(a.v), b.e) + times(std::abs(b.v), a.e) + times(a.e, b.e);
    return {v, e + delta * (std::abs(v) + e)};
}
// A division by an interval that may contain 0 has no bound: e = infinity.
inline Bounded div(Bounded a, Bounded b, double delta) {
    const double inf = std::numeric_limits<double>::infinity();
    if (std::abs(b.v) <= b.e) return {b.v == 0 ? 0.0 : a.v / b.v, inf};
    const double v = a.v / b.v;
    const double e = (a.e + std::abs(v) * b.e) / (std::abs(b.v) - b.e);
    return {v, e + delta * (std::abs(v) + e)};
}
// sqrt of a >= 0: sqrt(a) - sqrt(a - e) <= e / sqrt(a) (and <= sqrt(e) near 0).
inline Bounded sqrt_of(Bounded a, double delta) {
    const double v = std::sqrt(std::max(a.v, 0.0));
    const double e = v > 0 ? std::min(a.e / v, std::sqrt(a.e)) : std::sqrt(a.e);
    return {v, e + delta * (v + e)};
}
// max(a, 0): a 1-Lipschitz function keeps the error.
inline Bounded max0(Bounded a) {
    return {std::max(a.v, 0.0), a.e};
}
inline Bounded clamp01(Bounded a) {
    return {std::clamp(a.v, 0.0, 1.0), a.e};
}
// a^s for a >= 0, s >= 1, rounded with relative error pow_delta: the derivative s x^(s-1) is
// largest at the top of a's interval.
inline Bounded pow_of(Bounded a, double s, double pow_delta) {
    const double x = std::max(a.v, 0.0);
    const double v = std::pow(x, s);
    const double top = std::pow(x + a.e, s);
    const double e = std::min(s * std::pow(x + a.e, s - 1) * a.e, top);
    return {v, e + pow_delta * (v + e)};
}

// sum_i a_i b_i over n terms as one step (see the top of this file).
template <size_t N>
Bounded dot(const std::array<Bounded, N> &a, const std::array<Bounded, N> &b, double delta) {
    double v = 0, abs = 0, e = 0;
    for (size_t i = 0; i < N; ++i) {
        v += a[i].v * b[i].v;
        abs += std::abs(a[i].v * b[i].v);
        e += times(std::abs(a[i].v), b[i].e) + times(std::abs(b[i].v), a[i].e) +
             times(a[i].e, b[i].e);
    }
    return {v, e + N * delta * (abs + e)};
}

inline BVec3 scale(const BVec3 &a, Bounded k, double delta) {
    return {mul(a[0], k, delta), mul(a[1], k, delta), mul(a[2], k, delta)};
}
inline BVec3 add(const BVec3 &a, const BVec3 &b, double delta) {
    return {add(a[0], b[0], delta), add(a[1], b[1], delta), add(a[2], b[2], delta)};
}
inline BVec3 sub(const BVec3 &a, const BVec3 &b, double delta) {
    return {sub(a[0], b[0], delta), sub(a[1], b[1], delta), sub(a[2], b[2], delta)};
}
// v / |v| as GL's programs do it: a reciprocal square root of the dot product, then a product.
// The reciprocal square root counts as sqrt then division (two roundings).
inline BVec3 normalized(const BVec3 &a, double delta) {
    const Bounded r = div(exact(1), sqrt_of(dot(a, a, delta), delta), delta);
    return scale(a, r, delta);
}
inline glm::dvec3 value(const BVec3 &a) {
    return {a[0].v, a[1].v, a[2].v};
}
inline double max_error(const BVec3 &a) {
    return std::max({a[0].e, a[1].e, a[2].e});
}

// A column-major 4x4 matrix of Bounded entries: m[c][r], as glm and GL store them.
using BMat4 = std::array<BVec4, 4>;

// A matrix GL was given in double and keeps in float.
inline BMat4 as_float(const glm::dmat4 &m, double delta) {
    BMat4 b;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            b[c][r] = as_float(m[c][r], delta);
    return b;
}
// Row r of m.
inline BVec4 row(const BMat4 &m, int r) {
    return {m[0][r], m[1][r], m[2][r], m[3][r]};
}
// M v, v a column.
inline BVec4 transform(const BMat4 &m, const BVec4 &v, double delta) {
    return {dot(row(m, 0), v, delta), dot(row(m, 1), v, delta), dot(row(m, 2), v, delta),
            dot(row(m, 3), v, delta)};
}
// p M, p a row.
inline BVec4 row_times(const BVec4 &p, const BMat4 &m, double delta) {
    return {dot(p, m[0], delta), dot(p, m[1], delta), dot(p, m[2], delta), dot(p, m[3], delta)};
}

// The inverse of an affine matrix (last row 0 0 0 1) as Mesa's m_matrix.c invert_matrix_3d
// computes it in float: the upper 3x3 by cofactors over the determinant, then the translation
// column as -(R^-1 t). Throws nothing: a singular matrix gives infinite errors.
inline BMat4 affine_inverse(const BMat4 &m, double delta) {
    auto at = [&](int r, int c) { return m[c][r]; };
    auto cof = [&](int r0, int c0, int r1, int c1) { // at(r0,c0) at(r1,c1) - at(r0,c1) at(r1,c0)
        return sub(mul(at(r0, c0), at(r1, c1), delta), mul(at(r0, c1), at(r1, c0), delta), delta);
    };
    // Cofactor C[i][j] of element (i, j); the inverse is C^T / det.
    Bounded c[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const int r0 = (i + 1) % 3, r1 = (i + 2) % 3, c0 = (j + 1) % 3, c1 = (j + 2) % 3;
            c[i][j] = cof(r0, c0, r1, c1);
        }
    const Bounded det = dot(std::array<Bounded, 3>{at(0, 0), at(0, 1), at(0, 2)},
                            std::array<Bounded, 3>{c[0][0], c[0][1], c[0][2]}, delta);
    const Bounded inv_det = div(exact(1), det, delta);
    BMat4 inv{};
    for (int r = 0; r < 3; ++r)
        for (int col = 0; col < 3; ++col)
            inv[col][r] = mul(c[col][r], inv_det, delta); // (C^T)[r][col] = C[col][r]
    for (int r = 0; r < 3; ++r) {
        const std::array<Bounded, 3> rr{inv[0][r], inv[1][r], inv[2][r]};
        const std::array<Bounded, 3> t{m[3][0], m[3][1], m[3][2]};
        const Bounded d = dot(rr, t, delta);
        inv[3][r] = {-d.v, d.e};
    }
    inv[0][3] = inv[1][3] = inv[2][3] = exact(0);
    inv[3][3] = exact(1);
    return inv;
}

} // namespace gt::ref
