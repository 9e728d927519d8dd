/* Slide "Rendering to texture": a scene drawn into a texture through a framebuffer object
 * (glGenFramebuffersEXT, glFramebufferTexture2DEXT), its mipmaps made by glGenerateMipmapEXT,
 * then shown on a monitor in perspective; along the bottom level 0 at 2:1, levels 1-3 at 1:1.
 *
 * The inner scene: a test card of colour bars and a white square that steps along, every
 * edge on a multiple of 8 texels, so each texel is exactly one colour and levels 1..3 (the
 * texture's GL_TEXTURE_MAX_LEVEL) average equal texels: exact however a driver rounds. Level
 * k is 64 / 2^k texels wide; drawn at that many pixels its lambda is k, so
 * GL_NEAREST_MIPMAP_NEAREST shows level k itself (level 0 at twice: magnified, GL_NEAREST).
 * The monitor, turned away, is magnified at its near edge and minified towards the far one;
 * its min filter is the F key.
 * Keys: F filter, Space pauses. --set filter=linear_mipmap_linear|linear_mipmap_nearest|linear
 * Try: build/demos/render_to_texture --set filter=linear */
#include "fixed_step.h"
#include "gt_demo.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <string.h>

enum { FILTER };
static const gt_choice filters[] = {{"linear_mipmap_linear", GL_LINEAR_MIPMAP_LINEAR},
                                    {"linear_mipmap_nearest", GL_LINEAR_MIPMAP_NEAREST},
                                    {"linear", GL_LINEAR}};
static const gt_option options[] = {{"filter", 'f', "GL_TEXTURE_MIN_FILTER", GT_TOKENS(filters)}};

#define SIZE 64
#define LEVELS 4 /* levels 0..3: 64, 32, 16, 8 texels */
static const float grey[4] = {0.25f, 0.25f, 0.25f, 1.0f};
/* The test card: x0, y0, x1, y1 in texels and a colour in bytes (exact in 8 bits). */
typedef struct rect {
    int x0, y0, x1, y1;
    unsigned char rgba[4];
} rect;
#define BARS 8
static const unsigned char bar[BARS][4] = {
    {255, 255, 255, 255}, {255, 255, 0, 255}, {0, 255, 255, 255}, {0, 255, 0, 255},
    {255, 0, 255, 255},   {255, 0, 0, 255},   {0, 0, 255, 255},   {0, 0, 0, 255}};
static GLuint tex_id, fbo;

/* Frame N is N - 1 steps of 1/60 s after reset() (fixed_step.h): any frame is reproducible. */
static gt_clock anim;
static void reset(void) {
    anim = (gt_clock){0, 0};
}
static void update(double dt) {
    gt_clock_advance(&anim, dt);
}

/* The card at this tick: the background, 8 bars in the top half, the moving square. */
static int card(rect r[BARS + 2]) {
    const rect back = {0, 0, SIZE, SIZE, {20, 40, 120, 255}};
    r[0] = back;
    for (int b = 0; b < BARS; ++b) {
        const rect bar_rect = {
            8 * b, 32, 8 * b + 8, 64, {bar[b][0], bar[b][1], bar[b][2], bar[b][3]}};
        r[1 + b] = bar_rect;
    }
    const int x = 8 * (int)(anim.ticks / 8 % 7); /* whole 8-texel cells, a step every 8 ticks */
    const rect square = {x, 8, x + 8, 16, {255, 255, 255, 255}};
    r[BARS + 1] = square;
    return BARS + 2;
}

/* Window-space quads for the final image, as clip coordinates (GL draws them with identity
 * matrices): the monitor in perspective, then level k at 1:1 along the bottom. */
static void monitor(int w, int h, double clip[4][4]) {
    double p[16], m[16];
    gt_ref_matrix_identity(p);
    gt_ref_matrix_frustum(p, -0.5 * w / h, 0.5 * w / h, -0.5, 0.5, 1, 20);
    gt_ref_matrix_identity(m);
    gt_ref_matrix_translate(m, 0.8, 0.45, -3.5); /* turned away: magnified near, minified far */
    gt_ref_matrix_rotate(m, -75, 0, 1, 0);
    static const double corner[4][2] = {{-1, -0.75}, {1, -0.75}, {1, 0.75}, {-1, 0.75}};
    for (int k = 0; k < 4; ++k) {
        const double v[4] = {corner[k][0], corner[k][1], 0, 1};
        for (int r = 0; r < 4; ++r) {
            double e = 0;
            for (int j = 0; j < 4; ++j) {
                double mj = 0;
                for (int i = 0; i < 4; ++i)
                    mj += m[4 * i + j] * v[i];
                e += p[4 * j + r] * mj;
            }
            clip[k][r] = e;
        }
    }
}
static void level_quad(int level, int w, int h, double clip[4][4]) {
    int x = 8;
    for (int k = 0; k < level; ++k)
        x += (k ? SIZE >> k : 2 * SIZE) + 6;
    const int side = level ? SIZE >> level : 2 * SIZE, y = 8; /* level 0 twice: magnified */
    const double xs[4] = {x, x + side, x + side, x}, ys[4] = {y, y, y + side, y + side};
    for (int k = 0; k < 4; ++k)
        clip[k][0] = 2.0 * xs[k] / w - 1, clip[k][1] = 2.0 * ys[k] / h - 1, clip[k][2] = 0,
        clip[k][3] = 1;
}
static const double st[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};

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

static void quad(double clip[4][4]) {
    glBegin(GL_QUADS);
    for (int k = 0; k < 4; ++k) {
        glTexCoord2dv(st[k]);
        glVertex4dv(clip[k]);
    }
    glEnd();
}

static void draw(const gt_value *opt, int width, int height) {
    rect r[BARS + 2];
    const int n = card(r);
    /* 1. Into the texture: the card with flat colours, in texel coordinates. */
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fbo);
    glViewport(0, 0, SIZE, SIZE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, SIZE, 0, SIZE, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    for (int i = 0; i < n; ++i) {
        glColor4ubv(r[i].rgba);
        glVertex2i(r[i].x0, r[i].y0), glVertex2i(r[i].x1, r[i].y0);
        glVertex2i(r[i].x1, r[i].y1), glVertex2i(r[i].x0, r[i].y1);
    }
    glEnd();
    glColor4ub(255, 255, 255, 255);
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
    double clip[4][4];
    monitor(width, height, clip);
    quad(clip);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    for (int level = 0; level < LEVELS; ++level) {
        level_quad(level, width, height, clip);
        quad(clip);
    }
    glDisable(GL_TEXTURE_2D);
}

/* The texture as the card fills it (exact: every edge on whole texels), its levels as this
 * driver's glGenerateMipmap makes them, and the same quads (common/ref/scene.hpp). */
static void reference(const gt_value *opt, gt_expect *expect) {
    static unsigned char texels[SIZE * SIZE * 4];
    rect r[BARS + 2];
    const int n = card(r);
    for (int i = 0; i < n; ++i)
        for (int y = r[i].y0; y < r[i].y1; ++y)
            for (int x = r[i].x0; x < r[i].x1; ++x)
                memcpy(texels + ((size_t)y * SIZE + x) * 4, r[i].rgba, 4);
    gt_ref_texture *tex = gt_ref_texture_2d(SIZE, SIZE, 4, texels);
    gt_ref_texture_generate_mipmaps(expect, tex);
    const int w = gt_expect_width(expect), h = gt_expect_height(expect);
    double identity[16], clip[4][4];
    gt_ref_matrix_identity(identity);
    gt_ref_scene *s = gt_ref_scene_begin(expect, grey, identity, identity);
    gt_ref_texenv env = gt_ref_texenv_defaults();
    env.mode = GL_REPLACE;
    gt_ref_sampler smp = gt_ref_sampler_defaults();
    smp.mag_filter = GL_LINEAR, smp.min_filter = opt[FILTER].gl, smp.max_level = LEVELS - 1;
    for (int q = -1; q < LEVELS; ++q) {
        if (q < 0) {
            monitor(w, h, clip);
        } else {
            level_quad(q, w, h, clip);
            smp.mag_filter = GL_NEAREST, smp.min_filter = GL_NEAREST_MIPMAP_NEAREST;
        }
        gt_ref_scene_unit(s, 0, tex, &smp, &env);
        gt_ref_vertex v[4];
        memset(v, 0, sizeof v);
        for (int k = 0; k < 4; ++k) {
            memcpy(v[k].position, clip[k], sizeof clip[k]);
            v[k].color[0] = v[k].color[1] = v[k].color[2] = v[k].color[3] = 1;
            v[k].texcoord[0][0] = st[k][0], v[k].texcoord[0][1] = st[k][1], v[k].texcoord[0][3] = 1;
        }
        gt_ref_scene_quad(s, v);
    }
    gt_ref_scene_end(s);
    gt_ref_texture_free(tex);
}

GT_DEMO(.name = "render_to_texture",
        .title = "Rendering to texture: an FBO, glGenerateMipmap, a monitor", GT_OPTIONS(options),
        .width = 320, .height = 240, .gl_version = "1.4",
        .gl_extensions = "GL_EXT_framebuffer_object", .init = init, .draw = draw, .update = update,
        .reset = reset, .reference = reference)
