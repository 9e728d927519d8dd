#include "sampling.hpp"

#include "cpu.hpp"
#include "gl_tokens.hpp"
#include "one_cell_avx2.hpp"
#include "precision.hpp"
#include "wrap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace gt::ref {

namespace {
int size_of(const Level &level, int axis) {
    return axis == 0 ? level.width : axis == 1 ? level.height : level.depth;
}
int wrap_of(const Sampler &smp, int axis) {
    return axis == 0 ? smp.wrap_s : axis == 1 ? smp.wrap_t : smp.wrap_r;
}
// f(std::integral_constant<int, dims>): the texel-space helpers below are templates on dims, so
// their loops over axes and corners unroll (the same operations in the same order as a loop).
// f by reference: a closure passed by value is stored in 8-byte halves and copied in 16-byte
// loads, a store-forwarding stall on every call (a third of the bounds' time per level).
template <class F> auto with_dims(int dims, const F &f) {
    switch (dims) {
    case 1:
        return f(std::integral_constant<int, 1>());
    case 2:
        return f(std::integral_constant<int, 2>());
    default:
        return f(std::integral_constant<int, 3>());
    }
}
} // namespace

// Texel-space position: (s, t, r) after GL_CLAMP's coordinate clamp, times the level size.
template <int dims>
static glm::dvec3 texel_space(const Level &level, const Sampler &smp, glm::dvec3 str) {
    glm::dvec3 u(0);
    for (int a = 0; a < dims; ++a)
        u[a] = wrap_coordinate(wrap_of(smp, a), str[a]) * size_of(level, a);
    return u;
}

template <int dims>
static Color nearest_texel_space(const Level &level, const Sampler &smp, glm::dvec3 u) {
    return fetch(level, smp, dims, {floor_to_int(u.x), floor_to_int(u.y), floor_to_int(u.z)},
                 false);
}

// Linear in texel space at p = (u, v, w) - 1/2, the slide's (p_u, p_v): the weights of the
// 2^dims corners are products of (1 - frac) and frac per axis.
// In two steps: the corners' texels of cell i0 (which the bounds reuse while their candidate
// points stay in one cell), then their weighted sum at p.
template <int dims> struct LinearCell {
    glm::ivec3 i0{0};
    Color corner[1 << dims];
};

template <int dims>
static void fetch_cell(const Level &level, const Sampler &smp, glm::ivec3 i0,
                       LinearCell<dims> &cell) {
    cell.i0 = i0;
    for (int corner = 0; corner < (1 << dims); ++corner) {
        glm::ivec3 ijk = i0;
        for (int a = 0; a < dims; ++a)
            ijk[a] += (corner >> a) & 1;
        cell.corner[corner] = fetch(level, smp, dims, ijk, true);
    }
}

template <int dims> static Color weigh_cell(const LinearCell<dims> &cell, glm::dvec3 p) {
    const glm::dvec3 f = p - glm::dvec3(cell.i0);
    Color sum(0.0);
    for (int corner = 0; corner < (1 << dims); ++corner) {
        double weight = 1;
        for (int a = 0; a < dims; ++a) {
            const int bit = (corner >> a) & 1;
            weight *= bit ? f[a] : 1 - f[a];
        }
        sum += weight * cell.corner[corner];
    }
    return sum;
}

template <int dims> static glm::ivec3 cell_of(glm::dvec3 p) {
    return {floor_to_int(p.x), floor_to_int(p.y), floor_to_int(p.z)};
}

template <int dims>
static Color linear_texel_space(const Level &level, const Sampler &smp, glm::dvec3 p) {
    LinearCell<dims> cell;
    fetch_cell<dims>(level, smp, cell_of<dims>(p), cell);
    return weigh_cell<dims>(cell, p);
}

Color filter_nearest(const Level &level, const Sampler &smp, int dims, glm::dvec3 str) {
    return with_dims(dims, [&](auto d) {
        return nearest_texel_space<d()>(level, smp, texel_space<d()>(level, smp, str));
    });
}

Color filter_linear(const Level &level, const Sampler &smp, int dims, glm::dvec3 str) {
    return with_dims(dims, [&](auto d) {
        return linear_texel_space<d()>(level, smp, texel_space<d()>(level, smp, str) - 0.5);
    });
}

Color filter_level(const Level &level, const Sampler &smp, int dims, int filter, glm::dvec3 str) {
    return filter == GL_LINEAR ? filter_linear(level, smp, dims, str)
                               : filter_nearest(level, smp, dims, str);
}

namespace {
// Texel-space positions that bound [x - d, x + d]: its ends, plus for LINEAR the integers
// inside, where the cell (and so the multilinear patch) changes. On each patch the filter is
// multilinear (or constant), so its extremes over a box lie on these grid points.
// NEAREST changes texel at the integers inside, LINEAR changes cell there: both filters take
// their extremes over the interval at its ends and those integers. Beyond kMax of them the
// caller falls back to the hull of every texel and the border.
struct Candidates {
    static constexpr int kMax = 34;
    double x[kMax];
    int n = 0;
    bool too_many = false;
};

// Filled in place: a returned copy (34 doubles per axis) cost more than the search.
void candidates(double x, double d, Candidates &c) {
    c.n = 0;
    c.too_many = false;
    c.x[c.n++] = x - d;
    for (double k = std::ceil(x - d); k <= x + d; k += 1.0) {
        if (c.n == Candidates::kMax - 1) {
            c.too_many = true;
            break;
        }
        c.x[c.n++] = k;
    }
    c.x[c.n++] = x + d;
}

ColorRange hull_of_level(const Level &level, const Sampler &smp) {
    ColorRange r{smp.border, smp.border};
    for (const Texel &t : level.texels) {
        r.lo = glm::min(r.lo, Color(t));
        r.hi = glm::max(r.hi, Color(t));
    }
    return r;
}
} // namespace

namespace {
ColorRange filter_level_range_at(const Level &level, const Sampler &smp, int dims, int filter,
                                 glm::dvec3 str, glm::dvec3 coord_error, bool search_only);

// Whether the filter may read the border colour on some axis (GL 2.1 section 3.8.8).
bool reads_border(const Sampler &smp, int dims, bool linear) {
    for (int a = 0; a < dims; ++a) {
        const int wrap = wrap_of(smp, a);
        if (wrap == GL_CLAMP_TO_BORDER || (wrap == GL_CLAMP && linear)) return true;
    }
    return false;
}
} // namespace

namespace {
ColorRange level_range_with_border(const Level &level, const Sampler &smp, int dims, int filter,
                                   glm::dvec3 str, glm::dvec3 coord_error, bool search_only) {
    if (!reads_border(smp, dims, filter == GL_LINEAR))
        return filter_level_range_at(level, smp, dims, filter, str, coord_error, search_only);
    // GL_TEXTURE_BORDER_COLOR is a float colour (precision.hpp, float_color_latitude). Every
    // filter weighs the border non-negatively, per channel: its extremes over the border's
    // interval lie at the ends.
    Sampler lo = smp, hi = smp;
    for (int k = 0; k < 4; ++k) {
        lo.border[k] -= float_color_latitude(smp.border[k]);
        hi.border[k] += float_color_latitude(smp.border[k]);
    }
    ColorRange r = filter_level_range_at(level, lo, dims, filter, str, coord_error, search_only);
    include(r, filter_level_range_at(level, hi, dims, filter, str, coord_error, search_only));
    return r;
}
} // namespace

ColorRange filter_level_range(const Level &level, const Sampler &smp, int dims, int filter,
                              glm::dvec3 str, glm::dvec3 coord_error) {
    return level_range_with_border(level, smp, dims, filter, str, coord_error, false);
}

ColorRange filter_level_range_by_search(const Level &level, const Sampler &smp, int dims,
                                        int filter, glm::dvec3 str, glm::dvec3 coord_error) {
    return level_range_with_border(level, smp, dims, filter, str, coord_error, true);
}

namespace {
// The candidate search over every grid point of the box (the oracle: tests compare the
// one-cell shortcut below with it).
template <int dims>
ColorRange filter_level_range_search(const Level &level, const Sampler &smp, bool linear,
                                     glm::dvec3 u, glm::dvec3 coord_error) {
    Candidates axis[3];
    for (int a = 0; a < 3; ++a) {
        if (a < dims) {
            candidates(u[a], kSubTexel + coord_error[a] * size_of(level, a), axis[a]);
            if (axis[a].too_many) return hull_of_level(level, smp);
        } else {
            axis[a].x[0] = 0;
            axis[a].n = 1;
        }
    }
    ColorRange r{Color(1e300), Color(-1e300)};
    LinearCell<dims> cell; // the candidate points mostly share one cell: its texels read once
    bool have_cell = false;
    for (int a = 0; a < axis[0].n; ++a) {
        for (int b = 0; b < axis[1].n; ++b) {
            for (int c = 0; c < axis[2].n; ++c) {
                const glm::dvec3 p(axis[0].x[a], axis[1].x[b], axis[2].x[c]);
                Color v;
                if (linear) {
                    const glm::ivec3 i0 = cell_of<dims>(p);
                    if (!have_cell || i0 != cell.i0) fetch_cell<dims>(level, smp, i0, cell);
                    have_cell = true;
                    v = weigh_cell<dims>(cell, p);
                } else {
                    v = nearest_texel_space<dims>(level, smp, p);
                }
                r.lo = glm::min(r.lo, v);
                r.hi = glm::max(r.hi, v);
            }
        }
    }
    return r;
}

// The one-cell shortcut, LINEAR in 2D: the box [lo, hi] lies inside cell i0 on both axes, so
// the search's candidates are its 4 corners (no integer inside on either axis), all read from
// the same 4 texels. Each corner's value is weigh_cell's sum with the same operations in the
// same order: weight (1 * w_x) * w_y = w_x * w_y (1 * w is exact), then ((((0 + W0 c0) + W1 c1)
// + W2 c2) + W3 c3) per channel; min and max do not depend on the order of the corners (no NaN
// reaches here, and no sum is -0: the weights and texels are >= +0). So the range is the
// search's, bit for bit.
struct Corners2 {
    double w[4][4]; // w[corner of the cell][corner of the box]
};
void corner_weights(const double lo[2], const double hi[2], glm::ivec3 i0, Corners2 &k) {
    double wx[2][2], wy[2][2]; // [box side][0: 1 - f, 1: f]
    detail::side_weights(lo, hi, i0, wx, wy);
    for (int corner = 0; corner < 4; ++corner)
        for (int box = 0; box < 4; ++box)
            k.w[corner][box] = wx[box & 1][corner & 1] * wy[box >> 1][corner >> 1];
}

ColorRange one_cell_linear_2d_scalar(const LinearCell<2> &cell, const Corners2 &k) {
    ColorRange r;
    for (int ch = 0; ch < 4; ++ch) {
        double lo = 1e300, hi = -1e300;
        for (int box = 0; box < 4; ++box) {
            double sum = 0.0;
            for (int corner = 0; corner < 4; ++corner)
                sum += k.w[corner][box] * cell.corner[corner][ch];
            lo = std::min(lo, sum);
            hi = std::max(hi, sum);
        }
        r.lo[ch] = lo;
        r.hi[ch] = hi;
    }
    return r;
}

#if GT_REF_AVX2_KERNELS
// The same cell, weights and sums with the four channels in one register (one_cell_avx2.hpp).
__attribute__((target("avx2"))) ColorRange
one_cell_linear_2d_avx2(const Level &level, const Sampler &smp, glm::ivec3 i0, const double lo[2],
                        const double hi[2]) {
    __m256d least, most;
    detail::one_cell_linear_2d(level, smp, i0, lo, hi, least, most);
    ColorRange r;
    detail::store_range(r, least, most);
    return r;
}
#endif

template <int dims>
ColorRange filter_level_range_d(const Level &level, const Sampler &smp, int filter, glm::dvec3 str,
                                glm::dvec3 coord_error, bool search_only) {
    const bool linear = filter == GL_LINEAR;
    const glm::dvec3 u = texel_space<dims>(level, smp, str) - (linear ? 0.5 : 0.0);
    if (search_only) return filter_level_range_search<dims>(level, smp, linear, u, coord_error);
    // The search's end points, the same expressions as candidates(). Where no integer lies in
    // [lo, hi] on any axis (ceil(lo) > hi; false for NaN and infinities), the candidates are the
    // box's corners alone, all in one cell of the grid: NEAREST reads one texel at all of them,
    // LINEAR one cell. That is the common case (the box is 2^-7 texel wide plus the
    // coordinate error), and the shortcut gives the search's range bit for bit.
    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    bool one_cell = true;
    for (int a = 0; a < dims; ++a) {
        const double d = kSubTexel + coord_error[a] * size_of(level, a);
        lo[a] = u[a] - d;
        hi[a] = u[a] + d;
        one_cell = one_cell && std::ceil(lo[a]) > hi[a];
    }
    if (!one_cell) return filter_level_range_search<dims>(level, smp, linear, u, coord_error);
    const glm::dvec3 p(lo[0], lo[1], lo[2]);
    if (!linear) {
        const Color v = nearest_texel_space<dims>(level, smp, p);
        return {v, v};
    }
    if constexpr (dims == 2) {
#if GT_REF_AVX2_KERNELS
        if (cpu_has_avx2()) return one_cell_linear_2d_avx2(level, smp, cell_of<2>(p), lo, hi);
#endif
    }
    LinearCell<dims> cell;
    fetch_cell<dims>(level, smp, cell_of<dims>(p), cell);
    if constexpr (dims == 2) {
        Corners2 k;
        corner_weights(lo, hi, cell.i0, k);
        return one_cell_linear_2d_scalar(cell, k);
    }
    ColorRange r{Color(1e300), Color(-1e300)};
    for (int box = 0; box < (1 << dims); ++box) {
        glm::dvec3 q(0.0);
        for (int a = 0; a < dims; ++a)
            q[a] = (box >> a) & 1 ? hi[a] : lo[a];
        const Color v = weigh_cell<dims>(cell, q);
        r.lo = glm::min(r.lo, v);
        r.hi = glm::max(r.hi, v);
    }
    return r;
}

ColorRange filter_level_range_at(const Level &level, const Sampler &smp, int dims, int filter,
                                 glm::dvec3 str, glm::dvec3 coord_error, bool search_only) {
    return with_dims(dims, [&](auto d) {
        return filter_level_range_d<d()>(level, smp, filter, str, coord_error, search_only);
    });
}
} // namespace

Color sample_nearest(const Level &tex, const Sampler &smp, double s, double t) {
    return filter_nearest(tex, smp, 2, {s, t, 0});
}

Color sample_linear(const Level &tex, const Sampler &smp, double s, double t) {
    return filter_linear(tex, smp, 2, {s, t, 0});
}

Color sample(const Level &tex, const Sampler &smp, int filter, double s, double t) {
    return filter_level(tex, smp, 2, filter, {s, t, 0});
}

ColorRange sample_range(const Level &tex, const Sampler &smp, int filter, double s, double t) {
    return widened(filter_level_range(tex, smp, 2, filter, {s, t, 0}),
                   kFramebufferRounding + filter_arithmetic(filter));
}

double magnification_switch(const Sampler &smp) {
    const bool nearest_mip =
        smp.min_filter == GL_NEAREST_MIPMAP_NEAREST || smp.min_filter == GL_NEAREST_MIPMAP_LINEAR;
    return (smp.mag_filter == GL_LINEAR && nearest_mip) ? 0.5 : 0.0;
}

} // namespace gt::ref
