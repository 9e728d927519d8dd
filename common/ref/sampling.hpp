// Texel fetch and the two filters of one mipmap level, NEAREST and LINEAR, in 1, 2 or 3
// dimensions (GL 2.1 sections 3.8.8 and 3.8.9: "quadlinear" for 3D is LINEAR here, then a lerp
// between two levels in filter.hpp), and the interval of results over sub-texel precision.
#pragma once

#include "gl_tokens.hpp"
#include "precision.hpp"
#include "texture.hpp"
#include "wrap.hpp"

#include <glm/glm.hpp>

namespace gt::ref {

// Colors in 8-bit units (0..255) as doubles, so the ideal result carries no rounding.
using Color = glm::dvec4;

// The sampling state of a texture object and its unit (GL 2.1 table 6.20 and 6.19).
struct Sampler {
    int wrap_s = 0x2901; // GL_REPEAT
    int wrap_t = 0x2901;
    int wrap_r = 0x2901;
    int min_filter = 0x2702;  // GL_NEAREST_MIPMAP_LINEAR, GL's default
    int mag_filter = 0x2601;  // GL_LINEAR
    Color border{0.0};        // GL_TEXTURE_BORDER_COLOR scaled to 0..255
    double lod_bias = 0;      // GL_TEXTURE_LOD_BIAS of the texture object plus that of the unit
    double max_lod_bias = 16; // GL_MAX_TEXTURE_LOD_BIAS (16 on llvmpipe and softpipe)
    double min_lod = -1000, max_lod = 1000;
    int base_level = 0, max_level = 1000;
    double max_anisotropy = 1; // GL_TEXTURE_MAX_ANISOTROPY_EXT

    bool operator==(const Sampler &o) const {
        return wrap_s == o.wrap_s && wrap_t == o.wrap_t && wrap_r == o.wrap_r &&
               min_filter == o.min_filter && mag_filter == o.mag_filter && border == o.border &&
               lod_bias == o.lod_bias && max_lod_bias == o.max_lod_bias && min_lod == o.min_lod &&
               max_lod == o.max_lod && base_level == o.base_level && max_level == o.max_level &&
               max_anisotropy == o.max_anisotropy;
    }
};

struct ColorRange {
    Color lo, hi;
};

// r grown to hold c (or add); r widened by slack on both sides.
inline void include(ColorRange &r, const Color &c) {
    r.lo = glm::min(r.lo, c);
    r.hi = glm::max(r.hi, c);
}
inline void include(ColorRange &r, const ColorRange &add) {
    r.lo = glm::min(r.lo, add.lo);
    r.hi = glm::max(r.hi, add.hi);
}
inline ColorRange widened(ColorRange r, double slack) {
    r.lo -= slack;
    r.hi += slack;
    return r;
}

// Texel (i, j, k) after wrapping, or the border color. Only the first dims indices count.
// Inline: every texel the bounds and the EWA ideal read comes through here, and a call with a
// constant dims (2 for the anisotropic paths) unrolls to two wraps and one load.
inline Color fetch(const Level &level, const Sampler &smp, int dims, glm::ivec3 ijk, bool linear) {
    const int wraps[3] = {smp.wrap_s, smp.wrap_t, smp.wrap_r};
    const int sizes[3] = {level.width, level.height, level.depth};
    glm::ivec3 w(0);
    for (int a = 0; a < dims; ++a) {
        w[a] = wrap_index(wraps[a], ijk[a], sizes[a], linear);
        if (w[a] == kBorderTexel) return smp.border;
    }
    return Color(level.at(w.x, w.y, w.z));
}

// NEAREST: texel floor(u), floor(v), floor(w) with (u, v, w) = (s, t, r) times the level size.
Color filter_nearest(const Level &level, const Sampler &smp, int dims, glm::dvec3 str);
// LINEAR: the slide's bilinear formula on the 2^dims texels around (u, v, w) - 1/2.
Color filter_linear(const Level &level, const Sampler &smp, int dims, glm::dvec3 str);
Color filter_level(const Level &level, const Sampler &smp, int dims, int filter, glm::dvec3 str);

// Exact min and max per channel of the filter over every coordinate within kSubTexel of
// str in texel space, plus coord_error (in s, t, r units: how far the interpolated coordinate
// itself may be off). No arithmetic slack: callers add what their path rounds (precision.hpp).
ColorRange filter_level_range(const Level &level, const Sampler &smp, int dims, int filter,
                              glm::dvec3 str, glm::dvec3 coord_error = glm::dvec3(0.0));
// The same range by the plain candidate search over every grid point of the box, without the
// one-cell shortcut filter_level_range takes where the box holds no texel edge: the oracle that
// ref_sampling_tests compares the shortcut with, bit for bit.
ColorRange filter_level_range_by_search(const Level &level, const Sampler &smp, int dims,
                                        int filter, glm::dvec3 str,
                                        glm::dvec3 coord_error = glm::dvec3(0.0));

// The arithmetic slack of one level's filter, 8-bit units (precision.hpp); inline, since the
// fused 2D bounds (filter.cpp) take it per level.
inline double filter_arithmetic(int filter) {
    return filter == GL_LINEAR ? kLinearArithmetic : kNearestArithmetic;
}

// 2D conveniences on one level.
Color sample_nearest(const Level &tex, const Sampler &smp, double s, double t);
Color sample_linear(const Level &tex, const Sampler &smp, double s, double t);
Color sample(const Level &tex, const Sampler &smp, int filter, double s, double t);
// filter_level_range widened by the filter's arithmetic and framebuffer rounding.
ColorRange sample_range(const Level &tex, const Sampler &smp, int filter, double s, double t);

// GL 2.1's switch point c: the mag filter applies when lambda <= c, where c = 0.5 if mag is
// LINEAR and min is NEAREST_MIPMAP_NEAREST or NEAREST_MIPMAP_LINEAR, else 0.
double magnification_switch(const Sampler &smp);

} // namespace gt::ref
