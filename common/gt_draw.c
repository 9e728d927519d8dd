/* gt_draw.h: gt_ref_vertex lists in GL. */
#include "gt_draw.h"

#include "test_card.h"

#include <GL/gl.h>

void gt_draw_vertices(int mode, const gt_ref_vertex *v, int count) {
    glBegin((GLenum)mode);
    for (int k = 0; k < count; ++k) {
        glColor4dv(v[k].color);
        glTexCoord4dv(v[k].texcoord[0]);
        glVertex4dv(v[k].position);
    }
    glEnd();
}

void gt_draw_mesh(const gt_env_mesh *mesh) {
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 3 * mesh->triangle_count; ++k) {
        const gt_env_vertex *v = &mesh->vertices[k];
        glTexCoord2f((float)v->texcoord[0], (float)v->texcoord[1]);
        glNormal3dv(v->normal);
        glVertex3dv(v->position);
    }
    glEnd();
}

void gt_draw_test_card(long tick) {
    gt_card_rect r[GT_CARD_RECTS];
    const int n = gt_test_card(tick, r);
    gt_draw_window_coordinates(GT_CARD_SIZE, GT_CARD_SIZE);
    glDisable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    for (int i = 0; i < n; ++i) {
        glColor4ubv(r[i].rgba);
        glVertex2i(r[i].x0, r[i].y0), glVertex2i(r[i].x1, r[i].y0);
        glVertex2i(r[i].x1, r[i].y1), glVertex2i(r[i].x0, r[i].y1);
    }
    glEnd();
    glColor4ub(255, 255, 255, 255);
}
