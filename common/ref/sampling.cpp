#include "sampling.hpp"

#include "gl_tokens.hpp"
#include "precision.hpp"
#include "wrap.hpp"

#include <cmath>

namespace gt::ref {

namespace {
int size_of(const Level &level, int axis) {
    return axis == 0 ? level.width : axis == 1 ? level.height : level.depth;
}
int wrap_of(const Sampler &smp, int axis) {
    return axis == 0 ? smp.wrap_s : axis == 1 ? smp.wrap_t : smp.wrap_r;
}
} // namespace

Color fetch(const Level &level, const Sampler &smp, int dims, glm::ivec3 ijk, bool linear) {
    glm::ivec3 w(0);
    for (int a = 0; a < dims; ++a) {
        w[a] = wrap_index(wrap_of(smp, a), ijk[a], size_of(level, a), linear);
        if (w[a] == kBorderTexel) return smp.border;
    }
    return Color(level.at(w.x, w.y, w.z));
}

// Texel-space position: (s, t, r) after GL_CLAMP's coordinate clamp, times the level size.
static glm::dvec3 texel_space(const Level &level, const Sampler &smp, int dims, glm::dvec3 str) {
    glm::dvec3 u(0);
    for (int a = 0; a < dims; ++a)
        u[a] = wrap_coordinate(wrap_of(smp, a), str[a]) * size_of(level, a);
    return u;
}

static Color nearest_texel_space(const Level &level, const Sampler &smp, int dims, glm::dvec3 u) {
    return fetch(level, smp, dims, {floor_to_int(u.x), floor_to_int(u.y), floor_to_int(u.z)},
                 false);
}

// Linear in texel space at p = (u, v, w) - 1/2, the slide's (p_u, p_v): the weights of the
// 2^dims corners are products of (1 - frac) and frac per axis.
static Color linear_texel_space(const Level &level, const Sampler &smp, int dims, glm::dvec3 p) {
    const glm::ivec3 i0(floor_to_int(p.x), floor_to_int(p.y), floor_to_int(p.z));
    const glm::dvec3 f = p - glm::dvec3(i0);
    Color sum(0.0);
    for (int corner = 0; corner < (1 << dims); ++corner) {
        double weight = 1;
        glm::ivec3 ijk = i0;
        for (int a = 0; a < dims; ++a) {
            const int bit = (corner >> a) & 1;
            ijk[a] += bit;
            weight *= bit ? f[a] : 1 - f[a];
        }
        sum += weight * fetch(level, smp, dims, ijk, true);
    }
    return sum;
}

Color filter_nearest(const Level &level, const Sampler &smp, int dims, glm::dvec3 str) {
    return nearest_texel_space(level, smp, dims, texel_space(level, smp, dims, str));
}

Color filter_linear(const Level &level, const Sampler &smp, int dims, glm::dvec3 str) {
    return linear_texel_space(level, smp, dims, texel_space(level, smp, dims, str) - 0.5);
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

Candidates candidates(double x, double d) {
    Candidates c;
    c.x[c.n++] = x - d;
    for (double k = std::ceil(x - d); k <= x + d; k += 1.0) {
        if (c.n == Candidates::kMax - 1) {
            c.too_many = true;
            break;
        }
        c.x[c.n++] = k;
    }
    c.x[c.n++] = x + d;
    return c;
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
ColorRange filter_level_range_at(const Level &level, const Sampler &smp, int dims, int filter,
                                 glm::dvec3 str, glm::dvec3 coord_error) {
    const bool linear = filter == GL_LINEAR;
    const glm::dvec3 u = texel_space(level, smp, dims, str) - (linear ? 0.5 : 0.0);
    Candidates axis[3];
    for (int a = 0; a < 3; ++a) {
        if (a < dims) {
            axis[a] = candidates(u[a], kSubTexel + coord_error[a] * size_of(level, a));
            if (axis[a].too_many) return hull_of_level(level, smp);
        } else {
            axis[a].x[0] = 0;
            axis[a].n = 1;
        }
    }
    ColorRange r{Color(1e300), Color(-1e300)};
    for (int a = 0; a < axis[0].n; ++a) {
        for (int b = 0; b < axis[1].n; ++b) {
            for (int c = 0; c < axis[2].n; ++c) {
                const glm::dvec3 p(axis[0].x[a], axis[1].x[b], axis[2].x[c]);
                const Color v = linear ? linear_texel_space(level, smp, dims, p)
                                       : nearest_texel_space(level, smp, dims, p);
                r.lo = glm::min(r.lo, v);
                r.hi = glm::max(r.hi, v);
            }
        }
    }
    return r;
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
