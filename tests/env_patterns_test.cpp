// The environment demos' images (textures/env_patterns): the ray-traced sphere map is the
// inverse of GL_SPHERE_MAP's formula, the cube faces follow GL 2.1 table 3.21, the sphere map
// resampled from the cube map matches the traced one, and the room GL draws into a cube map is
// the image the reference uses. Tolerances: 1e-12 on coordinates of order 1 (double rounding);
// the resampled map within the blur of one bilinear lookup (stated below).
#include "env_patterns.h"
#include "ref/cube_map.hpp"
#include "ref/texgen.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

TEST(EnvPatterns, TracedSphereMapIsTheInverseOfGlsFormula) {
    const int size = 64;
    std::vector<unsigned char> map(size * size * 3);
    gt_env_sphere_map_traced(size, map.data());
    int inside = 0;
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            const double s = (i + 0.5) / size, t = (j + 0.5) / size, x = 2 * s - 1, y = 2 * t - 1;
            if (x * x + y * y >= 1) continue;
            const double z = std::sqrt(1 - x * x - y * y);
            const double r[3] = {2 * x * z, 2 * y * z, 2 * z * z - 1};
            // GL_SPHERE_MAP of r (m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2)) is this texel's centre.
            const glm::dvec2 st = gt::ref::sphere_map_from_reflection({r[0], r[1], r[2]});
            ASSERT_NEAR(st.x, s, 1e-12);
            ASSERT_NEAR(st.y, t, 1e-12);
            unsigned char want[3];
            gt_env_sky(r, want);
            for (int c = 0; c < 3; ++c)
                ASSERT_EQ(map[3 * (j * size + i) + c], want[c]);
            ++inside;
        }
    EXPECT_GT(inside, size * size * 3 / 4); // pi/4 of the square
}

TEST(EnvPatterns, CubeFacesFollowTheSpecTable) {
    // Each face texel's direction selects that face and maps back to the texel centre, the
    // slide's r = (5, -1, 2) included (+X at (0.3, 0.6)).
    const int size = 16;
    for (int f = 0; f < 6; ++f) {
        std::vector<unsigned char> face(size * size * 3);
        gt_env_cube_face(f, size, face.data());
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                const double sc = 2.0 * (i + 0.5) / size - 1, tc = 2.0 * (j + 0.5) / size - 1;
                const glm::dvec3 d[6] = {{1, -tc, -sc}, {-1, -tc, sc}, {sc, 1, tc},
                                         {sc, -1, -tc}, {sc, -tc, 1},  {-sc, -tc, -1}};
                const gt::ref::CubeFaceCoord c = gt::ref::cube_face_coord(f, d[f]);
                ASSERT_NEAR(c.s, (i + 0.5) / size, 1e-12) << "face " << f;
                ASSERT_NEAR(c.t, (j + 0.5) / size, 1e-12) << "face " << f;
                unsigned char want[3];
                const double dir[3] = {d[f].x, d[f].y, d[f].z};
                gt_env_sky(dir, want);
                ASSERT_EQ(face[3 * (j * size + i)], want[0]);
            }
    }
    const gt::ref::CubeFaceCoord slide = gt::ref::select_cube_face({5, -1, 2});
    EXPECT_EQ(slide.face, 0);
    EXPECT_NEAR(slide.s, 0.3, 1e-12);
    EXPECT_NEAR(slide.t, 0.6, 1e-12);
}

TEST(EnvPatterns, SphereMapFromTheCubeMapMatchesTheTracedOne) {
    // A bilinear lookup in a 64-texel face blurs over one face texel (1/32 of the face's
    // [-1, 1] extent), so texels on the checker and sun edges may differ fully: no byte bound
    // holds. What must hold is that the resampling maps every direction where the tracing
    // does: the resampled map is far closer to the traced one than the traced one is to its
    // own mirror image (a wrong face or axis would put it at the mirror's distance or beyond).
    const int size = 128, face = 64;
    std::vector<unsigned char> faces[6], traced(size * size * 3), resampled(size * size * 3);
    const unsigned char *f[6];
    for (int k = 0; k < 6; ++k) {
        faces[k].resize(face * face * 3);
        gt_env_cube_face(k, face, faces[k].data());
        f[k] = faces[k].data();
    }
    gt_env_sphere_map_traced(size, traced.data());
    gt_env_sphere_map_from_cube(size, f, face, resampled.data());
    double sum = 0, mirrored = 0;
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i)
            for (int c = 0; c < 3; ++c) {
                const int k = 3 * (j * size + i) + c, m = 3 * (j * size + size - 1 - i) + c;
                sum += std::abs(traced[k] - resampled[k]);
                mirrored += std::abs(traced[k] - traced[m]);
            }
    const double mean = sum / traced.size(), mirror = mirrored / traced.size();
    std::printf("sphere map mean |difference|: traced vs resampled %.2f, traced vs its mirror "
                "%.2f\n",
                mean, mirror);
    EXPECT_LT(mean, mirror / 5);
    EXPECT_GT(mean, 0.0); // they are two different images (the demo's map option)
}

TEST(EnvPatterns, TheRoomIsItsRectanglesOverTheWall) {
    for (int f = 0; f < 6; ++f) {
        std::vector<unsigned char> rgb(GT_ENV_ROOM * GT_ENV_ROOM * 3);
        gt_env_room_face(f, rgb.data());
        unsigned char wall[3];
        const gt_env_rect *r;
        const int n = gt_env_room(f, wall, &r);
        ASSERT_GT(n, 0);
        const gt_env_rect &last = r[n - 1];
        const int i = (last.x0 + last.x1) / 2, j = (last.y0 + last.y1) / 2;
        for (int c = 0; c < 3; ++c)
            EXPECT_EQ(rgb[3 * (j * GT_ENV_ROOM + i) + c], last.rgb[c]) << "face " << f;
    }
}
