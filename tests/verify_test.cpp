// The verifier: exact pass, a one-byte miss under NEAREST, LINEAR tolerance, unset pixels,
// float colours' latitude (ties only, a step off rejected), failure messages that name what
// the worst pixel's value came from, and PNG round trips that replace files atomically.
#include "image.hpp"
#include "ref/expectation.hpp"
#include "ref/freed_memory.hpp"
#include "ref/gl_tokens.hpp"
#include "ref/precision.hpp"
#include "ref/scene.hpp"
#include "verify.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <random>
#include <set>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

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
// One colour everywhere: a model that writes every pixel of its region.
class Flat : public ref::PixelModel {
  public:
    explicit Flat(double v) : c_(v) {}
    ref::Color ideal(int, int) const override { return c_; }
    ref::ColorRange bounds(int, int) const override { return {c_, c_}; }

  private:
    ref::Color c_;
};
} // namespace

TEST(Expectation, UnsetPixelsReadZeroAndTheIdealStartsOnACacheLine) {
    // The ideal image is raw storage (not zeroed): an unset pixel must still read as zero,
    // whatever the memory held, and a set pixel what was set. glibc's M_PERTURB fills every
    // block malloc hands out with a non-zero byte (blocks from the heap: keep_freed_memory puts
    // 8 MiB there, as the demos do), so raw storage read as a colour is not zero here.
    ref::keep_freed_memory();
#if defined(__GLIBC__)
    mallopt(M_PERTURB, 0x5a);
#endif
    ref::Expectation e(512, 512);
#if defined(__GLIBC__)
    mallopt(M_PERTURB, 0);
#endif
    e.set_color(0, 0, ref::Color(1, 2, 3, 4));
    e.set_model(5, 5, 2, 2, std::make_shared<Flat>(9.0));
    for (int y = 0; y < 512; ++y)
        for (int x = 0; x < 512; ++x) {
            const bool in_model = x >= 5 && x < 7 && y >= 5 && y < 7;
            const ref::Color want = x == 0 && y == 0 ? ref::Color(1, 2, 3, 4)
                                    : in_model       ? ref::Color(9.0)
                                                     : ref::Color(0.0);
            ASSERT_EQ(e.ideal(x, y), want) << x << ", " << y;
        }
    // The first pixel on a 64-byte line: at malloc's 16 bytes, every other pixel's 32-byte
    // store straddled two lines where the block happened to start at 16 mod 32.
    for (int w : {1, 3, 17, 512}) {
        ref::Expectation one(w, 2);
        one.set_color(0, 0, ref::Color(0.0));
        EXPECT_EQ(reinterpret_cast<std::uintptr_t>(&one.ideal(0, 0)) % 64, 0u) << w << " wide";
    }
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
        ASSERT_LE(std::abs(static_cast<double>(x * 255.0f) - v), ref::float_color_latitude(v)) << x;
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

TEST(VerifyMessage, NamesTheClearColour) {
    ref::Expectation e(8, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            e.set_color(x, y, ref::Color(0.3f, 0.3f, 0.3f, 1.0f) * 255.0, "clear colour");
    Image img(8, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            *reinterpret_cast<glm::u8vec4 *>(img.pixel(x, y)) = {76, 76, 76, 255};
    EXPECT_TRUE(verify(e, img).pass());
    img.pixel(3, 4)[0] = 75;
    const Verdict v = verify(e, img);
    EXPECT_EQ(v.worst_source, "clear colour (0.3, 0.3, 0.3, 1)");
    EXPECT_EQ(v.reason(), "1 pixels outside the bound, worst R at (3, 4): 75 not in [76, 77] "
                          "(by 1); value from: clear colour (0.3, 0.3, 0.3, 1)");
}

TEST(VerifyMessage, NamesAPlainColourAndATexture) {
    ref::Expectation plain_colours(2, 1);
    plain_colours.set_color(0, 0, ref::Color(0, 51, 255, 255));
    plain_colours.set_color(1, 0, ref::Color(0, 51, 255, 255), "glColor");
    Image img(2, 1);
    *reinterpret_cast<glm::u8vec4 *>(img.pixel(0, 0)) = {0, 53, 255, 255};
    *reinterpret_cast<glm::u8vec4 *>(img.pixel(1, 0)) = {0, 52, 255, 255};
    EXPECT_EQ(verify(plain_colours, img).worst_source, "plain colour (0, 0.2, 1, 1)");
    EXPECT_EQ(plain_colours.describe(1, 0), "glColor (0, 0.2, 1, 1)");

    const auto e = quad(GL_NEAREST);
    Image t = ideal_image(e);
    t.pixel(3, 5)[1] += 9;
    EXPECT_EQ(verify(e, t).worst_source,
              "texture (GL_TEXTURE_2D 2x2 GL_RGB, min GL_NEAREST, mag GL_NEAREST, wrap GL_REPEAT "
              "GL_REPEAT) at (0.21875, 0.34375, 0), GL_REPLACE");
}

TEST(VerifyMessage, NamesTheSceneSourceOfTheWorstPixel) {
    // A 16x16 scene: clear colour 0.3, and a quad over [4.5, 12) x [4, 12) textured by a
    // white texel under GL_BLEND with an environment colour; its left edge runs through the
    // centres of column 4.
    const std::uint8_t white[4] = {255, 255, 255, 255};
    ref::SceneState state;
    ref::SceneUnit &u = state.units[0];
    u.enabled = true;
    u.texture = std::make_shared<const ref::Texture>(ref::make_texture_2d(1, 1, 4, white));
    u.sampler.min_filter = u.sampler.mag_filter = GL_NEAREST;
    u.env.mode = GL_BLEND;
    u.env.env_color = ref::Color(0.5f, 0.25f, 1.0f, 1.0f) * 255.0;
    auto scene = std::make_shared<ref::Scene>(ref::Viewport{0, 0, 16, 16},
                                              ref::Color(0.3f, 0.3f, 0.3f, 1.0f) * 255.0);
    ref::RasterVertex v[4];
    const double xs[4] = {4.5, 12, 12, 4.5}, ys[4] = {4, 4, 12, 12};
    for (int k = 0; k < 4; ++k) {
        v[k].clip = {xs[k] / 8.0 - 1, ys[k] / 8.0 - 1, 0, 1};
        for (int a = 0; a < 4; ++a) {
            v[k].attr[ref::kColorAttribute + a] = 255;
            v[k].attr[ref::texcoord_attribute(0) + a] = a == 3 ? 1.0 : 0.5;
        }
    }
    scene->add_quad(v, state);
    ref::Expectation e(16, 16);
    e.set_model(0, 0, 16, 16, scene);
    Image img = ideal_image(e);
    img.pixel(1, 2)[2] = 0; // the clear colour's pixel
    EXPECT_EQ(verify(e, img).worst_source, "clear colour (0.3, 0.3, 0.3, 1)");
    img = ideal_image(e);
    img.pixel(6, 7)[1] = 200; // inside the quad
    const Verdict in_quad = verify(e, img);
    EXPECT_EQ(in_quad.worst_x, 6);
    EXPECT_EQ(in_quad.worst_source,
              "quad 0: glColor (1, 1, 1, 1), texture unit 0 (GL_TEXTURE_2D 1x1 GL_RGBA, min "
              "GL_NEAREST, mag GL_NEAREST, wrap GL_REPEAT GL_REPEAT), texture environment "
              "GL_BLEND with GL_TEXTURE_ENV_COLOR (0.5, 0.25, 1, 1)");
    EXPECT_NE(in_quad.reason().find("; value from: quad 0: glColor"), std::string::npos);
    // On the quad's edge either the quad or the clear colour may show: both are named.
    const std::string edge = e.describe(4, 8);
    EXPECT_NE(edge.find("quad 0: "), std::string::npos) << edge;
    EXPECT_NE(edge.find("clear colour (0.3, 0.3, 0.3, 1)"), std::string::npos) << edge;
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

// Expectation::byte_bounds rounds a model's range to bytes (ceil of lo, floor of hi, clamped
// to [0, 255]), four channels at once where the CPU has AVX2: it must give the scalar
// formula's bytes for every value, on 200000 random ranges with integers, halves, values a few
// ulps from an integer, signed zeros, values far outside [0, 255] and infinities (NaN takes
// the scalar formula itself).
TEST(ByteBounds, VectorRoundingEqualsTheScalarFormula) {
    struct Ranges : ref::PixelModel {
        std::vector<ref::ColorRange> r;
        ref::Color ideal(int, int) const override { return ref::Color(0.0); }
        ref::ColorRange bounds(int x, int y) const override { return r[y * 64 + x]; }
    };
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto value = [&]() {
        switch (rng() % 8) {
        case 0:
            return std::floor(-3 + 262 * unit(rng));
        case 1:
            return std::floor(-3 + 262 * unit(rng)) + 0.5;
        case 2:
            return std::nextafter(std::floor(262 * unit(rng)), (rng() % 2) ? 1e9 : -1e9);
        case 3:
            return (rng() % 2) ? 0.0 : -0.0;
        case 4:
            return (unit(rng) - 0.5) * 1e12;
        case 5:
            return (rng() % 2) ? HUGE_VAL : -HUGE_VAL;
        default:
            return -10 + 275 * unit(rng);
        }
    };
    long checked = 0;
    for (int round = 0; round < 50; ++round) {
        auto model = std::make_shared<Ranges>();
        model->r.resize(64 * 64);
        for (auto &c : model->r)
            for (int k = 0; k < 4; ++k) {
                c.lo[k] = value();
                c.hi[k] = value();
            }
        ref::Expectation e(64, 64);
        e.set_model(0, 0, 64, 64, model);
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                glm::u8vec4 lo, hi;
                e.byte_bounds(x, y, lo, hi);
                const ref::ColorRange &c = model->r[y * 64 + x];
                for (int k = 0; k < 4; ++k) {
                    ASSERT_EQ(lo[k],
                              static_cast<std::uint8_t>(std::clamp(std::ceil(c.lo[k]), 0.0, 255.0)))
                        << c.lo[k];
                    ASSERT_EQ(hi[k], static_cast<std::uint8_t>(
                                         std::clamp(std::floor(c.hi[k]), 0.0, 255.0)))
                        << c.hi[k];
                }
                ++checked;
            }
    }
    EXPECT_EQ(checked, 50 * 64 * 64);
}
