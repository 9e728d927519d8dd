/* Perspective-correct texture coordinate interpolation (reading: "Från Värld till Skärm" ch.
 * 10). Two tiled squares lean back side by side. The left one is interpolated as GL does,
 * s = sum(b_k s_k / w_k) / sum(b_k / w_k) over the screen barycentrics b_k; the right one,
 * with interp=affine, linearly in screen space, s = sum(b_k s_k): its tiles bend along the
 * diagonal of its two triangles and do not shrink with distance. GL 1.x has no switch for that
 * (GL_PERSPECTIVE_CORRECTION_HINT is a hint, which Mesa ignores), so the right square passes
 * (s w, t w, 0, w): GL interpolates both perspective-correctly and divides by q = w per pixel,
 * and sum(b_k s_k) is what remains.
 * Keys: I right square's interpolation, F filter, T tilt in degrees (Up/Down), Esc quit.
 * --set interp=affine|perspective --set filter=nearest|linear|linear_mipmap_linear --set tilt=0..75
 * Example: build/demos/perspective_correct --headless --set interp=affine --out a.png */
#include "gt_demo.h"
#include "patterns.h"

#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>

enum { INTERP, FILTER, TILT };
static const gt_choice interps[] = {{"affine", 1}, {"perspective", 0}};
static const gt_choice filters[] = {{"nearest", GL_NEAREST},
                                    {"linear", GL_LINEAR},
                                    {"linear_mipmap_linear", GL_LINEAR_MIPMAP_LINEAR}};
static const double tilts[] = {60, 30};
static const gt_option options[] = {
    {"interp", 'i', "right square: s, t interpolated", GT_TOKENS(interps)},
    {"filter", 'f', "GL_TEXTURE_MIN/MAG_FILTER", GT_TOKENS(filters)},
    {"tilt", 't', "glRotate about x (degrees)", GT_NUMBER(0, 75, 5, tilts)}};

#define TEX_SIZE 128 /* 8 x 8 tiles of 16 texels across each square */
static unsigned char image[TEX_SIZE * TEX_SIZE * 3];
static GLuint tex_id;
static const float black[4] = {0, 0, 0, 1};

static void matrices(double projection[16], double modelview[16]) {
    gt_ref_matrix_identity(projection);
    gt_ref_matrix_frustum(projection, -1.4, 1.4, -0.7, 0.7, 1, 10);
    gt_ref_matrix_identity(modelview);
}

/* Square `side` (-1 left, 1 right) leaning back by tilt degrees about its centre, 2.5 in front
 * of the eye, as two triangles split along the diagonal from its bottom-left corner. */
static void square(int side, double tilt, gt_ref_vertex v[6]) {
    static const int corner[6][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
    const double c = cos(tilt * 3.14159265358979 / 180), s = sin(tilt * 3.14159265358979 / 180);
    for (int k = 0; k < 6; ++k) {
        const double u = 2.0 * corner[k][0] - 1, w = 2.0 * corner[k][1] - 1;
        v[k] = (gt_ref_vertex){{side * 1.15 + u, w * c, -2.5 - w * s, 1},
                               {1, 1, 1, 1},
                               {{corner[k][0], corner[k][1], 0, 1}}};
    }
}

static void init(void) {
    gt_pattern_tiles(image, TEX_SIZE, TEX_SIZE, 16);
    glGenTextures(1, &tex_id);
    glBindTexture(GL_TEXTURE_2D, tex_id);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    gluBuild2DMipmaps(GL_TEXTURE_2D, 3, TEX_SIZE, TEX_SIZE, GL_RGB, GL_UNSIGNED_BYTE, image);
}

static void draw(const gt_value *opt, int width, int height) {
    (void)width, (void)height;
    double projection[16], modelview[16];
    matrices(projection, modelview);
    glClearColor(black[0], black[1], black[2], black[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(projection);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(modelview);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST); /* only a hint: Mesa ignores it */

    glBindTexture(GL_TEXTURE_2D, tex_id);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER,
                    opt[FILTER].gl == GL_NEAREST ? GL_NEAREST : GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, opt[FILTER].gl);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_TRIANGLES);
    for (int side = -1; side <= 1; side += 2) {
        gt_ref_vertex v[6];
        square(side, opt[TILT].number, v);
        for (int k = 0; k < 6; ++k) {
            /* w of the clip position: this projection's last row is (0, 0, -1, 0). */
            const double q = side > 0 && opt[INTERP].gl ? -v[k].position[2] : 1;
            glTexCoord4d(v[k].texcoord[0][0] * q, v[k].texcoord[0][1] * q, 0, q);
            glVertex4dv(v[k].position);
        }
    }
    glEnd();
    glDisable(GL_TEXTURE_2D);
}

/* The same triangles; the reference interpolates the right square's (s, t) affinely itself
 * (gt_ref_scene_affine), derivatives and LOD included, rather than through (s w, t w, w). */
static void reference(const gt_value *opt, gt_expect *expect) {
    static gt_ref_texture *tex;
    if (!tex) {
        gt_pattern_tiles(image, TEX_SIZE, TEX_SIZE, 16);
        tex = gt_ref_texture_glu_mipmaps(GL_TEXTURE_2D, GL_RGB, TEX_SIZE, TEX_SIZE, 1, image);
    }
    gt_ref_sampler sampler = gt_ref_sampler_defaults(); /* GL_REPEAT */
    sampler.min_filter = opt[FILTER].gl;
    sampler.mag_filter = opt[FILTER].gl == GL_NEAREST ? GL_NEAREST : GL_LINEAR;
    gt_ref_texenv env = gt_ref_texenv_defaults();
    env.mode = GL_DECAL;
    double projection[16], modelview[16];
    matrices(projection, modelview);
    gt_ref_scene *scene = gt_ref_scene_begin(expect, black, projection, modelview);
    gt_ref_scene_unit(scene, 0, tex, &sampler, &env);
    for (int side = -1; side <= 1; side += 2) {
        gt_ref_vertex v[6];
        square(side, opt[TILT].number, v);
        gt_ref_scene_affine(scene, side > 0 && opt[INTERP].gl);
        gt_ref_scene_triangle(scene, v);
        gt_ref_scene_triangle(scene, v + 3);
    }
    gt_ref_scene_end(scene);
}

GT_DEMO(.name = "perspective_correct", .title = "Perspective-correct against affine interpolation",
        GT_OPTIONS(options), .width = 384, .height = 192, .gl_version = "1.4", .init = init,
        .draw = draw, .reference = reference)
