// The texture environment of fixed-function GL (GL 2.1 section 3.8.13): the texture functions
// REPLACE, MODULATE, DECAL, BLEND and ADD per base format (table 3.22), COMBINE with its RGB and
// alpha functions, sources and operands (tables 3.23, 3.24; ARB_texture_env_crossbar for
// TEXTUREn, ARB_texture_env_dot3 for DOT3), units chained as ARB_multitexture says (slide
// "Multitextures": c_out,0 = c_in * c_t,0 for MODULATE), and the slide "Bump mapping"'s normal
// encoding n -> (n + 1) / 2 * 255 that DOT3 decodes. Colors in 8-bit units 0..255 (sampling.hpp).
// Ideal values in double precision, and the interval a conforming implementation may produce.
#pragma once

#include "sampling.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace gt::ref {

// One texture unit's environment, with GL's initial values (GL 2.1 section 3.8.13).
struct TexEnv {
    int mode = 0x2100;        // GL_TEXTURE_ENV_MODE: GL_MODULATE
    Color env_color{0.0};     // GL_TEXTURE_ENV_COLOR in 8-bit units
    int combine_rgb = 0x2100; // GL_COMBINE_RGB: GL_MODULATE (used only when mode is GL_COMBINE)
    int combine_alpha = 0x2100;
    int source_rgb[3] = {0x1702, 0x8578, 0x8576};  // GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT
    int operand_rgb[3] = {0x0300, 0x0300, 0x0302}; // SRC_COLOR, SRC_COLOR, SRC_ALPHA
    int source_alpha[3] = {0x1702, 0x8578, 0x8576};
    int operand_alpha[3] = {0x0302, 0x0302, 0x0302}; // SRC_ALPHA
    double rgb_scale = 1.0;                          // GL_RGB_SCALE: 1, 2 or 4
    double alpha_scale = 1.0;                        // GL_ALPHA_SCALE
};

// "GL_BLEND with GL_TEXTURE_ENV_COLOR (0.3, 0.3, 0.3, 1)", "GL_COMBINE (RGB GL_INTERPOLATE,
// alpha GL_REPLACE)": the environment as a failure message names it.
std::string describe_texenv(const TexEnv &env);

// False where table 3.22 leaves the result undefined: DECAL on ALPHA, LUMINANCE,
// LUMINANCE_ALPHA and INTENSITY textures. COMBINE is defined for every base format.
bool texenv_defined(int mode, int base_format);

// Latitude of the texture environment's arithmetic, in 8-bit units. GL does not fix its
// precision (GL 2.1 section 2.1.1 only asks for about 1 part in 10^5 for floating point);
// these numbers come from what Mesa does:
// - llvmpipe's linear path runs shaders made of texture fetches and products with constants
//   in 8-bit unorm, where lp_build_mul (lp_bld_arit.c) forms (t + (t >> 8) + 128) >> 8 with
//   t = a * b: at most 128/255 from a * b / 255 over all byte pairs (ref_texenv_test checks
//   all 65536). So each texture function with a product (MODULATE; INTERPOLATE, DECAL and
//   BLEND written as Arg1 + (Arg0 - Arg1) * Arg2, one product as 8-bit lerps do) may round
//   once by that much. Sums and differences of 8-bit values are exact (saturating adds), and
//   DOT3's signed products never run at 8 bits in Mesa (float only), so they get none.
constexpr double kTexEnvProductRounding = 128.0 / 255.0;
// - Everything else is float32 (softpipe's tgsi_exec, llvmpipe's general path, Mesa's
//   ff_fragment_shader program): a unit's function is at most 8 float operations (three
//   operands, a product or lerp, a scale, a clamp), each rounding by at most 2^-24 of values
//   up to 4 * 255 = 1020 units (the largest scale): 8 * 1020 * 2^-24 = 4.9e-4 units, which
//   1/1024 (9.8e-4) covers.
constexpr double kTexEnvFloatArithmetic = 1.0 / 1024.0;
// The framebuffer then rounds once more (precision.hpp kFramebufferRounding).

// One unit's texture function (GL 2.1 section 3.8.13). previous: Cp, the previous unit's
// result (the primary color on unit 0); texel: this unit's Cs/As as table 3.21 reads the
// base format (texture.hpp's expansion; INTENSITY reads (I, I, I, I)); primary: the fragment's
// primary color for GL_PRIMARY_COLOR; unit_texels[n], n < unit_count: unit n's texel for
// GL_TEXTUREn. Result clamped to [0, 255]. Throws std::invalid_argument for an undefined
// combination (texenv_defined), an unknown token, or a TEXTUREn beyond unit_count.
Color apply_texenv(const TexEnv &env, int base_format, const Color &previous, const Color &texel,
                   const Color &primary, const Color *unit_texels = nullptr, int unit_count = 0);

// The same over intervals: every value of the texture function for inputs anywhere in the
// given ranges, widened by this unit's arithmetic latitude (kTexEnvProductRounding where the
// function has a product, kTexEnvFloatArithmetic always), not by the framebuffer's rounding.
ColorRange apply_texenv_range(const TexEnv &env, int base_format, const ColorRange &previous,
                              const ColorRange &texel, const Color &primary,
                              const ColorRange *unit_texels = nullptr, int unit_count = 0);
// The same with the primary color (GL_PRIMARY_COLOR) itself an interval: an interpolated color.
ColorRange apply_texenv_range(const TexEnv &env, int base_format, const ColorRange &previous,
                              const ColorRange &texel, const ColorRange &primary,
                              const ColorRange *unit_texels = nullptr, int unit_count = 0);

// A unit of the chain: disabled units pass the previous color through (ARB_multitexture).
struct TexUnit {
    bool enabled = true;
    int base_format = 0x1908; // GL_RGBA
    TexEnv env;
    Color texel{0.0}; // this unit's filtered texel for the fragment
};
// The same with the texel an interval (every value the unit's filter may conformingly return).
struct TexUnitRange {
    bool enabled = true;
    int base_format = 0x1908; // GL_RGBA
    TexEnv env;
    ColorRange texel{Color(0.0), Color(0.0)};
};

// The one texture-environment path: every caller (these functions, the scene's ideal and
// bounds) evaluates units through the same chain, so what a test checks is what a demo gets.
// Units 0..count-1 in order: unit 0's previous color is the primary color, unit k's is unit
// k-1's result; a disabled unit passes it through. A TEXTUREn source naming a disabled unit or
// one beyond the chain throws std::invalid_argument: ARB_texture_env_crossbar (and GL 1.4,
// section 3.8.13) leave the result undefined there, so no image can be expected.
// kMaxTexEnvUnits bounds count (GL_TEXTURE0..31).
constexpr int kMaxTexEnvUnits = 32;
Color texenv_chain(const TexUnit *units, int count, const Color &primary);
// Over intervals: the primary colour an interval (an interpolated colour), each unit widened
// by its arithmetic latitude, not by the framebuffer's rounding (a scene takes the union over
// the primitives that may cover a pixel first, then rounds once).
ColorRange texenv_chain_range(const TexUnitRange *units, int count, const ColorRange &primary);
// Throws, as the chain would, if the units' environments cannot be evaluated: a TEXTUREn source
// naming a disabled unit, an undefined mode for a base format, an unknown token. A scene calls
// it when a primitive is added, so a bad state is refused where it is described.
void check_texenv_chain(const TexUnit *units, int count);

// texenv_chain over a vector.
Color apply_texenv_chain(const std::vector<TexUnit> &units, const Color &primary);

// The interval a conforming implementation may write to an 8-bit framebuffer: the chain over
// intervals, widened by kFramebufferRounding, clamped to [0, 255].
ColorRange apply_texenv_chain_range(const std::vector<TexUnit> &units, const Color &primary);

// The slide's normal map: a component n in [-1, 1] stored as (n + 1) / 2 * 255.
double encode_normal_component(double n);       // exact, in 8-bit units
std::uint8_t encode_normal_byte(double n);      // rounded to the nearest byte
Color encode_normal(const glm::dvec3 &n);       // bytes in r, g, b; alpha 255
glm::dvec3 decode_normal(const Color &encoded); // 2 * c / 255 - 1 per component

// DOT3's value before scale and clamp, in [-3, 3]: 4 * sum((a/255 - 0.5) * (b/255 - 0.5)) over
// r, g, b, which is dot(decode_normal(a), decode_normal(b)) since 4 (x - 1/2)(y - 1/2) =
// (2x - 1)(2y - 1): the reason the slide's encoding lets DOT3 light a bump map.
double dot3_unclamped(const Color &a, const Color &b);

} // namespace gt::ref
