/* Slide "Computing d for mipmapping" and "Anisotropic texture filtering": d = log2 sqrt(A)
 * approximates the pixel's footprint, a long thin quadrilateral on a grazing floor, with a
 * square, which "gives overblur"; anisotropic filtering covers the quad with up to N smaller
 * mipmap samples (EXT_texture_filter_anisotropic: N' = min(ceil(Pmax / Pmin), N) samples at
 * lambda' = log2(Pmax / N')). Stripes run towards the horizon: plain trilinear filtering
 * (N = 1) blurs them to grey where the floor is squeezed, N = 16 keeps them.
 * Keys: A GL_TEXTURE_MAX_ANISOTROPY_EXT (Up/Down), Esc quit.  --set aniso=1..16 (step 1)
 * Mesa 22.3.6's llvmpipe never caps the anisotropy at N: its N > 1 renders fail (docs/demos.md).
 * Example: build/demos/anisotropic --headless --set aniso=16 --out a.png */
#include "gt_demo.h"
#include "gt_draw.h"
#include "patterns.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>

enum { ANISO };
/* 4 and 8 only in the window: the criterion accepts any average over the footprint, so it
 * cannot tell them from a smaller N > 1 drawn instead (docs/demos.md). */
static const double degrees[] = {1, 2, 16};
static const gt_option options[] = {
    {"aniso", 'a', "GL_TEXTURE_MAX_ANISOTROPY_EXT", GT_NUMBER(1, 16, 1, degrees)}};

#define TEX_SIZE 64 /* 8 stripes of 8 texels; square, so every level is square */
static unsigned char image[TEX_SIZE * TEX_SIZE * 3];
static GLuint tex_id;
static const float sky[4] = {140 / 255.f, 179 / 255.f, 230 / 255.f, 1}; /* whole bytes */

/* The floor y = -1 from z = -1 (below the window) to z = -60 (just under the horizon), one
 * texture repeat every 2.5 units; the eye at the origin, 60 degrees field of view. The ratio
 * Pmax / Pmin of a pixel's footprint is about its distance: 2 at the bottom, 60 at the end. */
#define S(x) ((x) / 2.5)
static const gt_ref_vertex floor_quad[4] = {
    {{-50, -1, -1, 1}, {1, 1, 1, 1}, {{S(-50), S(1), 0, 1}}},
    {{50, -1, -1, 1}, {1, 1, 1, 1}, {{S(50), S(1), 0, 1}}},
    {{50, -1, -60, 1}, {1, 1, 1, 1}, {{S(50), S(60), 0, 1}}},
    {{-50, -1, -60, 1}, {1, 1, 1, 1}, {{S(-50), S(60), 0, 1}}}};

static void matrices(double projection[16], double modelview[16]) {
    const double n = 0.5, top = n * 0.57735, right = top * 4.0 / 3.0; /* tan 30 degrees */
    gt_ref_matrix_identity(projection);
    gt_ref_matrix_frustum(projection, -right, right, -top, top, n, 100);
    gt_ref_matrix_identity(modelview);
}

static void init(void) {
    gt_pattern_stripes(image, TEX_SIZE, 8);
    glGenTextures(1, &tex_id);
    glBindTexture(GL_TEXTURE_2D, tex_id);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    gluBuild2DMipmaps(GL_TEXTURE_2D, 3, TEX_SIZE, TEX_SIZE, GL_RGB, GL_UNSIGNED_BYTE, image);
}

static void draw(const gt_value *opt, int width, int height) {
    (void)width, (void)height;
    double projection[16], modelview[16];
    matrices(projection, modelview);
    glClearColor(sky[0], sky[1], sky[2], sky[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(projection);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(modelview);

    glBindTexture(GL_TEXTURE_2D, tex_id);
    /* 1 is plain trilinear filtering: the square footprint of the slide. */
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, (float)opt[ANISO].number);
    glEnable(GL_TEXTURE_2D);
    gt_draw_vertices(GL_QUADS, floor_quad, 4); /* glTexCoord4dv, glVertex4dv per corner */
    glDisable(GL_TEXTURE_2D);
}

/* The spec leaves the anisotropic filter to the implementation; the reference's ideal is an
 * elliptical weighted average, and it accepts any average over the pixel's footprint on the
 * levels lambda' allows for this N (docs/reference.md, "Anisotropic filtering"). */
static void reference(const gt_value *opt, gt_expect *expect) {
    static gt_ref_texture *tex;
    if (!tex) {
        gt_pattern_stripes(image, TEX_SIZE, 8);
        tex = gt_ref_texture_glu_mipmaps(GL_TEXTURE_2D, GL_RGB, TEX_SIZE, TEX_SIZE, 1, image);
    }
    gt_ref_sampler sampler = gt_ref_sampler_defaults(); /* GL_REPEAT */
    sampler.min_filter = GL_LINEAR_MIPMAP_LINEAR;
    sampler.mag_filter = GL_LINEAR;
    sampler.max_anisotropy = (float)opt[ANISO].number;
    gt_ref_texenv env = gt_ref_texenv_defaults();
    env.mode = GL_DECAL;
    double projection[16], modelview[16];
    matrices(projection, modelview);
    gt_ref_scene *scene = gt_ref_scene_begin(expect, sky, projection, modelview);
    gt_ref_scene_unit(scene, 0, tex, &sampler, &env);
    gt_ref_scene_quad(scene, floor_quad);
    gt_ref_scene_end(scene);
}

GT_DEMO(.name = "anisotropic", .title = "Anisotropic filtering: the footprint is not a square",
        GT_OPTIONS(options), .width = 320, .height = 240, .gl_version = "1.4",
        .gl_extensions = "GL_EXT_texture_filter_anisotropic", .init = init, .draw = draw,
        .reference = reference)
