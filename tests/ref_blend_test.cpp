// Blending, the alpha test and zoomed glDrawPixels against hand-computed bytes
// (common/ref/blend.hpp derives each latitude checked here).
#include "ref/blend.hpp"
#include "ref/gl_tokens.hpp"
#include "ref/precision.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

using namespace gt::ref;

namespace {
FragmentOps over() { // the sprite slide's glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
    FragmentOps o;
    o.blend = true;
    o.src_factor = GL_SRC_ALPHA;
    o.dst_factor = GL_ONE_MINUS_SRC_ALPHA;
    return o;
}
ColorRange bytes(const Color &c) {
    return {c, c};
}
// The bytes blend_range accepts in channel k, as [ceil(lo), floor(hi)].
std::pair<int, int> accepted(const ColorRange &r, int k) {
    return {static_cast<int>(std::ceil(r.lo[k])), static_cast<int>(std::floor(r.hi[k]))};
}
} // namespace

TEST(Blend, OpaqueSourceReplacesExactly) {
    const ColorRange r = blend_range(over(), bytes({255, 0, 0, 255}), bytes({0, 255, 255, 255}));
    for (int k = 0; k < 4; ++k)
        EXPECT_EQ(accepted(r, k).first, accepted(r, k).second) << k;
    EXPECT_EQ(accepted(r, 1).first, 0);
}

TEST(Blend, IntegralProductsAllowOnlyTheFinalRounding) {
    // Black at alpha 96 over cyan: G = 255 * 159 / 255 = 159 exactly, one byte.
    const ColorRange r = blend_range(over(), bytes({0, 0, 0, 96}), bytes({0, 255, 255, 255}));
    EXPECT_EQ(accepted(r, 1), std::make_pair(159, 159));
}

TEST(Blend, TwoFractionalProductsAllowOneMoreRounding) {
    // 200 * 100/255 + 50 * 155/255 = 78.43 + 30.39 = 108.82: llvmpipe's rounded products
    // may give 78 + 30 = 108, a float blend 109; 107 and 110 are out.
    const ColorRange r = blend_range(over(), bytes({200, 0, 0, 100}), bytes({50, 0, 0, 255}));
    EXPECT_EQ(accepted(r, 0), std::make_pair(108, 109));
}

TEST(Blend, OneFactorTokenChangesTheBytes) {
    FragmentOps additive = over();
    additive.dst_factor = GL_ONE;
    const ColorRange a = blend_range(over(), bytes({0, 0, 0, 96}), bytes({0, 255, 255, 255}));
    const ColorRange b = blend_range(additive, bytes({0, 0, 0, 96}), bytes({0, 255, 255, 255}));
    EXPECT_LT(accepted(a, 1).second, accepted(b, 1).first);
}

TEST(Blend, AlphaTestRoundsBothSides) {
    FragmentOps o;
    o.alpha_test = true;
    o.alpha_func = GL_GREATER;
    o.alpha_ref = 0.1f; // 25.5000004: within float latitude of the tie, 25 or 26
    bool pass = false, fail = false;
    alpha_test_outcomes(o, 25, 25, pass, fail);
    EXPECT_FALSE(pass);
    alpha_test_outcomes(o, 26, 26, pass, fail);
    EXPECT_TRUE(pass && fail);
    alpha_test_outcomes(o, 27, 27, pass, fail);
    EXPECT_TRUE(pass && !fail);
}

TEST(DrawPixels, ZoomedGroupsCoverWholePixels) {
    const signed char m[16] = {127, 0, 0, 127, 0, 127, 0, 0, 0, 0, 127, 127, 127, 127, 0, 0};
    DrawPixelsLayer layer(10, 20, 8, 8, 2, 2, GL_BYTE, m, 0, 0, 0);
    Color c;
    double z = 0;
    EXPECT_FALSE(layer.ideal(9, 20, c, z));
    ASSERT_TRUE(layer.ideal(10, 20, c, z));
    EXPECT_EQ(c, Color(255, 0, 0, 255));
    ASSERT_TRUE(layer.ideal(18, 27, c, z)); // group (1, 0)
    EXPECT_EQ(c, Color(0, 255, 0, 0));
    EXPECT_TRUE(layer.ideal(25, 35, c, z));
    EXPECT_FALSE(layer.ideal(26, 35, c, z));
    EXPECT_FALSE(layer.ideal(25, 36, c, z));
}

TEST(DrawPixels, ByteZeroIsZeroOrGl21sOneOver255) {
    const signed char m[4] = {0, 127, 0, 127};
    auto layer = std::make_shared<DrawPixelsLayer>(0, 0, 1, 1, 1, 1, GL_BYTE, m, 0, 0, 0);
    Canvas canvas(Color(0, 0, 0, 0));
    canvas.add(layer); // no blending: the fragment's bytes
    const ColorRange r = canvas.bounds(0, 0);
    EXPECT_EQ(accepted(r, 0), std::make_pair(0, 1)); // c / 127 = 0, (2c + 1) / 255 = 1/255
    EXPECT_EQ(accepted(r, 1), std::make_pair(255, 255));
    EXPECT_EQ(canvas.ideal(0, 0), Color(0, 255, 0, 255));
}

namespace {
// blend_range as the plain search over every pair of sample bytes (what it computed before its
// shortcut for factors that depend on alpha only): the shortcut must give the same numbers.
ColorRange blend_range_every_pair(const FragmentOps &ops, const ColorRange &s,
                                  const ColorRange &d) {
    auto points = [](double lo, double hi) {
        std::vector<double> v;
        if (hi - lo <= 8) {
            for (double b = lo; b <= hi; ++b)
                v.push_back(b);
        } else {
            v = {lo, hi};
            for (double b : {127.0, 128.0})
                if (b > lo && b < hi) v.push_back(b);
        }
        return v;
    };
    auto integral = [](double v) { return v == std::floor(v); };
    const double float_slack = 4 * kFloatColorLatitudeMax;
    ColorRange out{Color(HUGE_VAL), Color(-HUGE_VAL)};
    for (int c = 0; c < 4; ++c)
        for (double sv : points(s.lo[c], s.hi[c]))
            for (double sa : c == 3 ? std::vector<double>{sv} : points(s.lo.a, s.hi.a))
                for (double dv : points(d.lo[c], d.hi[c]))
                    for (double da : c == 3 ? std::vector<double>{dv} : points(d.lo.a, d.hi.a)) {
                        Color src(0.0), dst(0.0);
                        src[c] = sv, src.a = sa, dst[c] = dv, dst.a = da;
                        const double p1 = sv * blend_factor(ops.src_factor, c, src, dst);
                        const double p2 = dv * blend_factor(ops.dst_factor, c, src, dst);
                        const double v = std::clamp(p1 + p2, 0.0, 255.0);
                        const double slack =
                            kFramebufferRounding + float_slack +
                            (!integral(p1) && !integral(p2) ? kBlendArithmetic : 0.0);
                        out.lo[c] = std::min(out.lo[c], v - slack);
                        out.hi[c] = std::max(out.hi[c], v + slack);
                    }
    return out;
}
} // namespace

TEST(Blend, ShortcutEqualsTheSearchOverEveryPair) {
    const int factors[] = {GL_ZERO,      GL_ONE,
                           GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR,
                           GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA,
                           GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA,
                           GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR};
    unsigned seed = 12345;
    auto next = [&seed](int n) { // a small LCG: the same cases every run
        seed = seed * 1103515245u + 12345u;
        return static_cast<int>((seed >> 16) % static_cast<unsigned>(n));
    };
    int cases = 0;
    for (int sf : factors)
        for (int df : factors)
            for (int k = 0; k < 40; ++k) {
                FragmentOps o = over();
                o.src_factor = sf, o.dst_factor = df;
                ColorRange s, d;
                for (int c = 0; c < 4; ++c) { // narrow ranges (up to 9 bytes) and wide ones
                    const int w1 = k % 5 == 4 ? 60 + next(100) : next(9),
                              w2 = k % 7 == 6 ? 90 : next(9);
                    s.lo[c] = next(256 - w1), s.hi[c] = s.lo[c] + w1;
                    d.lo[c] = next(256 - w2), d.hi[c] = d.lo[c] + w2;
                }
                const ColorRange fast = blend_range(o, s, d),
                                 every = blend_range_every_pair(o, s, d);
                for (int c = 0; c < 4; ++c) {
                    ASSERT_EQ(fast.lo[c], every.lo[c])
                        << token_name(sf) << " " << token_name(df) << " " << c;
                    ASSERT_EQ(fast.hi[c], every.hi[c])
                        << token_name(sf) << " " << token_name(df) << " " << c;
                }
                ++cases;
            }
    EXPECT_EQ(cases, 4000);
}
