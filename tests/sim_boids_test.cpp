// The flock (common/sim/boids.h): the grid finds exactly the neighbours all pairs find, the
// state after N steps keeps its invariants and matches the recorded one, coincident boids
// stay finite, and 10^5 steps neither blow up nor produce NaN (stress).
#include "boids.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>

namespace {
constexpr double kDt = 1.0 / 60.0;
constexpr uint64_t kSeed = 1986; // Reynolds' boids, 1986-87

std::unique_ptr<gt_flock> flock(int count, long steps) {
    auto f = std::make_unique<gt_flock>();
    gt_flock_init(f.get(), count, kSeed);
    for (long i = 0; i < steps; ++i)
        gt_flock_step(f.get(), kDt);
    return f;
}

// Every boid finite, inside the box, its speed within [min_speed, max_speed] (up to the
// rounding of the rescale, a few ulps).
void expect_invariants(const gt_flock &f) {
    for (int i = 0; i < f.count; ++i) {
        for (int k = 0; k < 2; ++k)
            ASSERT_TRUE(std::isfinite(f.position[i][k]) && std::isfinite(f.velocity[i][k])) << i;
        ASSERT_GE(f.position[i][0], 0.0);
        ASSERT_LE(f.position[i][0], f.width);
        ASSERT_GE(f.position[i][1], 0.0);
        ASSERT_LE(f.position[i][1], f.height);
        const double s = std::hypot(f.velocity[i][0], f.velocity[i][1]);
        ASSERT_GE(s, f.min_speed * (1 - 1e-12)) << i;
        ASSERT_LE(s, f.max_speed * (1 + 1e-12)) << i;
    }
}

// FNV-1a over the state's bytes: the recorded state in one number.
uint64_t digest(const gt_flock &f) {
    uint64_t h = 1469598103934665603ULL;
    auto add = [&](const void *p, size_t n) {
        for (size_t k = 0; k < n; ++k)
            h = (h ^ static_cast<const unsigned char *>(p)[k]) * 1099511628211ULL;
    };
    add(f.position, sizeof(double) * 2 * f.count);
    add(f.velocity, sizeof(double) * 2 * f.count);
    return h;
}
} // namespace

TEST(Boids, GridFindsExactlyTheNeighboursOfAllPairs) {
    for (long steps : {0L, 200L, 2000L}) {
        const auto f = flock(160, steps);
        for (int i = 0; i < f->count; ++i)
            ASSERT_EQ(gt_flock_neighbours_grid(f.get(), i), gt_flock_neighbours_all_pairs(f.get(), i))
                << "boid " << i << " after " << steps << " steps";
    }
}

TEST(Boids, InvariantsAndTheRecordedState) {
    const auto f = flock(160, 1000);
    expect_invariants(*f);
    // Recorded from this implementation; any change to the rules or their order changes it.
    EXPECT_EQ(digest(*f), 17864907689603255882ULL) << std::hex << digest(*f);
    EXPECT_EQ(digest(*f), digest(*flock(160, 1000))); // and it is reproducible
}

TEST(Boids, CoincidentBoidsStayFinite) {
    auto f = std::make_unique<gt_flock>();
    gt_flock_init(f.get(), 64, kSeed);
    for (int i = 0; i < f->count; ++i) { // all on one point, all at rest, one inside an obstacle
        f->position[i][0] = i == 0 ? f->obstacle[0][0] : 8.0, f->position[i][1] = i == 0 ? f->obstacle[0][1] : 5.0;
        f->velocity[i][0] = f->velocity[i][1] = 0;
    }
    for (int s = 0; s < 600; ++s)
        gt_flock_step(f.get(), kDt);
    expect_invariants(*f);
}

TEST(BoidsStress, HundredThousandSteps) {
    auto f = flock(256, 0); // 256 boids in the 16 x 10 box: a dense flock, 10^5 steps
    for (long s = 0; s < 100000; ++s) {
        gt_flock_step(f.get(), kDt);
        if (s % 1000 == 999) expect_invariants(*f);
    }
    expect_invariants(*f);
}
