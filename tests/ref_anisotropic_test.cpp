// Anisotropic filtering in the reference (anisotropic.hpp; EXT_texture_filter_anisotropic, GL 4.6
// compatibility 8.14.1) against values worked out by hand: the footprint's Px, Py and ellipse
// axes, the spec's N' and lambda' for N = 1, 2, 16, the lambda range of the criterion, EWA
// weights, the level choice, the reduction to isotropic filtering at N = 1, the footprint hull
// on tiny textures (axis-aligned and diagonal), and a striped grazing footprint whose isotropic
// value lies outside the N = 16 bounds and whose anisotropic value outside the N = 1 bounds.
//
// Numeric tolerances (1e-12 on values of order 1 to 10, 1e-9 on 8-bit values up to 255, 1e-15
// on exact-in-binary values) only absorb double rounding: a few dozen operations of relative
// error 2^-53 (1.1e-16) each, and hand values written to 17 significant digits. The smallest
// effect the tests look for (one texel, one weight step, one level) is 1e-3 or more.
#include "ref/anisotropic.hpp"
#include "ref/filter.hpp"
#include "ref/gl_tokens.hpp"
#include "ref/precision.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>

using namespace gt::ref;

namespace {

// A 2D RGBA texture, level 0 only, texel (i, j) = texel_at(i, j).
Texture texture_of(int w, int h, const std::function<Texel(int, int)> &texel_at) {
    Level l;
    l.width = w;
    l.height = h;
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
            l.texels.push_back(texel_at(i, j));
    return make_texture(GL_TEXTURE_2D, GL_RGBA, l);
}

// Adds levels down to 1x1, each texel (a + b + c + d + 2) / 4 of the level above (GLU's
// halving for square power-of-two levels).
void add_box_mipmaps(Texture &tex) {
    while (tex.level(tex.level_count() - 1).width > 1) {
        const Level &up = tex.level(tex.level_count() - 1);
        Level down;
        down.width = up.width / 2;
        down.height = up.height / 2;
        for (int j = 0; j < down.height; ++j)
            for (int i = 0; i < down.width; ++i) {
                glm::ivec4 sum(2);
                for (int k = 0; k < 4; ++k)
                    sum += glm::ivec4(up.at(2 * i + (k & 1), 2 * j + (k >> 1)));
                down.texels.push_back(Texel(sum / 4));
            }
        tex.faces[0].push_back(down);
    }
}

// Level l uniformly gray 10 * (l + 1): which level was read shows in the value.
Texture gray_per_level(int size) {
    Texture tex = texture_of(size, size, [](int, int) { return Texel(10, 10, 10, 255); });
    for (int l = 1, s = size / 2; s >= 1; ++l, s /= 2) {
        Level level;
        level.width = level.height = s;
        const auto g = static_cast<std::uint8_t>(10 * (l + 1));
        level.texels.assign(static_cast<size_t>(s) * s, Texel(g, g, g, 255));
        tex.faces[0].push_back(level);
    }
    return tex;
}

Sampler sampler(int min_filter, int mag_filter, double max_anisotropy) {
    Sampler s;
    s.min_filter = min_filter;
    s.mag_filter = mag_filter;
    s.max_anisotropy = max_anisotropy;
    return s;
}

TexelDerivatives derivatives(glm::dvec2 dx, glm::dvec2 dy) {
    return {{dx, 0}, {dy, 0}};
}

} // namespace

TEST(Anisotropic, FootprintAxesAndRatio) {
    // Axis-aligned: dx = (4, 0), dy = (0, 1): Px = 4, Py = 1, the ellipse's axes the same.
    Footprint f = footprint(derivatives({4, 0}, {0, 1}));
    EXPECT_DOUBLE_EQ(f.px, 4);
    EXPECT_DOUBLE_EQ(f.py, 1);
    EXPECT_DOUBLE_EQ(f.p_max, 4);
    EXPECT_DOUBLE_EQ(f.p_min, 1);
    EXPECT_DOUBLE_EQ(f.major, 4);
    EXPECT_DOUBLE_EQ(f.minor, 1);
    // Rotated, still orthogonal: dx = (3, 4), dy = (-0.8, 0.6) (dot 0): Px = 5, Py = 1, and
    // S = 26, det = 3 * 0.6 + 0.8 * 4 = 5, axes^2 = (26 +- sqrt(676 - 100)) / 2 = 25, 1.
    f = footprint(derivatives({3, 4}, {-0.8, 0.6}));
    EXPECT_DOUBLE_EQ(f.px, 5);
    EXPECT_DOUBLE_EQ(f.py, 1);
    EXPECT_NEAR(f.major, 5, 1e-12);
    EXPECT_NEAR(f.minor, 1, 1e-12);
    // Sheared: dx = (1, 0), dy = (1, 1): the spec's ratio Pmax / Pmin = sqrt 2, but J J^T =
    // [[2, 1], [1, 1]] has eigenvalues (3 +- sqrt 5) / 2: axes phi = 1.6180339887 and 1 / phi,
    // ratio phi^2 = 2.618. The spec measures Px and Py, not the ellipse.
    f = footprint(derivatives({1, 0}, {1, 1}));
    EXPECT_DOUBLE_EQ(f.p_max, std::sqrt(2.0));
    EXPECT_DOUBLE_EQ(f.p_min, 1);
    EXPECT_NEAR(f.major, 1.6180339887498949, 1e-12);
    EXPECT_NEAR(f.minor, 0.6180339887498949, 1e-12);
}

TEST(Anisotropic, SpecLambdaForOneTwoAndSixteenSamples) {
    // Px = 16, Py = 2: ratio 8. N' = min(8, N): N = 1 -> log2 16 = 4, N = 2 -> log2 8 = 3,
    // N = 16 -> N' = 8, log2 2 = 1.
    const TexelDerivatives d = derivatives({16, 0}, {0, 2});
    const Footprint f = footprint(d);
    EXPECT_DOUBLE_EQ(anisotropic_samples(f, 1), 1);
    EXPECT_DOUBLE_EQ(anisotropic_samples(f, 2), 2);
    EXPECT_DOUBLE_EQ(anisotropic_samples(f, 16), 8);
    EXPECT_DOUBLE_EQ(anisotropic_lambda(d, sampler(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 1)), 4);
    EXPECT_DOUBLE_EQ(anisotropic_lambda(d, sampler(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 2)), 3);
    EXPECT_DOUBLE_EQ(anisotropic_lambda(d, sampler(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 16)), 1);
    // Bias then clamps apply to lambda' as to lambda: 1 + 0.5 = 1.5; clamped to max_lod 1.25.
    Sampler biased = sampler(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 16);
    biased.lod_bias = 0.5;
    EXPECT_DOUBLE_EQ(anisotropic_lambda(d, biased), 1.5);
    biased.max_lod = 1.25;
    EXPECT_DOUBLE_EQ(anisotropic_lambda(d, biased), 1.25);
    // Ratio 10 / 4 = 2.5 rounds up: N' = ceil 2.5 = 3 for N >= 3: log2(10 / 3) = 1.7369655942;
    // N = 2: log2 5 = 2.3219280949. dx is the short one here (Py > Px).
    const TexelDerivatives e = derivatives({0, 4}, {10, 0});
    EXPECT_NEAR(anisotropic_lambda(e, sampler(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 16)),
                1.7369655941662063, 1e-12);
    EXPECT_NEAR(anisotropic_lambda(e, sampler(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 2)),
                2.3219280948873622, 1e-12);
    // Pmin = 0 (a line): N' = N = 16, log2(8 / 16) = -1.
    EXPECT_DOUBLE_EQ(anisotropic_lambda(derivatives({8, 0}, {0, 0}),
                                        sampler(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 16)),
                     -1);
}

TEST(Anisotropic, LambdaRangeOfTheCriterion) {
    // Px = 16, Py = 2, N = 16, one candidate, axis-aligned (the rho latitude adds nothing).
    // Low: max(16 / 16, 16 * 2 / 18) = 16 / 9: log2 = 0.8300749986, minus kLodPrecision
    // (0.0450031) and kMipWeightPrecision (1/256): 0.7811656. High: max(2, 16 / 16) = 2:
    // 1 + 0.0450031 + 1/256 = 1.0489094. The spec's lambda' = 1 lies inside, the isotropic 4
    // does not.
    const double widen = kLodPrecision + kMipWeightPrecision;
    const TexelDerivatives d = derivatives({16, 0}, {0, 2});
    LodRange r = anisotropic_lambda_range(&d, 1, sampler(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 16));
    EXPECT_DOUBLE_EQ(r.lo, std::log2(16.0 / 9.0) - widen);
    EXPECT_DOUBLE_EQ(r.hi, 1 + widen);
    // N = 2: both ends at 16 / 2 = 8: [3 - widen, 3 + widen].
    r = anisotropic_lambda_range(&d, 1, sampler(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 2));
    EXPECT_DOUBLE_EQ(r.lo, 3 - widen);
    EXPECT_DOUBLE_EQ(r.hi, 3 + widen);
    // N = 1.5 truncates to 1 at the high end (Mesa does): max(2, 16 / 1) = 16 -> 4 + widen.
    r = anisotropic_lambda_range(&d, 1, sampler(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 1.5));
    EXPECT_DOUBLE_EQ(r.hi, 4 + widen);
    // Levels: floor(0.78) = 0 .. ceil(1.05) = 2 for a mipmapped filter on 64x64 (q = 6); the
    // base level alone for GL_LINEAR; clamped to MAX_LEVEL 1.
    const Texture tex = gray_per_level(64);
    Sampler s = sampler(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 16);
    const LodRange r16 = anisotropic_lambda_range(&d, 1, s);
    EXPECT_EQ(anisotropic_levels(tex, s, r16).first, 0);
    EXPECT_EQ(anisotropic_levels(tex, s, r16).last, 2);
    s.max_level = 1;
    EXPECT_EQ(anisotropic_levels(tex, s, r16).last, 1);
    EXPECT_EQ(anisotropic_levels(tex, sampler(GL_LINEAR, GL_LINEAR, 16), r16).last, 0);
}

TEST(Anisotropic, EwaWeightsByHand) {
    // J = 0: M = I, r^2 = |c - p|^2. p = (1.5, 1.5) is texel (1, 1)'s center (200); its four
    // edge neighbors (100) lie at r^2 = 1 (inside, weight e^-2), the diagonals at 2 (outside):
    // (200 + 4 * 100 e^-2) / (1 + 4 e^-2) = 164.8785644284.
    const Texture a = texture_of(4, 4, [](int i, int j) {
        const int manhattan = std::abs(i - 1) + std::abs(j - 1);
        const auto v = static_cast<std::uint8_t>(manhattan == 0 ? 200 : manhattan == 1 ? 100 : 0);
        return Texel(v, v, v, 255);
    });
    // ewa_level_exact (glibc's exp, within 1 ulp) to 1e-9; ewa_level (the kernel's exp,
    // within kEwaExpError = 2^-26) to kEwaIdealError (anisotropic.hpp derives both).
    for (auto ewa : {ewa_level_exact, ewa_level}) {
        const double tolerance = ewa == ewa_level ? kEwaIdealError : 1e-9;
        const Color c = ewa(a.level(0), Sampler{}, {1.5, 1.5}, glm::dmat2(0.0));
        EXPECT_NEAR(c.r, 164.87856442839393, tolerance);
        EXPECT_NEAR(c.a, 255, tolerance);
    }
    // dx = (2, 0) texels: M = [[5, 0], [0, 1]], r^2 = du^2 / 5 + dv^2. Around (3.5, 1.5): row 1
    // holds du = -2..2 (r^2 = 0.8, 0.2, 0, 0.2, 0.8), du = 3 gives 1.8 (out); rows 0 and 2 only
    // du = 0 (r^2 = 1). Only texel (5, 1) is 255: 255 e^-1.6 / (1 + 2 e^-0.4 + 2 e^-1.6 +
    // 2 e^-2) = 51.4836 / 3.0151037 = 17.0752376384.
    const Texture b = texture_of(8, 4, [](int i, int j) {
        const auto v = static_cast<std::uint8_t>(i == 5 && j == 1 ? 255 : 0);
        return Texel(v, v, v, 255);
    });
    for (auto ewa : {ewa_level_exact, ewa_level}) {
        const double tolerance = ewa == ewa_level ? kEwaIdealError : 1e-9;
        EXPECT_NEAR(ewa(b.level(0), Sampler{}, {3.5, 1.5}, glm::dmat2(2, 0, 0, 0)).r,
                    17.075237638418052, tolerance);
    }
}

TEST(Anisotropic, IdealReadsTheLevelsOfLambdaPrime) {
    // Level l is gray 10 (l + 1), so the EWA (an average) returns the level's gray.
    const Texture tex = gray_per_level(64);
    const glm::dvec3 str(0.3, 0.6, 0);
    const TexelDerivatives d = derivatives({16, 0}, {0, 2});
    // N = 16: lambda' = 1, level 1 alone: 20. N = 2: lambda' = 3: 40. N = 1: isotropic,
    // lambda 4: 50.
    EXPECT_NEAR(sample_anisotropic(tex, sampler(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 16), str, d).r,
                20, 1e-9);
    EXPECT_NEAR(sample_anisotropic(tex, sampler(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 2), str, d).r,
                40, 1e-9);
    EXPECT_NEAR(sample_anisotropic(tex, sampler(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 1), str, d).r,
                50, 1e-9);
    // lambda' = log2(10 / 3) = 1.7369656 between levels 1 and 2: 20 + 0.7369656 * 10.
    const TexelDerivatives e = derivatives({0, 4}, {10, 0});
    EXPECT_NEAR(sample_anisotropic(tex, sampler(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 16), str, e).r,
                27.369655941662063, 1e-9);
    // NEAREST_MIPMAP_NEAREST at 1.737: level 2 (30); GL_LINEAR: the base level (10).
    EXPECT_NEAR(
        sample_anisotropic(tex, sampler(GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR, 16), str, e).r, 30,
        1e-9);
    EXPECT_NEAR(sample_anisotropic(tex, sampler(GL_LINEAR, GL_LINEAR, 16), str, e).r, 10, 1e-9);
}

TEST(Anisotropic, ReducesToIsotropicAtOne) {
    // N = 1: the ideal is sample_lod at lambda_from_rho(rho_exact) and the bounds are
    // sample_lod_range over lambda_range, exactly, for random textures and derivatives.
    std::mt19937 rng(7);
    Texture tex = texture_of(16, 16, [&](int, int) {
        return Texel(rng() & 255, rng() & 255, rng() & 255, rng() & 255);
    });
    add_box_mipmaps(tex);
    std::uniform_real_distribution<double> u(-6, 6);
    for (int k = 0; k < 200; ++k) {
        const Sampler s = sampler(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 1);
        const TexelDerivatives d[2] = {derivatives({u(rng), u(rng)}, {u(rng), u(rng)}),
                                       derivatives({u(rng), u(rng)}, {u(rng), u(rng)})};
        const glm::dvec3 str(u(rng), u(rng), 0);
        const Color ideal = sample_anisotropic(tex, s, str, d[0]);
        const Color iso = sample_lod(tex, s, 0, str, lambda_from_rho(rho_exact(d[0]), s));
        EXPECT_EQ(ideal, iso);
        const ColorRange r = sample_anisotropic_range(tex, s, str, d, 2);
        const LodRange l = lambda_range(d, 2, s);
        const ColorRange ri = sample_lod_range(tex, s, 0, str, l.lo, l.hi);
        EXPECT_EQ(r.lo, ri.lo);
        EXPECT_EQ(r.hi, ri.hi);
    }
}

TEST(Anisotropic, HullOfAnAxisAlignedFootprintOnATinyTexture) {
    // 8x8, R = 30 i + j, G = 255 - R. GL_LINEAR (one level), N = 16, s = t = 0.5: p = (4, 4),
    // dx = (2, 0), dy = (0, 0.25). kappa = sqrt(1024 / 1023) = 1.000489; the ellipse's
    // half-extents are 2 kappa = 2.000977 (u) and 0.25 kappa = 0.250122 (v); R = kappa + 1/256
    // = 1.004395. Rows: |j + 0.5 - 4| <= 0.250122 + 1.004395 -> j = 3, 4. Columns (the slab
    // holds v = 0, so the full u extent): |i + 0.5 - 4| <= 2.000977 + 1.004395 -> i = 1..6.
    // R over those: 30 + 3 = 33 .. 180 + 4 = 184; G: 71 .. 222; then +- 1.5 (0.5 linear, 0.5
    // mip lerp, 0.5 framebuffer).
    const Texture tex = texture_of(8, 8, [](int i, int j) {
        const auto r = static_cast<std::uint8_t>(30 * i + j);
        return Texel(r, 255 - r, 0, 255);
    });
    const TexelDerivatives d = derivatives({2, 0}, {0, 0.25});
    const Sampler s = sampler(GL_LINEAR, GL_LINEAR, 16);
    const ColorRange r = sample_anisotropic_range(tex, s, {0.5, 0.5, 0}, &d, 1);
    EXPECT_DOUBLE_EQ(r.lo.r, 33 - 1.5);
    EXPECT_DOUBLE_EQ(r.hi.r, 184 + 1.5);
    EXPECT_DOUBLE_EQ(r.lo.g, 71 - 1.5);
    EXPECT_DOUBLE_EQ(r.hi.g, 222 + 1.5);
    EXPECT_DOUBLE_EQ(r.lo.b, -1.5);
    EXPECT_DOUBLE_EQ(r.hi.a, 256.5);
    // It rejects texels outside the footprint: column 0 (R <= 7) and 7 (R >= 210).
    // The isotropic bound (N = 1) is the bilinear sample at (3.5, 3.5): texels (3..4, 3..4),
    // R = 93, 94, 123, 124, average 108.5, within its sub-texel latitude: much narrower.
    const ColorRange iso =
        sample_anisotropic_range(tex, sampler(GL_LINEAR, GL_LINEAR, 1), {0.5, 0.5, 0}, &d, 1);
    EXPECT_GT(iso.lo.r, 100);
    EXPECT_LT(iso.hi.r, 117);
}

TEST(Anisotropic, HullOfADiagonalFootprint) {
    // dx = (2, 2), dy = 0: a segment p + t (2, 2) kappa, |t| <= 1, p = (4, 4). A texel center
    // c = p + (a, b) is inside when some t has |a - t|, |b - t| <= R = 1.004395 with |t| <=
    // 2.000977: |a - b| <= 2.0088 and a, b in [-3.0054, 3.0054]; with a, b = i - 3.5, j - 3.5:
    // i, j in 1..6 and |i - j| <= 2. R = 30 |i - j| is at most 60 there (the texture holds 210).
    const Texture tex = texture_of(8, 8, [](int i, int j) {
        const auto r = static_cast<std::uint8_t>(30 * std::abs(i - j));
        return Texel(r, r, r, 255);
    });
    const TexelDerivatives d = derivatives({2, 2}, {0, 0});
    const ColorRange r =
        sample_anisotropic_range(tex, sampler(GL_LINEAR, GL_LINEAR, 16), {0.5, 0.5, 0}, &d, 1);
    EXPECT_DOUBLE_EQ(r.lo.r, -1.5);
    EXPECT_DOUBLE_EQ(r.hi.r, 60 + 1.5);
    // The other diagonal, dx = (2, -2): offsets (t, -t); now |a + b| <= 2.0088 and the same
    // box: texel (1, 6) (a, b = -2.5, 2.5, t = -2) is inside, |i - j| = 5: up to 150.
    const TexelDerivatives e = derivatives({2, -2}, {0, 0});
    EXPECT_DOUBLE_EQ(
        sample_anisotropic_range(tex, sampler(GL_LINEAR, GL_LINEAR, 16), {0.5, 0.5, 0}, &e, 1).hi.r,
        150 + 1.5);
}

namespace {
// Whether the box [c - r, c + r] meets the ellipse {p + kappa J w : |w| <= 1}, by minimizing
// g(x) = (x - p)^T M^-1 (x - p), M = kappa^2 J J^T + 1e-12 I, over the box: 0 if p is inside,
// else the least of the four edges, each a clamped 1D quadratic (g is convex).
bool box_meets_ellipse(glm::dvec2 c, glm::dvec2 r, glm::dvec2 p, const glm::dmat2 &J) {
    const glm::dmat2 m =
        kEwaCutoffScale * kEwaCutoffScale * J * glm::transpose(J) + glm::dmat2(1e-12, 0, 0, 1e-12);
    const glm::dmat2 a = glm::inverse(m);
    const glm::dvec2 lo = c - r - p, hi = c + r - p; // the box relative to p
    if (lo.x <= 0 && hi.x >= 0 && lo.y <= 0 && hi.y >= 0) return true;
    double best = HUGE_VAL;
    for (int axis = 0; axis < 2; ++axis)
        for (double fixed : {lo[axis], hi[axis]}) {
            const int other = 1 - axis;
            // g = a_ff f^2 + 2 a_fo f o + a_oo o^2, least at o = -a_fo f / a_oo.
            const double o =
                std::clamp(-a[axis][other] * fixed / a[other][other], lo[other], hi[other]);
            glm::dvec2 d;
            d[axis] = fixed;
            d[other] = o;
            best = std::min(best, glm::dot(d, a * d));
        }
    return best <= 1;
}
} // namespace

TEST(Anisotropic, FootprintHullHoldsExactlyTheTexelsWhoseBoxMeetsTheEllipse) {
    // One bright texel among zeros, the border zero: the hull's top is 255 exactly when the
    // row-slab method takes that texel. Compared with a direct box-ellipse test over random
    // ellipses (sheared, rotated, thin), centers and radii, one and two candidates.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-3, 3), pos(0, 8), rad(0.5, 1.5);
    Sampler smp;
    smp.wrap_s = smp.wrap_t = GL_CLAMP_TO_BORDER;
    int inside = 0, outside = 0;
    for (int trial = 0; trial < 60; ++trial) {
        const glm::dmat2 j[2] = {glm::dmat2(u(rng), u(rng), u(rng), u(rng)),
                                 glm::dmat2(u(rng), u(rng), u(rng), u(rng)) * 0.3};
        const glm::dvec2 p(pos(rng), pos(rng)), r(rad(rng), rad(rng));
        const int count = 1 + trial % 2;
        for (int bright = 0; bright < 64; ++bright) {
            const Texture tex = texture_of(8, 8, [&](int i, int jj) {
                const auto v = static_cast<std::uint8_t>(i + 8 * jj == bright ? 255 : 0);
                return Texel(v, v, v, 255);
            });
            const glm::dvec2 c(bright % 8 + 0.5, bright / 8 + 0.5);
            bool expect = false;
            for (int k = 0; k < count; ++k)
                expect = expect || box_meets_ellipse(c, r, p, j[k]);
            const ColorRange h = footprint_hull(tex.level(0), smp, p, j, count, r);
            EXPECT_EQ(h.hi.r == 255, expect) << "trial " << trial << " texel " << bright;
            (expect ? inside : outside) += 1;
        }
    }
    // Both kinds occur often enough for the comparison to mean something.
    EXPECT_GT(inside, 500);
    EXPECT_GT(outside, 500);
}

TEST(Anisotropic, StripesAtAGrazingAngleTellSixteenFromOne) {
    // 64x64 vertical stripes 8 texels wide (white on [0, 8), black on [8, 16), ...), box
    // mipmaps: levels 1-3 keep stripes 4, 2, 1 texels wide, level 4 on are (255 * 2 + 2) / 4
    // = 128 gray. A grazing footprint: 0.8 texel per pixel across the stripes (x), 21 along
    // them (y), centered in a white stripe (u = 4).
    Texture tex = texture_of(64, 64, [](int i, int) {
        const auto v = static_cast<std::uint8_t>((i / 8) % 2 ? 0 : 255);
        return Texel(v, v, v, 255);
    });
    add_box_mipmaps(tex);
    ASSERT_EQ(tex.level(4).at(0, 0).r, 128);
    const TexelDerivatives d = derivatives({0.8, 0}, {0, 21});
    const glm::dvec3 str(4.0 / 64, 0.5, 0);
    const Sampler s16 = sampler(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 16);
    const Sampler s1 = sampler(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 1);
    // N = 16: rho' = max(21 / 16, 0.8) = 1.3125 at both ends (ratio 26 > 16), lambda' in
    // 0.3923 -+ 0.0900: levels 0 and 1. Level 0: |c - 4| <= 0.8 kappa + R = 1.805 -> centers
    // 2.5..5.5, white; level 1: |c - 2| <= 0.4 kappa + R = 1.405 -> 1.5, 2.5, white. The hull
    // is 255 alone: [253.5, 256.5].
    const ColorRange r16 = sample_anisotropic_range(tex, s16, str, &d, 1);
    EXPECT_DOUBLE_EQ(r16.lo.r, 253.5);
    EXPECT_DOUBLE_EQ(r16.hi.r, 256.5);
    // N = 1: lambda = log2 21 = 4.39 -+ 0.09: levels 4 and 5, all 128.
    const ColorRange r1 = sample_anisotropic_range(tex, s1, str, &d, 1);
    EXPECT_LT(r1.hi.r, 130);
    EXPECT_GT(r1.lo.r, 126);
    // Each ideal lies inside its own bounds and outside the other's.
    const Color ideal16 = sample_anisotropic(tex, s16, str, d);
    const Color ideal1 = sample_anisotropic(tex, s1, str, d);
    EXPECT_NEAR(ideal16.r, 255, 1e-9);
    EXPECT_NEAR(ideal1.r, 128, 1e-9);
    EXPECT_GT(ideal16.r, r1.hi.r);
    EXPECT_LT(ideal1.r, r16.lo.r);
}

TEST(Anisotropic, OnlyTwoDimensionalTextures) {
    Level l;
    l.width = 4;
    l.texels.assign(4, Texel(0));
    const Texture tex = make_texture(GL_TEXTURE_1D, GL_RGBA, l);
    const TexelDerivatives d = derivatives({1, 0}, {0, 1});
    EXPECT_THROW(sample_anisotropic(tex, sampler(GL_LINEAR, GL_LINEAR, 4), {0, 0, 0}, d),
                 std::invalid_argument);
}
