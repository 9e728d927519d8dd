/* Vertices drawn in GL exactly as the reference is given them (gt_ref_vertex, gt_ref.h), so
 * draw() and reference() share one list and cannot drift apart. For the geometry a slide draws
 * without being about it (a billboard's quad, a monitor's quad, a boid): the slide's own
 * state calls stay in the demo. */
#ifndef GT_DRAW_H
#define GT_DRAW_H

#include "env_patterns.h"
#include "gt_ref.h"

#ifdef __cplusplus
extern "C" {
#endif

/* glBegin(mode); per vertex glColor4dv(color), glTexCoord4dv(texcoord[0]) (unit 0, q included)
 * and glVertex4dv(position); glEnd(). The latitudes are the reference's only; the last
 * vertex's colour and texture coordinates stay current. */
void gt_draw_vertices(int mode, const gt_ref_vertex *v, int count);

/* glBegin(GL_TRIANGLES); per vertex of the mesh, in its order, glTexCoord2f(s, t) (in float),
 * glNormal3dv and glVertex3dv; glEnd(). */
void gt_draw_mesh(const gt_env_mesh *mesh);

/* glViewport(0, 0, width, height), glOrtho(0, width, 0, height, -1, 1) as the projection and
 * the identity modelview, current: a vertex at (x, y) lands on window position (x, y). The
 * tests' gt::gl_window_coordinates (gl_state.cpp, which defines this one too). */
void gt_draw_window_coordinates(int width, int height);

/* The test card of textures/test_card.h at animation tick `tick` into the bound framebuffer,
 * GT_CARD_SIZE square: glViewport(0, 0, GT_CARD_SIZE, GT_CARD_SIZE), glOrtho over its texels
 * (the modelview the identity, current), GL_TEXTURE_2D disabled, one glBegin(GL_QUADS) of a
 * glColor4ubv and four glVertex2i per rectangle, then the current colour white again: every
 * edge on whole texels, so it writes exactly gt_test_card_texels' bytes. */
void gt_draw_test_card(long tick);

#ifdef __cplusplus
}
#endif
#endif
