/* Slides "Sphere map": the texture is an orthographic view of a reflective unit sphere; GL
 * computes the reflection vector R per vertex and (GL_SPHERE_MAP, GL 2.1 section 2.12.4)
 *   L = sqrt(Rx^2 + Ry^2 + (Rz + 1)^2),  s = 0.5 (Rx / L + 1),  t = 0.5 (Ry / L + 1)
 * (GL writes m = 2L: s = Rx / m + 1/2). The sphere map is made here, not photographed: ray
 * traced from a procedural sky (M map=traced) or resampled from a cube map of the same sky
 * (map=from_cube). W view: tilted, or singular: the torus moved so that a vertex on the view
 * axis has its normal across it, R = (0, 0, -1), L = 0: GL's s, t are 0 / 0 there (unspecified;
 * the reference accepts any colour on the triangles around that vertex rather than compute a
 * NaN). Mouse drag / wheel: turn.
 * --set map=traced|from_cube  --set view=tilted|singular
 * Try:  ./gltexlab show sphere_map --set view=singular */
#include "gt_demo.h"
#include "gt_env_gl.h"

#include <GL/gl.h>

enum { MAP, VIEW };
static const gt_choice maps[] = {{"traced", 0}, {"from_cube", 1}};
static const gt_choice views[] = {{"tilted", 0}, {"singular", 1}};
static const gt_option options[] = {{"map", 'm', "sphere map image", GT_TOKENS(maps)},
                                    {"view", 'w', "modelview", GT_TOKENS(views)}};

#define MAP_SIZE 128
#define FACE 64
static unsigned char sphere_maps[2][MAP_SIZE * MAP_SIZE * 3], faces[6][FACE * FACE * 3];
static const float clear_color[4] = {0.1f, 0.1f, 0.15f, 1.0f}, tint[4] = {1.0f, 0.95f, 0.9f, 1};
static const double ring = 1.0, tube = 0.5;
static gt_env_mesh torus;
static GLuint tex[2];

static void matrices(int view, double projection[16], double modelview[16]) {
    const gt_view orbit = gt_current_view();
    /* singular: the inner equator's vertex (ring - tube, 0, 0), normal (-1, 0, 0), onto the
     * view axis (exactly: 0.5 is a binary fraction). */
    gt_env_camera(projection, modelview, view ? -(ring - tube) : 0, 5);
    gt_ref_matrix_rotate(modelview, orbit.pitch + (view ? 0 : -60), 1, 0, 0);
    gt_ref_matrix_rotate(modelview, orbit.yaw + (view ? 0 : 25), 0, 0, 1);
}

static void init(void) {
    const unsigned char *f[6];
    for (int k = 0; k < 6; ++k) {
        gt_env_cube_face(k, FACE, faces[k]);
        f[k] = faces[k];
    }
    gt_env_sphere_map_traced(MAP_SIZE, sphere_maps[0]);
    gt_env_sphere_map_from_cube(MAP_SIZE, f, FACE, sphere_maps[1]);
    torus = gt_env_torus(ring, tube, 48, 24);
    glGenTextures(2, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int k = 0; k < 2; ++k) {
        glBindTexture(GL_TEXTURE_2D, tex[k]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, MAP_SIZE, MAP_SIZE, 0, GL_RGB, GL_UNSIGNED_BYTE,
                     sphere_maps[k]);
    }
}

static void draw(const gt_value *opt, int width, int height) {
    (void)width, (void)height;
    double projection[16], modelview[16];
    matrices(opt[VIEW].gl, projection, modelview);
    glClearColor(clear_color[0], clear_color[1], clear_color[2], clear_color[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(projection);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(modelview);
    glBindTexture(GL_TEXTURE_2D, tex[opt[MAP].gl]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR); /* one level */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEnable(GL_TEXTURE_GEN_S), glEnable(GL_TEXTURE_GEN_T);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
    glColor4fv(tint);
    gt_env_draw_front(&torus, modelview, NULL, 0); /* glNormal3dv, glVertex3dv: no glTexCoord */
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_TEXTURE_GEN_S), glDisable(GL_TEXTURE_GEN_T);
}

/* (s, t) per vertex by the slide's formula with its float latitude (common/ref/texgen.hpp):
 * infinite at R = (0, 0, -1), where the scene accepts any colour. */
static void reference(const gt_value *opt, gt_expect *expect) {
    static gt_ref_texture *textures[2];
    for (int k = 0; k < 2 && !textures[k]; ++k)
        textures[k] =
            gt_ref_texture_image(GL_TEXTURE_2D, GL_RGB, MAP_SIZE, MAP_SIZE, 1, sphere_maps[k]);
    gt_ref_sampler sampler = gt_ref_sampler_defaults();
    sampler.min_filter = sampler.mag_filter = GL_LINEAR;
    const gt_ref_texenv env = gt_ref_texenv_defaults(); /* GL_MODULATE */
    gt_ref_texgen gen = gt_ref_texgen_defaults();
    for (int c = 0; c < 2; ++c)
        gen.enabled[c] = 1, gen.mode[c] = GL_SPHERE_MAP;
    double projection[16], modelview[16];
    matrices(opt[VIEW].gl, projection, modelview);
    gt_ref_scene *scene = gt_ref_scene_begin(expect, clear_color, projection, modelview);
    gt_ref_scene_unit(scene, 0, textures[opt[MAP].gl], &sampler, &env);
    gt_env_ref_front(scene, expect, &torus, modelview, NULL, tint, NULL, &gen);
    gt_ref_scene_end(scene);
}

GT_DEMO(.name = "sphere_map", .title = "Sphere map: s, t from the reflection vector",
        GT_OPTIONS(options), .width = 256, .height = 256, .orbit = 1, .gl_version = "1.1",
        .init = init, .draw = draw, .reference = reference)
