/* Slide "Rendering to texture": a scene drawn into a texture through a framebuffer object
 * (glGenFramebuffersEXT, glFramebufferTexture2DEXT), its mipmaps made by glGenerateMipmapEXT,
 * then shown on a monitor in perspective; along the bottom level 0 at 2:1, levels 1-3 at 1:1.
 * The inner scene is a test card whose every texel is one colour and whose levels 1..3
 * (GL_TEXTURE_MAX_LEVEL 3) average equal texels: exact however a driver rounds
 * (textures/test_card.h). Level k is 64 / 2^k texels wide; drawn at that many pixels its lambda
 * is k, so GL_NEAREST_MIPMAP_NEAREST shows level k itself (level 0 at twice: magnified). The
 * monitor, turned away, is magnified at its near edge and minified towards the far one.
 * Keys: F filter, Space pauses. --set filter=linear_mipmap_linear|linear_mipmap_nearest|linear
 * Try: build/demos/render_to_texture --set filter=linear */
#include "fixed_step.h"
#include "gt_demo.h"
#include "gt_draw.h"
#include "test_card.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <stddef.h> /* NULL */

enum { FILTER };
static const gt_choice filters[] = {{"linear_mipmap_linear", GL_LINEAR_MIPMAP_LINEAR},
                                    {"linear_mipmap_nearest", GL_LINEAR_MIPMAP_NEAREST},
                                    {"linear", GL_LINEAR}};
static const gt_option options[] = {{"filter", 'f', "GL_TEXTURE_MIN_FILTER", GT_TOKENS(filters)}};

#define SIZE GT_CARD_SIZE
#define LEVELS 4 /* levels 0..3: 64, 32, 16, 8 texels */
static const float grey[4] = {0.25f, 0.25f, 0.25f, 1.0f};
static const double st[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
static GLuint tex_id, fbo;

/* Quad q of the final image in clip coordinates (GL draws them with identity matrices): q = -1
 * the monitor in perspective, q = k >= 0 level k at 1:1 along the bottom (level 0 at 2:1). */
static void quad(int q, int w, int h, gt_ref_vertex v[4]) {
    double p[16], m[16], eye[4], clip[4];
    gt_ref_matrix_identity(p);
    gt_ref_matrix_frustum(p, -0.5 * w / h, 0.5 * w / h, -0.5, 0.5, 1, 20);
    gt_ref_matrix_identity(m);
    gt_ref_matrix_translate(m, 0.8, 0.45, -3.5); /* turned away: magnified near, minified far */
    gt_ref_matrix_rotate(m, -75, 0, 1, 0);
    int x = 8, side = 2 * SIZE; /* level 0 twice: magnified */
    for (int k = 0; k < q; ++k)
        x += side + 6, side = SIZE >> (k + 1);
    for (int k = 0; k < 4; ++k) { /* the monitor's corner, or the window pixel (x, 8) + side st */
        const double corner[4] = {2 * st[k][0] - 1, 1.5 * st[k][1] - 0.75, 0, 1},
                     pixel[4] = {2.0 * (x + side * st[k][0]) / w - 1,
                                 2.0 * (8 + side * st[k][1]) / h - 1, 0, 1};
        gt_ref_matrix_transform(m, corner, eye);
        gt_ref_matrix_transform(p, eye, clip);
        const double *c = q < 0 ? clip : pixel;
        v[k] = gt_ref_vertex_at(c[0], c[1], c[2], c[3]);
        v[k].texcoord[0][0] = st[k][0], v[k].texcoord[0][1] = st[k][1];
    }
}

static void init(void) {
    glGenTextures(1, &tex_id);
    glBindTexture(GL_TEXTURE_2D, tex_id);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, SIZE, SIZE, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, LEVELS - 1);
    glGenFramebuffersEXT(1, &fbo);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fbo);
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, tex_id,
                              0);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, gt_target_framebuffer());
}

static void draw(const gt_value *opt, int width, int height) {
    /* 1. Into the texture: the card with flat colours, in texel coordinates (gt_draw.h). */
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fbo);
    gt_draw_test_card(gt_demo_clock.ticks);
    /* 2. Back to the harness's framebuffer (not 0); the mipmaps from the new level 0. */
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, gt_target_framebuffer());
    glViewport(0, 0, width, height);
    glBindTexture(GL_TEXTURE_2D, tex_id);
    glGenerateMipmapEXT(GL_TEXTURE_2D);
    /* 3. The monitor, then the levels, with identity matrices (the quads are in clip space). */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glClearColor(grey[0], grey[1], grey[2], grey[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, opt[FILTER].gl);
    for (int q = -1; q < LEVELS; ++q) {
        if (q == 0) { /* the levels, each at its own scale */
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
        }
        gt_ref_vertex v[4];
        quad(q, width, height, v);
        gt_draw_vertices(GL_QUADS, v, 4);
    }
    glDisable(GL_TEXTURE_2D);
}

/* The texture as the card fills it, its levels as this driver's glGenerateMipmap makes them,
 * and the same quads (common/ref/scene.hpp). */
static void reference(const gt_value *opt, gt_expect *expect) {
    static unsigned char texels[SIZE * SIZE * 4];
    gt_card_rect r[GT_CARD_RECTS];
    gt_test_card_texels(r, gt_test_card(gt_demo_clock.ticks, r), texels);
    gt_ref_texture *tex = gt_ref_texture_2d(SIZE, SIZE, 4, texels);
    gt_ref_texture_generate_mipmaps(expect, tex);
    double identity[16];
    gt_ref_matrix_identity(identity);
    gt_ref_scene *s = gt_ref_scene_begin(expect, grey, identity, identity);
    gt_ref_texenv env = gt_ref_texenv_defaults();
    env.mode = GL_REPLACE;
    gt_ref_sampler smp = gt_ref_sampler_defaults();
    smp.mag_filter = GL_LINEAR, smp.min_filter = opt[FILTER].gl, smp.max_level = LEVELS - 1;
    for (int q = -1; q < LEVELS; ++q) {
        if (q == 0) smp.mag_filter = GL_NEAREST, smp.min_filter = GL_NEAREST_MIPMAP_NEAREST;
        gt_ref_scene_unit(s, 0, tex, &smp, &env);
        gt_ref_vertex v[4];
        quad(q, gt_expect_width(expect), gt_expect_height(expect), v);
        gt_ref_scene_quad(s, v);
    }
    gt_ref_scene_end(s);
    gt_ref_texture_free(tex);
}

GT_DEMO(.name = "render_to_texture",
        .title = "Rendering to texture: an FBO, glGenerateMipmap, a monitor", GT_OPTIONS(options),
        .width = 320, .height = 240, .gl_version = "1.4",
        .gl_extensions = "GL_EXT_framebuffer_object", .init = init, .draw = draw,
        .update = gt_demo_clock_update, .reset = gt_demo_clock_reset, .reference = reference)
