/* Slide "Billboards": 2D images in a 3D scene (trees, clouds), turned towards the viewer.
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
#include "gt_draw.h"
#include "sprite_patterns.h"

#include <GL/gl.h>
#include <math.h>

enum { TRANSPARENCY };
enum { ALPHA_TEST, SORTED, UNSORTED };
static const gt_choice modes[] = {
    {"alpha_test", ALPHA_TEST}, {"sorted", SORTED}, {"unsorted", UNSORTED}};
static const gt_option options[] = {
    {"transparency", 't', "GL_ALPHA_TEST / GL_BLEND + glDepthMask", GT_TOKENS(modes)}};

enum { TEX = 32, COUNT = 6 };
#define M 0.0625f /* texcoords 2 texels beyond [0, 1]: the wrap mode shows at the trunk's foot */
static const float sky[4] = {0.45f, 0.65f, 0.9f, 1.0f};
static const double up_w[3] = {0, 1, 0};
static unsigned char images[2][TEX * TEX * 4];
static GLuint tex_ids[2];
/* Board b: orientation b / 2 (GT_BILLBOARD_VIEW_PLANE, ...), image b % 2 (a tree, a cloud). */
static const double centres[COUNT][3] = {{-3.2, 1.1, 0.6}, {-2.7, 1.8, -1.6}, {0.0, 1.1, 0.6},
                                         {0.5, 1.8, -1.6}, {3.2, 1.1, 0.6},   {3.7, 1.8, -1.6}};
static const double sizes[2][2] = {{1.8, 2.2}, {2.6, 1.7}}; /* width, height: tree, cloud */

/* The camera sways sideways (each orientation reacts differently); the billboards in drawing
 * order, GL's and the reference's: back to front for sorted blending, front to back otherwise
 * (the worst case for blending with depth writes; the alpha test does not care). */
typedef struct frame {
    double projection[16], modelview[16];
    int image[COUNT];
    gt_ref_vertex v[COUNT][4];
} frame;
static frame make_frame(int mode, int width, int height) {
    frame f;
    static const double st[4][2] = {{-M, -M}, {1 + M, -M}, {1 + M, 1 + M}, {-M, 1 + M}};
    const double eye[3] = {2.5 * sin(0.4 * (double)gt_demo_clock.ticks * GT_STEP), 3.2, 7.5},
                 target[3] = {0, 1.0, 0}, top = 0.42, right = top * width / height;
    gt_ref_matrix_identity(f.projection);
    gt_ref_matrix_frustum(f.projection, -right, right, -top, top, 1, 40);
    const gt_camera cam = gt_camera_look_at(eye, target, up_w, f.modelview);
    int list[COUNT];
    gt_back_to_front(cam.eye, centres[0], sizeof centres[0], COUNT, list);
    for (int i = 0; i < COUNT; ++i) {
        const int b = list[mode == SORTED ? i : COUNT - 1 - i], image = b % 2;
        double c[4][3];
        gt_billboard_corners(b / 2, &cam, centres[b], up_w, sizes[image][0], sizes[image][1], c);
        f.image[i] = image;
        for (int k = 0; k < 4; ++k) {
            f.v[i][k] = gt_ref_vertex_at(c[k][0], c[k][1], c[k][2], 1);
            f.v[i][k].texcoord[0][0] = st[k][0], f.v[i][k].texcoord[0][1] = st[k][1];
        }
    }
    return f;
}

static void init(void) {
    gt_sprite_tree(images[0], TEX), gt_sprite_cloud(images[1], TEX);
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
    const frame f = make_frame(opt[TRANSPARENCY].gl, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(f.projection);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(f.modelview);
    glClearColor(sky[0], sky[1], sky[2], sky[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushAttrib(GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT); /* popped at the end */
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
        glBindTexture(GL_TEXTURE_2D, tex_ids[f.image[i]]);
        gt_draw_vertices(GL_QUADS, f.v[i], 4);
    }
    glPopAttrib(); /* the masks, tests and blending as they were */
}

/* The same quads, in the same order, through the same fragment operations (blend.hpp). */
static void reference(const gt_value *opt, gt_expect *expect) {
    static gt_ref_texture *tex[2];
    if (!tex[0]) gt_sprite_tree(images[0], TEX), gt_sprite_cloud(images[1], TEX); /* as init() */
    for (int i = 0; i < 2; ++i)
        if (!tex[i]) tex[i] = gt_ref_texture_2d(TEX, TEX, 4, images[i]);
    const frame f =
        make_frame(opt[TRANSPARENCY].gl, gt_expect_width(expect), gt_expect_height(expect));
    gt_ref_sampler sampler = gt_ref_sampler_defaults();
    sampler.min_filter = sampler.mag_filter = GL_LINEAR;
    sampler.wrap_s = sampler.wrap_t = GL_CLAMP_TO_EDGE;
    gt_ref_texenv env = gt_ref_texenv_defaults();
    env.mode = GL_REPLACE;
    gt_ref_fragment_ops ops = gt_ref_fragment_ops_defaults();
    ops.write_alpha = 0, ops.depth_test = 1, ops.depth_func = GL_LESS;
    if (opt[TRANSPARENCY].gl == ALPHA_TEST) {
        ops.alpha_test = 1, ops.alpha_func = GL_GREATER, ops.alpha_ref = 0.1f;
    } else {
        ops.blend = 1, ops.src_factor = GL_SRC_ALPHA, ops.dst_factor = GL_ONE_MINUS_SRC_ALPHA;
        ops.depth_mask = opt[TRANSPARENCY].gl != SORTED;
    }
    gt_ref_canvas *canvas = gt_ref_canvas_begin(expect, sky);
    for (int i = 0; i < COUNT; ++i)
        gt_ref_canvas_quad(canvas, f.projection, f.modelview, f.v[i], tex[f.image[i]], &sampler,
                           &env, &ops);
    gt_ref_canvas_end(canvas);
}

GT_DEMO(.name = "billboards",
        .title = "Billboards: view-plane, viewpoint, axial; alpha test vs sorted blending",
        GT_OPTIONS(options), .width = 320, .height = 192, .needs_depth = 1, .gl_version = "1.4",
        .init = init, .draw = draw, .update = gt_demo_clock_update, .reset = gt_demo_clock_reset,
        .reference = reference)
