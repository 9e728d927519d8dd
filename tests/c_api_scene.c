/* The C API as a demo uses it, compiled as C11: an orthographic quad through a scene. */
#include "gt_ref.h"

#include <GL/gl.h>

/* A scene over the window, glOrtho(-1, 1, -1, 1, -1, 1), cleared to black, tex on unit 0. */
static gt_ref_scene *ortho_scene(gt_expect *expect, const gt_ref_texture *tex,
                                 const gt_ref_sampler *sampler, const gt_ref_texenv *env) {
    double projection[16], modelview[16];
    gt_ref_matrix_identity(projection);
    gt_ref_matrix_ortho(projection, -1, 1, -1, 1, -1, 1);
    gt_ref_matrix_identity(modelview);
    const float clear[4] = {0, 0, 0, 1};
    gt_ref_scene *scene = gt_ref_scene_begin(expect, clear, projection, modelview);
    gt_ref_scene_unit(scene, 0, tex, sampler, env);
    return scene;
}

/* 8x8 RGB texture of distinct texels; a quad filling the window with texcoords -1.5..2.5. */
void gt_c_api_quad_scene(gt_expect *expect, int wrap, int filter) {
    static unsigned char texels[8 * 8 * 3];
    for (int k = 0; k < 8 * 8 * 3; ++k)
        texels[k] = (unsigned char)((k * 37 + 11) & 255);
    gt_ref_texture *tex = gt_ref_texture_image(GL_TEXTURE_2D, GL_RGB, 8, 8, 1, texels);
    gt_ref_sampler sampler = gt_ref_sampler_defaults();
    sampler.wrap_s = sampler.wrap_t = wrap;
    sampler.min_filter = sampler.mag_filter = filter;
    gt_ref_texenv env = gt_ref_texenv_defaults();
    env.mode = GL_REPLACE;
    gt_ref_scene *scene = ortho_scene(expect, tex, &sampler, &env);
    const double xy[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    gt_ref_vertex v[4];
    for (int k = 0; k < 4; ++k) {
        v[k] = gt_ref_vertex_at(xy[k][0], xy[k][1], 0, 1);
        v[k].texcoord[0][0] = xy[k][0] * 2 + 0.5, v[k].texcoord[0][1] = xy[k][1] * 2 + 0.5;
    }
    gt_ref_scene_quad(scene, v);
    gt_ref_scene_end(scene);
    gt_ref_texture_free(tex);
}

/* A 4x4x8 RGB 3D texture of distinct texels on a quad filling the window: s, t from 0 to 1
 * across it, r from -1/4 to 5/4 along x (an orthographic quad: all three affine). */
void gt_c_api_volume_scene(gt_expect *expect, int wrap_r, int filter) {
    static unsigned char texels[4 * 4 * 8 * 3];
    for (int k = 0; k < 4 * 4 * 8 * 3; ++k)
        texels[k] = (unsigned char)((k * 53 + 7) & 255);
    gt_ref_texture *tex = gt_ref_texture_image(GL_TEXTURE_3D, GL_RGB, 4, 4, 8, texels);
    gt_ref_sampler sampler = gt_ref_sampler_defaults();
    sampler.wrap_s = sampler.wrap_t = GL_CLAMP_TO_EDGE;
    sampler.wrap_r = wrap_r;
    sampler.min_filter = sampler.mag_filter = filter;
    gt_ref_texenv env = gt_ref_texenv_defaults();
    env.mode = GL_REPLACE;
    gt_ref_scene *scene = ortho_scene(expect, tex, &sampler, &env);
    const double xy[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    gt_ref_vertex v[4];
    for (int k = 0; k < 4; ++k) {
        const double s = (xy[k][0] + 1) / 2, t = (xy[k][1] + 1) / 2;
        v[k] = gt_ref_vertex_at(xy[k][0], xy[k][1], 0, 1);
        v[k].texcoord[0][0] = s, v[k].texcoord[0][1] = t, v[k].texcoord[0][2] = 1.5 * s - 0.25;
    }
    gt_ref_scene_quad(scene, v);
    gt_ref_scene_end(scene);
    gt_ref_texture_free(tex);
}

/* One lit-looking triangle on the 8x8 texture, its latitudes given per vertex (per_vertex 1:
 * vertex k has k + 1 times the base, as gt_ref_vertex_light would store them), at the scene
 * level (per_vertex 0: the largest of those, as a demo set it before per-vertex latitudes), or
 * not at all (per_vertex -1). */
void gt_c_api_latitude_scene(gt_expect *expect, int per_vertex) {
    static unsigned char texels[8 * 8 * 3];
    for (int k = 0; k < 8 * 8 * 3; ++k)
        texels[k] = (unsigned char)((k * 37 + 11) & 255);
    gt_ref_texture *tex = gt_ref_texture_image(GL_TEXTURE_2D, GL_RGB, 8, 8, 1, texels);
    gt_ref_sampler sampler = gt_ref_sampler_defaults();
    sampler.min_filter = sampler.mag_filter = GL_LINEAR;
    const gt_ref_texenv env = gt_ref_texenv_defaults(); /* GL_MODULATE: the colour shows */
    double identity[16];
    gt_ref_matrix_identity(identity);
    const float clear[4] = {0, 0, 0, 1};
    gt_ref_scene *scene = gt_ref_scene_begin(expect, clear, identity, identity);
    gt_ref_scene_unit(scene, 0, tex, &sampler, &env);
    const double xy[3][2] = {{-0.9, -0.8}, {0.85, -0.6}, {0.1, 0.9}};
    const double color_base = 0.004, texcoord_base = 0.01, position_base = 0.002;
    gt_ref_vertex v[3];
    for (int k = 0; k < 3; ++k) {
        v[k] = gt_ref_vertex_at(xy[k][0], xy[k][1], 0, 1);
        v[k].color[0] = 0.25 * (k + 1), v[k].color[1] = 0.5, v[k].color[2] = 1 - 0.3 * k;
        v[k].texcoord[0][0] = xy[k][0] + 0.5, v[k].texcoord[0][1] = 0.5 - xy[k][1];
        if (per_vertex == 1) {
            for (int c = 0; c < 4; ++c)
                v[k].color_error[c] = color_base * (k + 1);
            v[k].texcoord_error[0] = texcoord_base * (3 - k);
            v[k].position_error = position_base * (k == 1);
        }
    }
    if (per_vertex == 0) {
        const double color[4] = {3 * color_base, 3 * color_base, 3 * color_base, 3 * color_base};
        gt_ref_scene_color_latitude(scene, color);
        gt_ref_scene_texcoord_latitude(scene, 0, 3 * texcoord_base);
        gt_ref_scene_position_latitude(scene, position_base);
    }
    gt_ref_scene_triangle(scene, v);
    gt_ref_scene_end(scene);
    gt_ref_texture_free(tex);
}
