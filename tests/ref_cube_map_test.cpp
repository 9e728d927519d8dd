// Cube map face selection, face coordinates and their derivatives against hand-computed values
// (GL 2.1 section 3.8.6 table 3.21, GL 4.6 compatibility section 8.13 table 8.19 and section
// 8.14.1; the slide "Cube mapping").
//
// Face coordinates here are quotients of small integers whose denominators are powers of two,
// exact in double: compared with EXPECT_DOUBLE_EQ (4 ulps).
//
// Numeric tolerances (1e-12 on values of order 1 to 10, 1e-9 on 8-bit values up to 255, 1e-15
// on exact-in-binary values) only absorb double rounding: a few dozen operations of relative
// error 2^-53 (1.1e-16) each, and hand values written to 17 significant digits. The smallest
// effect the tests look for (one texel, one weight step, one level) is 1e-3 or more.
#include "ref/cube_map.hpp"
#include "ref/gl_tokens.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace gt::ref;

namespace {

constexpr int kPosX = GL_TEXTURE_CUBE_MAP_POSITIVE_X - GL_TEXTURE_CUBE_MAP_POSITIVE_X;
constexpr int kNegX = GL_TEXTURE_CUBE_MAP_NEGATIVE_X - GL_TEXTURE_CUBE_MAP_POSITIVE_X;
constexpr int kPosY = GL_TEXTURE_CUBE_MAP_POSITIVE_Y - GL_TEXTURE_CUBE_MAP_POSITIVE_X;
constexpr int kNegY = GL_TEXTURE_CUBE_MAP_NEGATIVE_Y - GL_TEXTURE_CUBE_MAP_POSITIVE_X;
constexpr int kPosZ = GL_TEXTURE_CUBE_MAP_POSITIVE_Z - GL_TEXTURE_CUBE_MAP_POSITIVE_X;
constexpr int kNegZ = GL_TEXTURE_CUBE_MAP_NEGATIVE_Z - GL_TEXTURE_CUBE_MAP_POSITIVE_X;

struct FaceCase {
    glm::dvec3 r;
    int face;
    double sc, tc, ma, s, t;
};

} // namespace

TEST(CubeMap, FaceIndicesFollowTheTokenOrder) {
    EXPECT_EQ(kPosX, 0);
    EXPECT_EQ(kNegX, 1);
    EXPECT_EQ(kPosY, 2);
    EXPECT_EQ(kNegY, 3);
    EXPECT_EQ(kPosZ, 4);
    EXPECT_EQ(kNegZ, 5);
}

// The slide: "r = (5,-1,2) gives POS_X face. Divide r by 5 gives (u,v) = (-1/5, 2/5)".
// The slide's (u, v) are the two minor components in axis order (ry, rz) divided by the major
// one, with no signs and still in [-1, 1]: (-1/5, 2/5). The table orients the face instead: for
// +X, sc = -rz and tc = -ry, so the face's [-1,1] coordinates are (sc/|ma|, tc/|ma|) =
// (-2/5, 1/5) = (-v, -u): swapped and negated. Then [-1,1] -> [0,1] by (x + 1)/2:
// s = (-0.4 + 1)/2 = 0.3, t = (0.2 + 1)/2 = 0.6.
TEST(CubeMap, SlideExamplePosXAndItsTableCoordinates) {
    const glm::dvec3 r(5, -1, 2);
    EXPECT_EQ(cube_face_candidates(r), std::vector<int>{kPosX});
    const CubeFaceCoord c = select_cube_face(r);
    EXPECT_EQ(c.face, kPosX);
    EXPECT_DOUBLE_EQ(c.sc, -2.0);
    EXPECT_DOUBLE_EQ(c.tc, 1.0);
    EXPECT_DOUBLE_EQ(c.ma, 5.0);
    EXPECT_NEAR(c.s, 0.3, 1e-15); // 0.3 and 0.6 are not dyadic: 1e-15 > 2 ulps of 0.6
    EXPECT_NEAR(c.t, 0.6, 1e-15);
    const double u = -1.0 / 5, v = 2.0 / 5; // the slide's pair
    EXPECT_NEAR(c.sc / std::fabs(c.ma), -v, 1e-15);
    EXPECT_NEAR(c.tc / std::fabs(c.ma), -u, 1e-15);
    // Another face's row for the same r gives other coordinates: -X has sc = +rz, s = 0.7; +Z
    // (|ma| = 2) has sc = rx = 5, s = (2.5 + 1)/2 = 1.75, off the face.
    EXPECT_NEAR(cube_face_coord(kNegX, r).s, 0.7, 1e-15);
    EXPECT_DOUBLE_EQ(cube_face_coord(kPosZ, r).s, 1.75);
}

TEST(CubeMap, EveryRowOfTheTable) {
    // The components 4 (major), 1 and 2, placed on each axis in turn:
    //   +X (4,1,2):  sc = -rz = -2, tc = -ry = -1 -> s = (-2/4+1)/2 = 0.25, t = (-1/4+1)/2 = 0.375
    //   -X (-4,1,2): sc = +rz = 2,  tc = -ry = -1 -> s = 0.75,  t = 0.375
    //   +Y (1,4,2):  sc = +rx = 1,  tc = +rz = 2  -> s = 0.625, t = 0.75
    //   -Y (1,-4,2): sc = +rx = 1,  tc = -rz = -2 -> s = 0.625, t = 0.25
    //   +Z (1,2,4):  sc = +rx = 1,  tc = -ry = -2 -> s = 0.625, t = 0.25
    //   -Z (1,2,-4): sc = -rx = -1, tc = -ry = -2 -> s = 0.375, t = 0.25
    const FaceCase cases[] = {
        {{4, 1, 2}, kPosX, -2, -1, 4, 0.25, 0.375}, {{-4, 1, 2}, kNegX, 2, -1, -4, 0.75, 0.375},
        {{1, 4, 2}, kPosY, 1, 2, 4, 0.625, 0.75},   {{1, -4, 2}, kNegY, 1, -2, -4, 0.625, 0.25},
        {{1, 2, 4}, kPosZ, 1, -2, 4, 0.625, 0.25},  {{1, 2, -4}, kNegZ, -1, -2, -4, 0.375, 0.25},
    };
    for (const FaceCase &fc : cases) {
        SCOPED_TRACE(fc.face);
        EXPECT_EQ(cube_face_candidates(fc.r), std::vector<int>{fc.face});
        const CubeFaceCoord c = select_cube_face(fc.r);
        EXPECT_EQ(c.face, fc.face);
        EXPECT_DOUBLE_EQ(c.sc, fc.sc);
        EXPECT_DOUBLE_EQ(c.tc, fc.tc);
        EXPECT_DOUBLE_EQ(c.ma, fc.ma);
        EXPECT_DOUBLE_EQ(c.s, fc.s);
        EXPECT_DOUBLE_EQ(c.t, fc.t);
    }
}

TEST(CubeMap, TiesOfferEveryTiedFaceAndTheyMeetOnTheSharedEdge) {
    // (1, 1, 0.5): |rx| = |ry| = 1. +X: sc = -0.5, tc = -1 -> (s,t) = (0.25, 0); +Y: sc = 1,
    // tc = 0.5 -> (1, 0.75). Both are on the edge the faces share (t = 0 of +X, s = 1 of +Y).
    const glm::dvec3 r(1, 1, 0.5);
    EXPECT_EQ(cube_face_candidates(r), (std::vector<int>{kPosX, kPosY}));
    EXPECT_EQ(select_cube_face(r).face, kPosX); // x over y over z, as softpipe
    EXPECT_DOUBLE_EQ(cube_face_coord(kPosX, r).s, 0.25);
    EXPECT_DOUBLE_EQ(cube_face_coord(kPosX, r).t, 0.0);
    EXPECT_DOUBLE_EQ(cube_face_coord(kPosY, r).s, 1.0);
    EXPECT_DOUBLE_EQ(cube_face_coord(kPosY, r).t, 0.75);
    // Breaking the tie by 1e-9 leaves one face.
    EXPECT_EQ(cube_face_candidates({1, 1 + 1e-9, 0.5}), std::vector<int>{kPosY});
    // A corner: all three magnitudes 3, signs pick -X, +Y, -Z.
    EXPECT_EQ(cube_face_candidates({-3, 3, -3}), (std::vector<int>{kNegX, kPosY, kNegZ}));
    // x and z tied, y zero.
    EXPECT_EQ(cube_face_candidates({2, 0, -2}), (std::vector<int>{kPosX, kNegZ}));
    // r = 0: every face, and no coordinates (ma = 0).
    EXPECT_EQ(cube_face_candidates({0, 0, 0}),
              (std::vector<int>{kPosX, kNegX, kPosY, kNegY, kPosZ, kNegZ}));
    EXPECT_TRUE(std::isnan(select_cube_face({0, 0, 0}).s));
}

TEST(CubeMap, DerivativesByHand) {
    // +X at r = (4,1,2): s = (-rz/rx + 1)/2, t = (-ry/rx + 1)/2.
    // dr/dx = (0,0,1) (only rz moves): ds/dx = -1/(2 rx) = -1/8, dt/dx = 0.
    // dr/dy = (1,0,0) (only rx moves): ds/dy = rz/(2 rx^2) = 2/32 = 1/16,
    //                                  dt/dy = ry/(2 rx^2) = 1/32.
    const CubeFaceDerivatives d = cube_face_derivatives(kPosX, {4, 1, 2}, {0, 0, 1}, {1, 0, 0});
    EXPECT_DOUBLE_EQ(d.d_dx.x, -1.0 / 8);
    EXPECT_DOUBLE_EQ(d.d_dx.y, 0.0);
    EXPECT_DOUBLE_EQ(d.d_dy.x, 1.0 / 16);
    EXPECT_DOUBLE_EQ(d.d_dy.y, 1.0 / 32);
    // -X at r = (-4,1,2): s = (rz/|rx| + 1)/2 = (-rz/rx + 1)/2, so ds/drx = rz/(2 rx^2) = 1/16
    // again. llvmpipe's 0.5 (dsc - sc dma/ma)/ma with signed ma = -4, dsc = 0, dma = 1 gives
    // 0.5 (0 - 2/(-4))/(-4) = -1/16: the same magnitude, the opposite sign.
    const CubeFaceDerivatives n = cube_face_derivatives(kNegX, {-4, 1, 2}, {0, 0, 0}, {1, 0, 0});
    EXPECT_DOUBLE_EQ(n.d_dy.x, 1.0 / 16);
    // Moving r along itself does not move the point on the face: dr = r gives zero.
    const CubeFaceDerivatives radial =
        cube_face_derivatives(kNegY, {1, -4, 2}, {1, -4, 2}, {0.5, -2, 1});
    EXPECT_DOUBLE_EQ(radial.d_dx.x, 0.0);
    EXPECT_DOUBLE_EQ(radial.d_dx.y, 0.0);
    EXPECT_DOUBLE_EQ(radial.d_dy.x, 0.0);
    EXPECT_DOUBLE_EQ(radial.d_dy.y, 0.0);
}

// Central differences of the face mapping along r(h) = r0 + h dr, face held fixed.
// Tolerance. Along the line sc = a + b h and ma = c + d h, so s = (sign(c) (a+bh)/(c+dh) + 1)/2
// and |s'''| = 3 d^2 |ad - bc| / |c + dh|^4. The central difference errs by at most
// h^2/6 max|s'''| <= h^2 d^2 |ad - bc| / (2 (|c| - |d| h)^4)
//                <= h^2 |dr|^3 |r0| / (|c| - |dr| h)^4   (max norms; |ad - bc| <= 2 |r0| |dr|).
// Rounding, u = 2^-53. h = 2^-17 makes h dr exact and r0 + h dr rounds once per component
// (relative u on sc and on ma); on the major face |sc/ma| <= 1, so sc/|ma| moves by <= 2u and s
// by <= u; the division adds <= u/2 to s, the + 1 (a result below 2) <= u, the / 2 nothing:
// 2.5u per evaluation, 3u with second-order terms. plus.s - minus.s is exact (Sterbenz) and
// so is the division by 2h (a power of two): the quotient errs by <= 3u/h. The analytic value
// rounds a handful of times on terms below 1: < 8u. At h = 2^-17: 4.4e-11 in all, with the
// truncation term below 1e-14 for these vectors (|r0| = |ma| = 4, |dr| <= 0.45).
TEST(CubeMap, DerivativesMatchFiniteDifferencesOnEveryFace) {
    struct Major {
        glm::dvec3 r;
        int face;
    };
    const Major cases[] = {
        {{4, 1, 2}, kPosX},  {{-4, 1, 2}, kNegX}, {{1, 4, 2}, kPosY},
        {{1, -4, 2}, kNegY}, {{1, 2, 4}, kPosZ},  {{1, 2, -4}, kNegZ},
    };
    const double h = std::ldexp(1.0, -17);
    const double u = std::ldexp(1.0, -53);
    const double r_max = 4.0, abs_ma = 4.0;
    const glm::dvec3 dr_dx(0.3, -0.2, 0.45), dr_dy(-0.15, 0.35, 0.25);
    for (const Major &m : cases) {
        SCOPED_TRACE(m.face);
        const CubeFaceDerivatives d = cube_face_derivatives(m.face, m.r, dr_dx, dr_dy);
        for (int axis = 0; axis < 2; ++axis) {
            const glm::dvec3 dr = axis == 0 ? dr_dx : dr_dy;
            const glm::dvec2 analytic = axis == 0 ? d.d_dx : d.d_dy;
            const double dr_max =
                std::fmax(std::fabs(dr.x), std::fmax(std::fabs(dr.y), std::fabs(dr.z)));
            const double truncation =
                h * h * dr_max * dr_max * dr_max * r_max / std::pow(abs_ma - dr_max * h, 4);
            const double tolerance = truncation + 3 * u / h + 8 * u;
            const CubeFaceCoord plus = cube_face_coord(m.face, m.r + h * dr);
            const CubeFaceCoord minus = cube_face_coord(m.face, m.r - h * dr);
            const double ds = (plus.s - minus.s) / (2 * h);
            const double dt = (plus.t - minus.t) / (2 * h);
            EXPECT_NEAR(analytic.x, ds, tolerance);
            EXPECT_NEAR(analytic.y, dt, tolerance);
            // Dropping the quotient rule's ma term (ds = dsc / (2|ma|)) misses by
            // |sc dma| / (2 ma^2) >= 1 * 0.15 / 32 here (|sc| >= 1, |dma| >= 0.15): far outside.
            const CubeFaceCoord c = cube_face_coord(m.face, m.r);
            const CubeFaceCoord dc = cube_face_coord(m.face, dr); // the table is linear in r
            const double without_ma_term = dc.sc / (2 * std::fabs(c.ma));
            EXPECT_GT(std::fabs(without_ma_term - ds), 100 * tolerance);
        }
    }
}

TEST(CubeMap, FacesWithinTheErrorWidenTheTies) {
    // With no error, exactly the ties.
    for (const glm::dvec3 r : {glm::dvec3(5, -1, 2), glm::dvec3(-3, 3, -3), glm::dvec3(0, 0, 0),
                               glm::dvec3(2, 0, -2), glm::dvec3(0, -1, 0)})
        EXPECT_EQ(cube_faces_within(r, glm::dvec3(0.0)), cube_face_candidates(r));
    // A component within the error of the major one may take over, with either sign it can
    // have; one that cannot reach it never.
    EXPECT_EQ(cube_faces_within({1, 0.95, 0}, glm::dvec3(0.03)), (std::vector<int>{kPosX, kPosY}));
    EXPECT_EQ(cube_faces_within({1, 0.9, 0}, glm::dvec3(0.03)), std::vector<int>{kPosX});
    EXPECT_EQ(cube_faces_within({1, 0.01, 0}, glm::dvec3(0.02)), std::vector<int>{kPosX});
    // r within the error of 0: every face (the Scene's r = 0 used to select none).
    EXPECT_EQ(cube_faces_within({1e-9, 0, -1e-9}, glm::dvec3(1e-8)).size(), 6u);
    EXPECT_EQ(cube_faces_within({0, 0, 0}, glm::dvec3(1e-12)).size(), 6u);
}
