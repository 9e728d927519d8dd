/* Slide "Particle systems": a fountain of 256 particles, each a small blended billboard or a
 * point sprite (GL_ARB_point_sprite), fading with its age.
 * Each step of dt = 1/60 s (common/sim/particles.h): v += g dt, x += v dt; a particle older
 * than its life respawns at the nozzle with a random velocity from the seed, so frame N is
 * one exact state: 90 warm-up steps, then N - 1 more. Colour (1 - a/2, 1 - a/4, 1, 1 - a) with
 * a = age / life, modulating the glow texture; blended C = Cs As + Cd (additive) or over.
 * Keys: I primitive, B blend, Space pauses, R restarts. --set primitive=quads|point_sprites
 * blend=additive|over. Try: build/demos/particles --set primitive=point_sprites */
#include "particles.h"
#include "billboard.h"
#include "fixed_step.h"
#include "gt_demo.h"
#include "gt_draw.h"
#include "sprite_patterns.h"

#include <GL/gl.h>
#include <GL/glext.h>

enum { PRIMITIVE, BLEND };
static const gt_choice primitives[] = {{"quads", GL_QUADS}, {"point_sprites", GL_POINT_SPRITE}};
static const gt_choice blends[] = {{"additive", GL_ONE}, {"over", GL_ONE_MINUS_SRC_ALPHA}};
static const gt_option options[] = {
    {"primitive", 'i', "GL_QUADS / GL_POINT_SPRITE", GT_TOKENS(primitives)},
    {"blend", 'b', "glBlendFunc dfactor", GT_TOKENS(blends)}};

enum { TEX = 16, WARMUP = 90 };
#define SEED 20061124u
#define SIZE 0.3        /* world units: a quad's side, magnified near the camera */
#define POINT_SIZE 24.0 /* pixels: a point sprite's side, 16 texels magnified */
static const float night[4] = {0.05f, 0.05f, 0.15f, 1.0f};
static const double up_w[3] = {0, 1, 0};
static unsigned char glow[TEX * TEX * 4];
static GLuint tex_id;
static gt_fountain fountain;

/* Frame N: the seed, WARMUP steps, then N - 1 steps of 1/60 s (fixed_step.h). */
static void reset(void) {
    gt_demo_clock_reset();
    gt_fountain_init(&fountain, SEED);
    for (int i = 0; i < WARMUP; ++i)
        gt_fountain_step(&fountain, GT_STEP);
}
static void update(double dt) {
    for (int n = gt_clock_advance(&gt_demo_clock, dt); n > 0; --n)
        gt_fountain_step(&fountain, GT_STEP);
}

/* The frame: the camera, and each particle's square back to front (over needs it; additive
 * does not care; ties by index: one order), coloured by its age: a view-plane billboard of side
 * SIZE (object coordinates), or (sprite) the point sprite's, the window-space square of side
 * POINT_SIZE around the point, s from 0 to 1 left to right, t from 1 to 0 bottom to top (GL 2.1
 * eq. 3.4, origin upper left), with the point's window z, in normalized device coordinates. */
static gt_ref_vertex squares[4 * GT_PARTICLES_MAX]; /* GL's quads and the reference's */
static int order[GT_PARTICLES_MAX];
static void frame(int sprite, int w, int h, double projection[16], double modelview[16]) {
    static const double st[2][4][2] = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}},
                                       {{0, 1}, {1, 1}, {1, 0}, {0, 0}}};
    const double eye[3] = {0, 1.2, 3.6}, target[3] = {0, 0.75, 0}, top = 0.45, right = top * w / h;
    gt_ref_matrix_identity(projection);
    gt_ref_matrix_frustum(projection, -right, right, -top, top, 1, 40);
    const gt_camera cam = gt_camera_look_at(eye, target, up_w, modelview);
    gt_back_to_front(cam.eye, fountain.p[0].position, sizeof fountain.p[0], fountain.count, order);
    for (int i = 0; i < fountain.count; ++i) {
        const gt_particle *p = &fountain.p[order[i]];
        const double a = p->age / p->life;
        double c[4][4], q[4][3];
        gt_billboard_corners(GT_BILLBOARD_VIEW_PLANE, &cam, p->position, up_w, SIZE, SIZE, q);
        for (int k = 0; k < 4; ++k)
            c[k][0] = q[k][0], c[k][1] = q[k][1], c[k][2] = q[k][2], c[k][3] = 1;
        if (sprite) gt_point_sprite_square(projection, modelview, p->position, POINT_SIZE, w, h, c);
        for (int k = 0; k < 4; ++k) {
            gt_ref_vertex *v = &squares[4 * i + k];
            *v = gt_ref_vertex_at(c[k][0], c[k][1], c[k][2], c[k][3]);
            v->color[0] = 1 - a / 2, v->color[1] = 1 - a / 4, v->color[3] = 1 - a;
            v->texcoord[0][0] = st[sprite][k][0], v->texcoord[0][1] = st[sprite][k][1];
        }
    }
}

static void init(void) {
    gt_sprite_glow(glow, TEX);
    glGenTextures(1, &tex_id);
    glBindTexture(GL_TEXTURE_2D, tex_id);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, TEX, TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, glow);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    /* No wrap mode: the glow's border texels are all transparent, so none would show. */
}

static void draw(const gt_value *opt, int width, int height) {
    const int sprites = opt[PRIMITIVE].gl == GL_POINT_SPRITE;
    double projection[16], modelview[16];
    frame(sprites, width, height, projection, modelview);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(projection);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(modelview);
    glClearColor(night[0], night[1], night[2], night[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glPushAttrib(GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT | GL_CURRENT_BIT); /* popped at the end */
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE); /* alpha stays 1: the image is opaque */
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, opt[BLEND].gl);
    if (sprites) {
        glEnable(GL_POINT_SPRITE);
        glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE); /* s, t across the square */
        glPointSize((float)POINT_SIZE);
        glBegin(GL_POINTS);
        for (int i = 0; i < fountain.count; ++i) {
            glColor4dv(squares[4 * i].color);
            glVertex3dv(fountain.p[order[i]].position);
        }
        glEnd();
    } else { /* view-plane aligned billboards */
        gt_draw_vertices(GL_QUADS, squares, 4 * fountain.count);
    }
    glPopAttrib(); /* colour, masks, blending and enables as they were */
}

/* The same squares, blended in the same order (common/ref/blend.hpp); a point sprite's in
 * normalized device coordinates, through identity matrices. */
static void reference(const gt_value *opt, gt_expect *expect) {
    static gt_ref_texture *tex;
    if (!tex) gt_sprite_glow(glow, TEX), tex = gt_ref_texture_2d(TEX, TEX, 4, glow);
    const int sprites = opt[PRIMITIVE].gl == GL_POINT_SPRITE;
    double projection[16], modelview[16], identity[16];
    frame(sprites, gt_expect_width(expect), gt_expect_height(expect), projection, modelview);
    gt_ref_matrix_identity(identity);
    gt_ref_sampler sampler = gt_ref_sampler_defaults();
    sampler.min_filter = sampler.mag_filter = GL_LINEAR;
    gt_ref_texenv env = gt_ref_texenv_defaults(); /* GL_MODULATE */
    gt_ref_fragment_ops ops = gt_ref_fragment_ops_defaults();
    ops.blend = 1, ops.src_factor = GL_SRC_ALPHA, ops.dst_factor = opt[BLEND].gl,
    ops.write_alpha = 0;
    gt_ref_canvas *canvas = gt_ref_canvas_begin(expect, night);
    for (int i = 0; i < fountain.count; ++i)
        gt_ref_canvas_quad(canvas, sprites ? identity : projection, sprites ? identity : modelview,
                           &squares[4 * i], tex, &sampler, &env, &ops);
    gt_ref_canvas_end(canvas);
}

GT_DEMO(.name = "particles",
        .title = "Particle systems: a fountain of blended billboards or point sprites",
        GT_OPTIONS(options), .width = 256, .height = 256, .gl_version = "1.4",
        .gl_extensions = "GL_ARB_point_sprite", .init = init, .draw = draw, .update = update,
        .reset = reset, .reference = reference)
