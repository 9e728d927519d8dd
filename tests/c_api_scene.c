/* The C API as a demo uses it, compiled as C11: an orthographic quad through a scene. */
#include "gt_ref.h"

#include <GL/gl.h>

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
    double projection[16], modelview[16];
    gt_ref_matrix_identity(projection);
    gt_ref_matrix_ortho(projection, -1, 1, -1, 1, -1, 1);
    gt_ref_matrix_identity(modelview);
    const float clear[4] = {0, 0, 0, 1};
    gt_ref_scene *scene = gt_ref_scene_begin(expect, clear, projection, modelview);
    gt_ref_scene_unit(scene, 0, tex, &sampler, &env);
    const double xy[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    gt_ref_vertex v[4];
    for (int k = 0; k < 4; ++k) {
        gt_ref_vertex vertex = {{xy[k][0], xy[k][1], 0, 1},
                                {1, 1, 1, 1},
                                {{xy[k][0] * 2 + 0.5, xy[k][1] * 2 + 0.5, 0, 1}}};
        v[k] = vertex;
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
    double projection[16], modelview[16];
    gt_ref_matrix_identity(projection);
    gt_ref_matrix_ortho(projection, -1, 1, -1, 1, -1, 1);
    gt_ref_matrix_identity(modelview);
    const float clear[4] = {0, 0, 0, 1};
    gt_ref_scene *scene = gt_ref_scene_begin(expect, clear, projection, modelview);
    gt_ref_scene_unit(scene, 0, tex, &sampler, &env);
    const double xy[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    gt_ref_vertex v[4];
    for (int k = 0; k < 4; ++k) {
        const double s = (xy[k][0] + 1) / 2, t = (xy[k][1] + 1) / 2;
        gt_ref_vertex vertex = {
            {xy[k][0], xy[k][1], 0, 1}, {1, 1, 1, 1}, {{s, t, 1.5 * s - 0.25, 1}}};
        v[k] = vertex;
    }
    gt_ref_scene_quad(scene, v);
    gt_ref_scene_end(scene);
    gt_ref_texture_free(tex);
}
