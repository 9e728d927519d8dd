/* Slide "Texture coordinates": what if (u,v) > 1.0 or < 0.0? Repeat, mirror, clamp, border.
 *
 * One quad fills the window with texture coordinates from -1.5 to 2.5, four periods of an 8x8
 * texture, so every wrap mode shows what it does outside [0, 1].
 * Keys: W wrap mode (GL_TEXTURE_WRAP_S and _T), F filter (GL_NEAREST / GL_LINEAR), Esc quit. */
#include "gt_demo.h"
#include "patterns.h"

#include <GL/gl.h>
#include <string.h>

enum { WRAP, FILTER };
static const gt_choice wraps[] = {{"repeat", GL_REPEAT},
                                  {"mirrored_repeat", GL_MIRRORED_REPEAT},
                                  {"clamp_to_edge", GL_CLAMP_TO_EDGE},
                                  {"clamp_to_border", GL_CLAMP_TO_BORDER}};
static const gt_choice filters[] = {{"nearest", GL_NEAREST}, {"linear", GL_LINEAR}};
static const gt_option options[] = {
    {"wrap", 'w', "GL_TEXTURE_WRAP_S/T", GT_TOKENS(wraps)},
    {"filter", 'f', "GL_TEXTURE_MAG/MIN_FILTER", GT_TOKENS(filters)}};

#define TEX_SIZE 8
static const float tc_lo = -1.5f, tc_hi = 2.5f;          /* well outside [0, 1] */
static const float border[4] = {1.0f, 0.0f, 1.0f, 1.0f}; /* magenta, so the border is seen */
static unsigned char image[TEX_SIZE * TEX_SIZE * 3];
static GLuint tex_id;

static void init(void) {
    gt_pattern_ramps(image, TEX_SIZE);
    glGenTextures(1, &tex_id);
    glBindTexture(GL_TEXTURE_2D, tex_id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    /* One level: the texture is only ever magnified, no mipmaps are sampled. */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, TEX_SIZE, TEX_SIZE, 0, GL_RGB, GL_UNSIGNED_BYTE, image);
}

static void draw(const gt_value *opt, int width, int height) {
    (void)width, (void)height;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBindTexture(GL_TEXTURE_2D, tex_id);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, opt[WRAP].gl);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, opt[WRAP].gl);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, opt[FILTER].gl);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, opt[FILTER].gl);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);

    /* clang-format off */
    glBegin(GL_QUADS); /* identity matrices: the quad is the whole viewport */
    glTexCoord2f(tc_lo, tc_lo); glVertex2f(-1, -1);
    glTexCoord2f(tc_hi, tc_lo); glVertex2f(1, -1);
    glTexCoord2f(tc_hi, tc_hi); glVertex2f(1, 1);
    glTexCoord2f(tc_lo, tc_hi); glVertex2f(-1, 1);
    glEnd();
    /* clang-format on */
    glDisable(GL_TEXTURE_2D);
}

/* Window only: the [0, 1] square in texture space, outlined, so a student sees which copy is
 * the texture itself and what each wrap mode does outside it. */
static void inset(const gt_value *opt, int width, int height) {
    (void)opt, (void)width, (void)height;
    const float lo = (0 - tc_lo) / (tc_hi - tc_lo) * 2 - 1,
                hi = (1 - tc_lo) / (tc_hi - tc_lo) * 2 - 1;
    glDisable(GL_TEXTURE_2D);
    glColor3f(1, 1, 1);
    glLineWidth(2);
    glBegin(GL_LINE_LOOP);
    glVertex2f(lo, lo), glVertex2f(hi, lo), glVertex2f(hi, hi), glVertex2f(lo, hi);
    glEnd();
}

/* Each pixel's texcoord is linear across the window; the wrap mode maps it into the texture
 * (5.3 -> 0.3 under repeat) and the filter picks or blends texels (common/ref). */
static void reference(const gt_value *opt, gt_expect *expect) {
    static gt_ref_texture *tex;
    if (!tex) {
        gt_pattern_ramps(image, TEX_SIZE);
        tex = gt_ref_texture_2d(TEX_SIZE, TEX_SIZE, 3, image);
    }
    gt_ref_sampler sampler = gt_ref_sampler_defaults();
    sampler.wrap_s = sampler.wrap_t = opt[WRAP].gl;
    sampler.min_filter = sampler.mag_filter = opt[FILTER].gl;
    memcpy(sampler.border_color, border, sizeof border);
    gt_expect_fullscreen_quad(expect, tex, &sampler, tc_lo, tc_lo, tc_hi, tc_hi);
}

GT_DEMO(.name = "wrap_modes", .title = "Texture coordinates: repeat, mirror, clamp, border",
        GT_OPTIONS(options), .width = 256, .height = 256, .gl_version = "1.4", .init = init,
        .draw = draw, .reference = reference, .inset = inset)
