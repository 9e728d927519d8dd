/* GLSL programs for the GL 2.x demos, loaded at run time from shaders/ (never compiled into the
 * executable, so a student can edit one and run again). A compile or link error prints the
 * driver's log with the file and line it points at ("shaders/bump.frag:12: error: ...") on
 * stderr and exits with status 1: a demo cannot draw without its program.
 * GT_SHADER_DIR in the environment overrides the directory (the tests feed broken shaders). */
#ifndef GT_SHADER_H
#define GT_SHADER_H

#ifdef __cplusplus
extern "C" {
#endif

/* Compiles shaders/VERTEX and shaders/FRAGMENT (file names, e.g. "bump.vert") and links them;
 * returns the program object. Call from init() (a context is current). */
unsigned gt_shader_program(const char *vertex, const char *fragment);

/* The directory the shaders are read from: GT_SHADER_DIR, or the project's shaders/. */
const char *gt_shader_dir(void);

#ifdef __cplusplus
}
#endif
#endif
