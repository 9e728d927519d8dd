// The slide's three billboard orientations (common/sim/billboard.h), checked by what each
// must satisfy rather than by its own formula: view-plane aligned quads are parallel to the
// image plane, viewpoint oriented ones face the eye, axial ones stand on the world's up axis
// and face the eye's projection onto the ground plane.
#include "billboard.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {
const double up_w[3] = {0, 1, 0};
double dot(const double *a, const double *b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
void normal(const double r[3], const double u[3], double n[3]) { // r x u
    n[0] = r[1] * u[2] - r[2] * u[1], n[1] = r[2] * u[0] - r[0] * u[2],
    n[2] = r[0] * u[1] - r[1] * u[0];
}
gt_camera cam() {
    const double eye[3] = {1.5, 3.2, 7.5}, target[3] = {0, 1, 0};
    double m[16];
    return gt_camera_look_at(eye, target, up_w, m);
}
const double centres[3][3] = {{-3.2, 1.1, 0.6}, {0, 1.1, 0.6}, {3.7, 1.8, -1.6}};
} // namespace

TEST(Billboard, ViewPlaneAlignedIsParallelToTheImagePlane) {
    const gt_camera c = cam();
    for (const auto &p : centres) {
        double r[3], u[3], n[3], f[3];
        gt_billboard_axes(GT_BILLBOARD_VIEW_PLANE, &c, p, up_w, r, u);
        normal(r, u, n);
        normal(c.right, c.up, f); // the camera's backward axis
        EXPECT_NEAR(dot(n, f), 1.0, 1e-12);
    }
}

TEST(Billboard, ViewpointOrientedFacesTheEye) {
    const gt_camera c = cam();
    for (const auto &p : centres) {
        double r[3], u[3], n[3];
        gt_billboard_axes(GT_BILLBOARD_VIEWPOINT, &c, p, up_w, r, u);
        normal(r, u, n);
        double to_eye[3] = {c.eye[0] - p[0], c.eye[1] - p[1], c.eye[2] - p[2]};
        const double len = std::sqrt(dot(to_eye, to_eye));
        EXPECT_NEAR(dot(n, to_eye) / len, 1.0, 1e-12);
        EXPECT_NEAR(dot(r, up_w), 0.0, 1e-12); // no roll: right stays horizontal
    }
}

TEST(Billboard, AxialTurnsAboutTheUpAxisOnly) {
    const gt_camera c = cam();
    for (const auto &p : centres) {
        double r[3], u[3], n[3];
        gt_billboard_axes(GT_BILLBOARD_AXIAL, &c, p, up_w, r, u);
        normal(r, u, n);
        EXPECT_NEAR(dot(u, up_w), 1.0, 1e-12);
        EXPECT_NEAR(n[1], 0.0, 1e-12);
        double ground[3] = {c.eye[0] - p[0], 0, c.eye[2] - p[2]};
        EXPECT_NEAR(dot(n, ground) / std::sqrt(dot(ground, ground)), 1.0, 1e-12);
    }
}

TEST(Billboard, EyeOnTheAxisFallsBackToTheCamera) {
    const gt_camera c = cam();
    double r[3], u[3];
    gt_billboard_axes(GT_BILLBOARD_AXIAL, &c, c.eye, up_w, r, u);
    for (int k = 0; k < 3; ++k)
        EXPECT_TRUE(std::isfinite(r[k]) && std::isfinite(u[k]));
}

TEST(Billboard, CornersSpanWidthAndHeight) {
    const gt_camera c = cam();
    double q[4][3];
    gt_billboard_corners(GT_BILLBOARD_VIEWPOINT, &c, centres[0], up_w, 2.0, 3.0, q);
    double w[3], h[3];
    for (int k = 0; k < 3; ++k)
        w[k] = q[1][k] - q[0][k], h[k] = q[3][k] - q[0][k];
    EXPECT_NEAR(std::sqrt(dot(w, w)), 2.0, 1e-12);
    EXPECT_NEAR(std::sqrt(dot(h, h)), 3.0, 1e-12);
    EXPECT_NEAR(dot(w, h), 0.0, 1e-12);
}
