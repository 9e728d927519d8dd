/* A fixed-step clock for the animated demos: the window's real time is spent in whole steps of
 * GT_STEP = 1/60 s, so what the window shows after N - 1 steps is exactly headless frame N
 * (the harness's update(1/60 s), N - 1 times, after reset()). */
#ifndef GT_SIM_FIXED_STEP_H
#define GT_SIM_FIXED_STEP_H

#ifdef __cplusplus
extern "C" {
#endif

#define GT_STEP (1.0 / 60.0)

typedef struct gt_clock {
    double pending; /* seconds not yet spent on a step */
    long ticks;     /* steps taken since the reset */
} gt_clock;

/* Adds dt seconds; returns how many whole steps became due (ticks grows by as many). A dt
 * within 1e-9 s of a whole number of steps counts as that number: headless dt is 1/60, whose
 * sums round either way. */
int gt_clock_advance(gt_clock *clock, double dt);

/* The clock of a demo whose animation is its tick count alone (a card, a camera, a walk):
 * GT_DEMO(..., .update = gt_demo_clock_update, .reset = gt_demo_clock_reset) and read
 * gt_demo_clock.ticks. Frame N is N - 1 steps of 1/60 s after the reset: any frame is
 * reproducible. */
extern gt_clock gt_demo_clock;
void gt_demo_clock_reset(void);
void gt_demo_clock_update(double dt);

#ifdef __cplusplus
}
#endif
#endif
