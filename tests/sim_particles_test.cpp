// The fountain (common/sim/particles.h): the same seed gives the same bytes, another seed
// another state, and 10^5 steps stay finite and inside the bounds its header derives.
#include "particles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

namespace {
constexpr double kDt = 1.0 / 60.0;
std::unique_ptr<gt_fountain> run(uint64_t seed, long steps) {
    auto f = std::make_unique<gt_fountain>();
    gt_fountain_init(f.get(), seed);
    for (long i = 0; i < steps; ++i)
        gt_fountain_step(f.get(), kDt);
    return f;
}
} // namespace

TEST(Particles, SameSeedSameBytes) {
    const auto a = run(7, 500), b = run(7, 500), c = run(8, 500);
    EXPECT_EQ(std::memcmp(a->p, b->p, sizeof a->p), 0);
    EXPECT_NE(std::memcmp(a->p, c->p, sizeof a->p), 0);
}

TEST(ParticlesStress, HundredThousandStepsStayBounded) {
    auto f = std::make_unique<gt_fountain>();
    gt_fountain_init(f.get(), 20061124u);
    const double horizontal = std::sqrt(2.0) * f->spread;
    const double speed = std::sqrt(horizontal * horizontal + f->speed_hi * f->speed_hi) +
                         9.81 * f->life_hi;
    const double height = f->speed_hi * f->speed_hi / (2 * 9.81) + speed * kDt;
    const double reach = horizontal * f->life_hi;
    for (long step = 0; step < 100000; ++step) {
        gt_fountain_step(f.get(), kDt);
        ASSERT_LE(f->count, GT_PARTICLES_MAX);
        for (int i = 0; i < f->count; ++i) {
            const gt_particle &p = f->p[i];
            double v2 = 0;
            for (int k = 0; k < 3; ++k) {
                ASSERT_TRUE(std::isfinite(p.position[k]) && std::isfinite(p.velocity[k]));
                v2 += p.velocity[k] * p.velocity[k];
            }
            ASSERT_LE(std::sqrt(v2), speed) << "step " << step;
            ASSERT_GE(p.position[1], 0.0) << "step " << step; // below ground respawns
            ASSERT_LE(p.position[1], height) << "step " << step;
            ASSERT_LE(std::hypot(p.position[0], p.position[2]), reach) << "step " << step;
            ASSERT_LE(p.age, p.life);
        }
    }
    EXPECT_EQ(f->count, GT_PARTICLES_MAX);
}
