/* Slide "Texture magnification" and "Bilinear interpolation": a 4x4 texture blown up to fill
 * the window. GL_NEAREST is the box filter (blocks), GL_LINEAR the tent filter, the slide's
 *   b = (1-u')(1-v') t(xl,yb) + u'(1-v') t(xr,yb) + (1-u')v' t(xl,yt) + u'v' t(xr,yt).
 * Keys: F filter (GL_TEXTURE_MAG_FILTER), Esc quit. */
#include "gt_demo.h"
#include "patterns.h"

#include <GL/gl.h>

enum { FILTER };
static const gt_choice filters[] = {{"nearest", GL_NEAREST}, {"linear", GL_LINEAR}};
static const gt_option options[] = {
    {"filter", 'f', "GL_TEXTURE_MAG/MIN_FILTER", GT_TOKENS(filters)}};

#define TEX_SIZE 4
static unsigned char image[TEX_SIZE * TEX_SIZE * 3];
static GLuint tex_id;

static void init(void) {
    gt_pattern_palette4(image);
    glGenTextures(1, &tex_id);
    glBindTexture(GL_TEXTURE_2D, tex_id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, TEX_SIZE, TEX_SIZE, 0, GL_RGB, GL_UNSIGNED_BYTE, image);
    /* As on the slide "Using textures in OpenGL". Under GL_LINEAR the outermost half texel
     * blends with the opposite edge: the texture is one tile of an endless plane. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
}

static void draw(const gt_value *opt, int width, int height) {
    (void)width, (void)height;
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBindTexture(GL_TEXTURE_2D, tex_id);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, opt[FILTER].gl);
    /* Never used (a texel covers 64 pixels: lambda = -6), set alike so no mipmap is expected. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, opt[FILTER].gl);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);

    /* clang-format off */
    glBegin(GL_QUADS); /* identity matrices: the quad is the whole viewport */
    glTexCoord2f(0, 0); glVertex2f(-1, -1);
    glTexCoord2f(1, 0); glVertex2f(1, -1);
    glTexCoord2f(1, 1); glVertex2f(1, 1);
    glTexCoord2f(0, 1); glVertex2f(-1, 1);
    glEnd();
    /* clang-format on */
    glDisable(GL_TEXTURE_2D);
}

static void reference(const gt_value *opt, gt_expect *expect) {
    static gt_ref_texture *tex;
    if (!tex) {
        gt_pattern_palette4(image);
        tex = gt_ref_texture_2d(TEX_SIZE, TEX_SIZE, 3, image);
    }
    gt_ref_sampler sampler = gt_ref_sampler_defaults();
    sampler.min_filter = sampler.mag_filter = opt[FILTER].gl; /* GL_REPEAT is the default wrap */
    gt_expect_fullscreen_quad(expect, tex, &sampler, 0, 0, 1, 1);
}

GT_DEMO(.name = "magnification", .title = "Texture magnification: nearest vs bilinear",
        GT_OPTIONS(options), .width = 256, .height = 256, .init = init, .draw = draw,
        .reference = reference)
