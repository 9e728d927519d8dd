#include "fixed_step.h"

int gt_clock_advance(gt_clock *clock, double dt) {
    int steps = 0;
    for (clock->pending += dt; clock->pending >= GT_STEP - 1e-9; clock->pending -= GT_STEP)
        ++steps;
    clock->ticks += steps;
    return steps;
}
