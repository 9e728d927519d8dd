/* Billboard orientation: the corners of a w x h quad centred at c that faces the viewer in
 * one of the slide's three ways. right and up span the quad:
 *   view-plane aligned:  right, up = the camera's right and up vectors (the quad is parallel
 *                        to the image plane: every billboard has the same orientation);
 *   viewpoint oriented:  n = (eye - c) / |eye - c|, right = up_w x n / |up_w x n|,
 *                        up = n x right (each quad faces the eye itself);
 *   axial:               up = up_w, n = eye - c with its up_w part removed, normalised,
 *                        right = up_w x n (turns about the fixed axis only: impostors).
 * Corners counter-clockwise from bottom-left: c - r w/2 - u h/2, c + r w/2 - u h/2, ... A
 * direction that vanishes (the eye on the axis) falls back to the camera's vectors. */
#ifndef GT_SIM_BILLBOARD_H
#define GT_SIM_BILLBOARD_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

enum { GT_BILLBOARD_VIEW_PLANE, GT_BILLBOARD_VIEWPOINT, GT_BILLBOARD_AXIAL };

typedef struct gt_camera {
    double eye[3], right[3], up[3]; /* world space; right and up orthonormal */
} gt_camera;

/* The camera of gluLookAt(eye, target, up_w), and its modelview matrix (column-major). */
gt_camera gt_camera_look_at(const double eye[3], const double target[3], const double up_w[3],
                            double modelview[16]);

void gt_billboard_axes(int orientation, const gt_camera *camera, const double c[3],
                       const double up_w[3], double right[3], double up[3]);
void gt_billboard_corners(int orientation, const gt_camera *camera, const double c[3],
                          const double up_w[3], double w, double h, double corners[4][3]);

/* The order to draw count points back to front, as blending with depth writes off needs:
 * farthest from eye first (squared distances, summed x, y, z), equal distances in index order,
 * so one order on every machine. Point i is three doubles at (char *)first + i * stride (a
 * field of an array of structs). */
void gt_back_to_front(const double eye[3], const void *first, size_t stride, int count, int *order);

/* A point sprite as GL 2.1 section 3.3.1 makes it: the square of side `size` pixels around
 * the window position of p (object coordinates) in a width x height viewport, as normalized
 * device coordinates: corners counter-clockwise from bottom-left, z the point's, w = 1. */
void gt_point_sprite_square(const double projection[16], const double modelview[16],
                            const double p[3], double size, int width, int height,
                            double ndc[4][4]);

#ifdef __cplusplus
}
#endif
#endif
