/* Slides "Mipmapping" and "Mipmapping: Memory requirements": the image pyramid, uploaded one
 * glTexImage2D call a level, each level half the one below (GL 2.0 rounds a non-power-of-two
 * size down, to at least 1). Every level has a colour of its own, so the floor of
 * demos/minification.c shows the level each pixel reads: d = log2 b, b = sqrt(A) for a
 * footprint of A texels (the spec's lambda = log2 rho). *_MIPMAP_NEAREST gives bands of one
 * colour, *_MIPMAP_LINEAR blends two (trilinear); the first NEAREST or LINEAR shows at the
 * edges of each level's 4-texel squares. Not twice the memory but a third more: draw() notes
 * each level's size as GL holds it and the total: 128x128 +33.33%, 300x200 (floors) +33.27%.
 * Keys: F min filter, T texture, Esc quit.
 * --set filter=nearest_mipmap_nearest|linear_mipmap_nearest|nearest_mipmap_linear|
 *              linear_mipmap_linear   --set texture=128x128|300x200
 * Example: build/demos/mip_levels --headless --set filter=linear_mipmap_linear --out a.png */
#include "gt_demo.h"
#include "gt_draw.h"
#include "patterns.h"

#include <GL/gl.h>

enum { FILTER, TEXTURE };
static const gt_choice filters[] = {{"nearest_mipmap_nearest", GL_NEAREST_MIPMAP_NEAREST},
                                    {"linear_mipmap_nearest", GL_LINEAR_MIPMAP_NEAREST},
                                    {"nearest_mipmap_linear", GL_NEAREST_MIPMAP_LINEAR},
                                    {"linear_mipmap_linear", GL_LINEAR_MIPMAP_LINEAR}};
static const gt_choice textures[] = {{"128x128", 0}, {"300x200", 1}};
static const gt_option options[] = {{"filter", 'f', "GL_TEXTURE_MIN_FILTER", GT_TOKENS(filters)},
                                    {"texture", 't', "level 0", GT_TOKENS(textures)}};

static const int sizes[2][2] = {{128, 128}, {300, 200}}; /* level 0 of each texture */
static unsigned char image[300 * 200 * 3];
static GLuint tex_id[2];
static const float sky[4] = {140 / 255.f, 179 / 255.f, 230 / 255.f, 1}; /* whole bytes */

/* The floor of demos/minification.c, y = 0 from z = -1 to z = -60 seen from 1 above it, one
 * texture repeat every 2.5 units. */
#define S(x) ((x) / 2.5)
static const gt_ref_vertex floor_quad[4] = {
    {{-50, 0, -1, 1}, {1, 1, 1, 1}, {{S(-50), S(1), 0, 1}}},
    {{50, 0, -1, 1}, {1, 1, 1, 1}, {{S(50), S(1), 0, 1}}},
    {{50, 0, -60, 1}, {1, 1, 1, 1}, {{S(50), S(60), 0, 1}}},
    {{-50, 0, -60, 1}, {1, 1, 1, 1}, {{S(-50), S(60), 0, 1}}}};

static void matrices(double projection[16], double modelview[16]) {
    const double n = 0.5, top = n * 0.57735, right = top * 4.0 / 3.0; /* tan 30 degrees */
    gt_ref_matrix_identity(projection);
    gt_ref_matrix_frustum(projection, -right, right, -top, top, n, 100);
    gt_ref_matrix_identity(modelview);
    gt_ref_matrix_translate(modelview, 0, -1, 0); /* the eye 1 above the floor */
}

/* One level up: half the size, rounded down, at least 1 (GL 2.1 section 3.8.8, Mipmapping). */
static int half(int n) {
    return n > 1 ? n / 2 : 1;
}

static void init(void) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); /* rows of 2, 75, 37 texels: no multiple of 4 bytes */
    glGenTextures(2, tex_id);
    for (int k = 0; k < 2; ++k) {
        glBindTexture(GL_TEXTURE_2D, tex_id[k]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR); /* min: in draw() */
        /* The pyramid by hand, down to 1x1: a level missing or of the wrong size leaves the
         * texture incomplete, and GL then draws the floor untextured (GL 2.1 3.8.10). */
        for (int level = 0, w = sizes[k][0], h = sizes[k][1];; ++level, w = half(w), h = half(h)) {
            gt_pattern_mip_level(image, w, h, level);
            glTexImage2D(GL_TEXTURE_2D, level, GL_RGB8, w, h, 0, GL_RGB, GL_UNSIGNED_BYTE, image);
            if (w == 1 && h == 1) break;
        }
    }
}

static void draw(const gt_value *opt, int width, int height) {
    (void)width, (void)height;
    double projection[16], modelview[16];
    matrices(projection, modelview);
    glClearColor(sky[0], sky[1], sky[2], sky[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(projection);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(modelview);

    const int k = opt[TEXTURE].gl;
    glBindTexture(GL_TEXTURE_2D, tex_id[k]);
    gt_note_mip_chain("levels:", "level 0's", (long)sizes[k][0] * sizes[k][1]); /* overlay */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, opt[FILTER].gl);
    glEnable(GL_TEXTURE_2D); /* GL's initial GL_MODULATE by white: the texel itself */
    gt_draw_vertices(GL_QUADS, floor_quad, 4); /* glTexCoord4dv, glVertex4dv per corner */
    glDisable(GL_TEXTURE_2D);
}

/* The same levels, one gt_ref_texture_set_level a glTexImage2D, the same floor and sampler:
 * the reference picks each pixel's level (or two) from its own lambda (common/ref). */
static void reference(const gt_value *opt, gt_expect *expect) {
    static gt_ref_texture *tex[2];
    for (int k = 0; k < 2 && !tex[1]; ++k)
        for (int level = 0, w = sizes[k][0], h = sizes[k][1];; ++level, w = half(w), h = half(h)) {
            gt_pattern_mip_level(image, w, h, level);
            if (level == 0)
                tex[k] = gt_ref_texture_image(GL_TEXTURE_2D, GL_RGB, w, h, 1, image);
            else
                gt_ref_texture_set_level(tex[k], level, w, h, image);
            if (w == 1 && h == 1) break;
        }
    gt_ref_sampler sampler = gt_ref_sampler_defaults(); /* GL_REPEAT, mag GL_LINEAR */
    sampler.min_filter = opt[FILTER].gl;
    gt_ref_texenv env = gt_ref_texenv_defaults(); /* GL_MODULATE, glColor white */
    double projection[16], modelview[16];
    matrices(projection, modelview);
    gt_ref_scene *scene = gt_ref_scene_begin(expect, sky, projection, modelview);
    gt_ref_scene_unit(scene, 0, tex[opt[TEXTURE].gl], &sampler, &env);
    gt_ref_scene_quad(scene, floor_quad);
    gt_ref_scene_end(scene);
}

GT_DEMO(.name = "mip_levels", .title = "Mipmaps: one colour per level, a third more memory",
        GT_OPTIONS(options), .width = 320, .height = 240, .gl_version = "2.0", .init = init,
        .draw = draw, .reference = reference)
