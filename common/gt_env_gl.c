/* gt_env_gl.h: the environment demos' meshes, room and halves in GL and in the reference. */
#include "gt_env_gl.h"

#include "gt_demo.h"
#include "gt_draw.h"

#include <GL/gl.h>
#include <stdlib.h>

void gt_env_camera(double projection[16], double modelview[16], double x, double distance) {
    gt_ref_matrix_identity(projection);
    gt_ref_matrix_frustum(projection, -0.5, 0.5, -0.5, 0.5, 1.5, 10);
    gt_ref_matrix_identity(modelview);
    gt_ref_matrix_translate(modelview, x, 0, -distance / gt_current_view().zoom);
}

void gt_env_half(int right, double m[16]) {
    gt_ref_matrix_identity(m);
    gt_ref_matrix_translate(m, right ? 0.5 : -0.5, 0, 0);
    gt_ref_matrix_scale(m, 0.5, 1, 1);
}

void gt_env_alpha_to_one(void) {
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

/* The front triangles' indices (malloc'd, *count of them), or NULL if out of memory. */
static int *front_triangles(const gt_env_mesh *mesh, const double modelview[16], int *count) {
    int *order =
        malloc(sizeof(int) * (size_t)(mesh->triangle_count > 0 ? mesh->triangle_count : 1));
    *count = order ? gt_env_front_triangles(mesh, modelview, order) : 0;
    return order;
}

void gt_env_draw_front(const gt_env_mesh *mesh, const double modelview[16], gt_env_color_fn color,
                       int texcoords) {
    int n;
    int *order = front_triangles(mesh, modelview, &n);
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 3 * n; ++k) {
        const gt_env_vertex *v = &mesh->vertices[3 * order[k / 3] + k % 3];
        double rgba[4];
        if (color) {
            color(v, rgba);
            glColor4dv(rgba);
        }
        glNormal3dv(v->normal);
        if (texcoords) glTexCoord2dv(v->texcoord);
        glVertex3dv(v->position);
    }
    glEnd();
    free(order);
}

void gt_env_ref_front(gt_ref_scene *scene, gt_expect *expect, const gt_env_mesh *mesh,
                      const double modelview[16], gt_env_color_fn color, const float current[4],
                      const gt_ref_lighting *lighting, const gt_ref_texgen *texgen) {
    const float white[4] = {1, 1, 1, 1}, *rgba = current ? current : white;
    int n;
    int *order = front_triangles(mesh, modelview, &n);
    for (int t = 0; t < n; ++t) {
        gt_ref_vertex v[3];
        for (int k = 0; k < 3; ++k) {
            const gt_env_vertex *m = &mesh->vertices[3 * order[t] + k];
            double material[4] = {rgba[0], rgba[1], rgba[2], rgba[3]};
            if (color) color(m, material);
            v[k] = gt_ref_vertex_at(m->position[0], m->position[1], m->position[2], 1);
            for (int c = 0; c < 4; ++c)
                v[k].color[c] = material[c];
            if (lighting)
                gt_ref_vertex_light(expect, lighting, modelview, m->normal, material, &v[k]);
            if (texgen)
                gt_ref_vertex_texgen(expect, texgen, modelview, NULL, m->normal, 0, 0, &v[k]);
            else
                v[k].texcoord[0][0] = m->texcoord[0], v[k].texcoord[0][1] = m->texcoord[1];
        }
        gt_ref_scene_triangle(scene, v);
    }
    free(order);
}

void gt_env_draw_room_face(int face) {
    unsigned char wall[3];
    const gt_env_rect *r;
    const int n = gt_env_room(face, wall, &r);
    gt_draw_window_coordinates(GT_ENV_ROOM, GT_ENV_ROOM);
    glClearColor(wall[0] / 255.0f, wall[1] / 255.0f, wall[2] / 255.0f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    for (int k = 0; k < n; ++k) {
        glColor3ubv(r[k].rgb);
        glRecti(r[k].x0, r[k].y0, r[k].x1, r[k].y1);
    }
}
