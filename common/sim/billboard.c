#include "billboard.h"

#include <math.h>
#include <stdlib.h>

static void cross(const double a[3], const double b[3], double out[3]) {
    const double r[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                         a[0] * b[1] - a[1] * b[0]};
    out[0] = r[0], out[1] = r[1], out[2] = r[2];
}
static double dot(const double a[3], const double b[3]) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
/* v / |v|, or 0 (and v untouched) where |v| is too small to give a direction. */
static int normalise(double v[3]) {
    const double n = sqrt(dot(v, v));
    if (!(n > 1e-12)) return 0;
    v[0] /= n, v[1] /= n, v[2] /= n;
    return 1;
}

gt_camera gt_camera_look_at(const double eye[3], const double target[3], const double up_w[3],
                            double m[16]) {
    gt_camera cam;
    double f[3] = {target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]};
    normalise(f);
    cross(f, up_w, cam.right);
    normalise(cam.right);
    cross(cam.right, f, cam.up);
    for (int k = 0; k < 3; ++k)
        cam.eye[k] = eye[k];
    /* gluLookAt: rows right, up, -f, then the translation by -eye. */
    for (int k = 0; k < 3; ++k) {
        m[4 * k + 0] = cam.right[k];
        m[4 * k + 1] = cam.up[k];
        m[4 * k + 2] = -f[k];
        m[4 * k + 3] = 0;
    }
    m[12] = -dot(cam.right, eye), m[13] = -dot(cam.up, eye), m[14] = dot(f, eye), m[15] = 1;
    return cam;
}

void gt_billboard_axes(int orientation, const gt_camera *cam, const double c[3],
                       const double up_w[3], double right[3], double up[3]) {
    for (int k = 0; k < 3; ++k)
        right[k] = cam->right[k], up[k] = cam->up[k];
    double n[3] = {cam->eye[0] - c[0], cam->eye[1] - c[1], cam->eye[2] - c[2]};
    if (orientation == GT_BILLBOARD_VIEWPOINT) {
        double r[3];
        if (!normalise(n)) return;
        cross(up_w, n, r);
        if (!normalise(r)) return;
        for (int k = 0; k < 3; ++k)
            right[k] = r[k];
        cross(n, right, up);
    } else if (orientation == GT_BILLBOARD_AXIAL) {
        double a[3] = {up_w[0], up_w[1], up_w[2]};
        if (!normalise(a)) return;
        const double along = dot(n, a);
        for (int k = 0; k < 3; ++k)
            n[k] -= along * a[k];
        if (!normalise(n)) return;
        cross(a, n, right);
        for (int k = 0; k < 3; ++k)
            up[k] = a[k];
    }
}

void gt_billboard_corners(int orientation, const gt_camera *cam, const double c[3],
                          const double up_w[3], double w, double h, double corners[4][3]) {
    double r[3], u[3];
    gt_billboard_axes(orientation, cam, c, up_w, r, u);
    static const double sx[4] = {-0.5, 0.5, 0.5, -0.5}, sy[4] = {-0.5, -0.5, 0.5, 0.5};
    for (int i = 0; i < 4; ++i)
        for (int k = 0; k < 3; ++k)
            corners[i][k] = c[k] + sx[i] * w * r[k] + sy[i] * h * u[k];
}

void gt_back_to_front(const double eye[3], const void *first, size_t stride, int count,
                      int *order) {
    double *d = malloc(sizeof(double) * (size_t)(count > 0 ? count : 1));
    for (int i = 0; i < count; ++i) {
        const double *p = (const double *)((const char *)first + (size_t)i * stride);
        d[i] = 0;
        for (int k = 0; k < 3; ++k)
            d[i] += (p[k] - eye[k]) * (p[k] - eye[k]);
    }
    for (int i = 0; i < count; ++i) { /* insertion sort: stable, so ties stay in index order */
        int j = i;
        for (; j > 0 && d[order[j - 1]] < d[i]; --j)
            order[j] = order[j - 1];
        order[j] = i;
    }
    free(d);
}

void gt_point_sprite_square(const double projection[16], const double modelview[16],
                            const double p[3], double size, int width, int height,
                            double ndc[4][4]) {
    static const double corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    double clip[4] = {0, 0, 0, 0};
    const double x[4] = {p[0], p[1], p[2], 1};
    for (int r = 0; r < 4; ++r)
        for (int k = 0; k < 4; ++k) {
            double e = 0;
            for (int j = 0; j < 4; ++j)
                e += modelview[4 * j + k] * x[j];
            clip[r] += projection[4 * k + r] * e;
        }
    for (int k = 0; k < 4; ++k) {
        ndc[k][0] = clip[0] / clip[3] + corner[k][0] * size / width;
        ndc[k][1] = clip[1] / clip[3] + corner[k][1] * size / height;
        ndc[k][2] = clip[2] / clip[3], ndc[k][3] = 1;
    }
}
