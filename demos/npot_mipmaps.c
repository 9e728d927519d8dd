/* Slides "Using glu to autogenerate mipmaps" and "Mipmapping": a 300x200 image, not a power
 * of two. gluBuild2DMipmaps (left) first rescales it to the nearest powers of two, 256x256,
 * with a box filter, then halves that to 1x1; GL 2.0 takes non-power-of-two textures, and
 * glGenerateMipmap (right) halves 300x200 itself, each size rounded down: 150x100, 75x50,
 * 37x25, ... 1x1. Both have 9 levels; init() prints them. Level L of each is shown alone
 * (GL_TEXTURE_BASE_LEVEL = _MAX_LEVEL = L) on a 300x200 quad: the grid of one-texel lines
 * smears in the rescaled image and stays sharp in the kept one.
 * Keys: L level (Up/Down), F filter, Esc quit.  --set level=0..8 --set filter=nearest|linear
 * Example: build/demos/npot_mipmaps --headless --set level=2 --out a.png */
#include "gt_demo.h"
#include "patterns.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>
#include <stdio.h>

enum { LEVEL, FILTER };
static const double levels[] = {0, 2, 5};
static const gt_choice filters[] = {{"nearest", GL_NEAREST}, {"linear", GL_LINEAR}};
static const gt_option options[] = {
    {"level", 'l', "GL_TEXTURE_BASE_LEVEL = _MAX_LEVEL", GT_NUMBER(0, 8, 1, levels)},
    {"filter", 'f', "GL_TEXTURE_MIN/MAG_FILTER", GT_TOKENS(filters)}};

#define W 300
#define H 200
static unsigned char image[W * H * 3];
static GLuint tex_id[2]; /* gluBuild2DMipmaps, glGenerateMipmap */
static const float black[4] = {0, 0, 0, 1};

static void matrices(double projection[16], double modelview[16]) {
    gt_ref_matrix_identity(projection);
    gt_ref_matrix_ortho(projection, 0, 624, 0, 216, -1, 1); /* window pixels */
    gt_ref_matrix_identity(modelview);
}

/* Quad k (0 left, 1 right): W x H pixels, 8 pixels from the window's edges and each other. */
static void quad(int k, gt_ref_vertex v[4]) {
    static const int corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int c = 0; c < 4; ++c)
        v[c] = (gt_ref_vertex){{8 + k * (W + 8) + corner[c][0] * W, 8 + corner[c][1] * H, 0, 1},
                               {1, 1, 1, 1},
                               {{corner[c][0], corner[c][1], 0, 1}}};
}

/* The bound texture's levels as GL reports them, and what they hold against the image. */
static void print_levels(const char *how) {
    long texels = 0;
    printf("%-18s", how);
    for (GLint l = 0, w, h;; ++l, texels += (long)w * h) {
        glGetTexLevelParameteriv(GL_TEXTURE_2D, l, GL_TEXTURE_WIDTH, &w);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, l, GL_TEXTURE_HEIGHT, &h);
        if (w == 0) break;
        printf(" %dx%d", w, h);
    }
    printf("; %ld texels, %+.1f%% of the image's %d\n", texels, 100.0 * texels / (W * H) - 100,
           W * H);
}

static void init(void) {
    gt_pattern_grid(image, W, H, 10);
    glGenTextures(2, tex_id);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    /* GL_REPEAT, the initial wrap: under GL_LINEAR the outer half texel blends with the
     * opposite edge, a band as wide as half a texel of the level shown. */
    glBindTexture(GL_TEXTURE_2D, tex_id[0]);
    gluBuild2DMipmaps(GL_TEXTURE_2D, 3, W, H, GL_RGB, GL_UNSIGNED_BYTE, image);
    print_levels("gluBuild2DMipmaps:");
    glBindTexture(GL_TEXTURE_2D, tex_id[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, W, H, 0, GL_RGB, GL_UNSIGNED_BYTE, image);
    glGenerateMipmap(GL_TEXTURE_2D);
    print_levels("glGenerateMipmap:");
}

static void draw(const gt_value *opt, int width, int height) {
    (void)width, (void)height;
    double projection[16], modelview[16];
    matrices(projection, modelview);
    glClearColor(black[0], black[1], black[2], black[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(projection);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(modelview);
    glEnable(GL_TEXTURE_2D);
    for (int k = 0; k < 2; ++k) {
        gt_ref_vertex v[4];
        quad(k, v);
        glBindTexture(GL_TEXTURE_2D, tex_id[k]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, opt[LEVEL].gl);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, opt[LEVEL].gl);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, opt[FILTER].gl);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, opt[FILTER].gl);
        glBegin(GL_QUADS);
        for (int c = 0; c < 4; ++c) {
            glTexCoord4dv(v[c].texcoord[0]);
            glVertex4dv(v[c].position);
        }
        glEnd();
    }
    glDisable(GL_TEXTURE_2D);
}

/* The two chains as GLU and this driver's glGenerateMipmap build them, byte for byte
 * (common/ref/mipmap.hpp), each read at the one level L. */
static void reference(const gt_value *opt, gt_expect *expect) {
    static gt_ref_texture *tex[2];
    if (!tex[0]) {
        gt_pattern_grid(image, W, H, 10);
        tex[0] = gt_ref_texture_glu_mipmaps(GL_TEXTURE_2D, GL_RGB, W, H, 1, image);
        tex[1] = gt_ref_texture_image(GL_TEXTURE_2D, GL_RGB, W, H, 1, image);
        gt_ref_texture_generate_mipmaps(expect, tex[1]);
    }
    gt_ref_sampler sampler = gt_ref_sampler_defaults();
    sampler.base_level = sampler.max_level = opt[LEVEL].gl;
    sampler.min_filter = sampler.mag_filter = opt[FILTER].gl;
    gt_ref_texenv env = gt_ref_texenv_defaults();
    env.mode = GL_DECAL;
    double projection[16], modelview[16];
    matrices(projection, modelview);
    gt_ref_scene *scene = gt_ref_scene_begin(expect, black, projection, modelview);
    for (int k = 0; k < 2; ++k) {
        gt_ref_vertex v[4];
        quad(k, v);
        gt_ref_scene_unit(scene, 0, tex[k], &sampler, &env);
        gt_ref_scene_quad(scene, v);
    }
    gt_ref_scene_end(scene);
}

GT_DEMO(.name = "npot_mipmaps", .title = "Mipmaps of a 300x200 image: GLU's rescale or GL 2.0",
        GT_OPTIONS(options), .width = 624, .height = 216, .gl_version = "2.0",
        .gl_extensions = "GL_ARB_framebuffer_object", .init = init, .draw = draw,
        .reference = reference)
