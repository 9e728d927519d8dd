/* Boids (Reynolds): each step, boid i steers by the slide's three rules over its neighbours
 * N_i (the boids within `radius`, found with gt_grid, never all pairs), plus obstacles and
 * walls, then moves by explicit Euler:
 *   separation  s_i = sum over j in N_i with d = p_i - p_j, |d| < sep_radius, of d / |d|^2
 *   alignment   a_i = mean of v_j over N_i  - v_i
 *   cohesion    c_i = mean of p_j over N_i  - p_i
 *   obstacles   o_i = sum over circles (centre q, radius R) within R + margin of
 *               n (R + margin - |p_i - q|) / margin, n = (p_i - q) / |p_i - q|
 *   v_i += dt (w_s s_i + w_a a_i + w_c c_i + w_o o_i + walls),  |v_i| clamped to
 *   [min_speed, max_speed],  p_i += dt v_i, then p_i clamped into the box.
 * Numerically safe where boids coincide: d / max(|d|^2, eps^2) (at most 1 / eps), a zero d
 * or a zero velocity takes one of eight fixed unit directions picked by the indices, so
 * nothing divides by zero and nothing grows without bound. The same
 * seed and step count give the same bytes (IEEE +, -, *, /, sqrt; no fused multiply-add). */
#ifndef GT_SIM_BOIDS_H
#define GT_SIM_BOIDS_H

#include "spatial_grid.h"

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GT_BOIDS_MAX 8192 /* bench_boids goes this far; the demo flies 160 */
#define GT_BOIDS_OBSTACLES 3

typedef struct gt_flock {
    int count;
    double position[GT_BOIDS_MAX][2], velocity[GT_BOIDS_MAX][2];
    double width, height;                   /* the box [0, width] x [0, height] */
    double obstacle[GT_BOIDS_OBSTACLES][3]; /* centre x, y and radius */
    double radius, sep_radius, margin, eps; /* neighbourhood, separation, obstacle margin */
    double w_sep, w_align, w_coh, w_obst, w_wall;
    double min_speed, max_speed;
    gt_grid grid;
    uint64_t rng;
    long steps;
} gt_flock;

void gt_flock_init(gt_flock *f, int count, uint64_t seed);
void gt_flock_step(gt_flock *f, double dt);
/* How many boids lie within `radius` of boid i, by the grid and by all pairs (tests). */
int gt_flock_neighbours_grid(const gt_flock *f, int i);
int gt_flock_neighbours_all_pairs(const gt_flock *f, int i);

#ifdef __cplusplus
}
#endif
#endif
