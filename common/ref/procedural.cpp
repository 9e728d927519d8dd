// Perlin noise and the procedural patterns, three ways from one template (procedural.hpp):
// exact (double), bounded (running error) and float32.
#include "procedural.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace gt::ref {

const int kPerlinGradients[12][3] = {{1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0},
                                     {1, 0, 1}, {-1, 0, 1}, {1, 0, -1}, {-1, 0, -1},
                                     {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1}};

namespace {

// The arithmetic the shader's formulas are written in, plain in T: double (exact, as the
// formulas are written) or float (as GLSL computes them). k(c): a literal or uniform.
template <class F> struct PlainOps {
    using T = F;
    T k(double c) const { return static_cast<T>(c); }
    T add(T a, T b) const { return a + b; }
    T sub(T a, T b) const { return a - b; }
    T mul(T a, T b) const { return a * b; }
    T sqrt(T a) const { return std::sqrt(a); }
    T sin(T a) const { return std::sin(a); }
    T abs(T a) const { return std::abs(a); }
    T clamp01(T a) const { return std::clamp(a, T(0), T(1)); }
    T fract(T a) const { return a - std::floor(a); }
    double value(T a) const { return a; }
};
using ExactOps = PlainOps<double>;
using FloatOps = PlainOps<float>;

struct BoundedOps {
    using T = Bounded;
    double d; // relative error of one operation
    T k(double c) const { return as_float(c, d); }
    T add(T a, T b) const { return gt::ref::add(a, b, d); }
    T sub(T a, T b) const { return gt::ref::sub(a, b, d); }
    T mul(T a, T b) const { return gt::ref::mul(a, b, d); }
    T sqrt(T a) const { return sqrt_of(a, d); }
    // sin of the argument rounded once more (argument reduction), 1e-5 absolute on the result;
    // the slope on the argument's interval is at most |cos x| + its half-width.
    T sin(T a) const {
        const double arg = a.e + d * std::abs(a.v);
        return {std::sin(a.v), arg * std::min(1.0, std::abs(std::cos(a.v)) + arg) + d};
    }
    T abs(T a) const { return {std::abs(a.v), a.e}; }
    T clamp01(T a) const { return gt::ref::clamp01(a); }
    // x - floor(x): either side of an integer inside x's interval gives a value near 0 or near 1.
    T fract(T a) const {
        const double v = a.v - std::floor(a.v);
        if (std::floor(a.v - a.e) != std::floor(a.v + a.e)) return {v, 1.0};
        return {v, a.e + d * (v + a.e)};
    }
    double value(T a) const { return a.v; }
};

template <class O> using V3 = std::array<typename O::T, 3>;

int wrap256(long i) {
    return static_cast<int>(((i % 256) + 256) % 256);
}

// mix(a, b, t) as GLSL defines it: a (1 - t) + b t.
template <class O>
typename O::T mix(const O &o, typename O::T a, typename O::T b, typename O::T t) {
    return o.add(o.mul(a, o.sub(o.k(1), t)), o.mul(b, t));
}
template <class O> typename O::T fade(const O &o, typename O::T t) {
    const auto t3 = o.mul(o.mul(t, t), t);
    return o.mul(t3, o.add(o.mul(t, o.sub(o.mul(t, o.k(6)), o.k(15))), o.k(10)));
}
// g . (f - c) for lattice entry h: f - c per component, then a 3-term dot product of gradient
// components -1, 0, 1 (exact).
template <class O>
typename O::T corner(const O &o, const PerlinLattice &l, int h, const V3<O> &f, int cx, int cy,
                     int cz) {
    const int *g = kPerlinGradients[l.gradient[static_cast<size_t>(h & 255)]];
    const int c[3] = {cx, cy, cz};
    typename O::T sum = o.k(0);
    if constexpr (std::is_same_v<O, BoundedOps>) {
        std::array<Bounded, 3> a, b;
        for (int k = 0; k < 3; ++k)
            a[k] = exact(g[k]), b[k] = c[k] ? o.sub(f[k], o.k(c[k])) : f[k];
        return dot(a, b, o.d);
    } else {
        for (int k = 0; k < 3; ++k) {
            const auto fk = c[k] ? o.sub(f[k], o.k(c[k])) : f[k];
            sum = o.add(sum, o.mul(o.k(g[k]), fk));
        }
        return sum;
    }
}
// The noise inside lattice cell (ix, iy, iz), f the position relative to its corner.
template <class O>
typename O::T noise_in_cell(const O &o, const PerlinLattice &l, long ix, long iy, long iz,
                            const V3<O> &f) {
    const int X = wrap256(ix), Y = wrap256(iy), Z = wrap256(iz);
    const auto &P = l.permutation;
    const int r0 = P[static_cast<size_t>(X)], r1 = P[static_cast<size_t>((X + 1) & 255)];
    const int r00 = P[static_cast<size_t>((r0 + Y) & 255)],
              r01 = P[static_cast<size_t>((r0 + Y + 1) & 255)];
    const int r10 = P[static_cast<size_t>((r1 + Y) & 255)],
              r11 = P[static_cast<size_t>((r1 + Y + 1) & 255)];
    const auto u = fade(o, f[0]), v = fade(o, f[1]), w = fade(o, f[2]);
    const auto x0 =
        mix(o, mix(o, corner(o, l, r00 + Z, f, 0, 0, 0), corner(o, l, r00 + Z + 1, f, 0, 0, 1), w),
            mix(o, corner(o, l, r01 + Z, f, 0, 1, 0), corner(o, l, r01 + Z + 1, f, 0, 1, 1), w), v);
    const auto x1 =
        mix(o, mix(o, corner(o, l, r10 + Z, f, 1, 0, 0), corner(o, l, r10 + Z + 1, f, 1, 0, 1), w),
            mix(o, corner(o, l, r11 + Z, f, 1, 1, 0), corner(o, l, r11 + Z + 1, f, 1, 1, 1), w), v);
    return mix(o, x0, x1, u);
}

template <class O> typename O::T noise(const O &o, const PerlinLattice &l, const V3<O> &p) {
    if constexpr (std::is_same_v<O, BoundedOps>) {
        // Every cell the implementation's floor may pick, per axis.
        long lo[3], hi[3], exact_cell[3];
        for (int k = 0; k < 3; ++k) {
            exact_cell[k] = static_cast<long>(std::floor(p[k].v));
            lo[k] = static_cast<long>(std::floor(p[k].v - p[k].e));
            hi[k] = static_cast<long>(std::floor(p[k].v + p[k].e));
            if (!std::isfinite(p[k].e) || hi[k] - lo[k] > 1)
                return {0.0, std::numeric_limits<double>::infinity()};
        }
        V3<O> f;
        for (int k = 0; k < 3; ++k)
            f[k] = o.sub(p[k], exact(static_cast<double>(exact_cell[k])));
        const Bounded ideal = noise_in_cell(o, l, exact_cell[0], exact_cell[1], exact_cell[2], f);
        double e = ideal.e;
        for (long cx = lo[0]; cx <= hi[0]; ++cx)
            for (long cy = lo[1]; cy <= hi[1]; ++cy)
                for (long cz = lo[2]; cz <= hi[2]; ++cz) {
                    if (cx == exact_cell[0] && cy == exact_cell[1] && cz == exact_cell[2]) continue;
                    const long c[3] = {cx, cy, cz};
                    for (int k = 0; k < 3; ++k)
                        f[k] = o.sub(p[k], exact(static_cast<double>(c[k])));
                    const Bounded other = noise_in_cell(o, l, cx, cy, cz, f);
                    e = std::max(e, std::abs(other.v - ideal.v) + other.e);
                }
        return {ideal.v, e};
    } else {
        V3<O> f;
        long c[3];
        for (int k = 0; k < 3; ++k) {
            const auto i = std::floor(p[k]);
            c[k] = static_cast<long>(i);
            f[k] = o.sub(p[k], i);
        }
        return noise_in_cell(o, l, c[0], c[1], c[2], f);
    }
}

// sum_k noise(2^k p) / 2^k (or of |noise|), as procedural.frag's fbm loop computes it.
template <class O>
typename O::T octaves_sum(const O &o, const PerlinLattice &l, V3<O> p, int octaves, bool absolute) {
    typename O::T sum = o.k(0), amplitude = o.k(1);
    for (int k = 0; k < octaves; ++k) {
        const auto n = noise(o, l, p);
        sum = o.add(sum, o.mul(absolute ? o.abs(n) : n, amplitude));
        for (auto &c : p)
            c = o.mul(c, o.k(2));
        amplitude = o.mul(amplitude, o.k(0.5));
    }
    return sum;
}

template <class O>
typename O::T pattern_value(const O &o, const ProceduralParams &pp, typename O::T s,
                            typename O::T t) {
    const V3<O> p = {o.mul(s, o.k(pp.scale)), o.mul(t, o.k(pp.scale)), o.k(pp.z)};
    const auto &l = pp.lattice;
    switch (pp.pattern) {
    case ProceduralPattern::marble: {
        const auto arg =
            o.add(o.mul(p[0], o.k(5)), o.mul(o.k(4), octaves_sum(o, l, p, pp.octaves, true)));
        return o.add(o.k(0.5), o.mul(o.k(0.5), o.sin(arg)));
    }
    case ProceduralPattern::wood: {
        const auto ds = o.sub(s, o.k(0.5)), dt = o.sub(t, o.k(0.5));
        typename O::T length;
        if constexpr (std::is_same_v<O, BoundedOps>)
            length = sqrt_of(
                dot(std::array<Bounded, 2>{ds, dt}, std::array<Bounded, 2>{ds, dt}, o.d), o.d);
        else
            length = o.sqrt(o.add(o.mul(ds, ds), o.mul(dt, dt)));
        const auto r = o.add(o.mul(o.k(10), length), octaves_sum(o, l, p, pp.octaves, false));
        return o.fract(r);
    }
    case ProceduralPattern::clouds:
    default:
        return o.clamp01(o.add(o.k(0.5), octaves_sum(o, l, p, pp.octaves, false)));
    }
}

} // namespace

double perlin_noise(const PerlinLattice &lattice, double x, double y, double z) {
    return noise(ExactOps{}, lattice, {x, y, z});
}
Bounded perlin_noise(const PerlinLattice &lattice, Bounded x, Bounded y, Bounded z, double delta) {
    return noise(BoundedOps{delta}, lattice, {x, y, z});
}
float perlin_noise_float(const PerlinLattice &lattice, float x, float y, float z) {
    return noise(FloatOps{}, lattice, {x, y, z});
}

double procedural_value(const ProceduralParams &p, double s, double t) {
    return pattern_value(ExactOps{}, p, s, t);
}
Bounded procedural_value(const ProceduralParams &p, Bounded s, Bounded t, double delta) {
    return pattern_value(BoundedOps{delta}, p, s, t);
}
float procedural_value_float(const ProceduralParams &p, float s, float t) {
    return pattern_value(FloatOps{}, p, s, t);
}

ProceduralColor procedural_color(const ProceduralParams &p, double s, double t, double st_error,
                                 double delta) {
    const BoundedOps o{delta};
    const Bounded v = procedural_value(p, Bounded{s, st_error}, Bounded{t, st_error}, delta);
    ProceduralColor c;
    for (int k = 0; k < 3; ++k) {
        // mix(from, to, v), the colours as the shader's float literals
        const Bounded m = mix(o, o.k(p.colors[0][static_cast<size_t>(k)]),
                              o.k(p.colors[1][static_cast<size_t>(k)]), v);
        const double exact_v = p.colors[0][static_cast<size_t>(k)] * (1 - v.v) +
                               p.colors[1][static_cast<size_t>(k)] * v.v;
        c.rgb[static_cast<size_t>(k)] = exact_v * 255;
        c.error[static_cast<size_t>(k)] = (m.e + std::abs(m.v - exact_v)) * 255;
    }
    return c;
}

} // namespace gt::ref
