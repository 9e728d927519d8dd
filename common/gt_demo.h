/* The demo API: what one lecture topic declares so the harness can show, render and verify it.
 *
 * A demo is one C file that defines `gt_demo_main` with GT_DEMO(...). The harness owns main():
 * it opens a GLFW window (keys cycle the options) or renders headless (EGL or OSMesa), then
 * hands the framebuffer and the demo's reference() to the verifier.
 *
 * Options are data: each is a name, a key and a list of choices, each choice a label and the GL
 * token it stands for. draw() and reference() receive the same array `opt`, indexed by the
 * demo's own option enum, holding the GL token of each option's current choice. */
#ifndef GT_DEMO_H
#define GT_DEMO_H

#include "gt_ref.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GT_MAX_OPTIONS 8
#define GT_MAX_CHOICES 16

typedef struct gt_choice {
    const char *label; /* what --set and the window title say: "repeat" */
    int gl;            /* the GL token (or plain value) the demo uses: GL_REPEAT */
} gt_choice;

typedef struct gt_option {
    const char *name; /* --set NAME=label */
    char key;         /* window key that cycles it (lower case; Shift cycles back) */
    const gt_choice *choices;
    int choice_count;
} gt_option;

#define GT_CHOICES(array) (array), (int)(sizeof(array) / sizeof((array)[0]))

typedef struct gt_demo {
    const char *name;  /* file and executable name: wrap_modes */
    const char *title; /* the slide it shows */
    const gt_option *options;
    int option_count;
    int width, height; /* default framebuffer size */
    int needs_depth;   /* 0 for 2D demos: no depth buffer is allocated */
    /* Once per GL context: textures and other objects. */
    void (*init)(void);
    /* Every frame: all GL state the options control, then the geometry. */
    void (*draw)(const int *opt, int width, int height);
    /* Optional: advance an animation by dt seconds (window mode redraws continuously). */
    void (*update)(double dt);
    /* Optional: the expected image, per pixel, from common/ref (see gt_ref.h). */
    void (*reference)(const int *opt, gt_expect *expect);
} gt_demo;

#define GT_DEMO(...) const gt_demo gt_demo_main = {__VA_ARGS__};

extern const gt_demo gt_demo_main;

#ifdef __cplusplus
}
#endif
#endif
