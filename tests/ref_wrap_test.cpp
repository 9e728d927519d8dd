// Wrap modes against hand-computed values (GL 4.6 compatibility, table of wrap functions).
#include "ref/gl_tokens.hpp"
#include "ref/wrap.hpp"

#include <gtest/gtest.h>

#include <vector>

using namespace gt::ref;

TEST(Wrap, SlideExampleRepeatUsesTheFractionalPart) {
    EXPECT_NEAR(fractional_part(5.3), 0.3, 1e-12); // the slide: 5.3 -> 0.3
    EXPECT_NEAR(fractional_part(-0.25), 0.75, 1e-12);
}

static std::vector<int> indices(int mode, int from, int to, int size, bool linear) {
    std::vector<int> v;
    for (int i = from; i <= to; ++i)
        v.push_back(wrap_index(mode, i, size, linear));
    return v;
}

TEST(Wrap, RepeatIsPeriodic) {
    EXPECT_EQ(indices(GL_REPEAT, -5, 5, 4, false),
              (std::vector<int>{3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1}));
}

TEST(Wrap, MirroredRepeatReflectsAtEveryEdge) {
    EXPECT_EQ(indices(GL_MIRRORED_REPEAT, -5, 9, 4, false),
              (std::vector<int>{3, 3, 2, 1, 0, 0, 1, 2, 3, 3, 2, 1, 0, 0, 1}));
}

TEST(Wrap, ClampToEdgeRepeatsTheEdgeTexel) {
    EXPECT_EQ(indices(GL_CLAMP_TO_EDGE, -2, 5, 4, true),
              (std::vector<int>{0, 0, 0, 1, 2, 3, 3, 3}));
}

TEST(Wrap, ClampToBorderSelectsTheBorderOutside) {
    const int B = kBorderTexel;
    EXPECT_EQ(indices(GL_CLAMP_TO_BORDER, -2, 5, 4, false),
              (std::vector<int>{B, B, 0, 1, 2, 3, B, B}));
}

TEST(Wrap, ClampClampsTheCoordinateAndBlendsWithTheBorderOnlyWhenLinear) {
    EXPECT_EQ(wrap_coordinate(GL_CLAMP, -3.0), 0.0);
    EXPECT_EQ(wrap_coordinate(GL_CLAMP, 1.5), 1.0);
    EXPECT_EQ(wrap_coordinate(GL_REPEAT, 1.5), 1.5);
    EXPECT_EQ(wrap_index(GL_CLAMP, -1, 4, false), 0);
    EXPECT_EQ(wrap_index(GL_CLAMP, 4, 4, false), 3);
    EXPECT_EQ(wrap_index(GL_CLAMP, -1, 4, true), kBorderTexel);
    EXPECT_EQ(wrap_index(GL_CLAMP, 4, 4, true), kBorderTexel);
}

TEST(Wrap, UnknownModeIsAnError) {
    EXPECT_THROW(wrap_index(0x1234, 0, 4, false), std::invalid_argument);
}
