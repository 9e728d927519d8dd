// The texture environment reference (GL 2.1 section 3.8.13) against values computed by hand:
// every classic mode on every base format (table 3.22), every COMBINE function, source, operand
// and scale (tables 3.23, 3.24), units chained (ARB_multitexture), the intervals and their
// widths, and the slide's normal encoding with DOT3.
//
// Numeric tolerances (1e-12 on values of order 1 to 10, 1e-9 on 8-bit values up to 255, 1e-15
// on exact-in-binary values) only absorb double rounding: a few dozen operations of relative
// error 2^-53 (1.1e-16) each, and hand values written to 17 significant digits. The smallest
// effect the tests look for (one texel, one weight step, one level) is 1e-3 or more.
#include "ref/gl_tokens.hpp"
#include "ref/precision.hpp"
#include "ref/scene.hpp"
#include "ref/texenv.hpp"
#include "ref/texture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

using namespace gt::ref;

namespace {

// The fragment's primary color Cf (= Cp on unit 0) and the environment color Cc, chosen so
// that texels of 51 (0.2), 102 (0.4), 153 (0.6), 204 (0.8) give round products.
const Color kPrimary(200, 100, 50, 150);
const Color kEnvColor(30, 180, 90, 220);

TexEnv classic(int mode) {
    TexEnv env;
    env.mode = mode;
    env.env_color = kEnvColor;
    return env;
}

TexEnv combine(int rgb, int alpha) {
    TexEnv env = classic(GL_COMBINE);
    env.combine_rgb = rgb;
    env.combine_alpha = alpha;
    return env;
}

Color unit0(const TexEnv &env, int format, const Color &texel) {
    return apply_texenv(env, format, kPrimary, texel, kPrimary);
}

void expect_color(const Color &got, const Color &want) {
    for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(got[c], want[c], 1e-9) << "channel " << c;
}

void expect_inside(const Color &v, const ColorRange &r) {
    for (int c = 0; c < 4; ++c) {
        EXPECT_LE(r.lo[c], v[c]) << "channel " << c;
        EXPECT_GE(r.hi[c], v[c]) << "channel " << c;
    }
}

} // namespace

// --- the derivation of kTexEnvProductRounding ------------------------------------------------

TEST(TexEnvLatitude, ProductRoundingIsLlvmpipesEightBitMultiplyWorstCase) {
    // lp_build_mul_norm for 8-bit unorm: (t + (t >> 8) + 128) >> 8 with t = a * b, against the
    // exact a * b / 255, over every byte pair. The worst case is 128/255, attained at
    // a = 152, b = 229: t = 34808, (34808 + 135 + 128) >> 8 = 136, exact 136.50196; so the
    // constant is tight.
    double worst = 0.0;
    for (int a = 0; a < 256; ++a)
        for (int b = 0; b < 256; ++b) {
            const int t = a * b;
            const int r = (t + (t >> 8) + 128) >> 8;
            worst = std::max(worst, std::abs(r - t / 255.0));
        }
    EXPECT_NEAR(worst, 128.0 / 255.0, 1e-12);
    EXPECT_LE(worst, kTexEnvProductRounding + 1e-12);
}

// --- table 3.22: REPLACE ----------------------------------------------------------------------

TEST(TexEnvReplace, EveryBaseFormat) {
    const TexEnv env = classic(GL_REPLACE);
    // ALPHA: Cv = Cp, Av = As.
    expect_color(unit0(env, GL_ALPHA, {0, 0, 0, 40}), {200, 100, 50, 40});
    // LUMINANCE: Cv = Cs = L, Av = Ap.
    expect_color(unit0(env, GL_LUMINANCE, {60, 60, 60, 255}), {60, 60, 60, 150});
    // LUMINANCE_ALPHA: Cv = L, Av = As.
    expect_color(unit0(env, GL_LUMINANCE_ALPHA, {60, 60, 60, 40}), {60, 60, 60, 40});
    // INTENSITY: Cv = I, Av = I.
    expect_color(unit0(env, GL_INTENSITY, {60, 60, 60, 60}), {60, 60, 60, 60});
    // RGB: Cv = Cs, Av = Ap.
    expect_color(unit0(env, GL_RGB, {10, 20, 30, 255}), {10, 20, 30, 150});
    // RGBA: Cv = Cs, Av = As.
    expect_color(unit0(env, GL_RGBA, {10, 20, 30, 40}), {10, 20, 30, 40});
}

// --- table 3.22: MODULATE ---------------------------------------------------------------------

TEST(TexEnvModulate, EveryBaseFormat) {
    const TexEnv env = classic(GL_MODULATE);
    // ALPHA: Cv = Cp, Av = Ap As = 150 * 0.4 = 60.
    expect_color(unit0(env, GL_ALPHA, {0, 0, 0, 102}), {200, 100, 50, 60});
    // LUMINANCE 0.2: Cv = Cp * 0.2 = (40, 20, 10), Av = Ap.
    expect_color(unit0(env, GL_LUMINANCE, {51, 51, 51, 255}), {40, 20, 10, 150});
    // LUMINANCE_ALPHA (0.2, 0.4): (40, 20, 10), 150 * 0.4 = 60.
    expect_color(unit0(env, GL_LUMINANCE_ALPHA, {51, 51, 51, 102}), {40, 20, 10, 60});
    // INTENSITY 0.2: (40, 20, 10), 150 * 0.2 = 30.
    expect_color(unit0(env, GL_INTENSITY, {51, 51, 51, 51}), {40, 20, 10, 30});
    // RGB (0.2, 1, 0): (200 * 0.2, 100 * 1, 50 * 0) = (40, 100, 0), Av = Ap.
    expect_color(unit0(env, GL_RGB, {51, 255, 0, 255}), {40, 100, 0, 150});
    // RGBA (0.2, 1, 0, 0.4): (40, 100, 0, 60).
    expect_color(unit0(env, GL_RGBA, {51, 255, 0, 102}), {40, 100, 0, 60});
}

TEST(TexEnvModulate, IsTheSlidesProductOfFragmentAndTexel) {
    // Slide "Multitextures": c_out,0 = c_in * c_t,0 for GL_MODULATE; 255 * 255 / 255 = 255.
    expect_color(unit0(classic(GL_MODULATE), GL_RGBA, {255, 255, 255, 255}), kPrimary);
    expect_color(unit0(classic(GL_MODULATE), GL_RGBA, {0, 0, 0, 0}), {0, 0, 0, 0});
}

// --- table 3.22: DECAL ------------------------------------------------------------------------

TEST(TexEnvDecal, RgbReplacesColorAndKeepsFragmentAlpha) {
    expect_color(unit0(classic(GL_DECAL), GL_RGB, {10, 20, 30, 255}), {10, 20, 30, 150});
}

TEST(TexEnvDecal, RgbaBlendsByTextureAlpha) {
    // As = 0.2: Cv = Cp * 0.8 + Cs * 0.2 = (160 + 2, 80 + 4, 40 + 6) = (162, 84, 46); Av = Ap.
    expect_color(unit0(classic(GL_DECAL), GL_RGBA, {10, 20, 30, 51}), {162, 84, 46, 150});
}

TEST(TexEnvDecal, IsUndefinedOnAlphaLuminanceAndIntensity) {
    for (int format : {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY}) {
        EXPECT_FALSE(texenv_defined(GL_DECAL, format)) << format;
        EXPECT_THROW(unit0(classic(GL_DECAL), format, {1, 1, 1, 1}), std::invalid_argument);
    }
    EXPECT_TRUE(texenv_defined(GL_DECAL, GL_RGB));
    EXPECT_TRUE(texenv_defined(GL_DECAL, GL_RGBA));
    for (int mode : {GL_REPLACE, GL_MODULATE, GL_BLEND, GL_ADD, GL_COMBINE})
        EXPECT_TRUE(texenv_defined(mode, GL_ALPHA)) << mode;
}

// --- table 3.22: BLEND ------------------------------------------------------------------------

TEST(TexEnvBlend, EveryBaseFormat) {
    const TexEnv env = classic(GL_BLEND); // Cc = (30, 180, 90, 220)
    // ALPHA: Cv = Cp, Av = Ap As = 150 * 0.4 = 60.
    expect_color(unit0(env, GL_ALPHA, {0, 0, 0, 102}), {200, 100, 50, 60});
    // LUMINANCE 0.2: Cv = Cp * 0.8 + Cc * 0.2 = (160 + 6, 80 + 36, 40 + 18) = (166, 116, 58).
    expect_color(unit0(env, GL_LUMINANCE, {51, 51, 51, 255}), {166, 116, 58, 150});
    // LUMINANCE_ALPHA (0.2, 0.4): (166, 116, 58), Av = Ap As = 60.
    expect_color(unit0(env, GL_LUMINANCE_ALPHA, {51, 51, 51, 102}), {166, 116, 58, 60});
    // INTENSITY 0.2: (166, 116, 58), Av = Ap * 0.8 + Ac * 0.2 = 120 + 44 = 164.
    expect_color(unit0(env, GL_INTENSITY, {51, 51, 51, 51}), {166, 116, 58, 164});
    // RGB (0.2, 0.4, 1): R = 160 + 6 = 166, G = 100 * 0.6 + 180 * 0.4 = 60 + 72 = 132,
    // B = 50 * 0 + 90 * 1 = 90; Av = Ap.
    expect_color(unit0(env, GL_RGB, {51, 102, 255, 255}), {166, 132, 90, 150});
    // RGBA: the same color, Av = 150 * 0.4 = 60.
    expect_color(unit0(env, GL_RGBA, {51, 102, 255, 102}), {166, 132, 90, 60});
}

// --- table 3.22: ADD --------------------------------------------------------------------------

TEST(TexEnvAdd, EveryBaseFormatClampedToOne) {
    const TexEnv env = classic(GL_ADD);
    // ALPHA: Cv = Cp, Av = Ap As = 60.
    expect_color(unit0(env, GL_ALPHA, {0, 0, 0, 102}), {200, 100, 50, 60});
    // LUMINANCE 60: (260 -> 255, 160, 110), Av = Ap.
    expect_color(unit0(env, GL_LUMINANCE, {60, 60, 60, 255}), {255, 160, 110, 150});
    // LUMINANCE_ALPHA (60, 0.4): (255, 160, 110), Av = Ap As = 60.
    expect_color(unit0(env, GL_LUMINANCE_ALPHA, {60, 60, 60, 102}), {255, 160, 110, 60});
    // INTENSITY 60: (255, 160, 110), Av = Ap + As = 210.
    expect_color(unit0(env, GL_INTENSITY, {60, 60, 60, 60}), {255, 160, 110, 210});
    // RGB (10, 200, 51): (210, 300 -> 255, 101), Av = Ap.
    expect_color(unit0(env, GL_RGB, {10, 200, 51, 255}), {210, 255, 101, 150});
    // RGBA: the same color, Av = Ap As = 60.
    expect_color(unit0(env, GL_RGBA, {10, 200, 51, 102}), {210, 255, 101, 60});
}

TEST(TexEnvClassic, RejectsUnknownModesAndFormats) {
    EXPECT_THROW(unit0(classic(GL_SUBTRACT), GL_RGBA, {1, 1, 1, 1}), std::invalid_argument);
    EXPECT_THROW(unit0(classic(GL_MODULATE), GL_DEPTH_COMPONENT, {1, 1, 1, 1}),
                 std::invalid_argument);
}

// --- tables 3.23 / 3.24: COMBINE --------------------------------------------------------------

namespace {
// Texel t = (0.2, 0.4, 0.6, 0.8) against Cp = (200, 100, 50, 150).
const Color kTexel(51, 102, 153, 204);

// Arg0 = TEXTURE, Arg1 = PREVIOUS, Arg2 = CONSTANT with the given operand for Arg2.
TexEnv texture_previous_constant(int rgb, int alpha) {
    TexEnv env = combine(rgb, alpha);
    env.source_rgb[0] = env.source_alpha[0] = GL_TEXTURE;
    env.source_rgb[1] = env.source_alpha[1] = GL_PREVIOUS;
    env.source_rgb[2] = env.source_alpha[2] = GL_CONSTANT;
    return env;
}
} // namespace

TEST(TexEnvCombine, DefaultsAreModulateOfTextureAndPrevious) {
    // GL's initial combine state: MODULATE(TEXTURE, PREVIOUS), scales 1: table 3.22's
    // MODULATE on RGBA. (40, 40, 30, 150 * 0.8 = 120).
    expect_color(unit0(classic(GL_COMBINE), GL_RGBA, kTexel), {40, 40, 30, 120});
    expect_color(unit0(classic(GL_COMBINE), GL_RGBA, kTexel),
                 unit0(classic(GL_MODULATE), GL_RGBA, kTexel));
}

TEST(TexEnvCombine, Replace) {
    expect_color(unit0(texture_previous_constant(GL_REPLACE, GL_REPLACE), GL_RGBA, kTexel), kTexel);
}

TEST(TexEnvCombine, Add) {
    // Arg0 + Arg1 with Arg1 = CONSTANT: (51 + 30, 102 + 180 -> 255, 153 + 90, 204 + 220 -> 255).
    TexEnv env = texture_previous_constant(GL_ADD, GL_ADD);
    env.source_rgb[1] = env.source_alpha[1] = GL_CONSTANT;
    expect_color(unit0(env, GL_RGBA, kTexel), {81, 255, 243, 255});
}

TEST(TexEnvCombine, AddSigned) {
    // Arg0 + Arg1 - 0.5: (51 + 200 - 127.5, 102 + 100 - 127.5, 153 + 50 - 127.5, 204 + 150 -
    // 127.5) = (123.5, 74.5, 75.5, 226.5).
    expect_color(unit0(texture_previous_constant(GL_ADD_SIGNED, GL_ADD_SIGNED), GL_RGBA, kTexel),
                 {123.5, 74.5, 75.5, 226.5});
}

TEST(TexEnvCombine, Interpolate) {
    // Arg0 * Arg2 + Arg1 * (1 - Arg2), Arg2 = CONSTANT's alpha 0.2 (Ac = 51 here):
    // R = 51 * 0.2 + 200 * 0.8 = 10.2 + 160 = 170.2, G = 20.4 + 80 = 100.4,
    // B = 30.6 + 40 = 70.6, A = 204 * 0.2 + 150 * 0.8 = 40.8 + 120 = 160.8.
    TexEnv env = texture_previous_constant(GL_INTERPOLATE, GL_INTERPOLATE);
    env.env_color = Color(30, 180, 90, 51);
    expect_color(unit0(env, GL_RGBA, kTexel), {170.2, 100.4, 70.6, 160.8});
}

TEST(TexEnvCombine, Subtract) {
    // Arg0 - Arg1: (51 - 200 -> 0, 102 - 100, 153 - 50, 204 - 150) = (0, 2, 103, 54).
    expect_color(unit0(texture_previous_constant(GL_SUBTRACT, GL_SUBTRACT), GL_RGBA, kTexel),
                 {0, 2, 103, 54});
}

TEST(TexEnvCombine, Modulate) {
    // Arg0 * Arg1: (200 * 0.2, 100 * 0.4, 50 * 0.6, 150 * 0.8) = (40, 40, 30, 120).
    expect_color(unit0(texture_previous_constant(GL_MODULATE, GL_MODULATE), GL_RGBA, kTexel),
                 {40, 40, 30, 120});
}

TEST(TexEnvCombine, ScalesMultiplyThenClamp) {
    // MODULATE x2: (80, 80, 60); alpha x4: 120 * 4 = 480 -> 255.
    TexEnv env = texture_previous_constant(GL_MODULATE, GL_MODULATE);
    env.rgb_scale = 2;
    env.alpha_scale = 4;
    expect_color(unit0(env, GL_RGBA, kTexel), {80, 80, 60, 255});
    // ADD_SIGNED x2 (scale after the bias): (247, 149, 151), alpha 226.5 * 2 -> 255.
    env = texture_previous_constant(GL_ADD_SIGNED, GL_ADD_SIGNED);
    env.rgb_scale = env.alpha_scale = 2;
    expect_color(unit0(env, GL_RGBA, kTexel), {247, 149, 151, 255});
    env.rgb_scale = 3;
    EXPECT_THROW(unit0(env, GL_RGBA, kTexel), std::invalid_argument);
}

TEST(TexEnvCombine, RgbOperands) {
    // ONE_MINUS_SRC_COLOR: (1 - t) * Cp = (0.8 * 200, 0.6 * 100, 0.4 * 50) = (160, 60, 20).
    TexEnv env = texture_previous_constant(GL_MODULATE, GL_REPLACE);
    env.operand_rgb[0] = GL_ONE_MINUS_SRC_COLOR;
    expect_color(unit0(env, GL_RGBA, kTexel), {160, 60, 20, 204});
    // SRC_ALPHA: the texel's alpha in every color channel; ONE_MINUS_SRC_ALPHA: 255 - 204.
    env = texture_previous_constant(GL_REPLACE, GL_REPLACE);
    env.operand_rgb[0] = GL_SRC_ALPHA;
    expect_color(unit0(env, GL_RGBA, kTexel), {204, 204, 204, 204});
    env.operand_rgb[0] = GL_ONE_MINUS_SRC_ALPHA;
    expect_color(unit0(env, GL_RGBA, kTexel), {51, 51, 51, 204});
}

TEST(TexEnvCombine, AlphaOperands) {
    TexEnv env = texture_previous_constant(GL_REPLACE, GL_REPLACE);
    env.operand_alpha[0] = GL_ONE_MINUS_SRC_ALPHA; // 255 - 204
    expect_color(unit0(env, GL_RGBA, kTexel), {51, 102, 153, 51});
    env.operand_alpha[0] = GL_SRC_COLOR; // not an alpha operand
    EXPECT_THROW(unit0(env, GL_RGBA, kTexel), std::invalid_argument);
}

TEST(TexEnvCombine, ConstantAndPrimarySources) {
    TexEnv env = texture_previous_constant(GL_REPLACE, GL_REPLACE);
    env.source_rgb[0] = GL_CONSTANT;
    env.source_alpha[0] = GL_PRIMARY_COLOR;
    // On a later unit previous and primary differ: REPLACE(PRIMARY) ignores previous.
    const Color previous(1, 2, 3, 4);
    expect_color(apply_texenv(env, GL_RGBA, previous, kTexel, kPrimary), {30, 180, 90, 150});
    env.source_rgb[0] = GL_PREVIOUS;
    expect_color(apply_texenv(env, GL_RGBA, previous, kTexel, kPrimary), {1, 2, 3, 150});
}

TEST(TexEnvCombine, CrossbarReadsAnotherUnitsTexel) {
    // ARB_texture_env_crossbar: TEXTURE1 is unit 1's texel whatever unit evaluates it.
    const Color units[2] = {kTexel, Color(7, 8, 9, 10)};
    TexEnv env = texture_previous_constant(GL_REPLACE, GL_REPLACE);
    env.source_rgb[0] = GL_TEXTURE1;
    env.source_alpha[0] = GL_TEXTURE0;
    expect_color(apply_texenv(env, GL_RGBA, kPrimary, kTexel, kPrimary, units, 2), {7, 8, 9, 204});
    env.source_rgb[0] = GL_TEXTURE2; // beyond the units given
    EXPECT_THROW(apply_texenv(env, GL_RGBA, kPrimary, kTexel, kPrimary, units, 2),
                 std::invalid_argument);
}

TEST(TexEnvCombine, OnlyTheArgumentsAFunctionReadsAreLookedUp) {
    // REPLACE reads Arg0 only, so an Arg1 naming a unit that does not exist is harmless.
    TexEnv env = texture_previous_constant(GL_REPLACE, GL_REPLACE);
    env.source_rgb[1] = GL_TEXTURE5;
    expect_color(unit0(env, GL_RGBA, kTexel), kTexel);
}

TEST(TexEnvCombine, BaseFormatActsOnlyThroughTheTexelExpansion) {
    // Table 3.21: an ALPHA texel is (0, 0, 0, A): MODULATE(TEXTURE, PREVIOUS) blackens the color
    // (unlike table 3.22's MODULATE on ALPHA, which keeps Cp).
    expect_color(unit0(classic(GL_COMBINE), GL_ALPHA, {0, 0, 0, 102}), {0, 0, 0, 60});
    expect_color(unit0(classic(GL_MODULATE), GL_ALPHA, {0, 0, 0, 102}), {200, 100, 50, 60});
}

// --- DOT3 and the slide's normal encoding -----------------------------------------------------

TEST(TexEnvNormals, EncodeIsOnePlusNHalvedTimes255) {
    // (n + 1) / 2 * 255: -1 -> 0, 0 -> 127.5, 1 -> 255, 0.6 -> 1.6 / 2 * 255 = 204.
    EXPECT_DOUBLE_EQ(encode_normal_component(-1.0), 0.0);
    EXPECT_DOUBLE_EQ(encode_normal_component(0.0), 127.5);
    EXPECT_DOUBLE_EQ(encode_normal_component(1.0), 255.0);
    EXPECT_DOUBLE_EQ(encode_normal_component(0.6), 204.0);
    EXPECT_EQ(encode_normal_byte(0.0), 128); // 127.5 rounds half away from zero
    EXPECT_EQ(encode_normal_byte(0.8), 230); // 229.5
    EXPECT_EQ(encode_normal_byte(-1.0), 0);
}

TEST(TexEnvNormals, ByteRoundTripIsWithinHalfAStep) {
    // Rounding to a byte moves the stored value by at most 0.5 units; decoding scales by
    // 2/255, so |decode(encode(n)) - n| <= 1/255.
    double worst = 0.0;
    for (int k = -1000; k <= 1000; ++k) {
        const double n = k / 1000.0;
        const Color c(encode_normal_byte(n), 0, 0, 255);
        worst = std::max(worst, std::abs(decode_normal(c).x - n));
    }
    EXPECT_LE(worst, 1.0 / 255.0 + 1e-12);
    EXPECT_GT(worst, 0.9 / 255.0); // and rounding does cost about that much
    // Exact encodings decode exactly.
    const glm::dvec3 n(0.6, 0.0, 0.8);
    const glm::dvec3 back =
        decode_normal({encode_normal_component(n.x), encode_normal_component(n.y),
                       encode_normal_component(n.z), 255});
    EXPECT_NEAR(glm::length(back - n), 0.0, 1e-12);
}

TEST(TexEnvNormals, Dot3OfEncodedNormalsIsTheirDotProduct) {
    // n = (0, 0, 1), l = (0.6, 0, 0.8): exact encodings (127.5, 127.5, 255) and
    // (204, 127.5, 229.5); 4 * ((0)(76.5) + 0 * 0 + (127.5)(102)) / 255^2 = 52020 / 65025 = 0.8.
    const Color n(127.5, 127.5, 255, 255), l(204, 127.5, 229.5, 255);
    EXPECT_NEAR(dot3_unclamped(n, l), 0.8, 1e-12);
    // Byte encodings (128, 128, 255) and (204, 128, 230): 4 * (0.5 * 76.5 + 0.5 * 0.5 +
    // 127.5 * 102.5) / 65025 = 4 * 13107.25 / 65025 = 52429 / 65025 = 0.806289...
    EXPECT_NEAR(dot3_unclamped(encode_normal({0, 0, 1}), encode_normal({0.6, 0, 0.8})),
                52429.0 / 65025.0, 1e-12);
    // Through COMBINE DOT3_RGB(TEXTURE = n, PRIMARY_COLOR = l): 0.8 * 255 = 204 in r, g, b;
    // alpha from COMBINE_ALPHA (REPLACE of the texel's 255).
    TexEnv env = combine(GL_DOT3_RGB, GL_REPLACE);
    env.source_rgb[1] = GL_PRIMARY_COLOR;
    expect_color(apply_texenv(env, GL_RGB, l, n, l), {204, 204, 204, 255});
    // Opposite normals: -1, clamped to 0.
    const Color down(127.5, 127.5, 0, 255);
    expect_color(apply_texenv(env, GL_RGB, down, n, down), {0, 0, 0, 255});
}

TEST(TexEnvNormals, Dot3RgbaPutsTheDotProductInAlphaWithAlphaScale) {
    // ARB_texture_env_dot3: alpha gets the dot product too (COMBINE_ALPHA ignored), each scaled
    // by its own scale: RGB 0.8 * 2 -> 1 (255), alpha 0.8 * 1 = 204.
    const Color n(127.5, 127.5, 255, 255), l(204, 127.5, 229.5, 17);
    TexEnv env = combine(GL_DOT3_RGBA, GL_SUBTRACT);
    env.source_rgb[1] = GL_PRIMARY_COLOR;
    env.rgb_scale = 2;
    expect_color(apply_texenv(env, GL_RGBA, l, n, l), {255, 255, 255, 204});
    env.combine_alpha = GL_DOT3_RGB; // not an alpha function, but ignored under DOT3_RGBA
    expect_color(apply_texenv(env, GL_RGBA, l, n, l), {255, 255, 255, 204});
    env.combine_rgb = GL_DOT3_RGB;
    EXPECT_THROW(apply_texenv(env, GL_RGBA, l, n, l), std::invalid_argument);
}

// --- chains of units --------------------------------------------------------------------------

namespace {
TexUnit unit(int format, const TexEnv &env, const Color &texel, bool enabled = true) {
    TexUnit u;
    u.enabled = enabled;
    u.base_format = format;
    u.env = env;
    u.texel = texel;
    return u;
}
} // namespace

TEST(TexEnvChain, TheSlidesLightMap) {
    // Slide "Light Maps - multitexture version": unit 0 DECAL with the brick (RGB, Cv = Cs),
    // unit 1 MODULATE with the light map (LUMINANCE 0.2): (10, 20, 30) * 0.2 = (2, 4, 6);
    // alpha: DECAL keeps Af = 150, MODULATE on LUMINANCE keeps it.
    const std::vector<TexUnit> units = {
        unit(GL_RGB, classic(GL_DECAL), {10, 20, 30, 255}),
        unit(GL_LUMINANCE, classic(GL_MODULATE), {51, 51, 51, 255})};
    expect_color(apply_texenv_chain(units, kPrimary), {2, 4, 6, 150});
}

TEST(TexEnvChain, UnitZeroStartsFromThePrimaryColorAndDisabledUnitsPassThrough) {
    EXPECT_EQ(apply_texenv_chain({}, kPrimary), kPrimary);
    // Unit 0 MODULATE by 0.2 -> (40, 20, 10, 30); unit 1 disabled (its REPLACE would give
    // the texel); unit 2 ADD LUMINANCE 60 -> (100, 80, 70, 30).
    const std::vector<TexUnit> units = {unit(GL_INTENSITY, classic(GL_MODULATE), {51, 51, 51, 51}),
                                        unit(GL_RGBA, classic(GL_REPLACE), {1, 2, 3, 4}, false),
                                        unit(GL_LUMINANCE, classic(GL_ADD), {60, 60, 60, 255})};
    expect_color(apply_texenv_chain(units, kPrimary), {100, 80, 70, 30});
}

TEST(TexEnvChain, PreviousIsTheLastUnitsResultAndCrossbarReadsOtherUnits) {
    // Unit 0: REPLACE(TEXTURE1) color, REPLACE(TEXTURE0) alpha -> (7, 8, 9, 204).
    // Unit 1: MODULATE(PREVIOUS, PRIMARY_COLOR): (7 * 200, 8 * 100, 9 * 50, 204 * 150) / 255.
    TexEnv first = texture_previous_constant(GL_REPLACE, GL_REPLACE);
    first.source_rgb[0] = GL_TEXTURE1;
    first.source_alpha[0] = GL_TEXTURE0;
    TexEnv second = texture_previous_constant(GL_MODULATE, GL_MODULATE);
    second.source_rgb[0] = second.source_alpha[0] = GL_PREVIOUS;
    second.source_rgb[1] = second.source_alpha[1] = GL_PRIMARY_COLOR;
    const std::vector<TexUnit> units = {unit(GL_RGBA, first, kTexel),
                                        unit(GL_RGBA, second, {7, 8, 9, 10})};
    expect_color(apply_texenv_chain(units, kPrimary),
                 {1400 / 255.0, 800 / 255.0, 450 / 255.0, 30600 / 255.0});
    // TEXTURE1 naming a disabled unit is not modelled.
    std::vector<TexUnit> disabled = units;
    disabled[1].enabled = false;
    EXPECT_THROW(apply_texenv_chain(disabled, kPrimary), std::invalid_argument);
}

// --- intervals --------------------------------------------------------------------------------

TEST(TexEnvRange, ExactInputsGiveTheIdealWidenedByTheDerivedLatitude) {
    const ColorRange texel{kTexel, kTexel}, previous{kPrimary, kPrimary};
    // MODULATE has a product: +-(128/255 + 1/1024) around the ideal (40, 40, 30, 120).
    const ColorRange m =
        apply_texenv_range(classic(GL_MODULATE), GL_RGBA, previous, texel, kPrimary);
    const double product = kTexEnvProductRounding + kTexEnvFloatArithmetic;
    for (int c = 0; c < 4; ++c) {
        const double ideal = Color(40, 40, 30, 120)[c];
        EXPECT_NEAR(m.lo[c], ideal - product, 1e-9);
        EXPECT_NEAR(m.hi[c], ideal + product, 1e-9);
    }
    // REPLACE and ADD have none: +-1/1024 only.
    const ColorRange r =
        apply_texenv_range(classic(GL_REPLACE), GL_RGBA, previous, texel, kPrimary);
    const ColorRange a = apply_texenv_range(classic(GL_ADD), GL_RGB, previous, texel, kPrimary);
    for (int c = 0; c < 4; ++c) {
        EXPECT_NEAR(r.hi[c] - r.lo[c], 2 * kTexEnvFloatArithmetic, 1e-9);
        EXPECT_NEAR(r.lo[c], kTexel[c] - kTexEnvFloatArithmetic, 1e-9);
    }
    // ADD on RGB: (251, 202, 203, Ap = 150), none clamped.
    for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(a.lo[c], Color(251, 202, 203, 150)[c] - kTexEnvFloatArithmetic, 1e-9);
}

TEST(TexEnvRange, ChainAddsTheFramebufferRoundingAndClamps) {
    // One MODULATE unit: +-(128/255 + 1/1024 + 0.5); a channel at 255 cannot exceed 255.
    const std::vector<TexUnit> units = {unit(GL_RGBA, classic(GL_MODULATE), {255, 51, 102, 255})};
    // Ideal (200, 20, 20, 150).
    const ColorRange r = apply_texenv_chain_range(units, {255, 100, 50, 150});
    const double slack = kTexEnvProductRounding + kTexEnvFloatArithmetic + kFramebufferRounding;
    EXPECT_NEAR(r.lo[0], 255 - slack, 1e-9);
    EXPECT_DOUBLE_EQ(r.hi[0], 255);
    EXPECT_NEAR(r.lo[1], 20 - slack, 1e-9);
    EXPECT_NEAR(r.hi[1], 20 + slack, 1e-9);
    expect_inside(apply_texenv_chain(units, {255, 100, 50, 150}), r);
}

TEST(TexEnvRange, InputIntervalsPropagateThroughProducts) {
    // previous R in [199, 201] times texel 0.2: [39.8, 40.2], then +-(128/255 + 1/1024).
    const ColorRange previous{{199, 100, 50, 150}, {201, 100, 50, 150}};
    const ColorRange texel{kTexel, kTexel};
    const ColorRange r =
        apply_texenv_range(classic(GL_MODULATE), GL_RGBA, previous, texel, kPrimary);
    const double e = kTexEnvProductRounding + kTexEnvFloatArithmetic;
    EXPECT_NEAR(r.lo[0], 39.8 - e, 1e-9);
    EXPECT_NEAR(r.hi[0], 40.2 + e, 1e-9);
}

TEST(TexEnvRange, ScalesAmplifyTheInputInterval) {
    // ADD_SIGNED(TEXTURE, PREVIOUS) x4: R: (120 + [20, 22] - 127.5) * 4 = [50, 58], +-1/1024
    // (the input width 2 became 8); G: (102 + [99, 101] - 127.5) * 4 = [294, 302] -> 255;
    // B: (153 + [49, 51] - 127.5) * 4 = [298, 306] -> 255.
    TexEnv env = texture_previous_constant(GL_ADD_SIGNED, GL_REPLACE);
    env.rgb_scale = 4;
    const ColorRange previous{{20, 99, 49, 150}, {22, 101, 51, 150}};
    const Color t(120, 102, 153, 204);
    const ColorRange r = apply_texenv_range(env, GL_RGBA, previous, {t, t}, kPrimary);
    EXPECT_NEAR(r.lo[0], 50 - kTexEnvFloatArithmetic, 1e-9);
    EXPECT_NEAR(r.hi[0], 58 + kTexEnvFloatArithmetic, 1e-9);
    EXPECT_DOUBLE_EQ(r.lo[1], 255);
    EXPECT_DOUBLE_EQ(r.hi[2], 255);
}

TEST(TexEnvRange, Dot3CentresBeforeMultiplying) {
    // Arg0 R in [127, 128] (G = B = 127.5), Arg1 = (0, 127.5, 127.5): the term
    // (R - 127.5)(0 - 127.5) lies in [-63.75, 63.75]; 4 / 255 of it is [-1, 1] units, so the
    // result is [0, 1] after the clamp (+1/1024). Multiplying uncentred [0, 255] values and
    // subtracting afterwards would get the sign of the term wrong at R = 127.
    TexEnv env = combine(GL_DOT3_RGB, GL_REPLACE);
    env.source_rgb[1] = GL_PRIMARY_COLOR;
    const ColorRange n{{127, 127.5, 127.5, 255}, {128, 127.5, 127.5, 255}};
    const Color l(0, 127.5, 127.5, 255);
    const ColorRange r = apply_texenv_range(env, GL_RGB, {l, l}, n, l);
    EXPECT_DOUBLE_EQ(r.lo[0], 0.0);
    EXPECT_NEAR(r.hi[0], 1.0 + kTexEnvFloatArithmetic, 1e-9);
    // No product rounding for DOT3 (Mesa never runs it at 8 bits): exact input, +-1/1024.
    const Color n0(127.5, 127.5, 255, 255), l0(204, 127.5, 229.5, 255);
    const ColorRange e = apply_texenv_range(env, GL_RGB, {l0, l0}, {n0, n0}, l0);
    EXPECT_NEAR(e.lo[0], 204 - kTexEnvFloatArithmetic, 1e-9);
    EXPECT_NEAR(e.hi[0], 204 + kTexEnvFloatArithmetic, 1e-9);
}

TEST(TexEnvRange, InterpolateCountsItsWeightOnce) {
    // DECAL on RGBA with texel alpha in [51, 52] and Cs = 0, Cp = 255: Cv = 255 (1 - As):
    // [203, 204] exactly (corner evaluation); interval arithmetic that used As twice
    // would give [203 - ..., 204 + ...] wider by the cross term.
    const ColorRange texel{{0, 0, 0, 51}, {0, 0, 0, 52}};
    const Color white(255, 255, 255, 255);
    const ColorRange r =
        apply_texenv_range(classic(GL_DECAL), GL_RGBA, {white, white}, texel, white);
    const double e = kTexEnvProductRounding + kTexEnvFloatArithmetic;
    EXPECT_NEAR(r.lo[0], 203 - e, 1e-9);
    EXPECT_NEAR(r.hi[0], 204 + e, 1e-9);
}

TEST(TexEnvRange, RandomSetupsContainTheIdealOfEveryPointOfTheirInputs) {
    // Soundness of the interval evaluation: for random environments (every mode, function,
    // source, operand, scale, base format) and random input boxes, the ideal at random points
    // of the box lies inside the range.
    std::mt19937 rng(1234);
    const int modes[] = {GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD, GL_COMBINE};
    const int formats[] = {GL_ALPHA,     GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                           GL_INTENSITY, GL_RGB,       GL_RGBA};
    const int rgb_fns[] = {GL_REPLACE,     GL_MODULATE, GL_ADD,      GL_ADD_SIGNED,
                           GL_INTERPOLATE, GL_SUBTRACT, GL_DOT3_RGB, GL_DOT3_RGBA};
    const int sources[] = {GL_TEXTURE,  GL_TEXTURE0,      GL_TEXTURE1,
                           GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS};
    const int rgb_ops[] = {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA,
                           GL_ONE_MINUS_SRC_ALPHA};
    const double scales[] = {1, 2, 4};
    auto pick = [&](const auto &array) {
        return array[std::uniform_int_distribution<size_t>(0, std::size(array) - 1)(rng)];
    };
    std::uniform_real_distribution<double> byte(0, 255), width(0, 3), unit_interval(0, 1);
    auto box = [&] {
        ColorRange r;
        for (int c = 0; c < 4; ++c) {
            r.lo[c] = byte(rng);
            r.hi[c] = std::min(255.0, r.lo[c] + width(rng));
        }
        return r;
    };
    auto point_in = [&](const ColorRange &r) {
        Color p;
        for (int c = 0; c < 4; ++c)
            p[c] = r.lo[c] + (r.hi[c] - r.lo[c]) * unit_interval(rng);
        return p;
    };
    int checked = 0;
    for (int trial = 0; trial < 4000; ++trial) {
        TexEnv env;
        env.mode = pick(modes);
        const int format = pick(formats);
        if (!texenv_defined(env.mode, format)) continue;
        env.env_color = point_in(box());
        env.combine_rgb = pick(rgb_fns);
        env.combine_alpha = pick(rgb_fns);
        if (env.combine_alpha == GL_DOT3_RGB || env.combine_alpha == GL_DOT3_RGBA)
            env.combine_alpha = GL_INTERPOLATE;
        for (int i = 0; i < 3; ++i) {
            env.source_rgb[i] = pick(sources);
            env.source_alpha[i] = pick(sources);
            env.operand_rgb[i] = pick(rgb_ops);
            env.operand_alpha[i] = pick(rgb_ops) & 1 ? GL_ONE_MINUS_SRC_ALPHA : GL_SRC_ALPHA;
        }
        env.rgb_scale = pick(scales);
        env.alpha_scale = pick(scales);
        const ColorRange previous = box(), texel = box();
        const ColorRange units[2] = {texel, box()};
        const Color primary = point_in(box());
        const ColorRange range =
            apply_texenv_range(env, format, previous, texel, primary, units, 2);
        for (int k = 0; k < 8; ++k) {
            const Color p = point_in(previous), t = point_in(texel);
            const Color u[2] = {t, point_in(units[1])};
            expect_inside(apply_texenv(env, format, p, t, primary, u, 2), range);
        }
        ++checked;
    }
    EXPECT_GT(checked, 3000);
}

// --- one path: the scene evaluates units through the same chain -----------------------------

namespace {
// A 1x1 RGBA texture (NEAREST reads exactly its texel) and a scene quad filling an 8x8
// viewport, primary colour kPrimary.
std::shared_ptr<const Texture> one_texel(const Color &c) {
    const std::uint8_t t[4] = {static_cast<std::uint8_t>(c.r), static_cast<std::uint8_t>(c.g),
                               static_cast<std::uint8_t>(c.b), static_cast<std::uint8_t>(c.a)};
    return std::make_shared<const Texture>(make_texture_2d(1, 1, 4, t));
}
SceneUnit scene_unit(const Color &texel, const TexEnv &env) {
    SceneUnit u;
    u.enabled = true;
    u.texture = one_texel(texel);
    u.sampler.min_filter = u.sampler.mag_filter = GL_NEAREST;
    u.env = env;
    return u;
}
void add_viewport_quad(Scene &scene, const SceneState &state) {
    RasterVertex v[4];
    const double xy[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int k = 0; k < 4; ++k) {
        v[k].clip = {xy[k][0], xy[k][1], 0, 1};
        for (int c = 0; c < 4; ++c)
            v[k].attr[kColorAttribute + c] = kPrimary[c];
        for (int u = 0; u < kSceneUnits; ++u)
            v[k].attr[texcoord_attribute(u) + 3] = 1; // q
    }
    scene.add_quad(v, state);
}
// Unit 0: COMBINE, RGB REPLACE of GL_TEXTURE1 (ARB_texture_env_crossbar), alpha REPLACE of its
// own texture.
TexEnv replace_with_texture1() {
    TexEnv env = combine(GL_REPLACE, GL_REPLACE);
    env.source_rgb[0] = GL_TEXTURE1;
    return env;
}
} // namespace

TEST(TexEnvScene, ATexture1SourceOnADisabledUnitIsRefusedAsTheChainDocuments) {
    // texenv.hpp: a GL_TEXTUREn source naming a disabled unit has no defined result and
    // throws. The scene used to run its own loop over the units, handing every unit's texel
    // (0 for a disabled one) without saying which were enabled, so unit 0 read unit 1's
    // "texel" 0 and the scene expected black where GL's result is undefined.
    Scene scene(Viewport{0, 0, 8, 8}, Color(0, 0, 0, 255));
    SceneState state;
    state.units[0] = scene_unit({10, 20, 30, 40}, replace_with_texture1());
    state.units[1] = scene_unit({200, 150, 100, 50}, classic(GL_MODULATE));
    state.units[1].enabled = false;
    try {
        add_viewport_quad(scene, state);
        FAIL() << "a GL_TEXTURE1 source on a disabled unit was accepted; the scene expects "
               << scene.ideal(4, 4).r << " in red";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("GL_TEXTURE1"), std::string::npos) << e.what();
    }
    // The chain refuses the same units.
    std::vector<TexUnit> units = {unit(GL_RGBA, replace_with_texture1(), {10, 20, 30, 40}),
                                  unit(GL_RGBA, classic(GL_MODULATE), {200, 150, 100, 50}, false)};
    EXPECT_THROW(apply_texenv_chain(units, kPrimary), std::invalid_argument);
}

TEST(TexEnvScene, IdealAndBoundsAreTheChainsOwn) {
    // Unit 0 reads unit 1's texel (crossbar), unit 1 MODULATEs by its own, unit 2 BLENDs with
    // the environment colour: the scene's ideal is apply_texenv_chain's, and its bounds are
    // the chain's range around the primary colour's own interval (float colour latitude; a
    // full-pixel quad has no snapping slack at pixel centres) plus the framebuffer rounding.
    Scene scene(Viewport{0, 0, 8, 8}, Color(0, 0, 0, 255));
    SceneState state;
    const Color t0(10, 20, 30, 40), t1(200, 150, 100, 50), t2(51, 102, 153, 204);
    state.units[0] = scene_unit(t0, replace_with_texture1());
    state.units[1] = scene_unit(t1, classic(GL_MODULATE));
    state.units[2] = scene_unit(t2, classic(GL_BLEND));
    add_viewport_quad(scene, state);
    const std::vector<TexUnit> units = {unit(GL_RGBA, replace_with_texture1(), t0),
                                        unit(GL_RGBA, classic(GL_MODULATE), t1),
                                        unit(GL_RGBA, classic(GL_BLEND), t2)};
    const Color want = apply_texenv_chain(units, kPrimary);
    const ColorRange chain = apply_texenv_chain_range(units, kPrimary);
    const ColorRange got = scene.bounds(4, 4);
    for (int c = 0; c < 4; ++c) {
        EXPECT_NEAR(scene.ideal(4, 4)[c], want[c], 1e-9) << "channel " << c;
        EXPECT_LE(got.lo[c], chain.lo[c]) << "channel " << c;
        EXPECT_GE(got.hi[c], chain.hi[c]) << "channel " << c;
        // The primary colour's latitude is far below one byte: the bounds stay within 0.01 of
        // the chain's (a one-step change of any input is still rejected).
        EXPECT_NEAR(got.lo[c], chain.lo[c], 0.01) << "channel " << c;
        EXPECT_NEAR(got.hi[c], chain.hi[c], 0.01) << "channel " << c;
    }
    // Unit 0's RGB is unit 1's texel, then times it (t1 * t1 / 255), then BLEND by t2.
    const double r1 = 200.0 * 200.0 / 255.0;
    EXPECT_NEAR(want.r, r1 * (1 - 51 / 255.0) + kEnvColor.r * 51 / 255.0, 1e-9);
}

// --- a second pass blended over a first (the multipass light map) -----------------------------

TEST(BlendedScene, ZeroSrcColorMultipliesTheStoredBytesWhereTheSameShapeShows) {
    // First pass: the quad with texel (200, 100, 50, 255) under REPLACE; second pass: the same
    // quad with texel (128, 255, 0, 255): glBlendFunc(GL_ZERO, GL_SRC_COLOR) gives dst * src.
    auto first = std::make_shared<Scene>(Viewport{0, 0, 8, 8}, Color(0, 0, 0, 255));
    auto second = std::make_shared<Scene>(Viewport{0, 0, 8, 8}, Color(0, 0, 0, 255));
    SceneState a, b;
    a.units[0] = scene_unit({200, 100, 50, 255}, classic(GL_REPLACE));
    b.units[0] = scene_unit({128, 255, 0, 255}, classic(GL_REPLACE));
    add_viewport_quad(*first, a);
    add_viewport_quad(*second, b);
    const BlendedScene blended(first, second, GL_ZERO, GL_SRC_COLOR, 0);
    const Color want(200 * 128 / 255.0, 100, 0, 255);
    const ColorRange r = blended.bounds(3, 3);
    for (int c = 0; c < 4; ++c) {
        EXPECT_NEAR(blended.ideal(3, 3)[c], want[c], 1e-9) << "channel " << c;
        // src within 0.5 (+ the texenv's float latitude) of its value, one 8-bit product
        // (128/255), the final rounding (0.5): 200 * 0.5 / 255 + 128/255 + 0.5 ~ 1.4 at most.
        EXPECT_LE(r.lo[c], want[c]);
        EXPECT_GE(r.hi[c], want[c]);
        EXPECT_LT(r.hi[c] - r.lo[c], 2 * 1.41) << "channel " << c;
    }
    // Where the first pass shows another shape (here: none, shape 1), the second pass fails
    // the depth test and the first pass stays.
    const BlendedScene elsewhere(first, second, GL_ZERO, GL_SRC_COLOR, 1);
    EXPECT_NEAR(elsewhere.ideal(3, 3).r, 200, 1e-9);
    EXPECT_THROW(BlendedScene(first, second, GL_SRC_COLOR, GL_ZERO, 0), std::invalid_argument);
}

// --- shaders/bump.frag's formula (Shading::bump_diffuse) --------------------------------------

TEST(BumpShading, IsTheNormalMapsDotTheNormalizedLightTimesTheBase) {
    // n encoded (0.6, 0, 0.8) -> bytes (n + 1) / 2 * 255; l = (0, 0, 0.5) encoded, not unit:
    // the shader normalizes it, so n . l^ = 0.8 (DOT3 would give 0.4); base (200, 100, 50, 255).
    const Color n(encode_normal_component(0.6), encode_normal_component(0),
                  encode_normal_component(0.8), 255);
    const Color l(127.5, 127.5, encode_normal_component(0.5), 255);
    Scene scene(Viewport{0, 0, 8, 8}, Color(0, 0, 0, 255));
    SceneState state;
    state.shading = Shading::bump_diffuse;
    state.units[0] = scene_unit({0, 0, 0, 0}, classic(GL_REPLACE));
    state.units[1] = scene_unit({200, 100, 50, 255}, classic(GL_REPLACE));
    // 1x1 textures hold bytes: use the nearest bytes of n and check against them exactly.
    const Color nb = glm::round(n);
    state.units[0].texture = one_texel(nb);
    RasterVertex v[4];
    const double xy[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int k = 0; k < 4; ++k) {
        v[k].clip = {xy[k][0], xy[k][1], 0, 1};
        for (int c = 0; c < 4; ++c)
            v[k].attr[kColorAttribute + c] = l[c];
        for (int u = 0; u < kSceneUnits; ++u)
            v[k].attr[texcoord_attribute(u) + 3] = 1;
    }
    scene.add_quad(v, state);
    const glm::dvec3 nd = glm::dvec3(nb) / 127.5 - 1.0;
    const double d = glm::dot(nd, glm::dvec3(0, 0, 1));
    EXPECT_NEAR(d, 0.8, 0.01);
    const Color ideal = scene.ideal(4, 4);
    EXPECT_NEAR(ideal.r, d * 200, 1e-9);
    EXPECT_NEAR(ideal.g, d * 100, 1e-9);
    EXPECT_NEAR(ideal.a, 255, 1e-9);
    // The bounds: the primary colour's tiny latitude through the normalization, the
    // framebuffer's 0.5: within a byte of the ideal, and DOT3's unnormalized 0.4 * 200 far out.
    const ColorRange r = scene.bounds(4, 4);
    EXPECT_LE(r.lo.r, ideal.r);
    EXPECT_GE(r.hi.r, ideal.r);
    EXPECT_LT(r.hi.r - r.lo.r, 2.0);
    EXPECT_GT(r.lo.r, 0.5 * 200);
}
