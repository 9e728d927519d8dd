// The noise three ways against each other and against an independent implementation:
// - the project's C noise (textures/perlin.c, which bakes the textures) against stb_perlin.h
//   (Sean Barrett's Perlin improved noise, Debian's libstb-dev), fed stb's own lattice: the
//   algorithm (hashing, fade, gradients, blending) is written independently, the tables shared;
// - the reference's exact noise and patterns (common/ref/procedural.hpp) against the C code;
// - the reference's running-error bound against an evaluation in IEEE float32, operation by
//   operation as procedural.frag writes it: the float result must lie inside the bound.
#define STB_PERLIN_IMPLEMENTATION
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wpedantic"
#include <stb/stb_perlin.h>
#pragma GCC diagnostic pop

#include "perlin.h"
#include "ref/procedural.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

using namespace gt::ref;

namespace {

gt_perlin_lattice stb_lattice() {
    gt_perlin_lattice l;
    for (int i = 0; i < 256; ++i) {
        l.permutation[i] = stb__perlin_randtab[i];
        l.gradient[i] = stb__perlin_randtab_grad_idx[i];
    }
    return l;
}

PerlinLattice to_ref(const gt_perlin_lattice &c) {
    PerlinLattice l;
    std::memcpy(l.permutation.data(), c.permutation, 256);
    std::memcpy(l.gradient.data(), c.gradient, 256);
    return l;
}

// stb computes in float: about 40 roundings (fade 6, gradient dots 3 each of 8, 7 lerps of 3)
// of magnitudes at most 10 (fade's 10 f^3) relative 2^-24: 40 * 10 * 2^-24 = 2.4e-5.
constexpr double kStbFloatError = 40 * 10.0 / (1 << 24);

TEST(PerlinNoise, MatchesStbPerlinOnItsLattice) {
    const gt_perlin_lattice l = stb_lattice();
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> coord(-300.0f, 300.0f);
    double worst = 0;
    for (int n = 0; n < 200000; ++n) {
        const float x = coord(rng), y = coord(rng), z = coord(rng);
        const double ours = gt_perlin_noise3(&l, x, y, z);
        const double theirs = stb_perlin_noise3(x, y, z, 0, 0, 0);
        worst = std::max(worst, std::abs(ours - theirs));
        ASSERT_NEAR(ours, theirs, kStbFloatError) << "at (" << x << ", " << y << ", " << z << ")";
    }
    std::printf("C noise vs stb_perlin_noise3: worst difference %.3g over 200000 points\n", worst);
}

// The comparison can fail: two entries of the permutation swapped, or one gradient changed,
// and the noise departs from stb's far beyond the float error somewhere.
TEST(PerlinNoise, ComparisonSeesOneChangedTableEntry) {
    for (int which = 0; which < 2; ++which) {
        gt_perlin_lattice l = stb_lattice();
        if (which == 0)
            std::swap(l.permutation[17], l.permutation[18]);
        else
            l.gradient[40] = static_cast<unsigned char>((l.gradient[40] + 1) % 12);
        std::mt19937 rng(7);
        std::uniform_real_distribution<float> coord(0.0f, 256.0f);
        double worst = 0;
        for (int n = 0; n < 100000; ++n) {
            const float x = coord(rng), y = coord(rng), z = coord(rng);
            worst = std::max(worst, std::abs(gt_perlin_noise3(&l, x, y, z) -
                                             stb_perlin_noise3(x, y, z, 0, 0, 0)));
        }
        EXPECT_GT(worst, 100 * kStbFloatError) << (which ? "gradient" : "permutation");
    }
}

TEST(PerlinNoise, ZeroAtLatticePointsAndPeriodic) {
    gt_perlin_lattice l;
    gt_perlin_lattice_make(&l, 2002);
    for (int i = -3; i < 3; ++i)
        EXPECT_EQ(gt_perlin_noise3(&l, i, 2 * i, 0), 0.0);
    EXPECT_NEAR(gt_perlin_noise3(&l, 0.3, 1.7, 0.5), gt_perlin_noise3(&l, 256.3, 1.7 - 512, 0.5),
                1e-12);
}

TEST(PerlinNoise, LatticeIsAPermutation) {
    gt_perlin_lattice l;
    gt_perlin_lattice_make(&l, 2002);
    int seen[256] = {0};
    for (int i = 0; i < 256; ++i) {
        ++seen[l.permutation[i]];
        EXPECT_LT(l.gradient[i], 12);
    }
    for (int i = 0; i < 256; ++i)
        EXPECT_EQ(seen[i], 1) << i;
}

ProceduralParams params(const gt_perlin_lattice &c, int pattern, int octaves) {
    ProceduralParams p;
    p.lattice = to_ref(c);
    p.pattern = static_cast<ProceduralPattern>(pattern);
    p.octaves = octaves;
    p.scale = 4;
    p.z = GT_PROCEDURAL_Z;
    for (int k = 0; k < 3; ++k) {
        p.colors[0][static_cast<size_t>(k)] = gt_procedural_colors[pattern][0][k];
        p.colors[1][static_cast<size_t>(k)] = gt_procedural_colors[pattern][1][k];
    }
    return p;
}

// The reference and the C code that bakes the textures are one function (to double rounding).
TEST(PerlinNoise, ReferenceEqualsTheCCode) {
    gt_perlin_lattice c;
    gt_perlin_lattice_make(&c, 2002);
    const PerlinLattice l = to_ref(c);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-40.0, 40.0), unit(0.0, 1.0);
    for (int n = 0; n < 20000; ++n) {
        const double x = u(rng), y = u(rng), z = u(rng);
        ASSERT_NEAR(perlin_noise(l, x, y, z), gt_perlin_noise3(&c, x, y, z), 1e-12);
    }
    for (int pattern = 0; pattern < 3; ++pattern)
        for (int octaves : {1, 4}) {
            const ProceduralParams p = params(c, pattern, octaves);
            for (int n = 0; n < 5000; ++n) {
                const double s = unit(rng), t = unit(rng);
                const double ours = procedural_value(p, s, t);
                const double theirs = gt_procedural_value(&c, pattern, octaves, 4, s, t);
                // wood's fract jumps by 1 where its argument is an integer to double rounding
                const double d = std::abs(ours - theirs);
                ASSERT_TRUE(d < 1e-9 || std::abs(d - 1) < 1e-9) << pattern << " " << s << " " << t;
            }
        }
}

// Float32 rounds far finer than the 1e-5 the bound grants: the float evaluation (exact inputs:
// a texcoord error of 0) must lie inside the bound at every point. And the bound must say
// something: on average below a tenth of v's range [0, 1] (it grows with the octaves, whose
// arguments 2^k p carry 1e-5 of their size), wood's either-side points under a tenth.
TEST(PerlinNoise, BoundHoldsForFloat32) {
    gt_perlin_lattice c;
    gt_perlin_lattice_make(&c, 2002);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int pattern = 0; pattern < 3; ++pattern)
        for (int octaves : {1, 4, 8}) {
            const ProceduralParams p = params(c, pattern, octaves);
            double worst_ratio = 0, mean_bound = 0;
            int n_total = 20000, jumps = 0;
            for (int n = 0; n < n_total; ++n) {
                const float s = unit(rng), t = unit(rng);
                const Bounded b = procedural_value(p, Bounded{s, 0}, Bounded{t, 0}, kGlslRelative);
                const float f = procedural_value_float(p, s, t);
                if (b.e >= 1) { // wood at a ring's edge: either side
                    ++jumps;
                    continue;
                }
                ASSERT_LE(std::abs(f - b.v), b.e)
                    << pattern << " " << octaves << " at " << s << ", " << t;
                worst_ratio = std::max(worst_ratio, std::abs(f - b.v) / b.e);
                mean_bound += b.e / n_total;
            }
            EXPECT_LT(mean_bound, 0.1) << "the bound is vacuous";
            EXPECT_LT(jumps, n_total / 10);
            std::printf("pattern %d, %d octaves: mean bound %.2g, float32 uses at most %.3f of it, "
                        "%d ring-edge points\n",
                        pattern, octaves, mean_bound, worst_ratio, jumps);
        }
}

// Either lattice cell: on a cell wall with an uncertain coordinate the bound covers the
// neighbour cell's value (continuity), and a coordinate off by more than a cell has no bound.
TEST(PerlinNoise, BoundCoversBothCells) {
    gt_perlin_lattice c;
    gt_perlin_lattice_make(&c, 2002);
    const PerlinLattice l = to_ref(c);
    const double e = 1e-3;
    for (double x0 : {3.0, 4.0, 17.0}) {
        const Bounded b = perlin_noise(l, Bounded{x0 + 0.2 * e, e}, exact(0.37), exact(0.5), 0);
        for (double dx : {-e, -0.5 * e, 0.0, 0.5 * e, e})
            EXPECT_LE(std::abs(perlin_noise(l, x0 + 0.2 * e + dx, 0.37, 0.5) - b.v), b.e);
    }
    EXPECT_TRUE(std::isinf(perlin_noise(l, Bounded{3.5, 1.2}, exact(0), exact(0), 0).e));
}

} // namespace
