// The 3D-texture demo's solid textures (textures/solid_patterns): every texel is its function
// at the texel's centre, as glTexImage3D lays texels out (i fastest, then j, then k), and the
// light volume's shadow is where the ball hides the lamp. Tolerances: the wood's grain is a
// stated +-6 on top of the ring colour, plus half a byte of rounding; the light texels are the
// function rounded once, so exactly equal.
#include "solid_patterns.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

const double kRoomMin[3] = {-2, -1.5, -7.5}, kRoomMax[3] = {2, 1.5, -3.5};
const double kLamp[3] = {1.1, 1.3, -4.4}, kBall[4] = {-0.25, -0.65, -5.4, 0.85};

unsigned char byte_of(double v) {
    return static_cast<unsigned char>(v <= 0 ? 0 : v >= 1 ? 255 : static_cast<int>(v * 255 + 0.5));
}

TEST(SolidPatterns, WoodTexelsAreTheRingColourAtTheirCentres) {
    const int size = 16;
    std::vector<unsigned char> wood(size * size * size * 3);
    gt_solid_wood(wood.data(), size);
    const double early[3] = {222, 176, 118}, late[3] = {118, 70, 34};
    double lo = 1, hi = 0;
    for (int k = 0; k < size; ++k)
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                const double p[3] = {(i + 0.5) / size, (j + 0.5) / size, (k + 0.5) / size};
                const double ring = gt_solid_wood_ring(p), v = ring * ring * ring;
                ASSERT_GE(ring, 0);
                ASSERT_LT(ring, 1);
                lo = std::min(lo, ring), hi = std::max(hi, ring);
                for (int c = 0; c < 3; ++c) {
                    const double want = early[c] + v * (late[c] - early[c]);
                    const int got = wood[3 * ((k * size + j) * size + i) + c];
                    ASSERT_LE(std::abs(got - want), 6.5) << i << " " << j << " " << k;
                }
            }
    EXPECT_LT(lo, 0.1); // the block holds whole rings: light starts and dark edges
    EXPECT_GT(hi, 0.9);
}

TEST(SolidPatterns, WoodRingsRunAroundTheTrunkNotAlongIt) {
    // Along the trunk's axis (nearly t) the phase changes slowly, across it fast: about 11
    // rings per unit, so s from 0 to 1 crosses many ring starts and t few.
    auto starts = [](int axis) {
        int n = 0;
        double prev = -1;
        for (int k = 0; k <= 1000; ++k) {
            double p[3] = {0.5, 0.5, 0.5};
            p[axis] = k / 1000.0;
            const double ring = gt_solid_wood_ring(p);
            if (prev > 0.8 && ring < 0.2) ++n;
            prev = ring;
        }
        return n;
    };
    EXPECT_GE(starts(0), 5);
    EXPECT_LE(starts(1), 2);
}

TEST(SolidPatterns, LightTexelsAreTheLightAtTheirCentresInTheRoom) {
    const int size = 8;
    std::vector<unsigned char> light(size * size * size * 3);
    gt_solid_room_light(light.data(), size, kRoomMin, kRoomMax, kLamp, kBall);
    for (int k = 0; k < size; ++k)
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                const int ijk[3] = {i, j, k};
                double p[3], rgb[3];
                for (int c = 0; c < 3; ++c)
                    p[c] = kRoomMin[c] + (ijk[c] + 0.5) / size * (kRoomMax[c] - kRoomMin[c]);
                gt_solid_light_at(p, kLamp, kBall, rgb);
                for (int c = 0; c < 3; ++c)
                    ASSERT_EQ(light[3 * ((k * size + j) * size + i) + c], byte_of(rgb[c]));
            }
}

TEST(SolidPatterns, TheBallShadowsTheLampAndNothingElse) {
    // Beyond the ball on the line from the lamp through its centre: only the ambient light,
    // the same at two such points; the point mirrored to the ball's other side is lit.
    double d[3], behind_near[3], behind_far[3], beside[3];
    for (int c = 0; c < 3; ++c)
        d[c] = kBall[c] - kLamp[c];
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int c = 0; c < 3; ++c) {
        behind_near[c] = kBall[c] + d[c] / len * (kBall[3] + 0.2);
        behind_far[c] = kBall[c] + d[c] / len * (kBall[3] + 0.6);
        beside[c] = kBall[c] - d[c] / len * (kBall[3] + 0.2);
    }
    double a[3], b[3], lit[3];
    gt_solid_light_at(behind_near, kLamp, kBall, a);
    gt_solid_light_at(behind_far, kLamp, kBall, b);
    gt_solid_light_at(beside, kLamp, kBall, lit);
    for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(a[c], b[c]) << "in the shadow the lamp's distance must not count";
        EXPECT_GT(lit[c], a[c] + 0.3);
    }
}

} // namespace
