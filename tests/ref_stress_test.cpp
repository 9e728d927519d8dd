// Numerical stress of the reference: huge and tiny coordinates, every wrap mode and filter,
// fixed seeds. Wrapping must stay periodic far from the origin, and the conforming interval
// must always contain the ideal value and stay within the representable range plus slack.
#include "random_tiles.hpp"
#include "ref/anisotropic.hpp"
#include "ref/fast_sampler.hpp"
#include "ref/gl_tokens.hpp"
#include "ref/precision.hpp"
#include "ref/projective.hpp"
#include "ref/sampling.hpp"
#include "ref/texgen.hpp"
#include "ref/wrap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

using namespace gt::ref;

namespace {
const int kWraps[] = {GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE,
                      GL_CLAMP_TO_BORDER};
const int kFilters[] = {GL_NEAREST, GL_LINEAR};
const int kMinFilters[] = {GL_NEAREST,
                           GL_LINEAR,
                           GL_NEAREST_MIPMAP_NEAREST,
                           GL_LINEAR_MIPMAP_NEAREST,
                           GL_NEAREST_MIPMAP_LINEAR,
                           GL_LINEAR_MIPMAP_LINEAR};

double unit_angle(std::mt19937 &rng) {
    return std::uniform_real_distribution<double>(0, 6.283185307179586)(rng);
}

Level random_texture(std::mt19937 &rng, int w, int h) {
    std::vector<std::uint8_t> rgba(static_cast<size_t>(w) * h * 4);
    for (auto &b : rgba)
        b = static_cast<std::uint8_t>(rng() & 255);
    return make_texture_2d(w, h, 4, rgba.data()).level(0);
}
} // namespace

TEST(Stress, RepeatIsPeriodicFarFromTheOrigin) {
    std::mt19937 rng(1);
    const Level tex = random_texture(rng, 16, 8);
    Sampler smp;
    for (int filter : kFilters) {
        smp.min_filter = smp.mag_filter = filter;
        for (int wrap : {GL_REPEAT, GL_MIRRORED_REPEAT}) {
            smp.wrap_s = smp.wrap_t = wrap;
            for (int n = 0; n < 20000; ++n) {
                // Dyadic fractions: s + 2k is exact in double, so any difference is the
                // reference's, not the input's.
                const double s = (rng() % 4096) / 4096.0, t = (rng() % 4096) / 4096.0;
                const double k = 2.0 * static_cast<double>(rng() % 1000000);
                EXPECT_EQ(sample(tex, smp, filter, s, t), sample(tex, smp, filter, s + k, t - k))
                    << "wrap 0x" << std::hex << wrap << " filter 0x" << filter << " s " << s;
            }
        }
    }
}

TEST(Stress, IntervalAlwaysContainsTheIdealAndStaysInRange) {
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> coord(-1e4, 1e4), small(-1e-7, 1e-7);
    // The border colour is a float colour: float_color_latitude of at most 255 on top.
    const double slack = kFramebufferRounding + kLinearArithmetic + kFloatColorLatitudeMax + 1e-9;
    long cases = 0;
    for (int size : {1, 2, 3, 16, 1024}) {
        const Level tex = random_texture(rng, size, std::max(1, size / 2));
        for (int wrap : kWraps) {
            for (int filter : kFilters) {
                Sampler smp;
                smp.wrap_s = smp.wrap_t = wrap;
                smp.min_filter = smp.mag_filter = filter;
                smp.border = Color(rng() & 255, rng() & 255, rng() & 255, 255);
                for (int n = 0; n < 2000; ++n, ++cases) {
                    const bool tiny = n % 2;
                    const double s = tiny ? small(rng) : coord(rng);
                    const double t = tiny ? 1.0 + small(rng) : coord(rng);
                    const Color v = sample(tex, smp, filter, s, t);
                    const ColorRange r = sample_range(tex, smp, filter, s, t);
                    for (int c = 0; c < 4; ++c) {
                        ASSERT_TRUE(std::isfinite(v[c]));
                        ASSERT_LE(r.lo[c], v[c]);
                        ASSERT_GE(r.hi[c], v[c]);
                        ASSERT_GE(r.lo[c], -slack);
                        ASSERT_LE(r.hi[c], 255 + slack);
                    }
                }
            }
        }
    }
    EXPECT_EQ(cases, 5L * 5 * 2 * 2000);
}

TEST(Stress, FastIdealEqualsTheGenericSampler) {
    // FastTexture2D re-implements sample_lod for speed: the same texel choices and weights in
    // double, its LINEAR lerps in float, so they agree to kFastIdealError (2^-13, derived in
    // fast_sampler.hpp from the float lerps' roundings).
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> coord(-3, 3), lod(-2, 8);
    long cases = 0;
    // The base format decides how the border converts (border_as_texel), so each size comes in
    // another format; BASE/MAX_LEVEL vary per sampler.
    const int formats[] = {GL_RGBA, GL_LUMINANCE, GL_ALPHA, GL_INTENSITY};
    int format_index = 0;
    for (int size : {1, 3, 8, 37}) {
        const Texture tex = *gt::random_tiles::random_mip_texture(rng, formats[format_index++],
                                                                  size, std::max(1, size / 2));
        for (int wrap : kWraps)
            for (int min_filter : kMinFilters)
                for (int mag_filter : kFilters) {
                    Sampler smp;
                    smp.wrap_s = wrap;
                    smp.wrap_t = kWraps[rng() % 5];
                    smp.min_filter = min_filter;
                    smp.mag_filter = mag_filter;
                    smp.border = Color(rng() & 255, rng() & 255, rng() & 255, rng() & 255);
                    const int levels = tex.level_count();
                    smp.base_level = static_cast<int>(rng() % levels);
                    smp.max_level =
                        smp.base_level + static_cast<int>(rng() % (levels - smp.base_level));
                    const FastTexture2D fast(tex, smp);
                    for (int n = 0; n < 200; ++n, ++cases) {
                        const double s = coord(rng), t = coord(rng), lambda = lod(rng);
                        const Color a = fast.sample(s, t, lambda);
                        const Color b = sample_lod(tex, smp, 0, {s, t, 0}, lambda);
                        for (int c = 0; c < 4; ++c)
                            ASSERT_NEAR(a[c], b[c], kFastIdealError)
                                << "size " << size << " min 0x" << std::hex << min_filter;
                    }
                }
    }
    EXPECT_EQ(cases, 4L * 5 * 6 * 2 * 200);
}

TEST(Stress, ProjectiveIdealWithinItsDerivedErrorOfSampleLod) {
    // ProjectiveTexture's 2D ideal against sample_lod at the exact (s, t) and the exact lambda,
    // pixel by pixel: within kProjectiveIdealError (projective.hpp), which covers the fast
    // sampler's float lerps and, for filters continuous in lambda, lambda from log2 in float.
    // Planes from magnified to lambda 8, all six min filters, both mag filters, four wraps.
    std::mt19937 rng(17);
    const Texture tex =
        *gt::random_tiles::random_mip_texture(rng, GL_RGBA, 64, 64); // REPEAT needs 2^n
    const auto shared = std::make_shared<const Texture>(tex);
    const int wraps[] = {GL_REPEAT, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT, GL_CLAMP_TO_BORDER};
    constexpr int kSize = 48;
    std::uniform_real_distribution<double> unit(-1, 1);
    long pixels = 0, fast_lambda = 0;
    double worst = 0;
    for (int trial = 0; trial < 24; ++trial) {
        ProjectiveMap map; // Q from 1 to about 1 + 6 across the window: lambda climbs with it
        const double spread = std::exp2(trial % 8 - 3);
        map.q = {unit(rng) * 2.0 / kSize, (3 + unit(rng)) / kSize, 1};
        map.s = {spread * (1 + unit(rng) * 0.3) / kSize, spread * unit(rng) * 0.2 / kSize,
                 unit(rng)};
        map.t = {spread * unit(rng) * 0.2 / kSize, spread * (3 + unit(rng)) / kSize, unit(rng)};
        for (int min_filter : kMinFilters)
            for (int mag_filter : kFilters) {
                Sampler smp;
                smp.min_filter = min_filter;
                smp.mag_filter = mag_filter;
                smp.wrap_s = wraps[trial % 4];
                smp.wrap_t = wraps[(trial / 4) % 4];
                smp.lod_bias = trial % 3 == 0 ? unit(rng) : 0.0;
                smp.border = Color(rng() & 255, rng() & 255, rng() & 255, rng() & 255);
                const ProjectiveTexture model(shared, smp, map);
                fast_lambda += FastTexture2D(tex, smp).continuous_in_lambda();
                for (int y = 0; y < kSize; ++y) {
                    Color row[kSize];
                    model.ideal_row(y, 0, kSize, row);
                    for (int x = 0; x < kSize; ++x, ++pixels) {
                        glm::dvec3 dx, dy;
                        map.derivatives(x + 0.5, y + 0.5, dx, dy);
                        const double lambda = lambda_from_rho(
                            rho_exact(texel_derivatives(dx, dy, 2, {64, 64, 1})), smp);
                        const Color want =
                            sample_lod(tex, smp, 0, map.at(x + 0.5, y + 0.5), lambda);
                        for (int c = 0; c < 4; ++c) {
                            worst = std::max(worst, std::abs(row[x][c] - want[c]));
                            ASSERT_NEAR(row[x][c], want[c], kProjectiveIdealError)
                                << "pixel (" << x << ", " << y << ") min 0x" << std::hex
                                << min_filter << " mag 0x" << mag_filter;
                        }
                    }
                }
            }
    }
    EXPECT_EQ(pixels, 24L * 6 * 2 * kSize * kSize);
    EXPECT_EQ(fast_lambda,
              24L * 2); // LINEAR_MIPMAP_LINEAR + LINEAR, NEAREST_MIPMAP_LINEAR + NEAREST
    std::printf("projective ideal: worst %.3g of %.3g\n", worst, kProjectiveIdealError);
}

TEST(Stress, EwaKernelExpWithinItsDerivedError) {
    // The AVX2 EWA kernel's exp (anisotropic.cpp) against std::exp on [-2, 0], the range of
    // -2 r^2 it is used on, to kEwaExpError (2^-26, derived there) relative, plus glibc's own
    // error (< 1 ulp, 2^-52). Without AVX2 there is no kernel: ewa_level is ewa_level_exact.
    const double x0[4] = {0, -1, -2, -0.5};
    double probe[4];
    if (!ewa_exp4(x0, probe)) {
        std::mt19937 rng(11);
        const Level level = random_texture(rng, 8, 8);
        const glm::dmat2 J(1.5, 0.3, -0.2, 4);
        EXPECT_EQ(ewa_level(level, Sampler{}, {3.1, 2.7}, J),
                  ewa_level_exact(level, Sampler{}, {3.1, 2.7}, J));
        return;
    }
    double worst = 0;
    constexpr int kSteps = 1 << 20;
    for (int n = 0; n <= kSteps; n += 4) {
        double x[4], y[4];
        for (int k = 0; k < 4; ++k)
            x[k] = -2.0 * std::min(n + k, kSteps) / kSteps;
        ASSERT_TRUE(ewa_exp4(x, y));
        for (int k = 0; k < 4; ++k)
            worst = std::max(worst, std::abs(y[k] - std::exp(x[k])) / std::exp(x[k]));
    }
    EXPECT_LE(worst, kEwaExpError + 1.0 / (1LL << 52)) << "worst relative error " << worst;
    std::printf("EWA exp: worst relative error %.3g (derived bound %.3g)\n", worst, kEwaExpError);
}

TEST(Stress, EwaCutoffWithoutDivisionIsTheDivisionsTest) {
    // The kernel skips a texel where fl(q - det) > det 2^-53 (ewa_outside), ewa_level_exact
    // where fl(q / det) > 1: the same decision for every q, det >= 1 (anisotropic.cpp). Near
    // the boundary (q within 64 ulps of det either way, where the two could part) and far
    // from it, on random determinants.
    std::mt19937 rng(14);
    std::uniform_real_distribution<double> exponent(0, 40), far(-3, 3);
    long cases = 0, outside = 0;
    for (int n = 0; n < 20000; ++n) {
        const double det = std::exp2(exponent(rng));
        std::vector<double> qs;
        double q = det;
        for (int k = 0; k < 64; ++k)
            q = std::nextafter(q, HUGE_VAL), qs.push_back(q);
        q = det;
        for (int k = 0; k < 64; ++k)
            q = std::nextafter(q, 0.0), qs.push_back(q);
        qs.push_back(det);
        qs.push_back(det * std::exp2(far(rng)));
        qs.push_back(-det * 1e-17);
        for (const double x : qs) {
            ++cases;
            outside += x / det > 1;
            ASSERT_EQ(ewa_outside(x, det), x / det > 1) << "q " << x << " det " << det;
        }
    }
    EXPECT_GT(outside, 0);
    EXPECT_LT(outside, cases);
}

TEST(Stress, FastEwaWithinItsDerivedErrorOfTheExactOne) {
    // ewa_level (the ideal: AVX2, four texels at a time, polynomial exp) against
    // ewa_level_exact (the definition) to kEwaIdealError (2^-16, derived in anisotropic.hpp
    // for up to 2^20 texels; these footprints hold at most a few thousand), on every wrap
    // mode, random positions (far ones included) and random footprints up to 40 texels long.
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> pos(-60, 60), axis(-20, 20), unit(0, 1);
    long cases = 0;
    for (int size : {1, 3, 8, 37, 64}) {
        const Level level = random_texture(rng, size, std::max(1, size / 2));
        for (int wrap_s : kWraps)
            for (int wrap_t : kWraps) {
                Sampler smp;
                smp.wrap_s = wrap_s;
                smp.wrap_t = wrap_t;
                smp.border = Color(rng() & 255, rng() & 255, rng() & 255, rng() & 255);
                for (int n = 0; n < 200; ++n, ++cases) {
                    const glm::dvec2 p(pos(rng), pos(rng));
                    // Every fourth footprint thin (minor axis below a texel), as under 16x.
                    const double thin = n % 4 == 0 ? 0.05 : 1;
                    const glm::dmat2 J(axis(rng), axis(rng), thin * axis(rng),
                                       thin * axis(rng) * unit(rng));
                    const Color a = ewa_level(level, smp, p, J);
                    const Color b = ewa_level_exact(level, smp, p, J);
                    for (int c = 0; c < 4; ++c)
                        ASSERT_NEAR(a[c], b[c], kEwaIdealError)
                            << "size " << size << " wrap 0x" << std::hex << wrap_s << " 0x"
                            << wrap_t << std::dec << " p (" << p.x << ", " << p.y << ")";
                }
            }
    }
    EXPECT_EQ(cases, 5L * 5 * 5 * 200);
}

TEST(Stress, AnisotropicIdealLiesInsideItsBounds) {
    // The verifier passes a byte within 0.5 of the ideal without computing the bounds
    // (verify.cpp). Under anisotropy that is sound because the ideal is a convex combination
    // of texels inside the criterion's footprint hull, which the bounds widen by more than
    // 0.5 (anisotropic.hpp): ideal +- 0.5 must lie inside sample_anisotropic_range on random
    // textures, samplers, coordinates and footprints (the exact derivatives and four
    // perturbed candidates, as the quad differences give).
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> coord(-3, 3), scale(0.01, 3), jitter(0.9, 1.1);
    const int min_filters[] = {GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                               GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
    long cases = 0;
    for (int size : {4, 16, 37}) {
        const auto tex = gt::random_tiles::random_mip_texture(rng, GL_RGBA, size, size);
        for (int wrap : kWraps)
            for (int min_filter : min_filters)
                for (double degree : {2.0, 4.0, 16.0}) {
                    Sampler smp;
                    smp.wrap_s = wrap;
                    smp.wrap_t = kWraps[rng() % 5];
                    smp.min_filter = min_filter;
                    smp.mag_filter = GL_LINEAR;
                    smp.max_anisotropy = degree;
                    smp.border = Color(rng() & 255, rng() & 255, rng() & 255, rng() & 255);
                    for (int n = 0; n < 60; ++n, ++cases) {
                        const glm::dvec3 str(coord(rng), coord(rng), 0);
                        // Up to 16:1 footprints of up to ~3 texels per pixel times size.
                        const double major = scale(rng) * size, minor = major / (1 + rng() % 16);
                        const double angle = unit_angle(rng);
                        TexelDerivatives d[5];
                        d[0].dx = {major * std::cos(angle), major * std::sin(angle), 0};
                        d[0].dy = {-minor * std::sin(angle), minor * std::cos(angle), 0};
                        for (int k = 1; k < 5; ++k) {
                            d[k].dx = d[0].dx * jitter(rng);
                            d[k].dy = d[0].dy * jitter(rng);
                        }
                        const Color ideal = sample_anisotropic(*tex, smp, str, d[0]);
                        // The row path (a batch of lookups, two kernels interleaved; eight,
                        // so that lambda' takes the float log2 where the ideal is continuous
                        // in it): the same bits where not, within kAnisotropicRowError where
                        // so; ideal +- 0.5 inside the bounds for both.
                        const glm::dvec2 st(str.x, str.y);
                        Color batch[8];
                        const glm::dvec2 sts[8] = {{0.37, 0.61}, st,          {-1.3, 2.2},
                                                   {0.1, 0.2},   {2.5, -0.7}, {-0.4, 0.9},
                                                   {1.7, 1.1},   {0.05, -2.9}};
                        const TexelDerivatives ds[8] = {d[4], d[0], d[1], d[2],
                                                        d[3], d[1], d[2], d[3]};
                        sample_anisotropic_bordered_n(*tex, with_texel_border(*tex, smp), sts, ds,
                                                      8, batch);
                        if (anisotropic_continuous_in_lambda(smp)) {
                            for (int c = 0; c < 4; ++c)
                                ASSERT_NEAR(batch[1][c], ideal[c], kAnisotropicRowError);
                        } else {
                            ASSERT_EQ(0, std::memcmp(&batch[1], &ideal, sizeof ideal));
                        }
                        const ColorRange r = sample_anisotropic_range(*tex, smp, str, d, 5);
                        for (const Color &v : {ideal, batch[1]})
                            for (int c = 0; c < 4; ++c) {
                                ASSERT_LE(r.lo[c], v[c] - 0.5)
                                    << "size " << size << " min 0x" << std::hex << min_filter;
                                ASSERT_GE(r.hi[c], v[c] + 0.5)
                                    << "size " << size << " min 0x" << std::hex << min_filter;
                            }
                    }
                }
    }
    EXPECT_EQ(cases, 3L * 5 * 5 * 3 * 60);
}

TEST(Stress, AnisotropicIdealOfARowIsThePixelsComposedSteps) {
    // ProjectiveTexture::ideal_row's anisotropic branch computes s, t and the derivatives with
    // map.at's and map.derivatives' expressions and takes a row's lookups in batches, two EWA
    // kernels interleaved (sample_anisotropic_bordered_n): the result is sample_anisotropic of
    // the composed public steps, pixel by pixel, the same bits where the ideal is not
    // continuous in lambda'; where it is, lambda' takes the float log2 and the result lies
    // within kAnisotropicRowError (a broken float log2 fails here: an error of 2^-10 in
    // lambda' moves a blend of two random levels by far more). Random planes, textures (NPOT
    // too), wraps, mipmapped min filters and degrees.
    std::mt19937 rng(21);
    double worst = 0;
    long continuous = 0;
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int mins[] = {GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                        GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
    long pixels = 0;
    for (int k = 0; k < 40; ++k) {
        const int w = k % 4 == 3 ? 5 + static_cast<int>(rng() % 40) : 1 << (rng() % 7);
        const int h = k % 4 == 3 ? 3 + static_cast<int>(rng() % 40) : 1 << (rng() % 7);
        const auto tex = gt::random_tiles::random_mip_texture(rng, GL_RGBA, w, h);
        Sampler smp;
        smp.min_filter = mins[rng() % 5];
        smp.mag_filter = rng() % 2 ? GL_LINEAR : GL_NEAREST;
        smp.wrap_s = kWraps[rng() % 5];
        smp.wrap_t = kWraps[rng() % 5];
        smp.border = Color(255 * unit(rng), 255 * unit(rng), 255 * unit(rng), 255 * unit(rng));
        smp.max_anisotropy = k % 3 == 0 ? 2 : k % 3 == 1 ? 4 : 16;
        ProjectiveMap map;
        map.s = {(unit(rng) - 0.5) / 4, (unit(rng) - 0.5) / 8, 4 * unit(rng) - 2};
        map.t = {(unit(rng) - 0.5) / 8, (unit(rng) - 0.5) / 4, 4 * unit(rng) - 2};
        map.q = {0, unit(rng) / 16, 1};
        const ProjectiveTexture model(tex, smp, map);
        Color row[70];
        for (int y = 0; y < 12; ++y) {
            model.ideal_row(y, 3, 73, row); // more than one of its 64-pixel chunks
            for (int x = 3; x < 73; ++x, ++pixels) {
                glm::dvec3 dx, dy;
                map.derivatives(x + 0.5, y + 0.5, dx, dy);
                const Color want = sample_anisotropic(*tex, smp, map.at(x + 0.5, y + 0.5),
                                                      texel_derivatives(dx, dy, 2, {w, h, 1}));
                if (anisotropic_continuous_in_lambda(smp)) {
                    ++continuous;
                    for (int c = 0; c < 4; ++c) {
                        worst = std::max(worst, std::abs(row[x - 3][c] - want[c]));
                        ASSERT_NEAR(row[x - 3][c], want[c], kAnisotropicRowError)
                            << "case " << k << " pixel (" << x << ", " << y << ")";
                    }
                } else {
                    ASSERT_EQ(0, std::memcmp(&row[x - 3], &want, sizeof want))
                        << "case " << k << " pixel (" << x << ", " << y << ")";
                }
            }
        }
    }
    EXPECT_EQ(pixels, 40L * 12 * 70);
    EXPECT_GT(continuous, 0);
    EXPECT_LT(continuous, pixels);
    std::printf("worst |row - pixel| where continuous in lambda' %.3g (derived bound %.3g)\n",
                worst, kAnisotropicRowError);
}

TEST(Stress, AnisotropicIdealWithinItsDerivedErrorOfTheDefinition) {
    // The whole ideal (sample_anisotropic: lambda', the levels, the kernel's EWA on each, the
    // blend) against the same steps with ewa_level_exact, the definition: each level's value is
    // within kEwaIdealError (anisotropic.hpp), so the blend (1 - w) a + w b is too, plus both
    // sides' roundings of it (3 each, of values <= 255: 6 * 255 * 2^-53 < 1e-12). Random
    // footprints up to 16:1 at random angles, on every wrap pair and degree.
    std::mt19937 rng(22);
    std::uniform_real_distribution<double> coord(-3, 3), scale(0.01, 3);
    double worst = 0, worst_row = 0;
    long cases = 0;
    for (int size : {8, 37, 64}) {
        const auto tex = gt::random_tiles::random_mip_texture(rng, GL_RGBA, size, size);
        for (int wrap_s : kWraps)
            for (int wrap_t : kWraps)
                for (double degree : {2.0, 16.0}) {
                    Sampler smp;
                    smp.wrap_s = wrap_s;
                    smp.wrap_t = wrap_t;
                    smp.min_filter = GL_LINEAR_MIPMAP_LINEAR;
                    smp.mag_filter = GL_LINEAR;
                    smp.max_anisotropy = degree;
                    smp.border = Color(rng() & 255, rng() & 255, rng() & 255, rng() & 255);
                    const Sampler bordered = with_texel_border(*tex, smp);
                    glm::dvec2 sts[40];
                    TexelDerivatives ds[40];
                    Color wants[40];
                    for (int n = 0; n < 40; ++n, ++cases) {
                        const glm::dvec3 str(coord(rng), coord(rng), 0);
                        const double major = scale(rng) * size, minor = major / (1 + rng() % 16);
                        const double angle = unit_angle(rng);
                        TexelDerivatives d;
                        d.dx = {major * std::cos(angle), major * std::sin(angle), 0};
                        d.dy = {-minor * std::sin(angle), minor * std::cos(angle), 0};
                        const Color got = sample_anisotropic(*tex, smp, str, d);
                        const LevelChoice c =
                            choose_levels(*tex, bordered, anisotropic_lambda(d, bordered));
                        const glm::dvec2 st(wrap_coordinate(smp.wrap_s, str.x),
                                            wrap_coordinate(smp.wrap_t, str.y));
                        auto exact = [&](int l) {
                            const Level &level = tex->level(l);
                            return ewa_level_exact(level, bordered,
                                                   {st.x * level.width, st.y * level.height},
                                                   level_jacobian(d, tex->level(0), level));
                        };
                        Color want = exact(c.level_a);
                        if (c.weight_b != 0)
                            want = (1 - c.weight_b) * want + c.weight_b * exact(c.level_b);
                        for (int ch = 0; ch < 4; ++ch) {
                            worst = std::max(worst, std::abs(got[ch] - want[ch]));
                            ASSERT_NEAR(got[ch], want[ch], kEwaIdealError + 1e-12)
                                << "size " << size << " wrap 0x" << std::hex << wrap_s << " 0x"
                                << wrap_t;
                        }
                        sts[n] = {str.x, str.y};
                        ds[n] = d;
                        wants[n] = want;
                    }
                    // The row path (40 lookups: lambda' by the float log2, this sampler being
                    // continuous in it) within kEwaIdealError + kAnisotropicRowError.
                    ASSERT_TRUE(anisotropic_continuous_in_lambda(bordered));
                    Color rows[40];
                    sample_anisotropic_bordered_n(*tex, bordered, sts, ds, 40, rows);
                    for (int n = 0; n < 40; ++n)
                        for (int ch = 0; ch < 4; ++ch) {
                            worst_row = std::max(worst_row, std::abs(rows[n][ch] - wants[n][ch]));
                            ASSERT_NEAR(rows[n][ch], wants[n][ch],
                                        kEwaIdealError + kAnisotropicRowError + 1e-12);
                        }
                }
    }
    EXPECT_EQ(cases, 3L * 5 * 5 * 2 * 40);
    // The kernel is not the definition (a polynomial exp, other sums): some difference shows.
    const double probe[4] = {-1, -1, -1, -1};
    double value[4];
    if (ewa_exp4(probe, value)) {
        EXPECT_GT(worst, 0.0);
    }
    std::printf("worst |ideal - definition| %.3g (derived bound %.3g), of the row path %.3g "
                "(%.3g)\n",
                worst, kEwaIdealError, worst_row, kEwaIdealError + kAnisotropicRowError);
}

TEST(Stress, FastIdealOfManyPointsEqualsOnePointAtATime) {
    // sample_n's kernels (four points portable, eight with AVX2) compute what sample computes
    // with the same roundings in the same order: bit-identical, every format, wrap pair, filter
    // pair and level range, with groups of points on one level (the kernel) and on several
    // (one at a time).
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> coord(-3, 3), lod(-2, 8);
    const int min_filters[] = {GL_NEAREST, GL_LINEAR, GL_LINEAR_MIPMAP_NEAREST,
                               GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST_MIPMAP_LINEAR};
    long kernel_cases = 0;
    for (int size : {1, 8, 16, 37}) {
        const Texture tex = *gt::random_tiles::random_mip_texture(
            rng, size == 16 ? GL_LUMINANCE_ALPHA : GL_RGBA, size, std::max(1, size / 4));
        for (int wrap_s : kWraps)
            for (int wrap_t : kWraps)
                for (int min_filter : min_filters)
                    for (int mag_filter : kFilters) {
                        Sampler smp;
                        smp.wrap_s = wrap_s;
                        smp.wrap_t = wrap_t;
                        smp.min_filter = min_filter;
                        smp.mag_filter = mag_filter;
                        smp.base_level = static_cast<int>(rng() % tex.level_count());
                        FastTexture2D fast(tex, smp);
                        // The kernel takes LINEAR on both sides and the wraps it does in vector
                        // integer ops, per axis: a mask (REPEAT, power-of-two sizes on every
                        // level read) or a clamp (CLAMP_TO_EDGE).
                        bool pot_width = true, pot_height = true;
                        for (int l = smp.base_level; l <= last_mip_level(tex, smp); ++l) {
                            const Level &level = tex.level(l);
                            pot_width = pot_width && (level.width & (level.width - 1)) == 0;
                            pot_height = pot_height && (level.height & (level.height - 1)) == 0;
                        }
                        auto vector_wrap = [&](int wrap, bool pot) {
                            return wrap == GL_CLAMP_TO_EDGE || (wrap == GL_REPEAT && pot);
                        };
                        const bool linear_levels =
                            min_filter != GL_NEAREST && min_filter != GL_NEAREST_MIPMAP_LINEAR;
                        ASSERT_EQ(fast.kernel_applies(), mag_filter == GL_LINEAR && linear_levels &&
                                                             vector_wrap(wrap_s, pot_width) &&
                                                             vector_wrap(wrap_t, pot_height));
                        kernel_cases += fast.kernel_applies();
                        for (int width : {4, 8}) {
                            fast.set_kernel_width(width);
                            constexpr int kPoints = 67; // not a multiple of 4 or 8
                            double s[kPoints], t[kPoints], lambda[kPoints];
                            for (int k = 0; k < kPoints; ++k) {
                                s[k] = coord(rng);
                                t[k] = coord(rng);
                                // The first four groups of 8 and every other one after them
                                // share one lambda each (one level pair: the kernel; two such
                                // groups in a row, the two-group trilinear kernel), the rest
                                // pick theirs.
                                lambda[k] =
                                    (k < 32 || (k / 8) % 2) && k % 8 ? lambda[k - 1] : lod(rng);
                            }
                            Color out[kPoints];
                            fast.sample_n(s, t, lambda, kPoints, out);
                            for (int k = 0; k < kPoints; ++k) {
                                const Color one = fast.sample(s[k], t[k], lambda[k]);
                                for (int c = 0; c < 4; ++c)
                                    ASSERT_EQ(out[k][c], one[c])
                                        << "size " << size << " point " << k << " width "
                                        << fast.kernel_width();
                            }
                        }
                    }
    }
    EXPECT_GT(kernel_cases, 0);
}

// Where GL leaves the result unspecified (a cube map's r = 0, a sphere map's singular
// reflection: NaN coordinates; rho = 0 or infinite), the reference's ideal and bounds stay
// finite: any texel of the levels the filters read, their middle as the ideal.
TEST(Stress, TwoGroupTrilinearKernelEqualsOnePointAtATime) {
    // Under LINEAR_MIPMAP_LINEAR, sample_n takes two groups of 8 at once where both groups'
    // lambdas each pick one level pair: bit-identical to sample, for pairs of groups on the
    // same or different levels, and where the second group spans two pairs (then the groups
    // of 8 take it).
    std::mt19937 rng(21);
    const Texture tex = *gt::random_tiles::random_mip_texture(rng, GL_RGBA, 64, 64);
    std::uniform_real_distribution<double> coord(-3, 3), within(0.05, 0.95);
    for (int wrap : {GL_REPEAT, GL_CLAMP_TO_EDGE}) {
        Sampler smp;
        smp.min_filter = GL_LINEAR_MIPMAP_LINEAR;
        smp.wrap_s = smp.wrap_t = wrap;
        const FastTexture2D fast(tex, smp);
        ASSERT_TRUE(fast.kernel_applies());
        for (int trial = 0; trial < 200; ++trial) {
            constexpr int kPoints = 53;
            double s[kPoints], t[kPoints], lambda[kPoints];
            const int level[2] = {static_cast<int>(rng() % 5), static_cast<int>(rng() % 5)};
            for (int k = 0; k < kPoints; ++k) {
                s[k] = coord(rng);
                t[k] = coord(rng);
                const int group = k / 8;
                // Groups 0 and 1 on one level pair each; in every fourth trial group 1 spans
                // two pairs.
                const bool spans = trial % 4 == 0 && group == 1 && k % 2;
                lambda[k] =
                    group < 2 ? level[group] + (spans ? 1 : 0) + within(rng) : 5.5 * within(rng);
            }
            Color out[kPoints];
            fast.sample_n(s, t, lambda, kPoints, out);
            for (int k = 0; k < kPoints; ++k) {
                const Color one = fast.sample(s[k], t[k], lambda[k]);
                for (int c = 0; c < 4; ++c)
                    ASSERT_EQ(out[k][c], one[c]) << "trial " << trial << " point " << k;
            }
        }
    }
}

TEST(Stress, NoNanOrInfWhereGlLeavesTheResultUnspecified) {
    std::mt19937 rng(5);
    const Texture tex = *gt::random_tiles::random_mip_texture(rng, GL_RGBA, 8, 8);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (int min_filter : gt::random_tiles::kMinFilters)
        for (int wrap : kWraps) {
            Sampler smp;
            smp.min_filter = min_filter;
            smp.wrap_s = smp.wrap_t = wrap;
            smp.border = Color(10, 20, 30, 40);
            for (const glm::dvec3 str :
                 {glm::dvec3(nan, 0.5, 0), glm::dvec3(0.5, nan, 0), glm::dvec3(nan, nan, 0)})
                for (double lambda : {nan, -inf, 0.0, inf}) {
                    const Color v = sample_lod(tex, smp, 0, str, lambda);
                    const ColorRange r = sample_lod_range(tex, smp, 0, str, lambda, lambda);
                    for (int c = 0; c < 4; ++c) {
                        ASSERT_TRUE(std::isfinite(v[c]) && std::isfinite(r.lo[c]) &&
                                    std::isfinite(r.hi[c]));
                        ASSERT_LE(r.lo[c], v[c]);
                        ASSERT_GE(r.hi[c], v[c]);
                    }
                }
            // Finite coordinates with rho = 0 (lambda -inf before the clamps) or inf.
            for (double rho : {0.0, inf}) {
                const double lambda = lambda_from_rho(rho, smp);
                const Color v = sample_lod(tex, smp, 0, {0.3, 0.7, 0}, lambda);
                for (int c = 0; c < 4; ++c)
                    ASSERT_TRUE(std::isfinite(v[c])) << rho;
            }
        }
    // The sphere map toward its singular reflection (0, 0, -1): finite and inside [0, 1] while
    // m > 0, NaN at the singular direction itself (texgen.hpp), which the above covers. Below
    // |(rx, ry)| ~ 1e-154 the squares underflow and m is 0 too (Mesa's float does so below
    // ~1e-19): NaN again, and the same hull.
    for (int k = 1; k <= 1000; k += 37)
        for (double e : {1e-3, 1e-8, 1e-15, 1e-150}) {
            const glm::dvec3 r(e * std::cos(k), e * std::sin(k), -1 + e * e / 2);
            if (e * e == 0) continue;
            const glm::dvec2 st = sphere_map_from_reflection(r);
            ASSERT_TRUE(std::isfinite(st.x) && std::isfinite(st.y)) << e;
            ASSERT_GE(st.x, 0);
            ASSERT_LE(st.x, 1);
        }
    EXPECT_TRUE(std::isnan(sphere_map_from_reflection({0, 0, -1}).x));
}
