// The verifier: exact pass, a one-byte miss under NEAREST, LINEAR tolerance, unset pixels,
// float colours' latitude (ties only, a step off rejected), and PNG round trips that replace
// files atomically.
#include "image.hpp"
#include "ref/gl_tokens.hpp"
#include "ref/precision.hpp"
#include "verify.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <set>

using namespace gt;

namespace {
std::shared_ptr<const ref::Texture> checker() {
    std::uint8_t rgb[12] = {10, 20, 30, 200, 210, 220, 90, 80, 70, 0, 255, 0};
    return std::make_shared<const ref::Texture>(ref::make_texture_2d(2, 2, 3, rgb));
}
ref::Expectation quad(int filter) {
    ref::Sampler smp;
    smp.min_filter = smp.mag_filter = filter;
    ref::Expectation e(16, 16);
    const auto tex = checker();
    // 2 texels over 16 pixels: 1/8 texel per pixel, lambda = -3 (magnified).
    const ref::TexelDerivatives d{{1.0 / 8, 0, 0}, {0, 1.0 / 8, 0}};
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x)
            e.set_texture_sample(x, y, tex, smp, {(x + 0.5) / 16, (y + 0.5) / 16, 0}, &d, 1);
    return e;
}
Image ideal_image(const ref::Expectation &e) {
    Image img(e.width(), e.height());
    for (int y = 0; y < e.height(); ++y)
        for (int x = 0; x < e.width(); ++x)
            for (int c = 0; c < 4; ++c)
                img.pixel(x, y)[c] = static_cast<std::uint8_t>(std::lround(e.ideal(x, y)[c]));
    return img;
}
} // namespace

TEST(Verify, ExactNearestPasses) {
    const auto e = quad(GL_NEAREST);
    const Verdict v = verify(e, ideal_image(e));
    EXPECT_TRUE(v.pass());
    EXPECT_EQ(v.max_error, 0.0);
    EXPECT_EQ(v.reason(), "ok");
}

TEST(Verify, OneByteOffUnderNearestFailsAndIsLocated) {
    const auto e = quad(GL_NEAREST);
    Image img = ideal_image(e);
    img.pixel(3, 5)[1] += 1;
    Image mask;
    const Verdict v = verify(e, img, &mask);
    EXPECT_FALSE(v.pass());
    EXPECT_EQ(v.outside, 1);
    EXPECT_EQ(v.worst_x, 3);
    EXPECT_EQ(v.worst_y, 5);
    EXPECT_EQ(v.worst_channel, 1);
    EXPECT_EQ(v.worst_excess, 1);
    EXPECT_EQ(mask.pixel(3, 5)[0], 255);
    EXPECT_EQ(mask.pixel(3, 5)[1], 0);
}

TEST(Verify, LinearAcceptsWhatTheBoundAllowsAndNoMore) {
    const auto e = quad(GL_LINEAR);
    Image img = ideal_image(e);
    glm::u8vec4 lo, hi;
    e.byte_bounds(7, 7, lo, hi);
    img.pixel(7, 7)[0] = hi[0];
    EXPECT_TRUE(verify(e, img).pass());
    img.pixel(7, 7)[0] = static_cast<std::uint8_t>(hi[0] + 1);
    EXPECT_FALSE(verify(e, img).pass());
}

TEST(Verify, NearestImageFailsALinearReference) {
    const auto linear = quad(GL_LINEAR);
    EXPECT_FALSE(verify(linear, ideal_image(quad(GL_NEAREST))).pass());
}

TEST(Verify, UnsetPixelsFail) {
    ref::Expectation e(4, 4);
    const Verdict v = verify(e, Image(4, 4));
    EXPECT_FALSE(v.pass());
    EXPECT_EQ(v.unset, 16);
}

namespace {
// The bytes a one-pixel expectation accepts in channel c.
std::set<int> accepted(const ref::Expectation &e, int c) {
    glm::u8vec4 lo, hi;
    e.byte_bounds(0, 0, lo, hi);
    std::set<int> s;
    for (int b = lo[c]; b <= hi[c]; ++b)
        s.insert(b);
    return s;
}
ref::Expectation plain(float x) {
    ref::Expectation e(1, 1);
    e.set_color(0, 0, ref::Color(static_cast<double>(x) * 255.0));
    return e;
}
// Both drivers' conversion of a float colour (precision.hpp): fl32(x * 255), ties to even.
int mesa_byte(float x) {
    return static_cast<int>(std::nearbyint(x * 255.0f));
}
} // namespace

TEST(FloatColor, LatitudeIsHalfAFloatUlp) {
    EXPECT_EQ(ref::float_color_latitude(0.0), 0.0);
    EXPECT_EQ(ref::float_color_latitude(76.5), std::ldexp(1.0, -18)); // [64, 128): ulp 2^-17
    EXPECT_EQ(ref::float_color_latitude(255.0), ref::kFloatColorLatitudeMax);
    EXPECT_EQ(ref::float_color_latitude(128.0), ref::kFloatColorLatitudeMax);
    EXPECT_EQ(ref::float_color_latitude(127.99), std::ldexp(1.0, -18));
    // It bounds fl32(v) - v: every float x in [0, 1] at 1e-6 steps and around every tie.
    for (int i = 0; i <= 1000000; ++i) {
        const float x = static_cast<float>(i * 1e-6);
        const double v = static_cast<double>(x) * 255.0;
        ASSERT_LE(std::abs(static_cast<double>(x * 255.0f) - v), ref::float_color_latitude(v))
            << x;
    }
}

TEST(FloatColor, ThreeTenthsMayBeEitherNeighbourOfItsTieAndNothingElse) {
    // 0.3f * 255 = 76.500003: fl32 makes it 76.5, which rounds to even, 76.
    EXPECT_EQ(mesa_byte(0.3f), 76);
    EXPECT_EQ(accepted(plain(0.3f), 0), (std::set<int>{76, 77}));
    // A step either way moves the pair: 76 and 77 are each rejected by one of them.
    EXPECT_EQ(accepted(plain(0.3f + 1 / 255.0f), 0).count(76), 0u);
    EXPECT_EQ(accepted(plain(static_cast<float>(0.3 - 1 / 255.0)), 0).count(77), 0u);
}

TEST(FloatColor, EveryByteAcceptsItselfOnlyAndAStepOffIsRejected) {
    for (int k = 0; k <= 255; ++k) {
        const float x = static_cast<float>(k / 255.0);
        EXPECT_EQ(accepted(plain(x), 0), (std::set<int>{k})) << k;
        if (k > 0) {
            EXPECT_EQ(accepted(plain(static_cast<float>((k - 1) / 255.0)), 0).count(k), 0u);
        }
        if (k < 255) {
            EXPECT_EQ(accepted(plain(static_cast<float>((k + 1) / 255.0)), 0).count(k), 0u);
        }
    }
}

TEST(FloatColor, OnlyValuesWithinTheLatitudeOfATieGainASecondByte) {
    // Around every tie (k + 1/2)/255, 64 floats either side: Mesa's byte is accepted; a second
    // byte only where v is within float_color_latitude(v) of the tie; never a third.
    for (int k = 0; k < 255; ++k) {
        float lo = static_cast<float>((k + 0.5) / 255.0), hi = lo;
        for (int n = 0; n < 64; ++n) {
            for (float x : {lo, hi}) {
                const double v = static_cast<double>(x) * 255.0;
                const std::set<int> a = accepted(plain(x), 0);
                ASSERT_EQ(a.count(mesa_byte(x)), 1u) << x;
                const bool near_tie = std::abs(v - (k + 0.5)) <= ref::float_color_latitude(v);
                ASSERT_EQ(a.size(), near_tie ? 2u : 1u) << x;
            }
            lo = std::nextafter(lo, 0.0f);
            hi = std::nextafter(hi, 2.0f);
        }
    }
}

TEST(FloatColor, BorderColorHasTheSameLatitude) {
    std::uint8_t rgb[3] = {10, 20, 30};
    const auto tex = std::make_shared<const ref::Texture>(ref::make_texture_2d(1, 1, 3, rgb));
    for (float x : {0.3f, 0.5f, 128 / 255.0f}) {
        ref::Sampler smp;
        smp.wrap_s = smp.wrap_t = GL_CLAMP_TO_BORDER;
        smp.min_filter = smp.mag_filter = GL_NEAREST;
        smp.border = ref::Color(static_cast<double>(x) * 255.0);
        ref::Expectation e(1, 1);
        const ref::TexelDerivatives d{{0.5, 0, 0}, {0, 0.5, 0}};
        e.set_texture_sample(0, 0, tex, smp, {3.0, 3.0, 0}, &d, 1); // outside: the border
        EXPECT_EQ(accepted(e, 0), accepted(plain(x), 0)) << x;
    }
}

TEST(ImageFiles, PngRoundTripKeepsRowsAndLeavesNoTemporaryFile) {
    const auto dir = std::filesystem::temp_directory_path() / "gltexlab_verify_test";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "a.png").string();
    Image img(3, 2);
    img.pixel(0, 0)[0] = 255; // bottom-left
    img.pixel(2, 1)[2] = 7;   // top-right
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x)
            img.pixel(x, y)[3] = 255;
    write_png(path, img);
    const Image back = read_png(path);
    EXPECT_EQ(back.rgba, img.rgba);
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
    std::filesystem::remove_all(dir);
}

TEST(ImageFiles, UnwritablePathNamesTheFile) {
    try {
        write_png("/nonexistent-dir/x.png", Image(1, 1));
        FAIL() << "expected an error";
    } catch (const std::runtime_error &e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.png"), std::string::npos);
    }
}
