/* Slides "More...: 3D textures" and "2D texture vs 3D texture": a texture can be a block of
 * texels, indexed by (s, t, r). glTexImage3D uploads it; glTexCoord (s, t, r) gives each vertex
 * its place in the block (the vertex lists below, drawn by gt_draw_vertices).
 * Carve the object out of a block: the ball's texture coordinates are its own points,
 * (s, t, r) = (p + 1) / 2, so the wood's rings run through it with no seam and no stretch.
 * Store light in a room: a 32^3 volume holds the lamp's light at every point of the room, the
 * ball's shadow included, and each wall reads it where it stands (GL_MODULATE by its colour).
 * Filtering is no longer trilinear but quadlinear: GL_LINEAR interpolates the 2x2x2 texels
 * around (s, t, r) along s, t and r; GL_LINEAR_MIPMAP_LINEAR does that on two levels of the 3D
 * chain (each an eighth of the one above) and interpolates between them: linear in four.
 * Keys: F filter.  --set filter=linear_mipmap_linear|linear|nearest
 * Try:  ./gltexlab show texture3d --set filter=nearest */
#include "env_patterns.h"
#include "gt_demo.h"
#include "gt_draw.h"
#include "solid_patterns.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <string.h> /* memcpy */

enum { FILTER };
static const gt_choice filters[] = {{"linear_mipmap_linear", GL_LINEAR_MIPMAP_LINEAR},
                                    {"linear", GL_LINEAR},
                                    {"nearest", GL_NEAREST}};
static const gt_option options[] = {
    {"filter", 'f', "GL_TEXTURE_MIN_FILTER (MAG: NEAREST or LINEAR)", GT_TOKENS(filters)}};
/* Magnified, GL_NEAREST shows the texels as cubes; the mipmapped filter magnifies with LINEAR. */
#define MAG_FILTER(min_filter) ((min_filter) == GL_NEAREST ? GL_NEAREST : GL_LINEAR)

enum { LIGHT, WOOD };
static const int sizes[2] = {32, 64};
static unsigned char light[32 * 32 * 32 * 3], wood[64 * 64 * 64 * 3];
static const unsigned char *const texels[2] = {light, wood};
static GLuint tex[2];
static const float clear_color[4] = {0.08f, 0.08f, 0.1f, 1};
/* The room (its front open to the viewer), the lamp, the ball (centre, radius). */
static const double room_min[3] = {-2, -1.5, -7.5}, room_max[3] = {2, 1.5, -3.5};
static const double lamp[3] = {1.1, 1.3, -4.4}, ball[4] = {-0.25, -0.65, -5.4, 0.85};
/* Back, floor, ceiling, left, right: corners of the room, bit 0 x, bit 1 y, bit 2 z. */
static const int walls[5][4] = {
    {0, 1, 3, 2}, {4, 5, 1, 0}, {2, 3, 7, 6}, {4, 0, 2, 6}, {1, 5, 7, 3}};
static const unsigned char wall_rgb[5][3] = {
    {235, 225, 200}, {190, 160, 130}, {245, 245, 240}, {170, 195, 225}, {225, 180, 165}};
static gt_env_mesh sphere;
static int order[2048], ball_count;
static gt_ref_vertex room_vertices[20], ball_vertices[3 * 2048]; /* GL's and the reference's */
static double projection[16], room[16], ball_modelview[16];

/* Once, for init() and reference(): the texels, the matrices and the vertices. A wall's
 * corner: its place in the room is its place in the light's block. The ball (it does not
 * move): the unit sphere's front faces, each point carved out of the block [-1, 1]^3 of wood. */
static void make_scene(void) {
    if (sphere.vertices) return;
    gt_solid_room_light(light, sizes[LIGHT], room_min, room_max, lamp, ball);
    gt_solid_wood(wood, sizes[WOOD]);
    sphere = gt_env_sphere(16, 32);
    gt_ref_matrix_identity(projection);
    gt_ref_matrix_frustum(projection, -0.6, 0.6, -0.45, 0.45, 1, 20);
    gt_ref_matrix_identity(room);
    gt_ref_matrix_rotate(room, 10, 1, 0, 0); /* from a little above, looking down */
    gt_ref_matrix_translate(room, 0, -0.4, 0);
    memcpy(ball_modelview, room, sizeof room); /* the ball: in the room, moved and scaled */
    gt_ref_matrix_translate(ball_modelview, ball[0], ball[1], ball[2]);
    gt_ref_matrix_scale(ball_modelview, ball[3], ball[3], ball[3]);
    for (int k = 0; k < 20; ++k) {
        gt_ref_vertex *v = &room_vertices[k];
        *v = gt_ref_vertex_at(0, 0, 0, 1);
        for (int c = 0; c < 3; ++c) {
            const int bit = walls[k / 4][k % 4] >> c & 1;
            v->position[c] = bit ? room_max[c] : room_min[c];
            v->texcoord[0][c] = bit;
            v->color[c] = wall_rgb[k / 4][c] / 255.0;
        }
    }
    ball_count = gt_env_front_triangles(&sphere, ball_modelview, order);
    for (int k = 0; k < 3 * ball_count; ++k) {
        const double *p = sphere.vertices[3 * order[k / 3] + k % 3].position;
        ball_vertices[k] = gt_ref_vertex_at(p[0], p[1], p[2], 1);
        for (int c = 0; c < 3; ++c)
            ball_vertices[k].texcoord[0][c] = (p[c] + 1) / 2;
    }
}

static void init(void) {
    make_scene();
    glGenTextures(2, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int k = 0; k < 2; ++k) {
        glBindTexture(GL_TEXTURE_3D, tex[k]);
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
        glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB8, sizes[k], sizes[k], sizes[k], 0, GL_RGB,
                     GL_UNSIGNED_BYTE, texels[k]);
        glGenerateMipmap(GL_TEXTURE_3D); /* 6 and 7 levels, 1/7 more texels */
    }
}

static void draw(const gt_value *opt, int width, int height) {
    (void)width, (void)height;
    glClearColor(clear_color[0], clear_color[1], clear_color[2], clear_color[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(projection);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(room);
    for (int k = 0; k < 2; ++k) {
        glBindTexture(GL_TEXTURE_3D, tex[k]);
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, MAG_FILTER(opt[FILTER].gl));
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, opt[FILTER].gl);
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_3D);
    glBindTexture(GL_TEXTURE_3D, tex[LIGHT]);
    gt_draw_vertices(GL_QUADS, room_vertices, 20); /* glTexCoord4dv: (s, t, r, 1) */
    glLoadMatrixd(ball_modelview);
    glBindTexture(GL_TEXTURE_3D, tex[WOOD]);
    gt_draw_vertices(GL_TRIANGLES, ball_vertices, 3 * ball_count);
    glDisable(GL_TEXTURE_3D);
}

/* The same walls, ball, texels and levels (this driver's glGenerateMipmap) and filters. */
static void reference(const gt_value *opt, gt_expect *expect) {
    static gt_ref_texture *textures[2];
    make_scene();
    for (int k = 0; k < 2 && !textures[1]; ++k) { /* once */
        textures[k] =
            gt_ref_texture_image(GL_TEXTURE_3D, GL_RGB, sizes[k], sizes[k], sizes[k], texels[k]);
        gt_ref_texture_generate_mipmaps(expect, textures[k]);
    }
    gt_ref_sampler sampler = gt_ref_sampler_defaults();
    sampler.wrap_s = sampler.wrap_t = sampler.wrap_r = GL_CLAMP_TO_EDGE;
    sampler.mag_filter = MAG_FILTER(opt[FILTER].gl), sampler.min_filter = opt[FILTER].gl;
    const gt_ref_texenv env = gt_ref_texenv_defaults(); /* GL_MODULATE */
    gt_ref_scene *scene = gt_ref_scene_begin(expect, clear_color, projection, room);
    gt_ref_scene_unit(scene, 0, textures[LIGHT], &sampler, &env);
    for (int w = 0; w < 5; ++w)
        gt_ref_scene_quad(scene, &room_vertices[4 * w]);
    gt_ref_scene_modelview(scene, ball_modelview);
    gt_ref_scene_unit(scene, 0, textures[WOOD], &sampler, &env);
    for (int t = 0; t < ball_count; ++t)
        gt_ref_scene_triangle(scene, &ball_vertices[3 * t]);
    gt_ref_scene_end(scene);
}

GT_DEMO(.name = "texture3d", .title = "3D textures: carved from a block, light stored in a room",
        GT_OPTIONS(options), .width = 256, .height = 192, .gl_version = "1.2",
        .gl_extensions = "GL_ARB_framebuffer_object", .init = init, .draw = draw,
        .reference = reference)
