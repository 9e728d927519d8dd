// NEAREST, LINEAR (the slide's bilinear formula), the magnification switch, and the
// conforming interval, against values computed by hand.
#include "ref/cpu.hpp"
#include "ref/filter.hpp"
#include "ref/gl_tokens.hpp"
#include "ref/mipmap.hpp"
#include "ref/precision.hpp"
#include "ref/sampling.hpp"
#include "ref/screen_quad.hpp"
#include "ref/wrap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

using namespace gt::ref;

namespace {
// 2x2 luminance-like texture (R = G = B): t(0,0)=0, t(1,0)=100, t(0,1)=200, t(1,1)=40.
Level two_by_two() {
    const std::uint8_t v[4] = {0, 100, 200, 40};
    std::uint8_t rgb[12];
    for (int k = 0; k < 4; ++k)
        rgb[3 * k] = rgb[3 * k + 1] = rgb[3 * k + 2] = v[k];
    return make_texture_2d(2, 2, 3, rgb).level(0);
}
Sampler sampler(int wrap, int filter) {
    Sampler s;
    s.wrap_s = s.wrap_t = wrap;
    s.min_filter = s.mag_filter = filter;
    s.border = Color(255, 0, 255, 255);
    return s;
}
} // namespace

TEST(Sampling, RgbTexturesReadAlphaOne) {
    EXPECT_EQ(two_by_two().at(1, 1), Texel(40, 40, 40, 255));
}

TEST(Sampling, NearestPicksFloorOfUTimesSize) {
    const Level tex = two_by_two();
    const Sampler smp = sampler(GL_REPEAT, GL_NEAREST);
    EXPECT_EQ(sample_nearest(tex, smp, 0.25, 0.25).r, 0);
    EXPECT_EQ(sample_nearest(tex, smp, 0.75, 0.25).r, 100);
    EXPECT_EQ(sample_nearest(tex, smp, 0.25, 0.75).r, 200);
    EXPECT_EQ(sample_nearest(tex, smp, 5.3 + 0.45, 0.75).r, 40); // 5.75 -> 0.75 under repeat
}

TEST(Sampling, BilinearMatchesTheSlideFormulaByHand) {
    const Level tex = two_by_two();
    const Sampler smp = sampler(GL_CLAMP_TO_EDGE, GL_LINEAR);
    // s = t = 0.5: p = (u - 1/2, v - 1/2) = (0.5, 0.5), u' = v' = 0.5, all four weights 1/4.
    EXPECT_DOUBLE_EQ(sample_linear(tex, smp, 0.5, 0.5).r, (0 + 100 + 200 + 40) / 4.0);
    // s = 0.375, t = 0.625: p = (0.25, 0.75): (1-u')(1-v') = 0.1875, u'(1-v') = 0.0625,
    // (1-u')v' = 0.5625, u'v' = 0.1875 -> 0.0625*100 + 0.5625*200 + 0.1875*40 = 126.25.
    EXPECT_DOUBLE_EQ(sample_linear(tex, smp, 0.375, 0.625).r, 126.25);
    // At a texel center the filter returns that texel.
    EXPECT_DOUBLE_EQ(sample_linear(tex, smp, 0.75, 0.25).r, 100);
}

TEST(Sampling, BilinearBlendsWithTheBorderColorOnlyUnderClampToBorder) {
    const Level tex = two_by_two();
    // s = 0, t = 0.25: p_u = -0.5, half texel 0 and half border.
    EXPECT_DOUBLE_EQ(sample_linear(tex, sampler(GL_CLAMP_TO_BORDER, GL_LINEAR), 0.0, 0.25).r,
                     127.5);
    EXPECT_DOUBLE_EQ(sample_linear(tex, sampler(GL_CLAMP_TO_EDGE, GL_LINEAR), 0.0, 0.25).r, 0);
    EXPECT_DOUBLE_EQ(sample_linear(tex, sampler(GL_REPEAT, GL_LINEAR), 0.0, 0.25).r, 50);
}

TEST(Sampling, MagnificationSwitchPointFollowsTheSpec) {
    Sampler smp = sampler(GL_REPEAT, GL_LINEAR);
    smp.min_filter = GL_NEAREST;
    EXPECT_EQ(magnification_switch(smp), 0.0);  // c = 0 for LINEAR with NEAREST
    smp.min_filter = GL_NEAREST_MIPMAP_NEAREST; // c = 0.5 for this pair
    EXPECT_EQ(magnification_switch(smp), 0.5);
    smp.mag_filter = GL_NEAREST; // and only with a LINEAR mag filter
    EXPECT_EQ(magnification_switch(smp), 0.0);
}

TEST(SamplingRange, NearestAwayFromATexelEdgeIsExact) {
    const Level tex = two_by_two();
    const ColorRange r = sample_range(tex, sampler(GL_REPEAT, GL_NEAREST), GL_NEAREST, 0.3, 0.3);
    EXPECT_DOUBLE_EQ(r.lo.r, 0 - kFramebufferRounding);
    EXPECT_DOUBLE_EQ(r.hi.r, 0 + kFramebufferRounding); // only byte 0 is conforming
}

TEST(SamplingRange, NearestWithinSubTexelPrecisionOfAnEdgeAcceptsBothTexels) {
    const Level tex = two_by_two();
    const double s = 0.5 + 0.25 * kSubTexel; // u = 1 + kSubTexel/2: either texel may be chosen
    const ColorRange r = sample_range(tex, sampler(GL_REPEAT, GL_NEAREST), GL_NEAREST, s, 0.25);
    EXPECT_DOUBLE_EQ(r.lo.r, -0.5);
    EXPECT_DOUBLE_EQ(r.hi.r, 100.5);
}

TEST(SamplingRange, LinearWidensByWeightPrecisionAndTwoRoundings) {
    // Texels 0 and 255 side by side, halfway: 127.5, and a weight off by kSubTexel moves the
    // result by 255 * kSubTexel; then 0.5 intermediate and 0.5 final rounding.
    std::uint8_t rgb[6] = {0, 0, 0, 255, 255, 255};
    const Level tex = make_texture_2d(2, 1, 3, rgb).level(0);
    const ColorRange r =
        sample_range(tex, sampler(GL_CLAMP_TO_EDGE, GL_LINEAR), GL_LINEAR, 0.5, 0.5);
    const double slack = 255 * kSubTexel + kFramebufferRounding + kLinearArithmetic;
    EXPECT_NEAR(r.lo.r, 127.5 - slack, 1e-9);
    EXPECT_NEAR(r.hi.r, 127.5 + slack, 1e-9);
}

TEST(SamplingRange, LinearAcrossATexelCenterSeesBothPatches) {
    // 0, 255, 0: at the middle texel's center the filter peaks at 255; a box around it must
    // not report a value above the peak, and must reach down the slopes on both sides.
    std::uint8_t rgb[9] = {0, 0, 0, 255, 255, 255, 0, 0, 0};
    const Level tex = make_texture_2d(3, 1, 3, rgb).level(0);
    const ColorRange r =
        sample_range(tex, sampler(GL_CLAMP_TO_EDGE, GL_LINEAR), GL_LINEAR, 0.5, 0.5);
    const double slack = kFramebufferRounding + kLinearArithmetic;
    EXPECT_NEAR(r.hi.r, 255 + slack, 1e-9);
    EXPECT_NEAR(r.lo.r, 255 - 255 * kSubTexel - slack, 1e-9);
}

TEST(ScreenQuad, TexcoordsAtPixelCentersAndLod) {
    const glm::dvec2 lo(-1.5), hi(2.5);
    const ProjectiveMap m = fullscreen_map(lo, hi, 256, 256);
    EXPECT_DOUBLE_EQ(m.at(0.5, 0.5).x, -1.5 + 0.5 / 256 * 4);
    EXPECT_DOUBLE_EQ(m.at(255.5, 0.5).x, -1.5 + 255.5 / 256 * 4);
    // 4 periods of 8 texels over 256 pixels: 1/8 texel per pixel, lambda = -3 (magnified).
    glm::dvec3 dx, dy;
    m.derivatives(0.5, 0.5, dx, dy);
    EXPECT_DOUBLE_EQ(std::log2(rho_exact(texel_derivatives(dx, dy, 2, {8, 8, 1}))), -3.0);
    // Non-square: rho is the larger of the two scale factors, 128/64 = 2 against 8/16.
    fullscreen_map({0, 0}, {1, 1}, 64, 16).derivatives(0.5, 0.5, dx, dy);
    EXPECT_DOUBLE_EQ(std::log2(rho_exact(texel_derivatives(dx, dy, 2, {128, 8, 1}))), 1.0);
}

// filter_level_range takes a one-cell shortcut where the box of conforming coordinates holds no
// texel edge (sampling.cpp); it must give the candidate search's range bit for bit. Random
// levels (1D/2D/3D, sizes 1 to 9, POT and NPOT), every wrap mode with a fractional border
// colour, NEAREST and LINEAR, coordinates anywhere, snapped near texel edges and centres (where
// the box straddles an edge and the search takes over), and coordinate errors from 0 to many
// texels (the search's fallback to the hull).
TEST(SamplingRange, OneCellShortcutEqualsTheCandidateSearchBitForBit) {
    std::mt19937 rng(20261215);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int wraps[] = {GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE,
                         GL_CLAMP_TO_BORDER};
    long shortcut = 0, searched = 0;
    for (int k = 0; k < 30000; ++k) {
        const int dims = 1 + static_cast<int>(rng() % 3);
        Level level;
        level.width = 1 + static_cast<int>(rng() % 9);
        level.height = dims >= 2 ? 1 + static_cast<int>(rng() % 9) : 1;
        level.depth = dims == 3 ? 1 + static_cast<int>(rng() % 5) : 1;
        level.texels.resize(static_cast<size_t>(level.width) * level.height * level.depth);
        for (Texel &t : level.texels)
            t = Texel(rng() & 255, rng() & 255, rng() & 255, rng() & 255);
        Sampler smp;
        smp.wrap_s = wraps[rng() % 5];
        smp.wrap_t = wraps[rng() % 5];
        smp.wrap_r = wraps[rng() % 5];
        smp.border = Color(255 * unit(rng), 255 * unit(rng), 255 * unit(rng), 255 * unit(rng));
        const int filter = rng() % 2 ? GL_LINEAR : GL_NEAREST;
        const int sizes[3] = {level.width, level.height, level.depth};
        glm::dvec3 str(0.0), error(0.0);
        bool one_cell = true;
        for (int a = 0; a < dims; ++a) {
            const double n = sizes[a];
            switch (rng() % 3) {
            case 0:
                str[a] = -1.5 + 4 * unit(rng);
                break;
            case 1: // within 0.01 texel of an edge (LINEAR: of a centre)
                str[a] = (std::floor(-2 * n + 5 * n * unit(rng)) + (filter == GL_LINEAR ? 0.5 : 0) +
                          0.02 * (unit(rng) - 0.5)) /
                         n;
                break;
            default: // exactly on one
                str[a] =
                    (std::floor(-2 * n + 5 * n * unit(rng)) + (filter == GL_LINEAR ? 0.5 : 0)) / n;
            }
            const int e = static_cast<int>(rng() % 4);
            error[a] = e == 0   ? 0.0
                       : e == 3 ? 6 * unit(rng) / n
                                : std::pow(10.0, -8 + 6 * unit(rng));
            const double u = wrap_coordinate(a == 0   ? smp.wrap_s
                                             : a == 1 ? smp.wrap_t
                                                      : smp.wrap_r,
                                             str[a]) *
                                 n -
                             (filter == GL_LINEAR ? 0.5 : 0.0);
            const double d = kSubTexel + error[a] * n;
            one_cell = one_cell && std::ceil(u - d) > u + d;
        }
        const ColorRange fast = filter_level_range(level, smp, dims, filter, str, error);
        const ColorRange search =
            filter_level_range_by_search(level, smp, dims, filter, str, error);
        ASSERT_EQ(0, std::memcmp(&fast, &search, sizeof fast))
            << "case " << k << ": dims " << dims << ", filter " << filter << ", str (" << str.x
            << ", " << str.y << ", " << str.z << ")";
        (one_cell ? shortcut : searched) += 1;
    }
    // Both paths ran often.
    EXPECT_GT(shortcut, 5000);
    EXPECT_GT(searched, 5000);
}

// sample_lod_range and sample_lod_range_unrounded take a fused path for 2D textures where the
// CPU has AVX2 (filter.cpp); it must give the generic level-by-level path's range bit for bit.
// Random mipmapped 2D textures (1x1 to 40x40, every base format), every min and mag filter and
// wrap mode, a fractional border colour, BASE/MAX_LEVEL, lambda ranges across the switch
// points, integers and the last level, coordinates anywhere (snapped near texel edges and
// centres), coordinate errors from 0 to many texels.
TEST(SamplingRange, Fused2DPathEqualsTheGenericPathBitForBit) {
    std::mt19937 rng(20261216);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int wraps[] = {GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE,
                         GL_CLAMP_TO_BORDER};
    const int mins[] = {GL_NEAREST,
                        GL_LINEAR,
                        GL_NEAREST_MIPMAP_NEAREST,
                        GL_LINEAR_MIPMAP_NEAREST,
                        GL_NEAREST_MIPMAP_LINEAR,
                        GL_LINEAR_MIPMAP_LINEAR};
    const int formats[] = {GL_RGBA, GL_RGB, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA};
    long blended = 0, one_cell = 0;
    for (int k = 0; k < 40000; ++k) {
        const int w = 1 + static_cast<int>(rng() % 40), h = 1 + static_cast<int>(rng() % 40);
        const int format = formats[rng() % 5];
        const int comps = format == GL_RGBA              ? 4
                          : format == GL_RGB             ? 3
                          : format == GL_LUMINANCE_ALPHA ? 2
                                                         : 1;
        std::vector<std::uint8_t> bytes(static_cast<size_t>(w) * h * comps);
        for (auto &b : bytes)
            b = static_cast<std::uint8_t>(rng() & 255);
        const Texture tex = glu_build_mipmaps(GL_TEXTURE_2D, format, w, h, 1, bytes.data());
        Sampler smp;
        smp.wrap_s = wraps[rng() % 5];
        smp.wrap_t = wraps[rng() % 5];
        smp.min_filter = mins[rng() % 6];
        smp.mag_filter = rng() % 2 ? GL_LINEAR : GL_NEAREST;
        smp.border = Color(255 * unit(rng), 255 * unit(rng), 255 * unit(rng), 255 * unit(rng));
        if (rng() % 4 == 0) {
            smp.base_level = static_cast<int>(rng() % tex.level_count());
            smp.max_level = smp.base_level + static_cast<int>(rng() % 4);
        }
        const Level &base = tex.level(smp.base_level);
        glm::dvec3 str(0.0), error(0.0);
        for (int a = 0; a < 2; ++a) {
            const double n = a == 0 ? base.width : base.height;
            switch (rng() % 3) {
            case 0:
                str[a] = -1.5 + 4 * unit(rng);
                break;
            case 1: // near a texel edge or centre of the base level
                str[a] = (std::floor(-2 * n + 5 * n * unit(rng)) + 0.5 * (rng() % 2) +
                          0.02 * (unit(rng) - 0.5)) /
                         n;
                break;
            default: // on one
                str[a] = (std::floor(-2 * n + 5 * n * unit(rng)) + 0.5 * (rng() % 2)) / n;
            }
            const int e = static_cast<int>(rng() % 4);
            error[a] = e == 0   ? 0.0
                       : e == 3 ? 6 * unit(rng) / n
                                : std::pow(10.0, -8 + 6 * unit(rng));
        }
        double lambda_lo, lambda_hi;
        switch (rng() % 4) {
        case 0: // around the switch points
            lambda_lo = -0.3 + 0.9 * unit(rng);
            lambda_hi = lambda_lo + 0.6 * unit(rng);
            break;
        case 1: // on integers and halves
            lambda_lo = 0.5 * static_cast<int>(rng() % 14) - 1;
            lambda_hi = lambda_lo + 0.5 * static_cast<int>(rng() % 4);
            break;
        default:
            lambda_lo = -2 + 12 * unit(rng);
            lambda_hi = lambda_lo + 2 * unit(rng) * unit(rng);
        }
        const ColorRange fused =
            sample_lod_range_unrounded(tex, smp, 0, str, lambda_lo, lambda_hi, error);
        const ColorRange generic =
            sample_lod_range_unrounded_generic(tex, smp, 0, str, lambda_lo, lambda_hi, error);
        ASSERT_EQ(0, std::memcmp(&fused, &generic, sizeof fused))
            << "case " << k << ": " << w << "x" << h << ", min " << smp.min_filter << ", mag "
            << smp.mag_filter << ", wrap " << smp.wrap_s << " " << smp.wrap_t << ", str (" << str.x
            << ", " << str.y << "), lambda [" << lambda_lo << ", " << lambda_hi << "]";
        const ColorRange rounded = sample_lod_range(tex, smp, 0, str, lambda_lo, lambda_hi, error);
        const ColorRange generic_rounded = widened(generic, kFramebufferRounding);
        ASSERT_EQ(0, std::memcmp(&rounded, &generic_rounded, sizeof rounded)) << "case " << k;
        blended += linear_between_levels(smp.min_filter) && lambda_hi > 0;
        const double u = str.x * base.width - 0.5, d = kSubTexel + error.x * base.width;
        one_cell += std::ceil(u - d) > u + d;
    }
    // The fused path exists only with AVX2; where it does, the blend between levels and the
    // one-cell shortcut both ran often.
    if (cpu_has_avx2()) {
        EXPECT_GT(blended, 5000);
        EXPECT_GT(one_cell, 5000);
    }
}
