/* gt_draw.h: gt_ref_vertex lists in GL. */
#include "gt_draw.h"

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
