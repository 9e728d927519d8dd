// A point sprite's square, as GL 2.1 section 3.3.1 places it: side = the point size, centred
// at the point's window position (xw, yw); the fragments are the pixels whose centres lie in
// it. The minimal reproduction of a Mesa 22.3.6 defect, kept as an expected failure on
// softpipe: its draw module's wide-point stage (draw_pipe_wide_point.c) moves the square by
// (+1/8, -1/8) pixel when pixel centres are at half integers, which the demo particles showed
// (its point-sprite variants pass on softpipe with exactly that shift in the reference, and
// fail without it). llvmpipe rasterizes points itself and places the square as specified.
#include "backend.hpp"

#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <set>
#include <utility>

namespace {
constexpr int kSize = 32;

// Pixels a size-2 point sprite at window (x, y) covers, read back as alpha > 0.
std::set<std::pair<int, int>> covered(double x, double y) {
    auto context = gt::make_egl_context(false);
    context->resize(kSize, kSize);
    glViewport(0, 0, kSize, kSize);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, kSize, 0, kSize, -1, 1); // object coordinates are window coordinates
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_POINT_SPRITE);
    glPointSize(2);
    glColor4f(1, 1, 1, 1);
    glBegin(GL_POINTS);
    glVertex2d(x, y);
    glEnd();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    const gt::Image image = context->read_pixels();
    std::set<std::pair<int, int>> pixels;
    for (int j = 0; j < kSize; ++j)
        for (int i = 0; i < kSize; ++i)
            if (image.pixel(i, j)[3] > 0) pixels.insert({i, j});
    return pixels;
}
} // namespace

// The square [9.4, 11.4] x [9.6, 11.6] holds the centres 9.5 and 10.5 across, 10.5 and 11.5
// up, each edge 0.1 pixel from the nearest centre: beyond the reference's snapping latitude
// (2^-4, raster.hpp), so a conforming rasterizer covers exactly these four pixels.
TEST(GlPointSprite, SquareIsCentredOnThePoint) {
    const std::set<std::pair<int, int>> expected{{9, 10}, {10, 10}, {9, 11}, {10, 11}};
    EXPECT_EQ(covered(10.4, 10.6), expected);
}

// Softpipe's square is [9.525, 11.525] x [9.475, 11.475]: centres 10.5 and 11.5 across, 9.5 and
// 10.5 up (each edge 0.025 pixel from a centre, on the side the shift puts it).
TEST(GlPointSprite, SoftpipeShiftsTheSquareByAnEighth) {
    const std::set<std::pair<int, int>> shifted{{10, 9}, {11, 9}, {10, 10}, {11, 10}};
    EXPECT_EQ(covered(10.4, 10.6), shifted);
}
