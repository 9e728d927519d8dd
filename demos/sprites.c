/* Slide "Sprites": a 4x4 RGBA image drawn with glDrawPixels, blown up with glPixelZoom and
 * blended over the background; and "Animation maps": the frames of a walking figure read
 * from one sprite sheet (GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_PIXELS pick the frame).
 *
 * Blending (GL_FUNC_ADD):  C = Cs * S + Cd * D,  the slide's S = As, D = 1 - As, so alpha 0
 * leaves the cyan background and alpha 1 (GL_BYTE 127) replaces it. Pixel group (i, j)
 * covers the window pixels whose centres lie in [xrp + z i, xrp + z (i + 1)) x [..j..].
 * Top right: the whole animation map at 1:1. Frame N shows tick N - 1 (--frames N).
 * Keys: S source factor, D destination factor, Z zoom (Up/Down), Space pauses the walk.
 * --set src=src_alpha|one  dst=one_minus_src_alpha|one|zero  zoom=1..16 (headless 8, 4)
 * Try: build/demos/sprites --set dst=one --set zoom=4 */
#include "fixed_step.h"
#include "gt_demo.h"
#include "sprite_patterns.h"

#include <GL/gl.h>
#include <math.h>

enum { SRC, DST, ZOOM };
static const gt_choice srcs[] = {{"src_alpha", GL_SRC_ALPHA}, {"one", GL_ONE}};
static const gt_choice dsts[] = {
    {"one_minus_src_alpha", GL_ONE_MINUS_SRC_ALPHA}, {"one", GL_ONE}, {"zero", GL_ZERO}};
static const double zooms[] = {8, 4};
static const gt_option options[] = {{"src", 's', "glBlendFunc sfactor", GT_TOKENS(srcs)},
                                    {"dst", 'd', "glBlendFunc dfactor", GT_TOKENS(dsts)},
                                    {"zoom", 'z', "glPixelZoom", GT_NUMBER(1, 16, 1, zooms)}};

/* clang-format off */
static const GLbyte M[64] = {  /* the slide's sprite, as written: rows bottom-up, 127 is 1.0 */
    127,0,0,127, 127,0,0,127,
    127,0,0,127, 127,0,0,127,
    0,127,0,0, 0,127,0,127,
    0,127,0,127, 0,127,0,0,
    0,0,127,0, 0,0,127,127,
    0,0,127,127, 0,0,127,0,
    127,127,0,0, 127,127,0,127,
    127,127,0,127, 127,127,0,0};
/* clang-format on */
static const float cyan[4] = {0.0f, 1.0f, 1.0f, 1.0f};
static unsigned char sheet[GT_SHEET_FRAMES * GT_SHEET_FRAME * GT_SHEET_FRAME * 4];

/* Where both sprites are at the current tick: whole window pixels, so no pixel centre lies
 * on a zoomed rectangle's edge, and inside the window (GL draws nothing from a raster position
 * outside it): a small window lowers M below its top edge and clips the map on the right. The
 * figure walks right and steps 7.5 frames a second. */
static double inside(double v, int size) {
    return fmax(0, fmin(v, size - 1));
}
typedef struct layout {
    double m_x, m_y, walker_x, walker_y, walker_zoom, sheet_x, sheet_y;
    int frame;
} layout;
static layout place(double zoom, int width, int height) {
    const long t = gt_demo_clock.ticks;
    const double wz = zoom > 1 ? zoom / 2 : 1, span = width - 2 * 16 - GT_SHEET_FRAME * wz;
    layout l;
    l.m_x = inside(16, width), l.m_y = inside(fmin(72, height - 4 * zoom - 8), height);
    l.walker_x = inside(16 + (double)(t / 2 % (long)(span > 1 ? span : 1)), width);
    l.walker_y = inside(8, height), l.walker_zoom = wz, l.frame = (int)(t / 8 % GT_SHEET_FRAMES);
    l.sheet_x = inside(width - 8 - GT_SHEET_FRAMES * GT_SHEET_FRAME, width);
    l.sheet_y = inside(height - 8 - GT_SHEET_FRAME, height);
    return l;
}

static void init(void) {
    gt_sprite_sheet_walk(sheet);
}

static void draw(const gt_value *opt, int width, int height) {
    const layout l = place(opt[ZOOM].number, width, height);
    double ortho[16];
    gt_ref_matrix_identity(ortho);
    gt_ref_matrix_ortho(ortho, 0, width, 0, height, -1, 1); /* glRasterPos in window pixels */
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(ortho);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glClearColor(cyan[0], cyan[1], cyan[2], cyan[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE); /* alpha stays 1: the image is opaque */
    glEnable(GL_BLEND);
    glBlendFunc(opt[SRC].gl, opt[DST].gl);
    glRasterPos2d(l.m_x, l.m_y);
    glPixelZoom((float)opt[ZOOM].number, (float)opt[ZOOM].number);
    glDrawPixels(4, 4, GL_RGBA, GL_BYTE, M);

    /* The animation map: one frame of the sheet, chosen by the unpack state. */
    glPixelStorei(GL_UNPACK_ROW_LENGTH, GT_SHEET_FRAMES * GT_SHEET_FRAME);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, l.frame * GT_SHEET_FRAME);
    glRasterPos2d(l.walker_x, l.walker_y);
    glPixelZoom((float)l.walker_zoom, (float)l.walker_zoom);
    glDrawPixels(GT_SHEET_FRAME, GT_SHEET_FRAME, GL_RGBA, GL_UNSIGNED_BYTE, sheet);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);

    glPixelZoom(1.0f, 1.0f); /* the slide's reset; the whole map at 1:1, top right */
    glRasterPos2d(l.sheet_x, l.sheet_y);
    glDrawPixels(GT_SHEET_FRAMES * GT_SHEET_FRAME, GT_SHEET_FRAME, GL_RGBA, GL_UNSIGNED_BYTE,
                 sheet);
    glDisable(GL_BLEND);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

/* The same three rectangles, blended over the clear colour (common/ref/blend.hpp). */
static void reference(const gt_value *opt, gt_expect *expect) {
    static int made;
    if (!made) gt_sprite_sheet_walk(sheet), made = 1;
    const layout l = place(opt[ZOOM].number, gt_expect_width(expect), gt_expect_height(expect));
    gt_ref_fragment_ops ops = gt_ref_fragment_ops_defaults();
    ops.blend = 1, ops.src_factor = opt[SRC].gl, ops.dst_factor = opt[DST].gl, ops.write_alpha = 0;
    gt_ref_canvas *canvas = gt_ref_canvas_begin(expect, cyan);
    const double z = opt[ZOOM].number;
    gt_ref_canvas_draw_pixels(canvas, l.m_x, l.m_y, z, z, 4, 4, GL_BYTE, M, 0, 0, 0, &ops);
    gt_ref_canvas_draw_pixels(canvas, l.walker_x, l.walker_y, l.walker_zoom, l.walker_zoom,
                              GT_SHEET_FRAME, GT_SHEET_FRAME, GL_UNSIGNED_BYTE, sheet,
                              GT_SHEET_FRAMES * GT_SHEET_FRAME, l.frame * GT_SHEET_FRAME, 0, &ops);
    gt_ref_canvas_draw_pixels(canvas, l.sheet_x, l.sheet_y, 1, 1, GT_SHEET_FRAMES * GT_SHEET_FRAME,
                              GT_SHEET_FRAME, GL_UNSIGNED_BYTE, sheet, 0, 0, 0, &ops);
    gt_ref_canvas_end(canvas);
}

GT_DEMO(.name = "sprites", .title = "Sprites: glDrawPixels, pixel zoom, blending, animation maps",
        GT_OPTIONS(options), .width = 256, .height = 128, .gl_version = "1.4", .init = init,
        .draw = draw, .update = gt_demo_clock_update, .reset = gt_demo_clock_reset,
        .reference = reference)
