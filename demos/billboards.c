/* Slide "Billboards": 2D images in a 3D scene (trees, clouds), turned towards the viewer.
 *
 * Left to right the three orientations (common/sim/billboard.h): view-plane aligned (right,
 * up = the camera's), viewpoint oriented (normal n = (eye - c) / |eye - c|), axial (turns
 * about the world's up axis only). Transparency, the T key:
 *   alpha_test:  glAlphaFunc(GL_GREATER, 0.1): any order works; edges are cut hard.
 *   sorted:      blend back to front with glDepthMask(GL_FALSE): soft and correct.
 *   unsorted:    blend front to back with depth writes: the artefact, the tree's transparent
 *                corners hide the cloud behind it.
 * Keys: T transparency, Space pauses the camera. --set transparency=alpha_test|sorted|unsorted
 * Try: build/demos/billboards --set transparency=unsorted
 * The slide's ref 0.1 is a rounding tie (25.5 of 255): either outcome conforms at alpha 25 or
 * 26 (common/ref/blend.hpp), so GL_GEQUAL cannot be told from GL_GREATER here. */
#include "billboard.h"
#include "fixed_step.h"
#include "gt_demo.h"
#include "sprite_patterns.h"

#include <GL/gl.h>
#include <math.h>
#include <string.h>

enum { TRANSPARENCY };
enum { ALPHA_TEST, SORTED, UNSORTED };
static const gt_choice modes[] = {
    {"alpha_test", ALPHA_TEST}, {"sorted", SORTED}, {"unsorted", UNSORTED}};
static const gt_option options[] = {
    {"transparency", 't', "GL_ALPHA_TEST / GL_BLEND + glDepthMask", GT_TOKENS(modes)}};

#define TEX 32
#define M 0.0625f /* texcoords 2 texels beyond [0, 1]: the wrap mode shows at the trunk's foot */
#define COUNT 6
static const float sky[4] = {0.45f, 0.65f, 0.9f, 1.0f};
static const double up_w[3] = {0, 1, 0};
static unsigned char images[2][TEX * TEX * 4];
static GLuint tex_ids[2];
typedef struct billboard {
    int orientation, image;
    double centre[3], w, h;
} billboard;
static const billboard boards[COUNT] = {/* per orientation a tree, a cloud behind it */
                                        {GT_BILLBOARD_VIEW_PLANE, 0, {-3.2, 1.1, 0.6}, 1.8, 2.2},
                                        {GT_BILLBOARD_VIEW_PLANE, 1, {-2.7, 1.8, -1.6}, 2.6, 1.7},
                                        {GT_BILLBOARD_VIEWPOINT, 0, {0.0, 1.1, 0.6}, 1.8, 2.2},
                                        {GT_BILLBOARD_VIEWPOINT, 1, {0.5, 1.8, -1.6}, 2.6, 1.7},
                                        {GT_BILLBOARD_AXIAL, 0, {3.2, 1.1, 0.6}, 1.8, 2.2},
                                        {GT_BILLBOARD_AXIAL, 1, {3.7, 1.8, -1.6}, 2.6, 1.7}};

/* Frame N is N - 1 steps of 1/60 s after reset() (fixed_step.h): any frame is reproducible. */
static gt_clock anim;
static void reset(void) {
    anim = (gt_clock){0, 0};
}
static void update(double dt) {
    gt_clock_advance(&anim, dt);
}

/* The camera sways sideways: each orientation reacts differently. */
static gt_camera camera(int width, int height, double projection[16], double modelview[16]) {
    const double eye[3] = {2.5 * sin(0.4 * (double)anim.ticks * GT_STEP), 3.2, 7.5},
                 target[3] = {0, 1.0, 0};
    const double top = 0.42, right = top * width / height;
    gt_ref_matrix_identity(projection);
    gt_ref_matrix_frustum(projection, -right, right, -top, top, 1, 40);
    return gt_camera_look_at(eye, target, up_w, modelview);
}

/* Drawing order: back to front for sorted blending, front to back otherwise (the worst
 * case for blending with depth writes; the alpha test does not care). */
static void order(int mode, const gt_camera *cam, int out[COUNT]) {
    gt_back_to_front(cam->eye, boards[0].centre, sizeof boards[0], COUNT, out);
    if (mode != SORTED)
        for (int i = 0; i < COUNT / 2; ++i) {
            const int t = out[i];
            out[i] = out[COUNT - 1 - i], out[COUNT - 1 - i] = t;
        }
}

static void init(void) {
    gt_sprite_tree(images[0], TEX);
    gt_sprite_cloud(images[1], TEX);
    glGenTextures(2, tex_ids);
    for (int i = 0; i < 2; ++i) {
        glBindTexture(GL_TEXTURE_2D, tex_ids[i]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, TEX, TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, images[i]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
}

static void draw(const gt_value *opt, int width, int height) {
    double projection[16], modelview[16];
    const gt_camera cam = camera(width, height, projection, modelview);
    int list[COUNT];
    order(opt[TRANSPARENCY].gl, &cam, list);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(projection);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(modelview);
    glClearColor(sky[0], sky[1], sky[2], sky[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE); /* alpha stays 1: the image is opaque */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    if (opt[TRANSPARENCY].gl == ALPHA_TEST) {
        glEnable(GL_ALPHA_TEST);
        glAlphaFunc(GL_GREATER, 0.1f);
        glDepthMask(GL_TRUE);
    } else {
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glDepthMask(opt[TRANSPARENCY].gl == SORTED ? GL_FALSE : GL_TRUE);
    }
    for (int i = 0; i < COUNT; ++i) {
        const billboard *b = &boards[list[i]];
        double c[4][3];
        gt_billboard_corners(b->orientation, &cam, b->centre, up_w, b->w, b->h, c);
        glBindTexture(GL_TEXTURE_2D, tex_ids[b->image]);
        /* clang-format off */
        glBegin(GL_QUADS);
        glTexCoord2f(-M, -M); glVertex3dv(c[0]);
        glTexCoord2f(1 + M, -M); glVertex3dv(c[1]);
        glTexCoord2f(1 + M, 1 + M); glVertex3dv(c[2]);
        glTexCoord2f(-M, 1 + M); glVertex3dv(c[3]);
        glEnd();
        /* clang-format on */
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_DEPTH_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

/* The same quads, in the same order, through the same fragment operations (blend.hpp). */
static void reference(const gt_value *opt, gt_expect *expect) {
    static gt_ref_texture *tex[2];
    if (!tex[0]) {
        gt_sprite_tree(images[0], TEX);
        gt_sprite_cloud(images[1], TEX);
        for (int i = 0; i < 2; ++i)
            tex[i] = gt_ref_texture_2d(TEX, TEX, 4, images[i]);
    }
    double projection[16], modelview[16];
    const gt_camera cam =
        camera(gt_expect_width(expect), gt_expect_height(expect), projection, modelview);
    int list[COUNT];
    order(opt[TRANSPARENCY].gl, &cam, list);
    gt_ref_sampler sampler = gt_ref_sampler_defaults();
    sampler.min_filter = sampler.mag_filter = GL_LINEAR;
    sampler.wrap_s = sampler.wrap_t = GL_CLAMP_TO_EDGE;
    gt_ref_texenv env = gt_ref_texenv_defaults();
    env.mode = GL_REPLACE;
    gt_ref_fragment_ops ops = gt_ref_fragment_ops_defaults();
    ops.write_alpha = 0;
    ops.depth_test = 1;
    ops.depth_func = GL_LESS;
    if (opt[TRANSPARENCY].gl == ALPHA_TEST) {
        ops.alpha_test = 1, ops.alpha_func = GL_GREATER, ops.alpha_ref = 0.1f;
    } else {
        ops.blend = 1, ops.src_factor = GL_SRC_ALPHA, ops.dst_factor = GL_ONE_MINUS_SRC_ALPHA;
        ops.depth_mask = opt[TRANSPARENCY].gl != SORTED;
    }
    gt_ref_canvas *canvas = gt_ref_canvas_begin(expect, sky);
    static const double st[4][2] = {{-M, -M}, {1 + M, -M}, {1 + M, 1 + M}, {-M, 1 + M}};
    for (int i = 0; i < COUNT; ++i) {
        const billboard *b = &boards[list[i]];
        double c[4][3];
        gt_billboard_corners(b->orientation, &cam, b->centre, up_w, b->w, b->h, c);
        gt_ref_vertex v[4];
        memset(v, 0, sizeof v);
        for (int k = 0; k < 4; ++k) {
            for (int a = 0; a < 3; ++a)
                v[k].position[a] = c[k][a];
            v[k].position[3] = 1;
            v[k].color[0] = v[k].color[1] = v[k].color[2] = v[k].color[3] = 1;
            v[k].texcoord[0][0] = st[k][0], v[k].texcoord[0][1] = st[k][1], v[k].texcoord[0][3] = 1;
        }
        gt_ref_canvas_quad(canvas, projection, modelview, v, tex[b->image], &sampler, &env, &ops);
    }
    gt_ref_canvas_end(canvas);
}

GT_DEMO(.name = "billboards",
        .title = "Billboards: view-plane, viewpoint, axial; alpha test vs sorted blending",
        GT_OPTIONS(options), .width = 320, .height = 192, .needs_depth = 1, .gl_version = "1.4",
        .init = init, .draw = draw, .update = update, .reset = reset, .reference = reference)
