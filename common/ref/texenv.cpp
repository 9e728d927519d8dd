// The texture environment (GL 2.1 section 3.8.13, tables 3.21-3.24), evaluated once over
// intervals: the ideal value is the same code on single points with no latitude, so the two
// cannot drift apart.
#include "texenv.hpp"

#include "gl_tokens.hpp"
#include "precision.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace gt::ref {

// texenv.hpp spells GL's defaults as numbers (the header includes no GL header).
static_assert(GL_MODULATE == 0x2100 && GL_TEXTURE == 0x1702 && GL_PREVIOUS == 0x8578 &&
              GL_CONSTANT == 0x8576 && GL_SRC_COLOR == 0x0300 && GL_SRC_ALPHA == 0x0302 &&
              GL_RGBA == 0x1908);

namespace {

// One channel's closed interval, in 8-bit units.
struct Interval {
    double lo, hi;
};

Interval operator+(Interval a, Interval b) {
    return {a.lo + b.lo, a.hi + b.hi};
}
Interval operator-(Interval a, Interval b) {
    return {a.lo - b.hi, a.hi - b.lo};
}
Interval shifted(Interval a, double d) {
    return {a.lo + d, a.hi + d};
}
Interval scaled(Interval a, double k) {
    return {a.lo * k, a.hi * k};
} // k >= 0
Interval widened(Interval a, double e) {
    return {a.lo - e, a.hi + e};
}
Interval clamped(Interval a) {
    return {std::clamp(a.lo, 0.0, 255.0), std::clamp(a.hi, 0.0, 255.0)};
}
Interval one_minus(Interval a) {
    return {255.0 - a.hi, 255.0 - a.lo};
}

// x * y over a box: a bilinear function, so its extremes are among the four corner products.
Interval times(Interval a, Interval b) {
    const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
    return {*std::min_element(p, p + 4), *std::max_element(p, p + 4)};
}

// (a / 255) * (b / 255) in 8-bit units.
Interval product(Interval a, Interval b) {
    return scaled(times(a, b), 1.0 / 255.0);
}

// Arg0 * Arg2 + Arg1 * (1 - Arg2), multilinear in its three arguments, so its extremes are
// among the 8 corners (plain interval arithmetic would count Arg2 twice and widen).
Interval interpolate(Interval a0, Interval a1, Interval a2) {
    Interval r{1e300, -1e300};
    for (double x : {a0.lo, a0.hi})
        for (double y : {a1.lo, a1.hi})
            for (double w : {a2.lo, a2.hi}) {
                const double v = (x * w + y * (255.0 - w)) / 255.0;
                r = {std::min(r.lo, v), std::max(r.hi, v)};
            }
    return r;
}

using IColor = std::array<Interval, 4>;

IColor as_interval(const Color &c) {
    return {{{c.r, c.r}, {c.g, c.g}, {c.b, c.b}, {c.a, c.a}}};
}
IColor as_interval(const ColorRange &c) {
    return {{{c.lo.r, c.hi.r}, {c.lo.g, c.hi.g}, {c.lo.b, c.hi.b}, {c.lo.a, c.hi.a}}};
}
ColorRange as_range(const IColor &c) {
    return {{c[0].lo, c[1].lo, c[2].lo, c[3].lo}, {c[0].hi, c[1].hi, c[2].hi, c[3].hi}};
}

// The arithmetic latitude of one unit: zero for the ideal value. float_colors: the
// GL_TEXTURE_ENV_COLOR is a float colour, with float_color_latitude (precision.hpp).
struct Latitude {
    double product = 0.0;
    double unit = 0.0;
    bool float_colors = false;
};
constexpr Latitude kIdeal{};
constexpr Latitude kConforming{kTexEnvProductRounding, kTexEnvFloatArithmetic, true};

std::string hex(int token) {
    char s[16];
    std::snprintf(s, sizeof s, "0x%04X", static_cast<unsigned>(token));
    return s;
}
[[noreturn]] void invalid(const std::string &what, int token) {
    throw std::invalid_argument("texenv: " + what + " " + hex(token));
}

void check_base_format(int base_format) {
    switch (base_format) {
    case GL_ALPHA:
    case GL_LUMINANCE:
    case GL_LUMINANCE_ALPHA:
    case GL_INTENSITY:
    case GL_RGB:
    case GL_RGBA:
        return;
    default:
        invalid("base format", base_format);
    }
}

// Table 3.22's columns: which of Cs and As a base format supplies.
bool has_color(int base_format) {
    return base_format != GL_ALPHA;
}
bool has_alpha(int base_format) {
    return base_format == GL_ALPHA || base_format == GL_LUMINANCE_ALPHA ||
           base_format == GL_INTENSITY || base_format == GL_RGBA;
}

// GL 2.1 table 3.22, one texture function: p = Cp/Ap, s = Cs/As, c = Cc/Ac.
IColor classic_function(int mode, int base_format, const IColor &p, const IColor &s,
                        const IColor &c, const Latitude &lat) {
    const bool color = has_color(base_format), alpha = has_alpha(base_format);
    const bool intensity = base_format == GL_INTENSITY;
    auto rounded = [&](Interval v) { return widened(v, lat.product); };
    IColor r = p;
    for (int k = 0; k < 3; ++k) {
        switch (mode) {
        case GL_REPLACE:
            r[k] = color ? s[k] : p[k];
            break;
        case GL_MODULATE:
            r[k] = color ? rounded(product(p[k], s[k])) : p[k];
            break;
        case GL_DECAL: // RGB: Cs; RGBA: Cp (1 - As) + Cs As
            r[k] = base_format == GL_RGB ? s[k] : rounded(interpolate(s[k], p[k], s[3]));
            break;
        case GL_BLEND: // Cp (1 - Cs) + Cc Cs
            r[k] = color ? rounded(interpolate(c[k], p[k], s[k])) : p[k];
            break;
        case GL_ADD:
            r[k] = color ? p[k] + s[k] : p[k];
            break;
        }
    }
    switch (mode) {
    case GL_REPLACE:
        r[3] = alpha ? s[3] : p[3];
        break;
    case GL_MODULATE:
        r[3] = alpha ? rounded(product(p[3], s[3])) : p[3];
        break;
    case GL_DECAL:
        r[3] = p[3];
        break;
    case GL_BLEND: // INTENSITY: Ap (1 - As) + Ac As; others Ap As
        r[3] = intensity ? rounded(interpolate(c[3], p[3], s[3]))
                         : (alpha ? rounded(product(p[3], s[3])) : p[3]);
        break;
    case GL_ADD: // INTENSITY: Ap + As; others Ap As
        r[3] = intensity ? p[3] + s[3] : (alpha ? rounded(product(p[3], s[3])) : p[3]);
        break;
    }
    return r;
}

// Everything a COMBINE source may name.
struct Sources {
    const IColor &previous, &texel, &constant, &primary;
    const IColor *units;      // unit n's texel for GL_TEXTUREn
    const char *unit_enabled; // null: every given unit is enabled
    int unit_count;
};

const IColor &source(const Sources &in, int src) {
    switch (src) {
    case GL_TEXTURE:
        return in.texel;
    case GL_CONSTANT:
        return in.constant;
    case GL_PRIMARY_COLOR:
        return in.primary;
    case GL_PREVIOUS:
        return in.previous;
    default:
        break;
    }
    const int n = src - GL_TEXTURE0;
    if (n < 0 || n >= 32) invalid("source", src);
    if (n >= in.unit_count || (in.unit_enabled && !in.unit_enabled[n]))
        throw std::invalid_argument("texenv: GL_TEXTURE" + std::to_string(n) +
                                    " names a unit that is disabled or not given");
    return in.units[n];
}

// Table 3.23's RGB operands: the source's color, 1 - color, alpha or 1 - alpha.
Interval rgb_operand(const IColor &s, int operand, int k) {
    switch (operand) {
    case GL_SRC_COLOR:
        return s[k];
    case GL_ONE_MINUS_SRC_COLOR:
        return one_minus(s[k]);
    case GL_SRC_ALPHA:
        return s[3];
    case GL_ONE_MINUS_SRC_ALPHA:
        return one_minus(s[3]);
    default:
        invalid("RGB operand", operand);
    }
}

// Table 3.24's alpha operands.
Interval alpha_operand(const IColor &s, int operand) {
    switch (operand) {
    case GL_SRC_ALPHA:
        return s[3];
    case GL_ONE_MINUS_SRC_ALPHA:
        return one_minus(s[3]);
    default:
        invalid("alpha operand", operand);
    }
}

int argument_count(int function) {
    switch (function) {
    case GL_REPLACE:
        return 1;
    case GL_MODULATE:
    case GL_ADD:
    case GL_ADD_SIGNED:
    case GL_SUBTRACT:
    case GL_DOT3_RGB:
    case GL_DOT3_RGBA:
        return 2;
    case GL_INTERPOLATE:
        return 3;
    default:
        invalid("combine function", function);
    }
}

// Tables 3.23/3.24 for one channel (every function but DOT3).
Interval combine_channel(int function, const Interval (&a)[3], const Latitude &lat) {
    switch (function) {
    case GL_REPLACE:
        return a[0];
    case GL_MODULATE:
        return widened(product(a[0], a[1]), lat.product);
    case GL_ADD:
        return a[0] + a[1];
    case GL_ADD_SIGNED:
        return shifted(a[0] + a[1], -127.5);
    case GL_INTERPOLATE:
        return widened(interpolate(a[0], a[1], a[2]), lat.product);
    case GL_SUBTRACT:
        return a[0] - a[1];
    default:
        invalid("combine function", function);
    }
}

// DOT3: 4 * sum((Arg0 - 1/2)(Arg1 - 1/2)) over r, g, b. The centred factors are signed, so
// each term takes the four corner products of the centred intervals (not of [0, 1] values);
// a repeated source is treated as independent, which can only widen.
Interval dot3(const Interval (&a0)[3], const Interval (&a1)[3]) {
    Interval sum{0.0, 0.0};
    for (int k = 0; k < 3; ++k)
        sum = sum + times(shifted(a0[k], -127.5), shifted(a1[k], -127.5));
    return scaled(sum, 4.0 / 255.0);
}

void check_scale(double scale) {
    if (scale != 1.0 && scale != 2.0 && scale != 4.0)
        throw std::invalid_argument("texenv: scale " + std::to_string(scale) + " is not 1, 2 or 4");
}

// GL 2.1 section 3.8.13, COMBINE: the RGB and alpha functions, the scales, the clamp.
IColor combine_function(const TexEnv &env, const Sources &in, const Latitude &lat) {
    check_scale(env.rgb_scale);
    check_scale(env.alpha_scale);
    const bool dot3_rgba = env.combine_rgb == GL_DOT3_RGBA;
    const bool dot3_any = dot3_rgba || env.combine_rgb == GL_DOT3_RGB;
    IColor r{};
    // RGB arguments per channel; only the ones the function reads are looked up.
    Interval rgb[3][3] = {};
    for (int i = 0; i < argument_count(env.combine_rgb); ++i) {
        const IColor &s = source(in, env.source_rgb[i]);
        for (int k = 0; k < 3; ++k)
            rgb[k][i] = rgb_operand(s, env.operand_rgb[i], k);
    }
    if (dot3_any) {
        const Interval a0[3] = {rgb[0][0], rgb[1][0], rgb[2][0]};
        const Interval a1[3] = {rgb[0][1], rgb[1][1], rgb[2][1]};
        const Interval d = dot3(a0, a1);
        r[0] = r[1] = r[2] = scaled(d, env.rgb_scale);
        if (dot3_rgba) // ARB_texture_env_dot3: alpha is the dot product too, COMBINE_ALPHA ignored
            r[3] = scaled(d, env.alpha_scale);
    } else {
        for (int k = 0; k < 3; ++k)
            r[k] = scaled(combine_channel(env.combine_rgb, rgb[k], lat), env.rgb_scale);
    }
    if (!dot3_rgba) {
        if (env.combine_alpha == GL_DOT3_RGB || env.combine_alpha == GL_DOT3_RGBA)
            invalid("alpha combine function", env.combine_alpha);
        Interval alpha[3] = {};
        for (int i = 0; i < argument_count(env.combine_alpha); ++i)
            alpha[i] = alpha_operand(source(in, env.source_alpha[i]), env.operand_alpha[i]);
        r[3] = scaled(combine_channel(env.combine_alpha, alpha, lat), env.alpha_scale);
    }
    return r;
}

IColor unit_function(const TexEnv &env, int base_format, const Sources &in, const Latitude &lat) {
    check_base_format(base_format);
    IColor r;
    if (env.mode == GL_COMBINE) {
        r = combine_function(env, in, lat);
    } else {
        if (env.mode != GL_REPLACE && env.mode != GL_MODULATE && env.mode != GL_DECAL &&
            env.mode != GL_BLEND && env.mode != GL_ADD)
            invalid("texture environment mode", env.mode);
        if (!texenv_defined(env.mode, base_format))
            throw std::invalid_argument("texenv: GL 2.1 table 3.22 leaves mode " + hex(env.mode) +
                                        " undefined on base format " + hex(base_format));
        r = classic_function(env.mode, base_format, in.previous, in.texel, in.constant, lat);
    }
    for (Interval &v : r) // GL 2.1 section 3.8.13: results are clamped to [0, 1]
        v = clamped(widened(v, lat.unit));
    return r;
}

IColor apply_one(const TexEnv &env, int base_format, const IColor &previous, const IColor &texel,
                 const IColor &primary, const IColor *units, const char *enabled, int count,
                 const Latitude &lat) {
    IColor constant = as_interval(env.env_color);
    if (lat.float_colors)
        for (Interval &v : constant)
            v = widened(v, float_color_latitude(v.lo));
    const Sources in{previous, texel, constant, primary, units, enabled, count};
    return unit_function(env, base_format, in, lat);
}

// The chain, once for ideal values (TexUnit, Color texels) and for intervals (TexUnitRange).
IColor texel_of(const TexUnit &u) {
    return as_interval(u.texel);
}
IColor texel_of(const TexUnitRange &u) {
    return as_interval(u.texel);
}

template <class Unit>
IColor chain(const Unit *units, int count, const IColor &primary, const Latitude &lat) {
    if (count < 0 || count > kMaxTexEnvUnits)
        throw std::invalid_argument("texenv: " + std::to_string(count) + " units, not 0.." +
                                    std::to_string(kMaxTexEnvUnits));
    std::array<IColor, kMaxTexEnvUnits> texels;
    std::array<char, kMaxTexEnvUnits> enabled;
    for (int n = 0; n < count; ++n) {
        texels[n] = texel_of(units[n]);
        enabled[n] = units[n].enabled;
    }
    IColor previous = primary;
    for (int n = 0; n < count; ++n)
        if (units[n].enabled)
            previous = apply_one(units[n].env, units[n].base_format, previous, texels[n], primary,
                                 texels.data(), enabled.data(), count, lat);
    return previous;
}

} // namespace

std::string describe_texenv(const TexEnv &env) {
    std::string d = token_name(env.mode);
    bool constant = env.mode == GL_BLEND;
    if (env.mode == GL_COMBINE) {
        d += " (RGB " + token_name(env.combine_rgb) + ", alpha " + token_name(env.combine_alpha) +
             ")";
        for (int k = 0; k < 3; ++k)
            constant = constant || env.source_rgb[k] == GL_CONSTANT ||
                       env.source_alpha[k] == GL_CONSTANT;
    }
    if (constant) {
        char c[96];
        std::snprintf(c, sizeof c, " with GL_TEXTURE_ENV_COLOR (%.6g, %.6g, %.6g, %.6g)",
                      env.env_color.r / 255, env.env_color.g / 255, env.env_color.b / 255,
                      env.env_color.a / 255);
        d += c;
    }
    return d;
}

bool texenv_defined(int mode, int base_format) {
    return mode != GL_DECAL || base_format == GL_RGB || base_format == GL_RGBA;
}

Color apply_texenv(const TexEnv &env, int base_format, const Color &previous, const Color &texel,
                   const Color &primary, const Color *unit_texels, int unit_count) {
    std::vector<IColor> units;
    for (int n = 0; n < unit_count; ++n)
        units.push_back(as_interval(unit_texels[n]));
    return as_range(apply_one(env, base_format, as_interval(previous), as_interval(texel),
                              as_interval(primary), units.data(), nullptr, unit_count, kIdeal))
        .lo;
}

ColorRange apply_texenv_range(const TexEnv &env, int base_format, const ColorRange &previous,
                              const ColorRange &texel, const ColorRange &primary,
                              const ColorRange *unit_texels, int unit_count) {
    std::vector<IColor> units;
    for (int n = 0; n < unit_count; ++n)
        units.push_back(as_interval(unit_texels[n]));
    return as_range(apply_one(env, base_format, as_interval(previous), as_interval(texel),
                              as_interval(primary), units.data(), nullptr, unit_count,
                              kConforming));
}

ColorRange apply_texenv_range(const TexEnv &env, int base_format, const ColorRange &previous,
                              const ColorRange &texel, const Color &primary,
                              const ColorRange *unit_texels, int unit_count) {
    return apply_texenv_range(env, base_format, previous, texel, ColorRange{primary, primary},
                              unit_texels, unit_count);
}

Color texenv_chain(const TexUnit *units, int count, const Color &primary) {
    return as_range(chain(units, count, as_interval(primary), kIdeal)).lo;
}

ColorRange texenv_chain_range(const TexUnitRange *units, int count, const ColorRange &primary) {
    return as_range(chain(units, count, as_interval(primary), kConforming));
}

void check_texenv_chain(const TexUnit *units, int count) {
    (void)texenv_chain(units, count, Color(0.0));
}

Color apply_texenv_chain(const std::vector<TexUnit> &units, const Color &primary) {
    return texenv_chain(units.data(), static_cast<int>(units.size()), primary);
}

ColorRange apply_texenv_chain_range(const std::vector<TexUnit> &units, const Color &primary) {
    std::vector<TexUnitRange> ranges;
    for (const TexUnit &u : units)
        ranges.push_back({u.enabled, u.base_format, u.env, {u.texel, u.texel}});
    IColor r = as_interval(
        texenv_chain_range(ranges.data(), static_cast<int>(ranges.size()), {primary, primary}));
    for (Interval &v : r)
        v = clamped(widened(v, kFramebufferRounding));
    return as_range(r);
}

double encode_normal_component(double n) {
    return (n + 1.0) / 2.0 * 255.0;
}

std::uint8_t encode_normal_byte(double n) {
    return static_cast<std::uint8_t>(
        std::lround(std::clamp(encode_normal_component(n), 0.0, 255.0)));
}

Color encode_normal(const glm::dvec3 &n) {
    return {encode_normal_byte(n.x), encode_normal_byte(n.y), encode_normal_byte(n.z), 255.0};
}

glm::dvec3 decode_normal(const Color &encoded) {
    return glm::dvec3(encoded) / 255.0 * 2.0 - 1.0;
}

double dot3_unclamped(const Color &a, const Color &b) {
    const glm::dvec3 u = glm::dvec3(a) / 255.0 - 0.5, v = glm::dvec3(b) / 255.0 - 0.5;
    return 4.0 * glm::dot(u, v);
}

} // namespace gt::ref
