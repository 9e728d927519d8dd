// Anisotropic filtering: the EWA ideal and the footprint-hull criterion (anisotropic.hpp;
// EXT_texture_filter_anisotropic, GL 4.6 compatibility section 8.14.1).
#include "anisotropic.hpp"

#include "filter.hpp"
#include "gl_tokens.hpp"
#include "precision.hpp"
#include "wrap.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <stdexcept>
#include <utility>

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
double max_u_in_slab(const Ellipse &e, double dv_lo, double dv_hi) {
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

double anisotropic_lambda(const TexelDerivatives &d, const Sampler &smp) {
    const Footprint f = footprint(d);
    return lambda_from_rho(f.p_max / anisotropic_samples(f, smp.max_anisotropy), smp);
}

glm::dmat2 level_jacobian(const TexelDerivatives &d, const Level &base, const Level &level) {
    const double su = static_cast<double>(level.width) / base.width;
    const double sv = static_cast<double>(level.height) / base.height;
    // glm is column-major: J[column][row]; column 0 = d/dx, column 1 = d/dy.
    return glm::dmat2(d.dx.x * su, d.dx.y * sv, d.dy.x * su, d.dy.y * sv);
}

Color ewa_level(const Level &level, const Sampler &smp, glm::dvec2 p, const glm::dmat2 &J) {
    // M = J J^T + I: the footprint blurred by Heckbert's unit reconstruction filter.
    const Ellipse e = ellipse_of(J, 1.0, 1.0);
    const double extent_v = std::sqrt(e.m11);
    Color sum(0.0);
    double weights = 0;
    for (int j = first_index(p.y - extent_v); j <= last_index(p.y + extent_v); ++j) {
        const double dv = j + 0.5 - p.y;
        double du_lo, du_hi;
        chord(e, dv, du_lo, du_hi);
        for (int i = first_index(p.x + du_lo); i <= last_index(p.x + du_hi); ++i) {
            const double du = i + 0.5 - p.x;
            const double r2 = (e.m11 * du * du - 2 * e.m01 * du * dv + e.m00 * dv * dv) / e.det;
            if (r2 > 1) continue;
            const double w = std::exp(-2 * r2); // Heckbert's Gaussian, alpha = 2
            sum += w * fetch(level, smp, 2, {i, j, 0}, false);
            weights += w;
        }
    }
    // The texel nearest to p is within 1/sqrt(2) texel and M >= I, so r^2 <= 1/2 there:
    // weights > 0 always.
    return sum / weights;
}

Color sample_anisotropic(const Texture &tex, const Sampler &sampler, glm::dvec3 str,
                         const TexelDerivatives &d) {
    require_2d(tex);
    if (sampler.max_anisotropy <= 1)
        return sample_lod(tex, sampler, 0, str, lambda_from_rho(rho_exact(d), sampler));
    const Sampler smp = with_texel_border(tex, sampler);
    const LevelChoice c = choose_levels(tex, smp, anisotropic_lambda(d, smp));
    const Level &base = tex.level(smp.base_level);
    // GL_CLAMP clamps the coordinate before it becomes a texel position (GL 2.1 3.8.8).
    const glm::dvec2 st(wrap_coordinate(smp.wrap_s, str.x), wrap_coordinate(smp.wrap_t, str.y));
    auto on_level = [&](int l) {
        const Level &level = tex.level(l);
        return ewa_level(level, smp, texel_position(level, st), level_jacobian(d, base, level));
    };
    const Color a = on_level(c.level_a);
    if (c.weight_b == 0) return a;
    return (1 - c.weight_b) * a + c.weight_b * on_level(c.level_b);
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
        for (int m = 0; m < n; ++m) {
            for (int i = std::max(spans[m].first, next); i <= spans[m].second; ++i) {
                const Color c = fetch(level, smp, 2, {i, j, 0}, false);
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
