// llvmpipe's texture sampling arithmetic, step by step as gallivm builds it (Mesa 22.3.6); each
// function names the code it follows. Every float operation rounds once, as llvmpipe's do: the
// steps llvmpipe fuses (lp_build_fmuladd) go through llvmpipe_arithmetic.hpp's fmuladd, and the
// others must not be contracted (the project builds with -ffp-contract=off).
#include "llvmpipe_profile.hpp"

#include "filter.hpp"
#include "gl_tokens.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace gt::ref::llvmpipe {

// ---- primitives -----------------------------------------------------------------------------

namespace {
std::uint32_t float_bits(float x) {
    std::uint32_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
}
float bits_float(std::uint32_t b) {
    float x;
    std::memcpy(&x, &b, sizeof x);
    return x;
}
// lp_build_extract_exponent(x, 0): the biased exponent field minus 127.
int exponent_of(float x) {
    return static_cast<int>((float_bits(x) >> 23) & 255) - 127;
}
// lp_build_extract_mantissa: the mantissa with the exponent of 1.0, in [1, 2).
float mantissa_of(float x) {
    return bits_float((float_bits(x) & 0x007fffffu) | 0x3f800000u);
}
} // namespace

float fast_log2(float x) {
    // lp_build_fast_log2: ipart = exponent - 1 (extract_exponent with bias -1), + mantissa.
    return static_cast<float>(exponent_of(x) - 1) + mantissa_of(x);
}

float quad_rho_squared(const glm::vec2 st[3], glm::vec2 base_size) {
    // lp_build_packed_ddx_ddy_twocoord: (TR - TL, BL - TL); lp_build_rho, no_rho_approx: scale
    // by the size, square, add s and t, max of x and y.
    const float dsdx = (st[1].x - st[0].x) * base_size.x, dsdy = (st[2].x - st[0].x) * base_size.x;
    const float dtdx = (st[1].y - st[0].y) * base_size.y, dtdy = (st[2].y - st[0].y) * base_size.y;
    const float rho_x = dsdx * dsdx + dtdx * dtdx;
    const float rho_y = dsdy * dsdy + dtdy * dtdy;
    return std::max(rho_x, rho_y);
}

// ---- sampler state as llvmpipe sees it ------------------------------------------------------

namespace {

enum class MipFilter { none, nearest, linear };

struct DerivedState {
    int min_image, mag_image; // GL_NEAREST or GL_LINEAR
    MipFilter mip;
    float bias = 0;
    bool apply_bias = false, apply_min_lod = false, apply_max_lod = false, lod_equal = false;
    float min_lod = 0, max_lod = 0;
    int first = 0, last = 0;
    bool aos = false;
    Ablation ablation = Ablation::none;
};

bool is_nearest_image(int min_filter) {
    return min_filter == GL_NEAREST || min_filter == GL_NEAREST_MIPMAP_NEAREST ||
           min_filter == GL_NEAREST_MIPMAP_LINEAR;
}
MipFilter mip_filter_of(int min_filter) {
    if (min_filter == GL_NEAREST_MIPMAP_NEAREST || min_filter == GL_LINEAR_MIPMAP_NEAREST)
        return MipFilter::nearest;
    if (min_filter == GL_NEAREST_MIPMAP_LINEAR || min_filter == GL_LINEAR_MIPMAP_LINEAR)
        return MipFilter::linear;
    return MipFilter::none;
}
bool simple_wrap(int mode) {
    return mode == GL_REPEAT || mode == GL_CLAMP_TO_EDGE; // lp_is_simple_wrap_mode
}

DerivedState derive(const Texture &tex, const Sampler &smp, Ablation ablation) {
    DerivedState d;
    d.ablation = ablation;
    d.min_image = is_nearest_image(smp.min_filter) ? GL_NEAREST : GL_LINEAR;
    d.mag_image = smp.mag_filter;
    d.mip = mip_filter_of(smp.min_filter);
    d.first = smp.base_level;
    d.last = d.mip == MipFilter::none ? d.first : last_mip_level(tex, smp);
    // Mesa's sampler state: util_quantize_lod_bias (clamp to 16, round to 1/256), MIN_LOD
    // clamped at 0 (samplerobj.c / texparam.c), MAX_LOD as given; all floats.
    const float gl_bias = static_cast<float>(std::clamp(smp.lod_bias, -16.0, 16.0));
    d.bias =
        ablation == Ablation::unquantized_bias ? gl_bias : std::round(gl_bias * 256.0f) / 256.0f;
    d.min_lod = std::max(static_cast<float>(smp.min_lod), 0.0f);
    d.max_lod = static_cast<float>(smp.max_lod);
    // lp_sampler_static_sampler_state: a view of level 0 only with MAX_LOD > 0 drops the mip
    // filter; the LOD clamps count only when a LOD is computed at all.
    const bool level_zero_only = d.last == 0;
    if (level_zero_only && d.max_lod > 0) d.mip = MipFilter::none;
    d.apply_bias = d.bias != 0;
    if (d.mip != MipFilter::none || d.min_image != d.mag_image) {
        if (d.min_lod == d.max_lod) {
            d.lod_equal = true;
        } else {
            d.apply_min_lod = d.min_lod > 0;
            d.apply_max_lod = d.max_lod < 15; // PIPE_MAX_TEXTURE_LEVELS - 1
        }
    }
    d.aos =
        simple_wrap(smp.wrap_s) && simple_wrap(smp.wrap_t) && ablation != Ablation::float_filter;
    return d;
}

bool needs_lod(const DerivedState &d) {
    return d.mip != MipFilter::none || d.min_image != d.mag_image;
}

QuadLod lod_from_state(const DerivedState &d, float rho_squared) {
    QuadLod r;
    r.level0 = r.level1 = d.first;
    float lod;
    if (d.lod_equal) {
        lod = d.min_lod;
    } else if (!d.apply_bias && !d.apply_min_lod && !d.apply_max_lod &&
               d.mip != MipFilter::linear) {
        // lp_build_ilog2_sqrt: (exponent(rho^2) + 1) >> 1; minified when rho^2 > 1.
        r.minified = rho_squared > 1.0f;
        if (d.mip == MipFilter::nearest)
            r.level0 = r.level1 =
                std::clamp(((exponent_of(rho_squared) + 1) >> 1) + d.first, d.first, d.last);
        return r;
    } else {
        lod =
            (d.ablation == Ablation::exact_log2 ? std::log2(rho_squared) : fast_log2(rho_squared)) *
            0.5f;
        if (d.apply_bias) lod += d.bias;
        if (d.apply_max_lod) lod = std::min(lod, d.max_lod);
        if (d.apply_min_lod) lod = std::max(lod, d.min_lod);
    }
    r.minified = lod > 0.0f;
    if (d.mip == MipFilter::linear) {
        // lp_build_ifloor_fract, lp_build_linear_mip_levels.
        const float whole = std::floor(lod);
        const int level0 = static_cast<int>(whole) + d.first;
        r.weight = lod - whole;
        if (level0 < d.first) {
            r.level0 = r.level1 = d.first;
            r.weight = 0;
        } else if (level0 >= d.last) {
            r.level0 = r.level1 = d.last;
            r.weight = 0;
        } else {
            r.level0 = level0;
            r.level1 = level0 + 1;
        }
    } else if (d.mip == MipFilter::nearest) {
        // lp_build_iround (nearest even), lp_build_nearest_mip_level.
        r.level0 = r.level1 =
            std::clamp(static_cast<int>(std::nearbyint(lod)) + d.first, d.first, d.last);
    }
    return r;
}

} // namespace

QuadLod quad_lod(const Texture &tex, const Sampler &smp, float rho_squared) {
    return lod_from_state(derive(tex, smp, Ablation::none), rho_squared);
}

// ---- texture coordinates --------------------------------------------------------------------

glm::vec2 TexcoordPlanes::st(int x, int y) const {
    // The projector: lp_build_rcp (a float division 1 / q), then one product per coordinate.
    const float inverse_q = 1.0f / q.at(x, y);
    return {s.at(x, y) * inverse_q, t.at(x, y) * inverse_q};
}

TexcoordPlanes planes_from_map(const ProjectiveMap &map) {
    auto plane = [](const glm::dvec3 &p) {
        return Plane{static_cast<float>(p.x * 0.5 + p.y * 0.5 + p.z), static_cast<float>(p.x),
                     static_cast<float>(p.y)};
    };
    return {plane(map.s), plane(map.t), plane(map.q)};
}

TexcoordPlanes planes_from_triangle(const glm::vec2 position[3], const glm::vec4 texcoord[3]) {
    auto coefficients = [&](int c) {
        const float value[3] = {texcoord[0][c], texcoord[1][c], texcoord[2][c]};
        return plane_from_triangle(position, value);
    };
    return {coefficients(0), coefficients(1), coefficients(3)};
}

TexcoordPlanes planes_at(const QuadPrimitive &quad, int x, int y) {
    const glm::vec2 corner[4] = {{quad.x0, quad.y0},
                                 {quad.x0 + quad.width, quad.y0},
                                 {quad.x0 + quad.width, quad.y0 + quad.height},
                                 {quad.x0, quad.y0 + quad.height}};
    glm::vec4 texcoord[4];
    for (int k = 0; k < 4; ++k) {
        const glm::dvec4 h = quad.map.homogeneous(corner[k].x, corner[k].y);
        texcoord[k] = glm::vec4(static_cast<float>(h.x), static_cast<float>(h.y), 0.0f,
                                static_cast<float>(h.w)); // glTexCoord4d rounds to float
    }
    // Pixels on and below the diagonal v0-v2 belong to triangle (0, 1, 2), the others to
    // (0, 2, 3); llvmpipe's setup sees each with its first two vertices swapped
    // (lp_setup_tri.c turns clockwise triangles around), anchoring the planes at vertex 1 or 2.
    const double dx = (x + 0.5 - quad.x0) * quad.height, dy = (y + 0.5 - quad.y0) * quad.width;
    const int tri[2][3] = {{1, 0, 2}, {2, 0, 3}};
    const int *t = dy <= dx ? tri[0] : tri[1];
    const glm::vec2 position[3] = {corner[t[0]], corner[t[1]], corner[t[2]]};
    const glm::vec4 coords[3] = {texcoord[t[0]], texcoord[t[1]], texcoord[t[2]]};
    return planes_from_triangle(position, coords);
}

// ---- filtering ------------------------------------------------------------------------------

namespace {

bool is_pot(int n) {
    return n > 0 && (n & (n - 1)) == 0;
}

// lp_build_fract_safe: x - floor(x), kept below 1.
float fract_safe(float x) {
    return std::min(x - std::floor(x), 0.99999994f);
}

// AoS NEAREST (lp_build_sample_image_nearest, lp_build_sample_wrap_nearest_int): one texel
// index from the float coordinate s and the level size.
int aos_nearest_index(float s, int size, bool pot_level0, int wrap) {
    const int i = static_cast<int>(std::floor(s * static_cast<float>(size)));
    if (wrap == GL_REPEAT) {
        if (pot_level0) return i & (size - 1);
        return static_cast<int>(fract_safe(s) * static_cast<float>(size)); // itrunc
    }
    return std::clamp(i, 0, size - 1); // CLAMP_TO_EDGE
}

// AoS LINEAR (lp_build_sample_image_linear, lp_build_sample_wrap_linear_int, block length 1):
// the two texels and the 8-bit weight of the second.
struct LinearTaps {
    int i0, i1, weight;
};
LinearTaps aos_linear_taps(float s, int size, bool pot_level0, int wrap) {
    if (wrap == GL_REPEAT && !pot_level0) {
        // lp_build_coord_repeat_npot_linear_int: fract, times the size, times 256, round.
        float f = s - std::floor(s);
        f = f * static_cast<float>(size);
        f = f * 256.0f;
        const FixedCoordinate c = fixed_coordinate(f);
        int i0 = c.texel < 0 ? size - 1 : c.texel;
        i0 = std::min(i0, size - 1);
        return {i0, i0 == size - 1 ? 0 : i0 + 1, c.weight};
    }
    const FixedCoordinate c = fixed_coordinate(s * static_cast<float>(size * 256));
    if (wrap == GL_REPEAT) {
        const int i0 = c.texel & (size - 1);
        return {i0, i0 == size - 1 ? 0 : i0 + 1, c.weight};
    }
    // CLAMP_TO_EDGE: both taps on the edge texel outside [0, size - 2].
    const bool low = c.texel >= 0, high = c.texel < size - 1;
    int i0 = low ? c.texel : 0;
    i0 = high ? i0 : size - 1;
    return {i0, i0 + (low && high ? 1 : 0), c.weight};
}

glm::ivec4 texel8(const Level &level, int i, int j) {
    return glm::ivec4(level.at(i, j));
}

glm::ivec4 aos_filter(const Level &level, int filter, glm::vec2 st, glm::bvec2 pot,
                      const Sampler &smp) {
    if (filter == GL_NEAREST)
        return texel8(level, aos_nearest_index(st.x, level.width, pot.x, smp.wrap_s),
                      aos_nearest_index(st.y, level.height, pot.y, smp.wrap_t));
    const LinearTaps u = aos_linear_taps(st.x, level.width, pot.x, smp.wrap_s);
    const LinearTaps v = aos_linear_taps(st.y, level.height, pot.y, smp.wrap_t);
    const glm::ivec4 a = texel8(level, u.i0, v.i0), b = texel8(level, u.i1, v.i0);
    const glm::ivec4 c = texel8(level, u.i0, v.i1), d = texel8(level, u.i1, v.i1);
    glm::ivec4 r;
    for (int ch = 0; ch < 4; ++ch)
        r[ch] = lerp8(v.weight, lerp8(u.weight, a[ch], b[ch]), lerp8(u.weight, c[ch], d[ch]));
    return r;
}

// ---- SoA (float) path -----------------------------------------------------------------------

// lp_build_coord_mirror(coord, posOnly): |2 (s / 2 - round(s / 2))|, round to nearest even.
float mirror(float s) {
    const float half = s * 0.5f;
    const float f = half - std::nearbyint(half);
    return std::abs(f + f);
}

// One axis of lp_build_sample_wrap_nearest. Returns a texel index; out of [0, size) means the
// border color (CLAMP_TO_BORDER only).
int soa_nearest_index(float s, int size, bool pot_level0, int wrap) {
    const float fsize = static_cast<float>(size);
    switch (wrap) {
    case GL_REPEAT:
        if (pot_level0) return static_cast<int>(std::floor(s * fsize)) & (size - 1);
        return static_cast<int>(fract_safe(s) * fsize);
    case GL_CLAMP_TO_EDGE:
        return std::clamp(static_cast<int>(s * fsize), 0, size - 1); // itrunc, clamp
    case GL_CLAMP_TO_BORDER:
        return static_cast<int>(std::floor(s * fsize));
    default: // GL_MIRRORED_REPEAT
        return std::min(static_cast<int>(mirror(s) * fsize), size - 1);
    }
}

// One axis of lp_build_sample_wrap_linear (not gather): two indices and the float weight.
struct FloatTaps {
    int i0, i1;
    float weight;
};
FloatTaps floor_fract(float u) {
    const float whole = std::floor(u);
    return {static_cast<int>(whole), static_cast<int>(whole) + 1, u - whole};
}
FloatTaps soa_linear_taps(float s, int size, bool pot_level0, int wrap) {
    const float fsize = static_cast<float>(size);
    switch (wrap) {
    case GL_REPEAT: {
        if (pot_level0) {
            FloatTaps t = floor_fract(s * fsize - 0.5f);
            t.i0 &= size - 1;
            t.i1 &= size - 1;
            return t;
        }
        // lp_build_coord_repeat_npot_linear.
        const float u = (s - std::floor(s)) * fsize - 0.5f;
        FloatTaps t = floor_fract(u);
        if (u < 0.0f) t.i0 = size - 1;
        t.i1 = t.i0 == size - 1 ? 0 : t.i0 + 1;
        return t;
    }
    case GL_CLAMP_TO_EDGE: {
        const float u = std::max(std::min(s * fsize, fsize) - 0.5f, 0.0f);
        FloatTaps t = floor_fract(u);
        t.i1 = std::min(t.i1, size - 1);
        return t;
    }
    case GL_CLAMP_TO_BORDER:
        return floor_fract(s * fsize - 0.5f);
    default: { // GL_MIRRORED_REPEAT
        FloatTaps t = floor_fract(mirror(s) * fsize - 0.5f);
        t.i0 = std::max(t.i0, 0);
        t.i1 = std::min(t.i1, size - 1);
        return t;
    }
    }
}

// A texel as lp_build_fetch_rgba_soa returns it (b * (1 / 255) in float), or the border
// color (float, as glTexParameterfv received it) where a border-using axis is out of range.
glm::vec4 soa_texel(const Level &level, const Sampler &smp, const glm::vec4 &border, int i, int j) {
    const bool out_s = smp.wrap_s == GL_CLAMP_TO_BORDER && (i < 0 || i >= level.width);
    const bool out_t = smp.wrap_t == GL_CLAMP_TO_BORDER && (j < 0 || j >= level.height);
    if (out_s || out_t) return border;
    const float scale = static_cast<float>(1.0 / 255.0);
    return glm::vec4(level.at(i, j)) * scale;
}

glm::vec4 lerp_float4(float w, const glm::vec4 &a, const glm::vec4 &b) {
    return {lerp_float(w, a.x, b.x), lerp_float(w, a.y, b.y), lerp_float(w, a.z, b.z),
            lerp_float(w, a.w, b.w)};
}

// How a pixel is filtered on the SoA path: really NEAREST, LINEAR, or NEAREST emulated on
// the LINEAR taps with each weight replaced by (weight > 1/2) (lp_build_sample_mipmap_both).
enum class SoaFilter { nearest, linear, linear_as_nearest };

glm::vec4 soa_filter(const Level &level, SoaFilter filter, glm::vec2 st, glm::bvec2 pot,
                     const Sampler &smp, const glm::vec4 &border) {
    if (filter == SoaFilter::nearest)
        return soa_texel(level, smp, border,
                         soa_nearest_index(st.x, level.width, pot.x, smp.wrap_s),
                         soa_nearest_index(st.y, level.height, pot.y, smp.wrap_t));
    FloatTaps u = soa_linear_taps(st.x, level.width, pot.x, smp.wrap_s);
    FloatTaps v = soa_linear_taps(st.y, level.height, pot.y, smp.wrap_t);
    if (filter == SoaFilter::linear_as_nearest) {
        u.weight = u.weight > 0.5f ? 1.0f : 0.0f;
        v.weight = v.weight > 0.5f ? 1.0f : 0.0f;
    }
    const glm::vec4 a = soa_texel(level, smp, border, u.i0, v.i0);
    const glm::vec4 b = soa_texel(level, smp, border, u.i1, v.i0);
    const glm::vec4 c = soa_texel(level, smp, border, u.i0, v.i1);
    const glm::vec4 d = soa_texel(level, smp, border, u.i1, v.i1);
    return lerp_float4(v.weight, lerp_float4(u.weight, a, b), lerp_float4(u.weight, c, d));
}

// The fragment's float color to the RGBA8 framebuffer (lp_build_conv, float to unorm8):
// min(v, 1) * 255 rounded to nearest even, negative values saturating to 0.
int unorm8(float v) {
    const float scaled = std::min(v, 1.0f) * 255.0f;
    return std::clamp(static_cast<int>(std::nearbyint(scaled)), 0, 255);
}

glm::vec2 fragment_st(const TexcoordPlanes &planes, int x, int y, Ablation ablation) {
    if (ablation != Ablation::divide_once) return planes.st(x, y);
    const float q = planes.q.at(x, y);
    return {planes.s.at(x, y) / q, planes.t.at(x, y) / q};
}

// rho^2 from the exact derivatives of (S / Q, T / Q) at pixel (x, y) (Ablation::exact_derivatives).
float exact_rho_squared(const TexcoordPlanes &p, int x, int y, glm::vec2 size) {
    auto value = [&](const Plane &a) {
        return double(a.a0) + double(a.dadx) * x + double(a.dady) * y;
    };
    const double s = value(p.s), t = value(p.t), q = value(p.q);
    const double dsdx = (p.s.dadx * q - s * p.q.dadx) / (q * q) * size.x;
    const double dsdy = (p.s.dady * q - s * p.q.dady) / (q * q) * size.x;
    const double dtdx = (p.t.dadx * q - t * p.q.dadx) / (q * q) * size.y;
    const double dtdy = (p.t.dady * q - t * p.q.dady) / (q * q) * size.y;
    return static_cast<float>(std::max(dsdx * dsdx + dtdx * dtdx, dsdy * dsdy + dtdy * dtdy));
}

// The LOD of the quad whose top-left pixel is (qx, qy) (of pixel (qx, qy) itself with
// Ablation::exact_derivatives).
QuadLod quad_lod_at(const DerivedState &d, const Texture &tex, const TexcoordPlanes &planes, int qx,
                    int qy) {
    const Level &base = tex.level(d.first);
    const glm::vec2 size(static_cast<float>(base.width), static_cast<float>(base.height));
    if (d.ablation == Ablation::exact_derivatives)
        return lod_from_state(d, exact_rho_squared(planes, qx, qy, size));
    if (d.ablation == Ablation::other_quad_pixels) {
        // BR as the anchor: x differences along the lower gallium row, y along the right column.
        const glm::vec2 br = fragment_st(planes, qx + 1, qy + 1, d.ablation);
        const glm::vec2 bl = fragment_st(planes, qx, qy + 1, d.ablation);
        const glm::vec2 tr = fragment_st(planes, qx + 1, qy, d.ablation);
        const glm::vec2 st[3] = {br, br + (br - bl), br + (br - tr)};
        return lod_from_state(d, quad_rho_squared(st, size));
    }
    const glm::vec2 st[3] = {fragment_st(planes, qx, qy, d.ablation),
                             fragment_st(planes, qx + 1, qy, d.ablation),
                             fragment_st(planes, qx, qy + 1, d.ablation)};
    return lod_from_state(d, quad_rho_squared(st, size));
}

Color to_color(const glm::ivec4 &c) {
    return Color(c);
}

Color sample_aos(const Texture &tex, const Sampler &smp, const DerivedState &d, glm::vec2 st,
                 const QuadLod &lod) {
    const glm::bvec2 pot(is_pot(tex.level(0).width), is_pot(tex.level(0).height));
    if (!lod.minified && needs_lod(d) && d.min_image != d.mag_image)
        return to_color(aos_filter(tex.level(d.first), d.mag_image, st, pot, smp));
    // min == mag (no LOD, or a LOD only for the levels), or minified.
    const int filter = lod.minified || !needs_lod(d) ? d.min_image : d.mag_image;
    const glm::ivec4 a = aos_filter(tex.level(lod.level0), filter, st, pot, smp);
    // lp_build_sample_mipmap: the weight of level1 as fpart * 256 truncated.
    const int weight = static_cast<int>(lod.weight * 256.0f);
    if (weight <= 0) return to_color(a);
    const glm::ivec4 b = aos_filter(tex.level(lod.level1), filter, st, pot, smp);
    glm::ivec4 r;
    for (int ch = 0; ch < 4; ++ch)
        r[ch] = d.ablation == Ablation::float_mip_weight
                    ? static_cast<int>(std::nearbyint(a[ch] + lod.weight * (b[ch] - a[ch])))
                    : lerp8(weight, a[ch], b[ch]);
    return to_color(r);
}

Color sample_soa(const Texture &tex, const Sampler &smp, const DerivedState &d,
                 const TexcoordPlanes &planes, int x, int y, glm::vec2 st, const QuadLod &lod) {
    const glm::bvec2 pot(is_pot(tex.level(0).width), is_pot(tex.level(0).height));
    const Color b = border_as_texel(tex.base_format, smp.border);
    const glm::vec4 border(static_cast<float>(b.r / 255), static_cast<float>(b.g / 255),
                           static_cast<float>(b.b / 255), static_cast<float>(b.a / 255));
    SoaFilter filter;
    bool mip_lerp = d.mip == MipFilter::linear;
    if (!needs_lod(d) || d.min_image == d.mag_image) {
        filter = d.min_image == GL_NEAREST ? SoaFilter::nearest : SoaFilter::linear;
    } else {
        // lp_build_sample_general with a LOD per quad and min != mag: the 8-pixel vector
        // (two quads side by side) runs LINEAR taps for all if any quad needs LINEAR.
        const int qx = x & ~3, qy = y & ~1;
        const QuadLod left = quad_lod_at(d, tex, planes, qx, qy);
        const QuadLod right = quad_lod_at(d, tex, planes, qx + 2, qy);
        const bool min_linear = d.min_image == GL_LINEAR;
        auto wants_linear = [&](const QuadLod &q) { return q.minified == min_linear; };
        const bool any_linear = wants_linear(left) || wants_linear(right);
        const SoaFilter emulated = d.ablation == Ablation::soa_true_nearest
                                       ? SoaFilter::nearest
                                       : SoaFilter::linear_as_nearest;
        if (any_linear)
            filter = wants_linear(lod) ? SoaFilter::linear : emulated;
        else
            filter = SoaFilter::nearest;
        // Magnified pixels with a LINEAR min filter read level0 = base and weight 0 anyway;
        // the NEAREST-only branch of a LINEAR min filter skips the mip lerp.
        if (!any_linear && min_linear) mip_lerp = false;
    }
    glm::vec4 c = soa_filter(tex.level(lod.level0), filter, st, pot, smp, border);
    if (mip_lerp && lod.weight > 0.0f) {
        const glm::vec4 c1 = soa_filter(tex.level(lod.level1), filter, st, pot, smp, border);
        c = lerp_float4(lod.weight, c, c1);
    }
    return Color(unorm8(c.r), unorm8(c.g), unorm8(c.b), unorm8(c.a));
}

} // namespace

Color sample(const Texture &tex, const Sampler &smp, const TexcoordPlanes &planes, int x, int y,
             Ablation ablation) {
    const DerivedState d = derive(tex, smp, ablation);
    const glm::vec2 st = fragment_st(planes, x, y, ablation);
    QuadLod lod;
    lod.level0 = lod.level1 = d.first;
    if (needs_lod(d)) {
        const bool per_pixel = ablation == Ablation::exact_derivatives;
        lod = quad_lod_at(d, tex, planes, per_pixel ? x : x & ~1, per_pixel ? y : y & ~1);
    }
    if (d.aos) return sample_aos(tex, smp, d, st, lod);
    return sample_soa(tex, smp, d, planes, x, y, st, lod);
}

Color sample(const Texture &tex, const Sampler &smp, const ProjectiveMap &map, int x, int y) {
    return sample(tex, smp, planes_from_map(map), x, y);
}

Color sample(const Texture &tex, const Sampler &smp, const QuadPrimitive &quad, int x, int y,
             Ablation ablation) {
    const TexcoordPlanes planes =
        ablation == Ablation::ideal_planes ? planes_from_map(quad.map) : planes_at(quad, x, y);
    return sample(tex, smp, planes, x, y, ablation);
}

} // namespace gt::ref::llvmpipe
