/* Slides "Bump mapping" (Blinn 1978): a texture modifies the normal at each pixel. The normal
 * map stores n in [-1, 1] as (n + 1) / 2 * 255 (made here from a height map of the bricks);
 * the light vector l reaches each vertex in the primary colour, (l + 1) / 2, and
 *   diffuse = n . l = 4 sum((t - 1/2)(c - 1/2))     (GL_DOT3_RGB: t texel, c colour)
 * Left: fixed function, GL_COMBINE with GL_DOT3_RGB on unit 0, MODULATE by the bricks on unit
 * 1. Right: the GLSL 1.10 program shaders/bump.vert + bump.frag, which also normalizes the
 * interpolated l per pixel. Keys: L light direction (degrees around the wall; Up/Down step).
 * --set light=0..330 (steps of 30)
 * Try:  ./gltexlab show bump_mapping --set light=210 */
#include "gt_demo.h"
#include "gt_env_gl.h"
#include "gt_shader.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <math.h>

enum { LIGHT };
static const double angles[] = {30, 210};
static const gt_option options[] = {
    {"light", 'l', "light direction (degrees)", GT_NUMBER(0, 330, 30, angles)}};

#define TEX 64
#define GRID 8 /* the wall as GRID x GRID squares: l is given per vertex */
static unsigned char normals[TEX * TEX * 3], bricks[TEX * TEX * 4];
static double heights[TEX * TEX];
static const float clear_color[4] = {0, 0, 0, 1};
static GLuint tex[2], program; /* normal map, bricks */

/* Vertex n of the wall's triangles (two a square, row by row): position on [-1, 1]^2, texcoords
 * 0..2 on both units, and the light vector from it to a lamp in front of the wall, encoded as a
 * colour (tangent space is the wall's: x, y along it, z out of it). */
static gt_ref_vertex corner(int n, double angle) {
    const int i = n / 6 % GRID, j = n / 6 / GRID, k = n % 6;
    const int di[6] = {0, 1, 1, 0, 1, 0}, dj[6] = {0, 0, 1, 0, 1, 1}; /* two triangles */
    const double x = -1 + 2.0 * (i + di[k]) / GRID, y = -1 + 2.0 * (j + dj[k]) / GRID;
    const double a = angle * 3.14159265358979323846 / 180;
    const double l[3] = {0.9 * cos(a) - x, 0.9 * sin(a) - y, 0.7};
    const double len = sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
    gt_ref_vertex v = gt_ref_vertex_at(x, y, 0, 1);
    for (int c = 0; c < 3; ++c)
        v.color[c] = (l[c] / len + 1) / 2;
    for (int u = 0; u < 2; ++u)
        v.texcoord[u][0] = x + 1, v.texcoord[u][1] = y + 1;
    return v;
}

static void wall(double angle) {
    glBegin(GL_TRIANGLES);
    for (int n = 0; n < 6 * GRID * GRID; ++n) {
        const gt_ref_vertex v = corner(n, angle);
        glColor4dv(v.color);
        glMultiTexCoord2f(GL_TEXTURE0, (float)v.texcoord[0][0], (float)v.texcoord[0][1]);
        glMultiTexCoord2f(GL_TEXTURE1, (float)v.texcoord[1][0], (float)v.texcoord[1][1]);
        glVertex2d(v.position[0], v.position[1]);
    }
    glEnd();
}

static void init(void) {
    gt_env_brick_heights(heights, TEX);
    gt_env_normal_map(heights, TEX, 4.0, normals);
    gt_env_bricks(bricks, TEX);
    glGenTextures(2, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, TEX, TEX, 0, GL_RGB, GL_UNSIGNED_BYTE, normals);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR); /* one level */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, TEX, TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, bricks);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    program = gt_shader_program("bump.vert", "bump.frag"); /* exits on an error */
    glUseProgram(program);
    glUniform1i(glGetUniformLocation(program, "normal_map"), 0);
    glUniform1i(glGetUniformLocation(program, "base"), 1);
    glUseProgram(0);
}

static void draw(const gt_value *opt, int width, int height) {
    (void)width, (void)height;
    double m[16];
    glClearColor(clear_color[0], clear_color[1], clear_color[2], clear_color[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    /* Left: n . l in the texture environment, then times the bricks. */
    gt_env_half(0, m);
    glLoadMatrixd(m);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DOT3_RGB);      /* Arg0 GL_TEXTURE (initial) */
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR); /* Arg1: the light vector */
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    wall(opt[LIGHT].number);
    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_TEXTURE_2D);
    /* Right: the same inputs through the GLSL program (its samplers: units 0 and 1). */
    gt_env_half(1, m);
    glLoadMatrixd(m);
    glUseProgram(program);
    wall(opt[LIGHT].number);
    glUseProgram(0);
    gt_env_alpha_to_one(); /* for the PNG files */
}

static void reference(const gt_value *opt, gt_expect *expect) {
    static gt_ref_texture *normal_map, *base;
    if (!normal_map) {
        normal_map = gt_ref_texture_image(GL_TEXTURE_2D, GL_RGB, TEX, TEX, 1, normals);
        base = gt_ref_texture_image(GL_TEXTURE_2D, GL_RGBA, TEX, TEX, 1, bricks);
    }
    gt_ref_sampler sampler = gt_ref_sampler_defaults();
    sampler.min_filter = sampler.mag_filter = GL_LINEAR;
    gt_ref_texenv dot3 = gt_ref_texenv_defaults(), modulate = gt_ref_texenv_defaults();
    dot3.mode = GL_COMBINE;
    dot3.combine_rgb = GL_DOT3_RGB;
    dot3.source_rgb[1] = GL_PRIMARY_COLOR;
    const double angle = opt[LIGHT].number;
    double identity[16], m[16];
    gt_ref_matrix_identity(identity);
    gt_env_half(0, m);
    gt_ref_scene *scene = gt_ref_scene_begin(expect, clear_color, identity, m);
    gt_ref_scene_color_mask(scene, 1, 1, 1, 0);
    gt_ref_scene_unit(scene, 0, normal_map, &sampler, &dot3);
    gt_ref_scene_unit(scene, 1, base, &sampler, &modulate);
    for (int right = 0; right < 2; ++right) {
        gt_env_half(right, m);
        gt_ref_scene_modelview(scene, m);
        gt_ref_scene_bump_shader(scene, right);
        for (int n = 0; n < 6 * GRID * GRID; n += 3) {
            const gt_ref_vertex v[3] = {corner(n, angle), corner(n + 1, angle),
                                        corner(n + 2, angle)};
            gt_ref_scene_triangle(scene, v);
        }
    }
    gt_ref_scene_end(scene);
}

GT_DEMO(.name = "bump_mapping",
        .title = "Bump mapping: DOT3 in the texture environment and in GLSL", GT_OPTIONS(options),
        .width = 512, .height = 256, .gl_version = "2.0", .init = init, .draw = draw,
        .reference = reference)
