// Level of detail and mipmap filtering against values worked out by hand: rho and the spec's
// bounds on its approximations, the slide's d = log2 sqrt(A), bias and clamps, the level each
// min filter reads (BASE/MAX_LEVEL too), trilinear and 3D quadlinear values, and the bounds
// over a lambda range, which must reject a one-token change of the min filter.
#include "ref/anisotropic.hpp"
#include "ref/expectation.hpp"
#include "ref/filter.hpp"
#include "ref/gl_tokens.hpp"
#include "ref/lod.hpp"
#include "ref/mipmap.hpp"
#include "ref/precision.hpp"
#include "ref/projective.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <stdexcept>
#include <vector>

using namespace gt::ref;

namespace {
// A 2D texture whose level l is filled with the single gray value values[l].
Texture uniform_levels(int width, int height, std::initializer_list<int> values) {
    Texture tex;
    tex.target = GL_TEXTURE_2D;
    tex.base_format = GL_RGB;
    tex.faces.resize(1);
    int w = width, h = height;
    for (int v : values) {
        Level l;
        l.width = w;
        l.height = h;
        const auto b = static_cast<std::uint8_t>(v);
        l.texels.assign(static_cast<size_t>(w) * h, Texel(b, b, b, 255));
        tex.faces[0].push_back(l);
        w = std::max(1, w / 2);
        h = std::max(1, h / 2);
    }
    return tex;
}
Sampler with_min(int min_filter) {
    Sampler s;
    s.min_filter = min_filter;
    s.mag_filter = GL_LINEAR;
    return s;
}
} // namespace

TEST(Lod, RhoIsTheLongerDerivativeInTexels) {
    // s changes by 1/32 per pixel along x on a 64-wide texture: 2 texels per pixel; t by 1/64
    // along y on a 32-high one: 0.5 texel. rho = max(2, 0.5) = 2, lambda = 1.
    const TexelDerivatives d =
        texel_derivatives({1.0 / 32, 0, 0}, {0, 1.0 / 64, 0}, 2, {64, 32, 1});
    EXPECT_DOUBLE_EQ(d.dx.x, 2.0);
    EXPECT_DOUBLE_EQ(d.dy.y, 0.5);
    EXPECT_DOUBLE_EQ(rho_exact(d), 2.0);
    EXPECT_DOUBLE_EQ(lambda_from_rho(rho_exact(d), Sampler{}), 1.0);
    // A rotated footprint: dx = (3, 4) texels has length 5.
    EXPECT_DOUBLE_EQ(rho_exact({{3, 4, 0}, {0, 1, 0}}), 5.0);
}

TEST(Lod, SpecBoundsOnRhoApproximations) {
    // dx = (3, 4), dy = (-1, 2): m_u = max(3, 1) = 3, m_v = max(4, 2) = 4. Any conforming
    // f lies in [max(3, 4), 3 + 4] = [4, 7]; the exact rho 5 is inside.
    const TexelDerivatives d{{3, 4, 0}, {-1, 2, 0}};
    EXPECT_DOUBLE_EQ(rho_lower(d), 4.0);
    EXPECT_DOUBLE_EQ(rho_upper(d), 7.0);
    EXPECT_GE(rho_exact(d), rho_lower(d));
    EXPECT_LE(rho_exact(d), rho_upper(d));
}

TEST(Lod, SlideAreaFormula) {
    // A pixel covering a 4 x 4 texel square: A = 16, b = sqrt(A) = 4, d = log2 4 = 2.
    EXPECT_DOUBLE_EQ(lod_area({{4, 0, 0}, {0, 4, 0}}), 2.0);
    // A 8 x 2 footprint: A = 16 again, d = 2, though GL's rho = 8 gives lambda = 3: the area
    // formula blurs less along the long axis and more along the short one ("overblur").
    const TexelDerivatives stretched{{8, 0, 0}, {0, 2, 0}};
    EXPECT_DOUBLE_EQ(lod_area(stretched), 2.0);
    EXPECT_DOUBLE_EQ(std::log2(rho_exact(stretched)), 3.0);
    // A sheared parallelogram: dx = (2, 0), dy = (1, 2): area |2*2 - 0*1| = 4, d = 1.
    EXPECT_DOUBLE_EQ(lod_area({{2, 0, 0}, {1, 2, 0}}), 1.0);
}

TEST(Lod, BiasIsClampedThenLambdaIsClampedToMinMaxLod) {
    Sampler s;
    s.lod_bias = 1.5;
    EXPECT_DOUBLE_EQ(lambda_from_rho(4.0, s), 2.0 + 1.5);
    s.lod_bias = 40; // clamped to max_lod_bias = 16
    EXPECT_DOUBLE_EQ(lambda_from_rho(1.0, s), 16.0);
    s.lod_bias = 0;
    s.min_lod = 0.25;
    s.max_lod = 2.5;
    EXPECT_DOUBLE_EQ(lambda_from_rho(1.0, s), 0.25); // log2 1 = 0 < min_lod
    EXPECT_DOUBLE_EQ(lambda_from_rho(64.0, s), 2.5); // 6 > max_lod
    EXPECT_DOUBLE_EQ(lambda_from_rho(0.0, s), 0.25); // log2 0 = -inf
}

TEST(Lod, Log2SeriesIsWithinItsTruncationBound) {
    // log2_series leaves out the series from 2 z^15 / 15 / ln 2 on (< 6.4e-13, lod.hpp); its
    // dozen double roundings add < 2e-13 at exponents up to 1023. So 1e-12 against libm.
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> mantissa(1, 2);
    std::uniform_int_distribution<int> exponent(-1021, 1023);
    double worst = 0;
    for (int n = 0; n < 100000; ++n) {
        const double x = std::ldexp(mantissa(rng), exponent(rng));
        worst = std::max(worst, std::abs(log2_series(x) - std::log2(x)));
    }
    // The worst |z| is at the split m = sqrt 2: both sides of it.
    for (double m = 1.4142135623730951 - 1e-6; m < 1.4142135623730951 + 1e-6; m += 1e-8)
        worst = std::max(worst, std::abs(log2_series(m) - std::log2(m)));
    EXPECT_LT(worst, 1e-12);
    for (int e = -1022; e <= 1023; ++e)
        ASSERT_EQ(log2_series(std::ldexp(1.0, e)), e); // z = 0: exact
    // Zero, subnormals, infinity, negatives and NaN are libm's.
    EXPECT_EQ(log2_series(0.0), -HUGE_VAL);
    EXPECT_EQ(log2_series(HUGE_VAL), HUGE_VAL);
    EXPECT_EQ(log2_series(1e-310), std::log2(1e-310));
    EXPECT_TRUE(std::isnan(log2_series(-1.0)));
    EXPECT_TRUE(std::isnan(log2_series(std::nan(""))));
}

TEST(Lod, LambdaFourAtATimeEqualsOneAtATime) {
    // lambda_from_rho_squared_n's AVX2 lanes repeat lambda_from_rho_squared's operations: equal
    // bit for bit, through bias and both clamps, and special values fall back to it.
    std::mt19937_64 rng(6);
    std::uniform_real_distribution<double> exponent(-40, 40);
    for (int trial = 0; trial < 200; ++trial) {
        Sampler smp;
        smp.lod_bias = trial % 3 ? 0.0 : exponent(rng) / 8;
        if (trial % 2) {
            smp.min_lod = exponent(rng) / 10;
            smp.max_lod = smp.min_lod + std::abs(exponent(rng)) / 10;
        }
        constexpr int kCount = 37;
        double rho2[kCount], lambda[kCount];
        for (int k = 0; k < kCount; ++k)
            rho2[k] = std::exp2(exponent(rng));
        if (trial % 5 == 0) rho2[trial % kCount] = trial % 2 ? 0.0 : HUGE_VAL;
        lambda_from_rho_squared_n(rho2, kCount, smp, lambda);
        for (int k = 0; k < kCount; ++k)
            ASSERT_EQ(lambda[k], lambda_from_rho_squared(rho2[k], smp)) << "rho^2 " << rho2[k];
    }
}

TEST(Lod, FastLambdaWithinItsDerivedError) {
    // lambda_from_rho_squared_fast_n takes log2 of the mantissa in float: within
    // kFastLambdaError (2^-22, derived in lod_simd.cpp) of the exact lambda (long double log2),
    // through bias and clamps, on rho^2 over float's whole normal range and both sides of the
    // split at sqrt 2; out of that range (and for zero, infinity, NaN) it is
    // lambda_from_rho_squared bit for bit. A coefficient of its series set to zero, or the
    // split left out, moves it past the bound.
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> exponent(-125, 127), mantissa(1, 2), bias(-3, 3);
    double worst = 0;
    long fast_lanes = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        Sampler smp;
        smp.lod_bias = trial % 3 ? 0.0 : bias(rng);
        if (trial % 4 == 1) {
            smp.min_lod = bias(rng);
            smp.max_lod = smp.min_lod + std::abs(bias(rng));
        }
        constexpr int kCount = 19; // two groups of eight and three left over
        double rho2[kCount], lambda[kCount];
        for (int k = 0; k < kCount; ++k) {
            const double m = trial % 7 == 0
                                 ? 1.4142135623730951 * (1 + (mantissa(rng) - 1.5) * 1e-6)
                                 : mantissa(rng);
            rho2[k] = std::ldexp(m, static_cast<int>(exponent(rng)));
        }
        if (trial % 50 == 0) rho2[trial % 16] = trial % 100 ? 0.0 : HUGE_VAL;
        if (trial % 50 == 25) rho2[trial % 16] = std::ldexp(1.0, trial % 2 ? -140 : 130);
        lambda_from_rho_squared_fast_n(rho2, kCount, smp, lambda);
        for (int k = 0; k < kCount; ++k) {
            const float f = static_cast<float>(rho2[k]);
            if (!(std::isnormal(f) && std::isfinite(f))) { // out of float's range: exact
                const double exact = lambda_from_rho_squared(rho2[k], smp);
                ASSERT_TRUE(lambda[k] == exact || (std::isnan(lambda[k]) && std::isnan(exact)))
                    << "rho^2 " << rho2[k];
                continue;
            }
            const long double exact = std::clamp(
                0.5L * std::log2(static_cast<long double>(rho2[k])) +
                    std::clamp(smp.lod_bias, -smp.max_lod_bias, smp.max_lod_bias),
                static_cast<long double>(smp.min_lod), static_cast<long double>(smp.max_lod));
            worst = std::max(worst, static_cast<double>(std::abs(lambda[k] - exact)));
            ++fast_lanes;
        }
    }
    EXPECT_GT(fast_lanes, 300000);
    EXPECT_LE(worst, kFastLambdaError);
    std::printf("fast lambda: worst error %.3g (bound %.3g) over %ld lambdas\n", worst,
                kFastLambdaError, fast_lanes);
}

TEST(Lod, RangeSpansTheRhoBoundsAndLog2Precision) {
    // dx = (2, 2) texels: rho in [2, 4] per the spec, so lambda in [1, 2], +- kLodPrecision
    // (log2) and kMipWeightPrecision (the weight between levels).
    const TexelDerivatives d{{2, 2, 0}, {0, 0, 0}};
    const LodRange r = lambda_range(&d, 1, Sampler{});
    EXPECT_DOUBLE_EQ(r.lo, 1.0 - kLodPrecision - kMipWeightPrecision);
    EXPECT_DOUBLE_EQ(r.hi, 2.0 + kLodPrecision + kMipWeightPrecision);
    // Two candidates (per-quad differences): the union. The first has rho in [1, 1 + 1], the
    // second in [max(8, 1), 8 + 1]: lambda from log2 1 = 0 to log2 9.
    const TexelDerivatives both[2] = {{{1, 0, 0}, {0, 1, 0}}, {{8, 0, 0}, {0, 1, 0}}};
    const LodRange u = lambda_range(both, 2, Sampler{});
    EXPECT_DOUBLE_EQ(u.lo, 0.0 - kLodPrecision - kMipWeightPrecision);
    EXPECT_DOUBLE_EQ(u.hi, std::log2(9.0) + kLodPrecision + kMipWeightPrecision);
}

TEST(Lod, TheWeightPrecisionSurvivesTheClamps) {
    // MIN_LOD = MAX_LOD = 0.25 pins lambda; the 8-bit weight between levels may still be off.
    Sampler s;
    s.min_lod = s.max_lod = 0.25;
    const TexelDerivatives d{{8, 0, 0}, {0, 8, 0}};
    const LodRange r = lambda_range(&d, 1, s);
    EXPECT_DOUBLE_EQ(r.lo, 0.25 - kMipWeightPrecision);
    EXPECT_DOUBLE_EQ(r.hi, 0.25 + kMipWeightPrecision);
}

TEST(MipLevels, LastLevelIsLog2OfTheLargestSideCappedByMaxLevel) {
    const Texture tex = uniform_levels(16, 4, {0, 1, 2, 3, 4});
    Sampler s = with_min(GL_LINEAR_MIPMAP_LINEAR);
    EXPECT_EQ(last_mip_level(tex, s), 4); // 16x4 8x2 4x1 2x1 1x1
    s.max_level = 2;
    EXPECT_EQ(last_mip_level(tex, s), 2);
    s.max_level = 1000;
    s.base_level = 1; // level 1 is 8x2: p = log2(8) + 1 = 4
    EXPECT_EQ(last_mip_level(tex, s), 4);
}

TEST(MipLevels, IncompleteTexturesAreNamed) {
    const Texture one_level = uniform_levels(8, 8, {10});
    EXPECT_NO_THROW(check_complete(one_level, with_min(GL_LINEAR)));
    try {
        check_complete(one_level, with_min(GL_LINEAR_MIPMAP_NEAREST));
        FAIL() << "a mipmapped filter on one level must be incomplete";
    } catch (const std::invalid_argument &e) {
        EXPECT_STREQ(e.what(), "texture incomplete: min filter GL_LINEAR_MIPMAP_NEAREST needs "
                               "level 1 (4x4), the texture has 1 levels");
    }
    Sampler capped = with_min(GL_LINEAR_MIPMAP_NEAREST);
    capped.max_level = 0; // GL_TEXTURE_MAX_LEVEL 0 makes one level complete
    EXPECT_NO_THROW(check_complete(one_level, capped));
}

TEST(MipLevels, EachMinFilterReadsTheLevelsOfTheSpec) {
    // Levels 0..3 of a 8x8 texture hold 0, 40, 80, 120.
    const Texture tex = uniform_levels(8, 8, {0, 40, 80, 120});
    // NEAREST_MIPMAP_*: d = ceil(lambda + 1/2) - 1: lambda 1.2 -> 1, 1.5 -> 1, 1.6 -> 2.
    const Sampler nn = with_min(GL_NEAREST_MIPMAP_NEAREST);
    EXPECT_EQ(choose_levels(tex, nn, 1.2).level_a, 1);
    EXPECT_EQ(choose_levels(tex, nn, 1.5).level_a, 1);
    EXPECT_EQ(choose_levels(tex, nn, 1.6).level_a, 2);
    EXPECT_EQ(choose_levels(tex, nn, 9.0).level_a, 3); // clamped to q = 3
    EXPECT_EQ(choose_levels(tex, nn, 1.2).filter, GL_NEAREST);
    EXPECT_EQ(choose_levels(tex, with_min(GL_LINEAR_MIPMAP_NEAREST), 1.2).filter, GL_LINEAR);
    // *_MIPMAP_LINEAR: d1 = floor(lambda), d2 = d1 + 1, weight frac(lambda): 1.25 -> 1 and 2.
    const LevelChoice ll = choose_levels(tex, with_min(GL_LINEAR_MIPMAP_LINEAR), 1.25);
    EXPECT_EQ(ll.level_a, 1);
    EXPECT_EQ(ll.level_b, 2);
    EXPECT_DOUBLE_EQ(ll.weight_b, 0.25);
    EXPECT_DOUBLE_EQ(sample_lod(tex, with_min(GL_LINEAR_MIPMAP_LINEAR), 0, {0.5, 0.5, 0}, 1.25).r,
                     0.75 * 40 + 0.25 * 80);
    EXPECT_DOUBLE_EQ(sample_lod(tex, with_min(GL_NEAREST_MIPMAP_LINEAR), 0, {0.5, 0.5, 0}, 3.5).r,
                     120); // beyond q: level q alone
    // Non-mipmapped min filters read level_base however far the texture is minified.
    EXPECT_DOUBLE_EQ(sample_lod(tex, with_min(GL_LINEAR), 0, {0.5, 0.5, 0}, 2.7).r, 0);
    Sampler based = with_min(GL_LINEAR);
    based.base_level = 2;
    EXPECT_DOUBLE_EQ(sample_lod(tex, based, 0, {0.5, 0.5, 0}, 2.7).r, 80);
    // BASE_LEVEL shifts the mip chain: lambda 0.75 from base 1 is 0.25 of the way to 2.
    Sampler from1 = with_min(GL_LINEAR_MIPMAP_LINEAR);
    from1.base_level = 1;
    EXPECT_DOUBLE_EQ(sample_lod(tex, from1, 0, {0.5, 0.5, 0}, 1.25).r, 0.75 * 80 + 0.25 * 120);
}

TEST(MipLevels, MagnificationSwitchUsesTheMagFilterOnTheBaseLevel) {
    const Texture tex = uniform_levels(8, 8, {0, 40, 80, 120});
    // mag LINEAR with NEAREST_MIPMAP_NEAREST: c = 0.5, so lambda 0.4 is still magnified.
    const LevelChoice c = choose_levels(tex, with_min(GL_NEAREST_MIPMAP_NEAREST), 0.4);
    EXPECT_EQ(c.filter, GL_LINEAR);
    EXPECT_EQ(c.level_a, 0);
    EXPECT_EQ(choose_levels(tex, with_min(GL_LINEAR_MIPMAP_NEAREST), 0.4).filter, GL_LINEAR);
    EXPECT_EQ(choose_levels(tex, with_min(GL_NEAREST_MIPMAP_LINEAR), 0.6).filter, GL_NEAREST);
}

TEST(MipLevels, QuadlinearIsLinearIn3DThenBetweenLevels) {
    // A 2x2x2 3D texture with texel (i, j, k) = 10 i + 20 j + 40 k + 5 and a 1x1x1 level 1 of 0.
    Texture tex;
    tex.target = GL_TEXTURE_3D;
    tex.base_format = GL_LUMINANCE;
    tex.faces.resize(1);
    Level l0;
    l0.width = l0.height = l0.depth = 2;
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i) {
                const auto v = static_cast<std::uint8_t>(10 * i + 20 * j + 40 * k + 5);
                l0.texels.push_back(Texel(v, v, v, 255));
            }
    Level l1;
    l1.width = l1.height = l1.depth = 1;
    l1.texels = {Texel(0, 0, 0, 255)};
    tex.faces[0] = {l0, l1};
    Sampler s = with_min(GL_LINEAR_MIPMAP_LINEAR);
    s.wrap_s = s.wrap_t = s.wrap_r = GL_CLAMP_TO_EDGE;
    // (s, t, r) = (0.5, 0.5, 0.625): p = (0.5, 0.5, 0.75), linear in each axis:
    // 5 + 10 * 0.5 + 20 * 0.5 + 40 * 0.75 = 50 on level 0; level 1 is 0. At lambda 0.5 the
    // fourth lerp halves it: 25.
    EXPECT_DOUBLE_EQ(filter_linear(tex.level(0), s, 3, {0.5, 0.5, 0.625}).r, 50);
    EXPECT_DOUBLE_EQ(sample_lod(tex, s, 0, {0.5, 0.5, 0.625}, 0.5).r, 25);
}

TEST(MipRange, ContainsTheIdealAndRejectsAnotherMinFilter) {
    // Levels 0, 100, 200, 250: at lambda 1.25 exactly, trilinear is 125 and nearest-mip 100.
    const Texture tex = uniform_levels(8, 8, {0, 100, 200, 250});
    const Sampler tri = with_min(GL_LINEAR_MIPMAP_LINEAR);
    const ColorRange r = sample_lod_range(tex, tri, 0, {0.5, 0.5, 0}, 1.25, 1.25);
    // tau in [0.25, 0.25]: 125 exactly, widened by 0.5 (row lerp) + 0.5 (level rounding)
    // + 0.5 (framebuffer).
    const double slack = kLinearArithmetic + kMipLerpArithmetic + kFramebufferRounding;
    EXPECT_DOUBLE_EQ(r.lo.r, 125 - slack);
    EXPECT_DOUBLE_EQ(r.hi.r, 125 + slack);
    const ColorRange n =
        sample_lod_range(tex, with_min(GL_LINEAR_MIPMAP_NEAREST), 0, {0.5, 0.5, 0}, 1.25, 1.25);
    EXPECT_DOUBLE_EQ(n.hi.r, 100 + kLinearArithmetic + kFramebufferRounding);
    EXPECT_LT(n.hi.r, r.lo.r); // the other filter's values are outside: detectable
}

TEST(MipRange, SpansLevelsWhenLambdaDoes) {
    const Texture tex = uniform_levels(8, 8, {0, 100, 200, 250});
    const Sampler tri = with_min(GL_LINEAR_MIPMAP_LINEAR);
    // lambda in [0.75, 2.5]: from 0.75 * 100 = 75 (tau 0.75 on levels 0, 1) to
    // 0.5 * 200 + 0.5 * 250 = 225 (tau 0.5 on levels 2, 3).
    const ColorRange r = sample_lod_range(tex, tri, 0, {0.5, 0.5, 0}, 0.75, 2.5);
    const double slack = kLinearArithmetic + kMipLerpArithmetic + kFramebufferRounding;
    EXPECT_DOUBLE_EQ(r.lo.r, 75 - slack);
    EXPECT_DOUBLE_EQ(r.hi.r, 225 + slack);
    // Nearest-mip over [1.5, 1.5] may round either way at the tie: levels 1 and 2.
    const ColorRange n =
        sample_lod_range(tex, with_min(GL_NEAREST_MIPMAP_NEAREST), 0, {0.5, 0.5, 0}, 1.5, 1.5);
    EXPECT_DOUBLE_EQ(n.lo.r, 100 - kFramebufferRounding);
    EXPECT_DOUBLE_EQ(n.hi.r, 200 + kFramebufferRounding);
    // A range reaching below c includes the magnified (mag filter, base level) value 0, and
    // just above c trilinear starts at level 0 too: tau in [0, 0.5] gives 0 .. 50.
    const ColorRange m = sample_lod_range(tex, tri, 0, {0.5, 0.5, 0}, -0.5, 0.5);
    EXPECT_DOUBLE_EQ(m.lo.r, 0 - slack);
    EXPECT_DOUBLE_EQ(m.hi.r, 50 + slack);
}

TEST(BadInput, IsReportedNotSampled) {
    const Texture one_level = uniform_levels(8, 8, {10});
    Sampler bad_min = with_min(0x1234);
    EXPECT_THROW(check_complete(one_level, bad_min), std::invalid_argument);
    Sampler bad_mag = with_min(GL_LINEAR);
    bad_mag.mag_filter = GL_LINEAR_MIPMAP_LINEAR; // not a mag filter
    EXPECT_THROW(check_complete(one_level, bad_mag), std::invalid_argument);
    Sampler crossed = with_min(GL_LINEAR);
    crossed.min_lod = 2;
    crossed.max_lod = 1; // GL leaves lambda undefined
    EXPECT_THROW(check_complete(one_level, crossed), std::invalid_argument);
}

TEST(BadInput, AnIncompleteTextureIsCaughtEvenWithAKnownSampler) {
    // The same sampler first with a complete texture, then with one lacking mipmaps: the
    // second pair must still be checked.
    Expectation e(2, 1);
    const auto full = std::make_shared<const Texture>(uniform_levels(2, 2, {10, 20}));
    const auto one = std::make_shared<const Texture>(uniform_levels(2, 2, {10}));
    const TexelDerivatives d{{2, 0, 0}, {0, 2, 0}};
    const Sampler smp = with_min(GL_LINEAR_MIPMAP_LINEAR);
    e.set_texture_sample(0, 0, full, smp, {0.5, 0.5, 0}, &d, 1);
    EXPECT_THROW(e.set_texture_sample(1, 0, one, smp, {0.5, 0.5, 0}, &d, 1), std::invalid_argument);
}

TEST(BadInput, AHugeCoordinateIsAnErrorNotAnIndexAndNaNAnyTexel) {
    const Texture tex = uniform_levels(4, 4, {10, 20, 30});
    EXPECT_THROW(sample_lod(tex, with_min(GL_NEAREST), 0, {1e300, 0.5, 0}, 0.5),
                 std::invalid_argument);
    // NaN (0 / 0: a cube map's r = 0, a sphere map's singular reflection) is GL's unspecified
    // result (GL 2.1 section 2.1.1): any texel of the levels read, the ideal their middle.
    const ColorRange r = sample_lod_range(tex, with_min(GL_LINEAR_MIPMAP_LINEAR), 0,
                                          {std::nan(""), 0.5, 0}, 0.5, 0.5);
    EXPECT_EQ(r.lo.r, 10 - kFramebufferRounding);
    EXPECT_EQ(r.hi.r, 30 + kFramebufferRounding);
    EXPECT_EQ(sample_lod(tex, with_min(GL_LINEAR_MIPMAP_LINEAR), 0, {std::nan(""), 0.5, 0}, 0.5).r,
              20);
    EXPECT_EQ(sample_lod(tex, with_min(GL_LINEAR), 0, {std::nan(""), 0.5, 0}, 0.5).r, 10);
}

TEST(Formats, IntensityReadsIEverywhereAndSoDoesItsBorder) {
    const std::uint8_t i = 77;
    EXPECT_EQ(expand_texel(GL_INTENSITY, &i), Texel(77, 77, 77, 77));
    EXPECT_EQ(border_as_texel(GL_INTENSITY, Color(10, 20, 30, 40)), Color(10, 10, 10, 10));
}

namespace {
// lambda_range as it was: log2 of every candidate's rho bounds (the oracle for the version that
// takes log2 only where it can decide, lod.cpp).
LodRange lambda_range_every_log2(const TexelDerivatives *c, int count, const Sampler &smp) {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (int k = 0; k < count; ++k) {
        lo = std::min(lo, std::log2(rho_lower(c[k])));
        hi = std::max(hi, std::log2(rho_upper(c[k])));
    }
    return {bias_and_clamp(lo - kLodPrecision, smp) - kMipWeightPrecision,
            bias_and_clamp(hi + kLodPrecision, smp) + kMipWeightPrecision};
}
bool same_bits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}
} // namespace

// Random candidates with ties, near ties (a few ulps apart: where log2's own error could
// reorder them), zeros, subnormals, infinities and NaNs, 1 to 10 of them (above 8 every log2 is
// taken): the same lambda range as taking every log2, bit for bit.
TEST(Lod, LambdaRangeTakesLog2OnlyWhereItDecidesAndGivesTheSameBits) {
    std::mt19937 rng(1215);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto value = [&](double near) {
        switch (rng() % 8) {
        case 0:
            return near; // a tie
        case 1:
            return near * (1 + (static_cast<int>(rng() % 9) - 4) * 0x1p-52); // ulps apart
        case 2:
            return near * (1 + (unit(rng) - 0.5) * 0x1p-19); // around the cut
        case 3:
            return 0.0;
        case 4:
            return std::ldexp(unit(rng), -1060); // subnormal
        case 5:
            return rng() % 4 ? std::pow(2.0, -20 + 40 * unit(rng)) : HUGE_VAL;
        case 6:
            return rng() % 8 ? -near : std::nan("");
        default:
            return near * (0.5 + unit(rng));
        }
    };
    for (int k = 0; k < 200000; ++k) {
        const int count = 1 + static_cast<int>(rng() % 10);
        TexelDerivatives c[10];
        const double near = std::pow(2.0, -10 + 20 * unit(rng));
        for (int j = 0; j < count; ++j) {
            for (int a = 0; a < 2; ++a) {
                c[j].dx[a] = value(near);
                c[j].dy[a] = value(near);
            }
            if (rng() % 4 == 0) c[j].dx.z = value(near);
        }
        Sampler smp;
        smp.lod_bias = rng() % 2 ? 0.0 : -4 + 8 * unit(rng);
        if (rng() % 4 == 0) {
            smp.min_lod = -2 + 4 * unit(rng);
            smp.max_lod = smp.min_lod + 6 * unit(rng);
        }
        const LodRange got = lambda_range(c, count, smp);
        const LodRange want = lambda_range_every_log2(c, count, smp);
        ASSERT_TRUE(same_bits(got.lo, want.lo) && same_bits(got.hi, want.hi))
            << "case " << k << ": [" << got.lo << ", " << got.hi << "] against [" << want.lo << ", "
            << want.hi << "]";
    }
}

// quad_derivative_candidates writes texel_derivatives of the exact derivatives and of the
// quad's four (row, column) differences, in that order, the same bits.
TEST(Lod, QuadCandidatesAreTheTexelDerivativesOfTheDifferences) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> v(-3.0, 3.0);
    for (int k = 0; k < 20000; ++k) {
        const int dims = 1 + static_cast<int>(rng() % 3);
        const glm::ivec3 size(1 + rng() % 512, 1 + rng() % 512, 1 + rng() % 64);
        const glm::dvec3 dx(v(rng), v(rng), v(rng)), dy(v(rng), v(rng), v(rng));
        glm::dvec3 quad[4];
        for (auto &q : quad)
            q = glm::dvec3(v(rng), v(rng), v(rng));
        TexelDerivatives got[5];
        ASSERT_EQ(5, quad_derivative_candidates(dx, dy, quad, dims, size, got));
        const TexelDerivatives want[5] = {
            texel_derivatives(dx, dy, dims, size),
            texel_derivatives(quad[1] - quad[0], quad[2] - quad[0], dims, size),
            texel_derivatives(quad[1] - quad[0], quad[3] - quad[1], dims, size),
            texel_derivatives(quad[3] - quad[2], quad[2] - quad[0], dims, size),
            texel_derivatives(quad[3] - quad[2], quad[3] - quad[1], dims, size)};
        ASSERT_EQ(0, std::memcmp(got, want, sizeof got)) << "case " << k;
    }
}

// ProjectiveTexture::bounds computes the pixel centre's quotient once for its position,
// derivatives and coordinate error, and for 2D textures only s and t of them, then the fused 2D
// lookup range; the result is the composition of the public steps with the generic lookup
// range, the same bits, for random planes, textures and every min filter (and anisotropy).
TEST(Lod, ProjectiveBoundsAreTheComposedStepsBitForBit) {
    std::mt19937 rng(99);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int mins[] = {GL_NEAREST,
                        GL_LINEAR,
                        GL_NEAREST_MIPMAP_NEAREST,
                        GL_LINEAR_MIPMAP_NEAREST,
                        GL_NEAREST_MIPMAP_LINEAR,
                        GL_LINEAR_MIPMAP_LINEAR};
    const int wraps[] = {GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE,
                         GL_CLAMP_TO_BORDER};
    for (int k = 0; k < 40; ++k) {
        const int w = 1 << (rng() % 7), h = 1 << (rng() % 7);
        std::vector<std::uint8_t> bytes(static_cast<size_t>(w) * h * 4);
        for (auto &b : bytes)
            b = static_cast<std::uint8_t>(rng() & 255);
        const auto tex = std::make_shared<const Texture>(
            glu_build_mipmaps(GL_TEXTURE_2D, GL_RGBA, w, h, 1, bytes.data()));
        Sampler smp;
        smp.min_filter = mins[rng() % 6];
        smp.mag_filter = rng() % 2 ? GL_LINEAR : GL_NEAREST;
        smp.wrap_s = wraps[rng() % 5];
        smp.wrap_t = wraps[rng() % 5];
        smp.border = Color(255 * unit(rng), 255 * unit(rng), 255 * unit(rng), 255 * unit(rng));
        if (k % 8 == 7) smp.max_anisotropy = 4;
        ProjectiveMap map;
        map.s = {(unit(rng) - 0.5) / 8, (unit(rng) - 0.5) / 8, 4 * unit(rng) - 2};
        map.t = {(unit(rng) - 0.5) / 8, (unit(rng) - 0.5) / 8, 4 * unit(rng) - 2};
        map.r = {(unit(rng) - 0.5) / 8, (unit(rng) - 0.5) / 8, 4 * unit(rng) - 2};
        map.q = {k % 2 ? (unit(rng) - 0.5) / 64 : 0.0, unit(rng) / 32, 1};
        const ProjectiveTexture model(tex, smp, map);
        for (int y = 0; y < 24; ++y)
            for (int x = 0; x < 24; ++x) {
                TexelDerivatives d[5];
                const int n = derivative_candidates(map, x, y, 2, {w, h, 1}, d);
                const glm::dvec3 str = map.at(x + 0.5, y + 0.5);
                const glm::dvec3 error = map.coordinate_error(x + 0.5, y + 0.5);
                ColorRange want;
                if (smp.max_anisotropy > 1) {
                    want = sample_anisotropic_range(*tex, smp, str, d, n, error);
                } else {
                    // The generic path (the fused 2D lookup range's oracle), from the full
                    // (s, t, r) and its error: bounds() leaves out r, which a 2D lookup
                    // never reads.
                    const LodRange lod = lambda_range(d, n, smp);
                    want = widened(sample_lod_range_unrounded_generic(*tex, smp, 0, str, lod.lo,
                                                                      lod.hi, error),
                                   kFramebufferRounding);
                }
                const ColorRange got = model.bounds(x, y);
                ASSERT_EQ(0, std::memcmp(&got, &want, sizeof got))
                    << "case " << k << " pixel (" << x << ", " << y << ")";
            }
    }
}
