#include "fixed_step.h"

int gt_clock_advance(gt_clock *clock, double dt) {
    int steps = 0;
    for (clock->pending += dt; clock->pending >= GT_STEP - 1e-9; clock->pending -= GT_STEP)
        ++steps;
    clock->ticks += steps;
    return steps;
}

gt_clock gt_demo_clock;
void gt_demo_clock_reset(void) {
    gt_demo_clock = (gt_clock){0, 0};
}
void gt_demo_clock_update(double dt) {
    gt_clock_advance(&gt_demo_clock, dt);
}
