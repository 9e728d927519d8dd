/* Slides "Light Maps" (example code, multitexture version): the brick wall times a light map,
 *   c = brick * light       (blending: src * 0 + dst * src; unit 1 MODULATE: c_out = c_in * c_t)
 * Left: two passes, the wall with the brick (repeated five times), then again with the light
 * map, glBlendFunc(GL_ZERO, GL_SRC_COLOR) and glDepthFunc(GL_EQUAL), so the light falls only
 * where the wall is the visible surface (not on the lamp in front of it). Right: one pass with
 * ARB multitexture, DECAL on unit 0, MODULATE on unit 1, the texture matrix moving the light map.
 * The two halves agree within 6 (tests: their different roundings). Keys: S light map shift
 * (glTranslatef on the texture matrix; Up/Down step it).
 * --set shift=-0.5..0.5 (steps of 0.125)
 * Try:  ./gltexlab show light_map --set shift=0.25 */
#include "gt_demo.h"
#include "gt_env_gl.h"

#include <GL/gl.h>
#include <GL/glext.h>

enum { SHIFT };
static const double shifts[] = {0.0, 0.25};
static const gt_option options[] = {
    {"shift", 's', "glTranslatef (GL_TEXTURE)", GT_NUMBER(-0.5, 0.5, 0.125, shifts)}};

#define TEX 64
static unsigned char brick[TEX * TEX * 4], light[TEX * TEX * 3];
static const float clear_color[4] = {0, 0, 0, 1}, lamp_color[4] = {1.0f, 0.95f, 0.7f, 1};
/* The slide's white; alpha 1/2 changes no colour (DECAL keeps it, the blend reads none) but
 * lets a blend factor that reads alpha show if one is swapped in. */
static const float white[4] = {1, 1, 1, 0.5f};
static const double wall[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}, lamp_z = -0.5;
static const double lamp[4][2] = {{-0.15, 0.5}, {0.15, 0.5}, {0.15, 0.74}, {-0.15, 0.74}};
static GLuint tex[2]; /* brick, light map */

static void init(void) {
    gt_env_bricks(brick, TEX);
    gt_env_light_map(light, TEX);
    glGenTextures(2, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, TEX, TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, brick);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR); /* one level */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, TEX, TEX, 0, GL_RGB, GL_UNSIGNED_BYTE, light);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE); /* shifted: no wrap */
}

/* The slide's quads: unit 0's texcoords (glTexCoord2f is unit 0's glMultiTexCoord2fARB) run
 * 0..repeat across the wall; two_units: the slide's wall(), a texcoord pair per corner. */
static void quad(const double v[4][2], double z, float repeat, int two_units) {
    glBegin(GL_QUADS);
    for (int k = 0; k < 4; ++k) {
        const float s = (float)(v[k][0] + 1) / 2, t = (float)(v[k][1] + 1) / 2;
        glMultiTexCoord2fARB(GL_TEXTURE0_ARB, repeat * s, repeat * t);
        if (two_units) glMultiTexCoord2fARB(GL_TEXTURE1_ARB, s, t);
        glVertex3d(v[k][0], v[k][1], z);
    }
    glEnd();
}

static void draw_lamp(void) {
    glDisable(GL_TEXTURE_2D);
    glColor4fv(lamp_color);
    quad(lamp, lamp_z, 1, 0);
}

static void draw(const gt_value *opt, int width, int height) {
    (void)width, (void)height;
    double m[16];
    glClearColor(clear_color[0], clear_color[1], clear_color[2], clear_color[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_MODELVIEW);
    gt_env_half(0, m); /* each half shows the slide's whole wall (-1..1) */
    glLoadMatrixd(m);
    /* Left, pass 1: the brick without light (the lamp in front of it too). */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glEnable(GL_TEXTURE_2D);
    glColor4fv(white);
    quad(wall, 0, 5, 0);
    draw_lamp();
    /* Pass 2: the light map, multiplied into what is drawn where the wall is. */
    glPushAttrib(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ZERO, GL_SRC_COLOR);
    glDepthFunc(GL_EQUAL);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glEnable(GL_TEXTURE_2D);
    glColor4fv(white);
    glMatrixMode(GL_TEXTURE);
    glPushMatrix();
    glTranslatef((float)opt[SHIFT].number, 0, 0);
    quad(wall, 0, 1, 0);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glPopAttrib();
    /* Right: both textures in one pass. */
    gt_env_half(1, m);
    glLoadMatrixd(m);
    glActiveTextureARB(GL_TEXTURE0_ARB);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glEnable(GL_TEXTURE_2D);
    glActiveTextureARB(GL_TEXTURE1_ARB);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_TEXTURE);
    glPushMatrix();
    glTranslatef((float)opt[SHIFT].number, 0, 0);
    glColor4fv(white);
    quad(wall, 0, 5, 1);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glDisable(GL_TEXTURE_2D);
    glActiveTextureARB(GL_TEXTURE0_ARB);
    draw_lamp();
    glDisable(GL_DEPTH_TEST);
    gt_env_alpha_to_one(); /* for the PNG files */
}

/* A quad for the reference: unit 0 reads (s, t) * repeat0 through the texture matrix
 * translate(shift0); with two_units, unit 1 reads (s, t) through translate(shift1) (GL's float
 * arithmetic there: gt_ref_vertex_texgen with nothing generated). */
static void ref_quad(gt_ref_scene *scene, gt_expect *expect, const double v[4][2], double z,
                     const float color[4], double repeat0, double shift0, int two_units,
                     double shift1) {
    const gt_ref_texgen none = gt_ref_texgen_defaults();
    const double normal[3] = {0, 0, 1};
    gt_ref_vertex q[4];
    for (int k = 0; k < 4; ++k) {
        const double s = (v[k][0] + 1) / 2, t = (v[k][1] + 1) / 2;
        q[k] = gt_ref_vertex_at(v[k][0], v[k][1], z, 1);
        for (int c = 0; c < 4; ++c)
            q[k].color[c] = color[c];
        for (int u = 0; u < 1 + two_units; ++u) {
            double matrix[16];
            gt_ref_matrix_identity(matrix);
            gt_ref_matrix_translate(matrix, u ? shift1 : shift0, 0, 0);
            q[k].texcoord[u][0] = u ? s : s * repeat0, q[k].texcoord[u][1] = u ? t : t * repeat0;
            gt_ref_vertex_texgen(expect, &none, matrix, matrix, normal, 0, u, &q[k]);
        }
    }
    gt_ref_scene_quad(scene, q);
}

static void reference(const gt_value *opt, gt_expect *expect) {
    static gt_ref_texture *bricks, *lights;
    if (!bricks) {
        bricks = gt_ref_texture_image(GL_TEXTURE_2D, GL_RGBA, TEX, TEX, 1, brick);
        lights = gt_ref_texture_image(GL_TEXTURE_2D, GL_RGB, TEX, TEX, 1, light);
    }
    gt_ref_sampler bs = gt_ref_sampler_defaults(), ls = gt_ref_sampler_defaults();
    bs.min_filter = bs.mag_filter = ls.min_filter = ls.mag_filter = GL_LINEAR;
    ls.wrap_s = GL_CLAMP_TO_EDGE;
    gt_ref_texenv decal = gt_ref_texenv_defaults(), modulate = gt_ref_texenv_defaults();
    decal.mode = GL_DECAL;
    const double shift = opt[SHIFT].number;
    double identity[16], m[16];
    gt_ref_matrix_identity(identity);
    gt_env_half(0, m);
    /* Pass 1 over the whole frame: shapes 0 (left wall), 1 (left lamp), 2, 3 (right). */
    gt_ref_scene *first = gt_ref_scene_begin(expect, clear_color, identity, m);
    gt_ref_scene_unit(first, 0, bricks, &bs, &decal);
    ref_quad(first, expect, wall, 0, white, 5, 0, 0, 0);
    gt_ref_scene_disable_unit(first, 0);
    ref_quad(first, expect, lamp, lamp_z, lamp_color, 1, 0, 0, 0);
    gt_env_half(1, m);
    gt_ref_scene_modelview(first, m);
    gt_ref_scene_unit(first, 0, bricks, &bs, &decal);
    gt_ref_scene_unit(first, 1, lights, &ls, &modulate);
    ref_quad(first, expect, wall, 0, white, 5, 0, 1, shift);
    gt_ref_scene_disable_unit(first, 0);
    gt_ref_scene_disable_unit(first, 1);
    ref_quad(first, expect, lamp, lamp_z, lamp_color, 1, 0, 0, 0);
    /* Pass 2: the left wall with the light map (DECAL on an RGB texture: its colour). */
    gt_env_half(0, m);
    gt_ref_scene *second = gt_ref_scene_begin(expect, clear_color, identity, m);
    gt_ref_scene_second_pass(second, first, GL_ZERO, GL_SRC_COLOR, 0);
    gt_ref_scene_color_mask(second, 1, 1, 1, 0);
    gt_ref_scene_unit(second, 0, lights, &ls, &decal);
    ref_quad(second, expect, wall, 0, white, 1, shift, 0, 0);
    gt_ref_scene_end(second);
}

GT_DEMO(.name = "light_map", .title = "Light maps: multipass blending and ARB multitexture",
        GT_OPTIONS(options), .width = 512, .height = 256, .needs_depth = 1, .gl_version = "1.3",
        .gl_extensions = "GL_ARB_multitexture", .init = init, .draw = draw, .reference = reference)
