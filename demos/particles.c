/* Slide "Particle systems": a fountain of 256 particles, each a small blended billboard or a
 * point sprite (GL_ARB_point_sprite), fading with its age.
 *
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
#include "sprite_patterns.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <string.h>

enum { PRIMITIVE, BLEND };
static const gt_choice primitives[] = {{"quads", GL_QUADS}, {"point_sprites", GL_POINT_SPRITE}};
static const gt_choice blends[] = {{"additive", GL_ONE}, {"over", GL_ONE_MINUS_SRC_ALPHA}};
static const gt_option options[] = {
    {"primitive", 'i', "GL_QUADS / GL_POINT_SPRITE", GT_TOKENS(primitives)},
    {"blend", 'b', "glBlendFunc dfactor", GT_TOKENS(blends)}};

#define TEX 16
#define SEED 20061124u
#define WARMUP 90
#define SIZE 0.3        /* world units: a quad's side, magnified near the camera */
#define POINT_SIZE 24.0 /* pixels: a point sprite's side, 16 texels magnified */
static const float night[4] = {0.05f, 0.05f, 0.15f, 1.0f};
static const double up_w[3] = {0, 1, 0};
static unsigned char glow[TEX * TEX * 4];
static GLuint tex_id;
static gt_fountain fountain;

/* Frame N: the seed, WARMUP steps, then N - 1 steps of 1/60 s (fixed_step.h). */
static gt_clock anim;
static void reset(void) {
    anim = (gt_clock){0, 0};
    gt_fountain_init(&fountain, SEED);
    for (int i = 0; i < WARMUP; ++i)
        gt_fountain_step(&fountain, GT_STEP);
}
static void update(double dt) {
    for (int n = gt_clock_advance(&anim, dt); n > 0; --n)
        gt_fountain_step(&fountain, GT_STEP);
}

static gt_camera camera(int width, int height, double projection[16], double modelview[16]) {
    const double eye[3] = {0, 1.2, 3.6}, target[3] = {0, 0.75, 0}, top = 0.45;
    gt_ref_matrix_identity(projection);
    gt_ref_matrix_frustum(projection, -top * width / height, top * width / height, -top, top, 1,
                          40);
    return gt_camera_look_at(eye, target, up_w, modelview);
}

/* Back to front (over needs it; additive does not care), ties by index: one order. */
static int order(const gt_camera *cam, int *out) {
    gt_back_to_front(cam->eye, fountain.p[0].position, sizeof fountain.p[0], fountain.count, out);
    return fountain.count;
}
static void colour(const gt_particle *p, double c[4]) {
    const double a = p->age / p->life;
    c[0] = 1 - a / 2, c[1] = 1 - a / 4, c[2] = 1, c[3] = 1 - a;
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
    double projection[16], modelview[16], corners[4][3], c[4];
    const gt_camera cam = camera(width, height, projection, modelview);
    int list[GT_PARTICLES_MAX];
    const int n = order(&cam, list);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(projection);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(modelview);
    glClearColor(night[0], night[1], night[2], night[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE); /* alpha stays 1: the image is opaque */
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, opt[BLEND].gl);
    if (opt[PRIMITIVE].gl == GL_POINT_SPRITE) {
        glEnable(GL_POINT_SPRITE);
        glTexEnvi(GL_POINT_SPRITE, GL_COORD_REPLACE, GL_TRUE); /* s, t across the square */
        glPointSize((float)POINT_SIZE);
        glBegin(GL_POINTS);
        for (int i = 0; i < n; ++i) {
            colour(&fountain.p[list[i]], c);
            glColor4dv(c);
            glVertex3dv(fountain.p[list[i]].position);
        }
        glEnd();
        glDisable(GL_POINT_SPRITE);
    } else {
        glBegin(GL_QUADS); /* view-plane aligned billboards */
        for (int i = 0; i < n; ++i) {
            colour(&fountain.p[list[i]], c);
            gt_billboard_corners(GT_BILLBOARD_VIEW_PLANE, &cam, fountain.p[list[i]].position, up_w,
                                 SIZE, SIZE, corners);
            glColor4dv(c);
            /* clang-format off */
            glTexCoord2f(0, 0); glVertex3dv(corners[0]);
            glTexCoord2f(1, 0); glVertex3dv(corners[1]);
            glTexCoord2f(1, 1); glVertex3dv(corners[2]);
            glTexCoord2f(0, 1); glVertex3dv(corners[3]);
            /* clang-format on */
        }
        glEnd();
    }
    glColor4d(1, 1, 1, 1);
    glDisable(GL_BLEND);
    glDisable(GL_TEXTURE_2D);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

/* The same quads; a point sprite is the window-space square of side POINT_SIZE around the
 * point, s from 0 to 1 left to right, t from 1 to 0 bottom to top (GL 2.1 eq. 3.4, origin
 * upper left), with the point's window z: a quad in normalized device coordinates. */
static void reference(const gt_value *opt, gt_expect *expect) {
    static gt_ref_texture *tex;
    if (!tex) gt_sprite_glow(glow, TEX), tex = gt_ref_texture_2d(TEX, TEX, 4, glow);
    const int w = gt_expect_width(expect), h = gt_expect_height(expect);
    double projection[16], modelview[16], corners[4][3], c[4], identity[16];
    const gt_camera cam = camera(w, h, projection, modelview);
    gt_ref_matrix_identity(identity);
    int list[GT_PARTICLES_MAX];
    const int n = order(&cam, list);
    gt_ref_sampler sampler = gt_ref_sampler_defaults();
    sampler.min_filter = sampler.mag_filter = GL_LINEAR;
    gt_ref_texenv env = gt_ref_texenv_defaults(); /* GL_MODULATE */
    gt_ref_fragment_ops ops = gt_ref_fragment_ops_defaults();
    ops.blend = 1, ops.src_factor = GL_SRC_ALPHA, ops.dst_factor = opt[BLEND].gl,
    ops.write_alpha = 0;
    static const double st[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}},
                        sprite_st[4][2] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    const int sprites = opt[PRIMITIVE].gl == GL_POINT_SPRITE;
    gt_ref_canvas *canvas = gt_ref_canvas_begin(expect, night);
    for (int i = 0; i < n; ++i) {
        const gt_particle *p = &fountain.p[list[i]];
        colour(p, c);
        gt_ref_vertex v[4];
        memset(v, 0, sizeof v);
        if (sprites) { /* the point's square, in normalized device coordinates */
            double ndc[4][4];
            gt_point_sprite_square(projection, modelview, p->position, POINT_SIZE, w, h, ndc);
            for (int k = 0; k < 4; ++k)
                memcpy(v[k].position, ndc[k], sizeof ndc[k]);
        } else {
            gt_billboard_corners(GT_BILLBOARD_VIEW_PLANE, &cam, p->position, up_w, SIZE, SIZE,
                                 corners);
            for (int k = 0; k < 4; ++k)
                memcpy(v[k].position, corners[k], sizeof corners[k]), v[k].position[3] = 1;
        }
        for (int k = 0; k < 4; ++k) {
            memcpy(v[k].color, c, sizeof c);
            v[k].texcoord[0][0] = sprites ? sprite_st[k][0] : st[k][0];
            v[k].texcoord[0][1] = sprites ? sprite_st[k][1] : st[k][1];
            v[k].texcoord[0][3] = 1;
        }
        gt_ref_canvas_quad(canvas, sprites ? identity : projection, sprites ? identity : modelview,
                           v, tex, &sampler, &env, &ops);
    }
    gt_ref_canvas_end(canvas);
}

GT_DEMO(.name = "particles",
        .title = "Particle systems: a fountain of blended billboards or point sprites",
        GT_OPTIONS(options), .width = 256, .height = 256, .gl_version = "1.4",
        .gl_extensions = "GL_ARB_point_sprite", .init = init, .draw = draw, .update = update,
        .reset = reset, .reference = reference)
