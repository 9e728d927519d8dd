/* Slide "Automatic Texture Generation": instead of glTexCoord, glTexGeni(GL_S / GL_T / GL_R,
 * GL_TEXTURE_GEN_MODE, mode) per vertex (GL 2.1 section 2.12.4):
 *   OBJECT_LINEAR  s = p . (xo, yo, zo, wo)       EYE_LINEAR  s = p' . (xe, ye, ze, we),
 *                                                 p' = p M^-1 with M the modelview AT glTexGen
 *   SPHERE_MAP     s = rx / m + 1/2, m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2),  r = u - 2 n (n . u)
 *   REFLECTION_MAP (s, t, r) = r               NORMAL_MAP  (s, t, r) = n (eye space)
 * A lit sphere, MODULATE. The eye planes are given with the identity modelview, so they stay
 * put in eye space: drag the sphere (mouse) and the EYE_LINEAR plaid swims while the
 * OBJECT_LINEAR one turns with it (the classic pitfall). Sphere map and cube map from
 * textures/env_patterns. Keys: G texgen mode, mouse drag / wheel turn and zoom.
 * --set mode=object_linear|eye_linear|sphere_map|reflection_map|normal_map
 * Try:  ./gltexlab show texgen --set mode=eye_linear */
#include "gt_demo.h"
#include "gt_env_gl.h"

#include <GL/gl.h>
#include <string.h>

enum { MODE };
static const gt_choice modes[] = {{"object_linear", GL_OBJECT_LINEAR},
                                  {"eye_linear", GL_EYE_LINEAR},
                                  {"sphere_map", GL_SPHERE_MAP},
                                  {"reflection_map", GL_REFLECTION_MAP},
                                  {"normal_map", GL_NORMAL_MAP}};
static const gt_option options[] = {{"mode", 'g', "GL_TEXTURE_GEN_MODE", GT_TOKENS(modes)}};

#define PLAID 32
#define MAP 128 /* the sphere map, texels across */
#define FACE 64
static unsigned char plaid[PLAID * PLAID * 3], sphere_map[MAP * MAP * 3], faces[6][FACE * FACE * 3];
static const double planes[2][4] = {{0.75, 0, 0, 0.5}, {0, 0.75, 0, 0.5}}; /* s, t */
static const float clear_color[4] = {0.1f, 0.1f, 0.15f, 1.0f};
static const double light_dir[4] = {-1.0, 1.0, 1.5, 0.0};
static gt_env_mesh sphere;
static GLuint tex_ids[3]; /* plaid, sphere map, cube map */

static int is_cube(int mode) {
    return mode == GL_REFLECTION_MAP || mode == GL_NORMAL_MAP;
}
static int texture_index(int mode) {
    return mode == GL_SPHERE_MAP ? 1 : is_cube(mode) ? 2 : 0;
}

static void matrices(double projection[16], double modelview[16]) {
    const gt_view view = gt_current_view();
    gt_env_camera(projection, modelview, 0, 4);
    gt_ref_matrix_rotate(modelview, view.pitch, 1, 0, 0);
    gt_ref_matrix_rotate(modelview, view.yaw + 25, 0, 1, 0); /* a fixed angle headless */
    gt_ref_matrix_rotate(modelview, -60, 1, 0, 0);
}

static void init(void) {
    gt_env_plaid(plaid, PLAID);
    gt_env_sphere_map_traced(MAP, sphere_map);
    for (int f = 0; f < 6; ++f)
        gt_env_cube_face(f, FACE, faces[f]);
    sphere = gt_env_sphere(16, 32);
    glGenTextures(3, tex_ids);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBindTexture(GL_TEXTURE_2D, tex_ids[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, PLAID, PLAID, 0, GL_RGB, GL_UNSIGNED_BYTE, plaid);
    glBindTexture(GL_TEXTURE_2D, tex_ids[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, MAP, MAP, 0, GL_RGB, GL_UNSIGNED_BYTE, sphere_map);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex_ids[2]);
    for (int f = 0; f < 6; ++f)
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGB8, FACE, FACE, 0, GL_RGB,
                     GL_UNSIGNED_BYTE, faces[f]);
}

static void draw(const gt_value *opt, int width, int height) {
    (void)width, (void)height;
    const int mode = opt[MODE].gl, target = is_cube(mode) ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D;
    const float light[4] = {(float)light_dir[0], (float)light_dir[1], (float)light_dir[2], 0};
    double projection[16], modelview[16];
    matrices(projection, modelview);
    glClearColor(clear_color[0], clear_color[1], clear_color[2], clear_color[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(projection);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity(); /* the light and the eye planes are given in eye space */
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_LIGHTING), glEnable(GL_LIGHT0);
    glTexGendv(GL_S, GL_OBJECT_PLANE, planes[0]);
    glTexGendv(GL_T, GL_OBJECT_PLANE, planes[1]);
    glTexGendv(GL_S, GL_EYE_PLANE, planes[0]);
    glTexGendv(GL_T, GL_EYE_PLANE, planes[1]);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, mode);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, mode);
    glEnable(GL_TEXTURE_GEN_S), glEnable(GL_TEXTURE_GEN_T);
    if (is_cube(mode)) {
        glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, mode);
        glEnable(GL_TEXTURE_GEN_R);
    }
    glBindTexture(target, tex_ids[texture_index(mode)]);
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(target, GL_TEXTURE_WRAP_S, is_cube(mode) ? GL_CLAMP_TO_EDGE : GL_REPEAT);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, is_cube(mode) ? GL_CLAMP_TO_EDGE : GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(target);
    glLoadMatrixd(modelview);
    gt_env_draw_front(&sphere, modelview, NULL, 0); /* glNormal3dv, glVertex3dv: no glTexCoord */
    glDisable(target);
    glDisable(GL_TEXTURE_GEN_S), glDisable(GL_TEXTURE_GEN_T), glDisable(GL_TEXTURE_GEN_R);
    glDisable(GL_LIGHTING);
}

/* Per vertex: the lit colour and the generated coordinates (common/ref lighting, texgen), each
 * with its float latitude, which the triangle takes; the rasterizer interpolates both. */
static void reference(const gt_value *opt, gt_expect *expect) {
    static gt_ref_texture *textures[3];
    if (!textures[0]) {
        const unsigned char *f[6] = {faces[0], faces[1], faces[2], faces[3], faces[4], faces[5]};
        textures[0] = gt_ref_texture_image(GL_TEXTURE_2D, GL_RGB, PLAID, PLAID, 1, plaid);
        textures[1] = gt_ref_texture_image(GL_TEXTURE_2D, GL_RGB, MAP, MAP, 1, sphere_map);
        textures[2] = gt_ref_texture_cube(GL_RGB, FACE, f);
    }
    const int mode = opt[MODE].gl;
    gt_ref_sampler sampler = gt_ref_sampler_defaults();
    sampler.min_filter = sampler.mag_filter = GL_LINEAR;
    if (is_cube(mode)) sampler.wrap_s = sampler.wrap_t = GL_CLAMP_TO_EDGE;
    const gt_ref_texenv env = gt_ref_texenv_defaults(); /* GL_MODULATE */
    double identity[16], projection[16], modelview[16];
    gt_ref_matrix_identity(identity);
    gt_ref_lighting lighting = gt_ref_lighting_defaults();
    gt_ref_light_position(&lighting.lights[0], light_dir, identity);
    gt_ref_texgen gen = gt_ref_texgen_defaults();
    for (int c = 0; c < (is_cube(mode) ? 3 : 2); ++c)
        gen.enabled[c] = 1, gen.mode[c] = mode;
    for (int c = 0; c < 2; ++c) {
        memcpy(gen.object_plane[c], planes[c], sizeof planes[c]);
        gt_ref_texgen_eye_plane(&gen, c, planes[c], identity);
    }
    matrices(projection, modelview);
    gt_ref_scene *scene = gt_ref_scene_begin(expect, clear_color, projection, modelview);
    gt_ref_scene_unit(scene, 0, textures[texture_index(mode)], &sampler, &env);
    gt_env_ref_front(scene, expect, &sphere, modelview, NULL, NULL, &lighting, &gen);
    gt_ref_scene_end(scene);
}

GT_DEMO(.name = "texgen", .title = "Automatic texture generation: glTexGen", GT_OPTIONS(options),
        .width = 256, .height = 256, .needs_depth = 0, .orbit = 1, .gl_version = "1.3",
        .init = init, .draw = draw, .reference = reference)
