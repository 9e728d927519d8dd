/* Vertices drawn in GL exactly as the reference is given them (gt_ref_vertex, gt_ref.h), so
 * draw() and reference() share one list and cannot drift apart. For the geometry a slide draws
 * without being about it (a billboard's quad, a room's walls, a boid): the slide's own state
 * calls stay in the demo. */
#ifndef GT_DRAW_H
#define GT_DRAW_H

#include "gt_ref.h"

#ifdef __cplusplus
extern "C" {
#endif

/* glBegin(mode); per vertex glColor4dv(color), glTexCoord4dv(texcoord[0]) (unit 0, q included)
 * and glVertex4dv(position); glEnd(). The latitudes are the reference's only. */
void gt_draw_vertices(int mode, const gt_ref_vertex *v, int count);

#ifdef __cplusplus
}
#endif
#endif
