#include "boids.h"

#include <math.h>
#include <stddef.h>

static double uniform(gt_flock *f) { /* xorshift64*, 53 bits in [0, 1) */
    f->rng ^= f->rng >> 12;
    f->rng ^= f->rng << 25;
    f->rng ^= f->rng >> 27;
    return (double)((f->rng * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
}

void gt_flock_init(gt_flock *f, int count, uint64_t seed) {
    f->count = count < 0 ? 0 : count > GT_BOIDS_MAX ? GT_BOIDS_MAX : count;
    f->width = 16, f->height = 10;
    static const double obstacles[GT_BOIDS_OBSTACLES][3] = {
        {5, 5, 1.0}, {11, 3.5, 0.8}, {11, 7.5, 0.6}};
    for (int k = 0; k < GT_BOIDS_OBSTACLES; ++k)
        for (int c = 0; c < 3; ++c)
            f->obstacle[k][c] = obstacles[k][c];
    f->radius = 1.2, f->sep_radius = 0.5, f->margin = 0.8, f->eps = 0.05;
    f->w_sep = 1.5, f->w_align = 1.0, f->w_coh = 0.6, f->w_obst = 12, f->w_wall = 6;
    f->min_speed = 1.0, f->max_speed = 3.0;
    f->rng = seed ? seed : 0x9E3779B97F4A7C15ULL;
    f->steps = 0;
    for (int i = 0; i < f->count; ++i) { /* left part of the box, heading right-ish */
        f->position[i][0] = 0.5 + 3.0 * uniform(f);
        f->position[i][1] = 0.5 + 9.0 * uniform(f);
        f->velocity[i][0] = 1.0 + uniform(f);
        f->velocity[i][1] = uniform(f) - 0.5;
    }
}

/* A fixed unit direction for a pair or a boid that has none (never (0, 0)): one of eight
 * exact unit vectors (3-4-5 triangles), picked by the indices, so no libm call decides it. */
static void fallback(int i, int j, double out[2]) {
    static const double dirs[8][2] = {{1, 0},  {0.6, 0.8},   {0, 1},  {-0.8, 0.6},
                                      {-1, 0}, {-0.6, -0.8}, {0, -1}, {0.8, -0.6}};
    const int k = (int)(((unsigned)i * 31u + (unsigned)j * 17u) % 8u);
    out[0] = dirs[k][0], out[1] = dirs[k][1];
}

typedef struct gather {
    const gt_flock *f;
    int i, n;
    double sep[2], vel[2], pos[2];
} gather;

static void visit(int j, void *data) {
    gather *g = data;
    const gt_flock *f = g->f;
    const double *p = f->position[g->i], *q = f->position[j];
    double d[2] = {p[0] - q[0], p[1] - q[1]};
    const double d2 = d[0] * d[0] + d[1] * d[1];
    ++g->n;
    g->vel[0] += f->velocity[j][0], g->vel[1] += f->velocity[j][1];
    g->pos[0] += q[0], g->pos[1] += q[1];
    if (d2 < f->sep_radius * f->sep_radius) {
        /* d / |d|^2, capped at |d| = eps: at most 1 / eps whatever the distance. */
        double s = 1.0 / (d2 > f->eps * f->eps ? d2 : f->eps * f->eps);
        if (d2 == 0) { /* coincident: opposite fixed directions for i and j */
            fallback(g->i < j ? g->i : j, g->i < j ? j : g->i, d);
            if (g->i > j) d[0] = -d[0], d[1] = -d[1];
            s = 1.0 / f->eps;
        }
        g->sep[0] += d[0] * s, g->sep[1] += d[1] * s;
    }
}

void gt_flock_step(gt_flock *f, double dt) {
    double accel[GT_BOIDS_MAX][2];
    gt_grid_build(&f->grid, f->width, f->height, f->radius, (const double(*)[2])f->position,
                  f->count);
    for (int i = 0; i < f->count; ++i) {
        gather g = {f, i, 0, {0, 0}, {0, 0}, {0, 0}};
        gt_grid_neighbours(&f->grid, (const double(*)[2])f->position, i, f->radius, visit, &g);
        const double *p = f->position[i], *v = f->velocity[i];
        double a[2] = {f->w_sep * g.sep[0], f->w_sep * g.sep[1]};
        if (g.n > 0) {
            a[0] += f->w_align * (g.vel[0] / g.n - v[0]) + f->w_coh * (g.pos[0] / g.n - p[0]);
            a[1] += f->w_align * (g.vel[1] / g.n - v[1]) + f->w_coh * (g.pos[1] / g.n - p[1]);
        }
        for (int k = 0; k < GT_BOIDS_OBSTACLES; ++k) {
            double n[2] = {p[0] - f->obstacle[k][0], p[1] - f->obstacle[k][1]};
            const double dist = sqrt(n[0] * n[0] + n[1] * n[1]),
                         reach = f->obstacle[k][2] + f->margin;
            if (dist >= reach) continue;
            if (dist > 0)
                n[0] /= dist, n[1] /= dist;
            else
                fallback(i, GT_BOIDS_MAX + k, n); /* at the very centre */
            const double push = f->w_obst * (reach - dist) / f->margin;
            a[0] += push * n[0], a[1] += push * n[1];
        }
        const double wall = 1.0; /* steer back within 1 unit of a wall */
        if (p[0] < wall) a[0] += f->w_wall * (wall - p[0]);
        if (p[0] > f->width - wall) a[0] -= f->w_wall * (p[0] - (f->width - wall));
        if (p[1] < wall) a[1] += f->w_wall * (wall - p[1]);
        if (p[1] > f->height - wall) a[1] -= f->w_wall * (p[1] - (f->height - wall));
        accel[i][0] = a[0], accel[i][1] = a[1];
    }
    for (int i = 0; i < f->count; ++i) { /* all boids see the same old state */
        double *v = f->velocity[i], *p = f->position[i];
        v[0] += dt * accel[i][0], v[1] += dt * accel[i][1];
        double s = sqrt(v[0] * v[0] + v[1] * v[1]);
        if (!(s > 0)) fallback(i, i, v), s = 1; /* stopped dead: any fixed heading */
        const double target = s < f->min_speed ? f->min_speed : s > f->max_speed ? f->max_speed : s;
        v[0] *= target / s, v[1] *= target / s;
        p[0] += dt * v[0], p[1] += dt * v[1];
        p[0] = p[0] < 0 ? 0 : p[0] > f->width ? f->width : p[0];
        p[1] = p[1] < 0 ? 0 : p[1] > f->height ? f->height : p[1];
    }
    ++f->steps;
}

static void count_one(int j, void *data) {
    (void)j;
    ++*(int *)data;
}

int gt_flock_neighbours_grid(const gt_flock *f, int i) {
    gt_grid g;
    int n = 0;
    gt_grid_build(&g, f->width, f->height, f->radius, (const double(*)[2])f->position, f->count);
    gt_grid_neighbours(&g, (const double(*)[2])f->position, i, f->radius, count_one, &n);
    return n;
}

int gt_flock_neighbours_all_pairs(const gt_flock *f, int i) {
    int n = 0;
    for (int j = 0; j < f->count; ++j) {
        const double dx = f->position[j][0] - f->position[i][0],
                     dy = f->position[j][1] - f->position[i][1];
        n += j != i && dx * dx + dy * dy < f->radius * f->radius;
    }
    return n;
}
