/* The demo API: what one lecture topic declares so the harness can show, render and verify it.
 *
 * A demo is one C file that defines `gt_demo_main` with GT_DEMO(...). The harness owns main():
 * it opens a GLFW window (keys change the options) or renders headless (EGL or OSMesa), then
 * hands the framebuffer and the demo's reference() to the verifier.
 *
 * Options are data. A token option is a list of choices, each a label and the GL token it
 * stands for (wrap mode, filter); a number option is a range with a step (LOD bias, an angle)
 * and the few values verified headless. draw() and reference() receive the same array `opt`,
 * indexed by the demo's own option enum: opt[WRAP].gl is the token, opt[BIAS].number the
 * number. docs/authoring.md walks through writing a demo. */
#ifndef GT_DEMO_H
#define GT_DEMO_H

#include "gt_ref.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GT_MAX_OPTIONS 8
#define GT_MAX_CHOICES 16

typedef struct gt_choice {
    const char *label; /* what --set and the overlay say: "repeat" */
    int gl;            /* the GL token (or plain value) the demo uses: GL_REPEAT */
} gt_choice;

typedef struct gt_option {
    const char *name;  /* --set NAME=VALUE */
    char key;          /* window key: next choice or one step up (Shift: back, down) */
    const char *param; /* the GL parameter it sets, for the overlay: "GL_TEXTURE_WRAP_S" */
    /* A token option: its choices (the first is the initial one). */
    const gt_choice *choices;
    int choice_count;
    /* A number option (choices NULL): any min + k * step up to max in the window; the values
     * listed (on that grid, the first is the initial one) are the headless variants. */
    double min, max, step;
    const double *values;
    int value_count;
} gt_option;

#define GT_COUNT(array) (int)(sizeof(array) / sizeof((array)[0]))
/* {..., GT_TOKENS(wraps)} and {..., GT_NUMBER(-2, 4, 0.25, biases)} complete an option. */
#define GT_TOKENS(choices) (choices), GT_COUNT(choices), 0, 0, 0, 0, 0
#define GT_NUMBER(min, max, step, values) 0, 0, (min), (max), (step), (values), GT_COUNT(values)
/* Inside GT_DEMO(...): the option array and its count, counted by the compiler. */
#define GT_OPTIONS(array) .options = (array), .option_count = GT_COUNT(array)

/* The current value of one option, as draw() and reference() receive it. */
typedef struct gt_value {
    int gl;        /* token options: the GL token; number options: the number rounded */
    double number; /* number options: the value; token options: the token as a number */
} gt_value;

typedef struct gt_demo {
    const char *name;  /* file and executable name: wrap_modes */
    const char *title; /* the slide it shows */
    const gt_option *options;
    int option_count;
    int width, height; /* default framebuffer size; the window keeps this aspect */
    int needs_depth;   /* 0 for 2D demos: no depth buffer is allocated */
    int orbit;         /* 1: mouse drag turns the scene, the wheel zooms (gt_current_view) */
    /* What the demo's GL calls need: "2.0" and "GL_ARB_multitexture GL_EXT_..." (NULL: 1.x). */
    const char *gl_version;
    const char *gl_extensions;
    /* Once per GL context: textures and other objects. */
    void (*init)(void);
    /* Every frame: all GL state the options control, then the geometry. */
    void (*draw)(const gt_value *opt, int width, int height);
    /* Optional: advance an animation by dt seconds (the window redraws continuously; headless
     * frame N is reset(), then N - 1 steps of 1/60 s). */
    void (*update)(double dt);
    /* With update: put the animation back to its first frame. Called before every headless
     * variant (so frame N of a variant never depends on the variants rendered before it),
     * before the window's first frame, and on R in the window. */
    void (*reset)(void);
    /* The expected image, per pixel, from common/ref (see gt_ref.h). */
    void (*reference)(const gt_value *opt, gt_expect *expect);
    /* Optional, window only: drawn over the frame with the overlay (H hides both), never part
     * of a verified frame: where the slide is about coordinates or footprints, show them (the
     * [0, 1] square in texture space, the chosen mip level). The harness restores all state. */
    void (*inset)(const gt_value *opt, int width, int height);
} gt_demo;

#define GT_DEMO(...) const gt_demo gt_demo_main = {__VA_ARGS__};

extern const gt_demo gt_demo_main;

/* The window's orbit for demos with .orbit = 1: degrees about the y axis (yaw) and the x axis
 * (pitch), and a zoom factor. Headless it is always {0, 0, 1}, so renders are reproducible;
 * draw() and reference() read the same view. */
typedef struct gt_view {
    double yaw, pitch, zoom;
} gt_view;
gt_view gt_current_view(void);

/* A line for the student, printf-style: what the demo built or draws, which the picture
 * alone does not say (a mipmap chain's sizes, what it costs). From init(): about what exists
 * for the whole run; from draw(): about that frame's state. The harness places them: in the
 * window's overlay under the options (init()'s, then the current frame's) and on stdout after
 * the keys line; headless after the run's result line, each distinct line once. Called
 * anywhere else, the line is printed at once. */
#if defined(__GNUC__)
__attribute__((format(printf, 1, 2)))
#endif
void gt_note(const char *format, ...);
/* Notes the mipmap chain of the texture bound to GL_TEXTURE_2D as GL holds it: label, each
 * level's size (glGetTexLevelParameteriv, level 0 up to the first without an image), their
 * total and how much more than base_texels that is, base_name saying whose ("level 0's",
 * "the image's"): "label 64x64 32x32 ... 1x1 = 5461 texels, +33.33% over level 0's 4096". */
void gt_note_mip_chain(const char *label, const char *base_name, long base_texels);

/* The framebuffer object the harness renders every frame into (headless and in the window,
 * which then copies it to the screen): a demo that renders to a texture through its own FBO
 * binds this one back, not 0. */
unsigned gt_target_framebuffer(void);

#ifdef __cplusplus
}
#endif
#endif
