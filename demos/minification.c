/* Slide "Texture minification": what does a pixel "see"? A checkerboard floor recedes to the
 * horizon, so a pixel covers ever more texels. Without mipmaps (GL_NEAREST, GL_LINEAR) the
 * far floor aliases into moire; the mipmapped filters read the level where a texel is about
 * a pixel, d = log2 sqrt(A) (lambda = log2 rho plus GL_TEXTURE_LOD_BIAS), and trade the
 * aliasing for blur. A negative bias brings the aliasing back, a positive one blurs more.
 * Set up as on the slide "Using textures in OpenGL" (gluBuild2DMipmaps, GL_DECAL).
 * Keys: F min filter, B LOD bias (Up/Down), Esc quit.
 * --set filter=nearest|linear|nearest_mipmap_nearest|linear_mipmap_nearest|
 *              nearest_mipmap_linear|linear_mipmap_linear   --set bias=-3..3 (step 0.25)
 * Example: build/demos/minification --headless --set filter=nearest --set bias=0 --out a.png */
#include "gt_demo.h"
#include "gt_draw.h"
#include "patterns.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>

enum { FILTER, BIAS };
static const gt_choice filters[] = {{"nearest", GL_NEAREST},
                                    {"linear", GL_LINEAR},
                                    {"nearest_mipmap_nearest", GL_NEAREST_MIPMAP_NEAREST},
                                    {"linear_mipmap_nearest", GL_LINEAR_MIPMAP_NEAREST},
                                    {"nearest_mipmap_linear", GL_NEAREST_MIPMAP_LINEAR},
                                    {"linear_mipmap_linear", GL_LINEAR_MIPMAP_LINEAR}};
static const double biases[] = {0, -1, 1.5};
static const gt_option options[] = {
    {"filter", 'f', "GL_TEXTURE_MIN_FILTER", GT_TOKENS(filters)},
    {"bias", 'b', "GL_TEXTURE_LOD_BIAS", GT_NUMBER(-3, 3, 0.25, biases)}};

#define TEX_SIZE 64 /* 8 x 8 checks of 8 texels: 7 levels, the checks one texel at level 3 */
static unsigned char image[TEX_SIZE * TEX_SIZE * 3];
static GLuint tex_id;
static const float sky[4] = {140 / 255.f, 179 / 255.f, 230 / 255.f, 1}; /* whole bytes */

/* The floor y = -1 from z = -1 (below the window) to z = -60 (just under the horizon), one
 * texture repeat every 2.5 units; the eye at the origin, 60 degrees field of view. */
#define S(x) ((x) / 2.5)
static const gt_ref_vertex floor_quad[4] = {
    {{-50, -1, -1, 1}, {1, 1, 1, 1}, {{S(-50), S(1), 0, 1}}},
    {{50, -1, -1, 1}, {1, 1, 1, 1}, {{S(50), S(1), 0, 1}}},
    {{50, -1, -60, 1}, {1, 1, 1, 1}, {{S(50), S(60), 0, 1}}},
    {{-50, -1, -60, 1}, {1, 1, 1, 1}, {{S(-50), S(60), 0, 1}}}};

static void matrices(double projection[16], double modelview[16]) {
    const double n = 0.5, top = n * 0.57735, right = top * 4.0 / 3.0; /* tan 30 degrees */
    gt_ref_matrix_identity(projection);
    gt_ref_matrix_frustum(projection, -right, right, -top, top, n, 100);
    gt_ref_matrix_identity(modelview);
}

/* The slide's GL_LINEAR magnification, except under a GL_LINEAR min filter: with both LINEAR
 * the switch at lambda = 0, which the bias moves (the floor's near edge is magnified), would
 * not show. */
static int mag_filter(int min_filter) {
    return min_filter == GL_LINEAR ? GL_NEAREST : GL_LINEAR;
}

static void init(void) {
    gt_pattern_tiles(image, TEX_SIZE, TEX_SIZE, 8);
    glGenTextures(1, &tex_id);
    glBindTexture(GL_TEXTURE_2D, tex_id);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    gluBuild2DMipmaps(GL_TEXTURE_2D, 3, TEX_SIZE, TEX_SIZE, GL_RGB, GL_UNSIGNED_BYTE, image);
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

    glBindTexture(GL_TEXTURE_2D, tex_id);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mag_filter(opt[FILTER].gl));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, opt[FILTER].gl);
    /* GL 1.4: the bias of the texture unit, added to lambda before the mag/min switch. */
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, (float)opt[BIAS].number);
    glEnable(GL_TEXTURE_2D);
    gt_draw_vertices(GL_QUADS, floor_quad, 4); /* glTexCoord4dv, glVertex4dv per corner */
    glDisable(GL_TEXTURE_2D);
}

/* The same quad, matrices, texture bytes and sampler: the reference rasterizes the floor
 * perspective-correctly and filters every pixel at its own lambda (common/ref). */
static void reference(const gt_value *opt, gt_expect *expect) {
    static gt_ref_texture *tex;
    if (!tex) {
        gt_pattern_tiles(image, TEX_SIZE, TEX_SIZE, 8);
        tex = gt_ref_texture_glu_mipmaps(GL_TEXTURE_2D, GL_RGB, TEX_SIZE, TEX_SIZE, 1, image);
    }
    gt_ref_sampler sampler = gt_ref_sampler_defaults(); /* GL_REPEAT */
    sampler.min_filter = opt[FILTER].gl;
    sampler.mag_filter = mag_filter(opt[FILTER].gl);
    sampler.lod_bias = (float)opt[BIAS].number;
    gt_ref_texenv env = gt_ref_texenv_defaults();
    env.mode = GL_DECAL;
    double projection[16], modelview[16];
    matrices(projection, modelview);
    gt_ref_scene *scene = gt_ref_scene_begin(expect, sky, projection, modelview);
    gt_ref_scene_unit(scene, 0, tex, &sampler, &env);
    gt_ref_scene_quad(scene, floor_quad);
    gt_ref_scene_end(scene);
}

GT_DEMO(.name = "minification", .title = "Texture minification: aliasing against blur",
        GT_OPTIONS(options), .width = 320, .height = 240, .gl_version = "1.4", .init = init,
        .draw = draw, .reference = reference)
