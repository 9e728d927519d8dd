/* A particle fountain, deterministic: the same seed and step count give the same state,
 * bit for bit, on any machine with IEEE doubles (no libm call reaches the state: only +, -, *
 * and /, which IEEE 754 rounds correctly; the build forbids fused multiply-adds).
 *
 * Each step of dt: every live particle ages by dt and moves by explicit Euler,
 *   v += g dt,  x += v dt,
 * with g = (0, -9.81, 0) m/s^2; a particle older than its life, or below the ground y = 0, is
 * respawned at the nozzle with v = (u_x, v_up, u_z), u_x, u_z uniform in [-spread, spread],
 * v_up uniform in [speed_lo, speed_hi], life uniform in [life_lo, life_hi] (xorshift64*).
 * Bounds that hold at every step: speed <= sqrt(spread^2 * 2 + speed_hi^2) + 9.81 * life_hi,
 * height <= speed_hi^2 / (2 * 9.81) + that speed * dt, |x|, |z| <= spread * life_hi. */
#ifndef GT_SIM_PARTICLES_H
#define GT_SIM_PARTICLES_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GT_PARTICLES_MAX 256

typedef struct gt_particle {
    double position[3], velocity[3];
    double age, life; /* seconds; age / life fades the particle */
} gt_particle;

typedef struct gt_fountain {
    gt_particle p[GT_PARTICLES_MAX];
    int count;        /* live particles: the nozzle emits up to GT_PARTICLES_MAX */
    double emit_rate; /* particles per second */
    double emit_debt; /* fractional particles not yet emitted */
    double spread, speed_lo, speed_hi, life_lo, life_hi;
    uint64_t rng;
    long steps;
} gt_fountain;

void gt_fountain_init(gt_fountain *f, uint64_t seed);
void gt_fountain_step(gt_fountain *f, double dt);
/* Uniform in [0, 1) from the fountain's generator (53 bits). */
double gt_fountain_uniform(gt_fountain *f);

#ifdef __cplusplus
}
#endif
#endif
