/* Slide "Miscellaneous: how to apply texturing": modulate (multiply texture with lighting),
 * replace, add... (GL 2.1 table 3.22; Cf the lit fragment colour, Cs/As the texel, Cc the
 * GL_TEXTURE_ENV_COLOR):
 *   MODULATE  Cf Cs          REPLACE  Cs          DECAL (RGBA)  Cf (1 - As) + Cs As
 *   BLEND     Cf (1 - Cs) + Cc Cs                  ADD           Cf + Cs
 * Two lit, coloured spheres (per-vertex lighting, GL_COLOR_MATERIAL) wear the same tiles: an
 * RGB texture on the left, an RGBA one whose alpha fades out and back along s on the right
 * (on RGB, DECAL is REPLACE: the table gives both Cs). Keys: M texture environment mode.
 * --set mode=modulate|replace|decal|blend|add
 * Try:  ./gltexlab show texenv_modes --set mode=decal */
#include "gt_demo.h"
#include "gt_env_gl.h"

#include <GL/gl.h>
#include <string.h>

enum { MODE };
static const gt_choice modes[] = {{"modulate", GL_MODULATE},
                                  {"replace", GL_REPLACE},
                                  {"decal", GL_DECAL},
                                  {"blend", GL_BLEND},
                                  {"add", GL_ADD}};
static const gt_option options[] = {{"mode", 'm', "GL_TEXTURE_ENV_MODE", GT_TOKENS(modes)}};

#define TEX 64
static unsigned char rgb[TEX * TEX * 3], rgba[TEX * TEX * 4];
static const float clear_color[4] = {0.1f, 0.1f, 0.15f, 1.0f};
static const float env_color[4] = {0.1f, 0.3f, 0.9f, 1.0f}; /* Cc for GL_BLEND */
static const double light_dir[4] = {-1.0, 1.0, 1.5, 0.0};   /* directional, eye space */
static const float specular[4] = {0.5f, 0.5f, 0.5f, 1.0f}, shininess = 24.0f;
static gt_env_mesh sphere;
static GLuint tex_ids[2];

/* Sphere 0 (RGB) on the left, sphere 1 (RGBA) on the right. */
static void matrices(int k, double projection[16], double modelview[16]) {
    gt_ref_matrix_identity(projection);
    gt_ref_matrix_frustum(projection, -1, 1, -0.5, 0.5, 1.5, 10);
    gt_ref_matrix_identity(modelview);
    gt_ref_matrix_translate(modelview, k ? 1.1 : -1.1, 0, -4);
    gt_ref_matrix_rotate(modelview, -70, 1, 0, 0); /* the pole tilted towards the viewer */
    gt_ref_matrix_rotate(modelview, 20, 0, 0, 1);
}

/* The material colour of a vertex (glColor with GL_COLOR_MATERIAL): warm at one pole, cool at
 * the other. */
static void vertex_color(const gt_env_vertex *v, double c[4]) {
    const double z = v->position[2];
    c[0] = 0.45 + 0.3 * z, c[1] = 0.35, c[2] = 0.45 - 0.3 * z, c[3] = 0.8;
}

static void init(void) {
    gt_env_tiles(rgb, TEX, 3);
    gt_env_tiles(rgba, TEX, 4);
    sphere = gt_env_sphere(16, 32);
    glGenTextures(2, tex_ids);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBindTexture(GL_TEXTURE_2D, tex_ids[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, TEX, TEX, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glBindTexture(GL_TEXTURE_2D, tex_ids[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, TEX, TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
}

static void draw(const gt_value *opt, int width, int height) {
    (void)width, (void)height;
    double projection[16], modelview[16];
    const float light[4] = {(float)light_dir[0], (float)light_dir[1], (float)light_dir[2], 0};
    matrices(0, projection, modelview);
    glClearColor(clear_color[0], clear_color[1], clear_color[2], clear_color[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(projection);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light); /* stored in eye space: the identity here */
    glEnable(GL_LIGHTING), glEnable(GL_LIGHT0);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, shininess);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, opt[MODE].gl);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
    glEnable(GL_TEXTURE_2D);
    for (int s = 0; s < 2; ++s) {
        glBindTexture(GL_TEXTURE_2D, tex_ids[s]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        matrices(s, projection, modelview);
        glLoadMatrixd(modelview);
        gt_env_draw_front(&sphere, modelview, vertex_color, 1); /* with glColor, glTexCoord */
    }
    glDisable(GL_TEXTURE_2D), glDisable(GL_COLOR_MATERIAL), glDisable(GL_LIGHTING);
    gt_env_alpha_to_one(); /* for the PNG files; the colours stay */
}

/* The lighting equation per vertex (common/ref/lighting.hpp), interpolated, then the
 * environment; each triangle carries its vertices' float latitude. */
static void reference(const gt_value *opt, gt_expect *expect) {
    static gt_ref_texture *textures[2];
    if (!textures[0]) {
        textures[0] = gt_ref_texture_image(GL_TEXTURE_2D, GL_RGB, TEX, TEX, 1, rgb);
        textures[1] = gt_ref_texture_image(GL_TEXTURE_2D, GL_RGBA, TEX, TEX, 1, rgba);
    }
    gt_ref_sampler sampler = gt_ref_sampler_defaults();
    sampler.min_filter = sampler.mag_filter = GL_LINEAR;
    gt_ref_texenv env = gt_ref_texenv_defaults();
    env.mode = opt[MODE].gl;
    memcpy(env.color, env_color, sizeof env_color);
    gt_ref_lighting lighting = gt_ref_lighting_defaults();
    double identity[16], projection[16], modelview[16];
    gt_ref_matrix_identity(identity);
    gt_ref_light_position(&lighting.lights[0], light_dir, identity);
    memcpy(lighting.specular, specular, sizeof specular);
    lighting.shininess = shininess;
    lighting.color_material = GL_AMBIENT_AND_DIFFUSE;
    matrices(0, projection, modelview);
    gt_ref_scene *scene = gt_ref_scene_begin(expect, clear_color, projection, modelview);
    gt_ref_scene_color_mask(scene, 1, 1, 1, 0);
    for (int s = 0; s < 2; ++s) {
        matrices(s, projection, modelview);
        gt_ref_scene_modelview(scene, modelview);
        gt_ref_scene_unit(scene, 0, textures[s], &sampler, &env);
        gt_env_ref_front(scene, expect, &sphere, modelview, vertex_color, NULL, &lighting, NULL);
    }
    gt_ref_scene_end(scene);
}

GT_DEMO(.name = "texenv_modes",
        .title = "How to apply texturing: modulate, replace, decal, blend, add",
        GT_OPTIONS(options), .width = 384, .height = 192, .gl_version = "1.3", .init = init,
        .draw = draw, .reference = reference)
