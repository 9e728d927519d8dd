#include "sampling.hpp"

#include "gl_tokens.hpp"
#include "precision.hpp"
#include "wrap.hpp"

#include <cmath>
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
template <class F> auto with_dims(int dims, F f) {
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
                                 glm::dvec3 str, glm::dvec3 coord_error);

// Whether the filter may read the border colour on some axis (GL 2.1 section 3.8.8).
bool reads_border(const Sampler &smp, int dims, bool linear) {
    for (int a = 0; a < dims; ++a) {
        const int wrap = wrap_of(smp, a);
        if (wrap == GL_CLAMP_TO_BORDER || (wrap == GL_CLAMP && linear)) return true;
    }
    return false;
}
} // namespace

ColorRange filter_level_range(const Level &level, const Sampler &smp, int dims, int filter,
                              glm::dvec3 str, glm::dvec3 coord_error) {
    if (!reads_border(smp, dims, filter == GL_LINEAR))
        return filter_level_range_at(level, smp, dims, filter, str, coord_error);
    // GL_TEXTURE_BORDER_COLOR is a float colour (precision.hpp, float_color_latitude). Every
    // filter weighs the border non-negatively, per channel: its extremes over the border's
    // interval lie at the ends.
    Sampler lo = smp, hi = smp;
    for (int k = 0; k < 4; ++k) {
        lo.border[k] -= float_color_latitude(smp.border[k]);
        hi.border[k] += float_color_latitude(smp.border[k]);
    }
    ColorRange r = filter_level_range_at(level, lo, dims, filter, str, coord_error);
    include(r, filter_level_range_at(level, hi, dims, filter, str, coord_error));
    return r;
}

namespace {
template <int dims>
ColorRange filter_level_range_d(const Level &level, const Sampler &smp, int filter, glm::dvec3 str,
                                glm::dvec3 coord_error) {
    const bool linear = filter == GL_LINEAR;
    const glm::dvec3 u = texel_space<dims>(level, smp, str) - (linear ? 0.5 : 0.0);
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

ColorRange filter_level_range_at(const Level &level, const Sampler &smp, int dims, int filter,
                                 glm::dvec3 str, glm::dvec3 coord_error) {
    return with_dims(dims, [&](auto d) {
        return filter_level_range_d<d()>(level, smp, filter, str, coord_error);
    });
}
} // namespace

double filter_arithmetic(int filter) {
    return filter == GL_LINEAR ? kLinearArithmetic : kNearestArithmetic;
}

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
