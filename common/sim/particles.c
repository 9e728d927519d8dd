#include "particles.h"

double gt_fountain_uniform(gt_fountain *f) {
    /* xorshift64* (Vigna): never 0 from a nonzero seed. */
    f->rng ^= f->rng >> 12;
    f->rng ^= f->rng << 25;
    f->rng ^= f->rng >> 27;
    return (double)((f->rng * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
}

static double uniform_in(gt_fountain *f, double lo, double hi) {
    return lo + (hi - lo) * gt_fountain_uniform(f);
}

static void spawn(gt_fountain *f, gt_particle *p) {
    p->position[0] = p->position[1] = p->position[2] = 0;
    p->velocity[0] = uniform_in(f, -f->spread, f->spread);
    p->velocity[1] = uniform_in(f, f->speed_lo, f->speed_hi);
    p->velocity[2] = uniform_in(f, -f->spread, f->spread);
    p->age = 0;
    p->life = uniform_in(f, f->life_lo, f->life_hi);
}

void gt_fountain_init(gt_fountain *f, uint64_t seed) {
    f->count = 0;
    f->emit_rate = 120;
    f->emit_debt = 0;
    f->spread = 1.0, f->speed_lo = 4.0, f->speed_hi = 5.0, f->life_lo = 1.2, f->life_hi = 1.8;
    f->rng = seed ? seed : 0x9E3779B97F4A7C15ULL; /* xorshift needs a nonzero state */
    f->steps = 0;
}

void gt_fountain_step(gt_fountain *f, double dt) {
    for (int i = 0; i < f->count; ++i) {
        gt_particle *p = &f->p[i];
        p->age += dt;
        p->velocity[1] -= 9.81 * dt;
        for (int k = 0; k < 3; ++k)
            p->position[k] += p->velocity[k] * dt;
        if (p->age > p->life || p->position[1] < 0) spawn(f, p);
    }
    for (f->emit_debt += f->emit_rate * dt; f->emit_debt >= 1 && f->count < GT_PARTICLES_MAX;
         f->emit_debt -= 1)
        spawn(f, &f->p[f->count++]);
    if (f->count == GT_PARTICLES_MAX) f->emit_debt = 0; /* full: no debt piles up */
    ++f->steps;
}
