// The C API end to end: a scene built from C (tests/c_api_scene.c) must expect what the
// analytic fullscreen quad expects, pixel for pixel (two independent paths: rasterizer +
// scene vs. projective map), and bad input is reported by name, not by a crash.
#include "ref/c_api.hpp"
#include "ref/gl_tokens.hpp"
#include "ref/sampling.hpp"
#include "ref/screen_quad.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

extern "C" void gt_c_api_quad_scene(gt_expect *expect, int wrap, int filter);
extern "C" void gt_c_api_volume_scene(gt_expect *expect, int wrap_r, int filter);
extern "C" void gt_c_api_latitude_scene(gt_expect *expect, int per_vertex);

namespace {
gt_expect make_expect(int size) {
    return gt_expect{gt::ref::Expectation(size, size), {}, "llvmpipe"};
}
} // namespace

TEST(CApi, SceneQuadEqualsTheAnalyticFullscreenQuad) {
    for (int filter : {GL_NEAREST, GL_LINEAR}) {
        gt_expect e = make_expect(64);
        gt_c_api_quad_scene(&e, GL_MIRRORED_REPEAT, filter);
        ASSERT_EQ(e.error, "");
        std::uint8_t texels[8 * 8 * 3];
        for (int k = 0; k < 8 * 8 * 3; ++k)
            texels[k] = static_cast<std::uint8_t>((k * 37 + 11) & 255);
        gt::ref::Sampler smp;
        smp.wrap_s = smp.wrap_t = GL_MIRRORED_REPEAT;
        smp.min_filter = smp.mag_filter = filter;
        gt::ref::Expectation analytic(64, 64);
        gt::ref::expect_fullscreen_quad(
            analytic,
            std::make_shared<const gt::ref::Texture>(gt::ref::make_texture_2d(8, 8, 3, texels)),
            smp, {-1.5, -1.5}, {2.5, 2.5});
        // Every pixel: the quad's outline lies on pixel edges, outside every centre. The two
        // paths interpolate s, t differently (barycentric in the rasterizer, a plane from the
        // origin here): coordinates up to 2.5 agree to ~1e-15, times at most 255 per texel
        // of weight change: 1e-6 is far above that and far below anything visible.
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                for (int c = 0; c < 4; ++c)
                    ASSERT_NEAR(e.impl.ideal(x, y)[c], analytic.ideal(x, y)[c], 1e-6)
                        << x << ", " << y << " channel " << c;
                // The bounds may differ (the rasterizer grants snapping slack the analytic map
                // has no reason to), but the scene's must contain the analytic ones in RGB.
                // Alpha differs by definition: the scene's GL_REPLACE on an RGB texture keeps
                // the fragment's alpha, exact (table 3.22); the analytic path's is the texel's.
                glm::u8vec4 lo, hi, alo, ahi;
                e.impl.byte_bounds(x, y, lo, hi);
                analytic.byte_bounds(x, y, alo, ahi);
                for (int c = 0; c < 3; ++c) {
                    ASSERT_LE(lo[c], alo[c]) << x << ", " << y << " channel " << c;
                    ASSERT_GE(hi[c], ahi[c]) << x << ", " << y << " channel " << c;
                }
            }
    }
}

TEST(CApi, SceneCarriesRToA3DTexture) {
    // Texture coordinate r reaches the 3D texture through gt_ref_vertex and the scene, wrapped
    // by wrap_r: every pixel's ideal is level 0 filtered at its centre's (s, t, r) (magnified
    // everywhere: 4 and 8 texels over 64 pixels, 0.19 texel per pixel at most), computed here
    // straight from the sampler, not through the rasterizer. Tolerance as above.
    std::uint8_t texels[4 * 4 * 8 * 3];
    for (int k = 0; k < 4 * 4 * 8 * 3; ++k)
        texels[k] = static_cast<std::uint8_t>((k * 53 + 7) & 255);
    const gt::ref::Level level = gt::ref::make_level(4, 4, 8, GL_RGB, texels);
    for (int wrap : {GL_REPEAT, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT})
        for (int filter : {GL_NEAREST, GL_LINEAR}) {
            gt_expect e = make_expect(64);
            gt_c_api_volume_scene(&e, wrap, filter);
            ASSERT_EQ(e.error, "");
            gt::ref::Sampler smp;
            smp.wrap_s = smp.wrap_t = GL_CLAMP_TO_EDGE;
            smp.wrap_r = wrap;
            smp.min_filter = smp.mag_filter = filter;
            for (int y = 0; y < 64; ++y)
                for (int x = 0; x < 64; ++x) {
                    const double s = (x + 0.5) / 64, t = (y + 0.5) / 64;
                    const gt::ref::Color want =
                        gt::ref::filter_level(level, smp, 3, filter, {s, t, 1.5 * s - 0.25});
                    for (int c = 0; c < 3; ++c)
                        ASSERT_NEAR(e.impl.ideal(x, y)[c], want[c], 1e-6)
                            << x << ", " << y << " channel " << c << " wrap "
                            << gt::ref::token_name(wrap) << " " << gt::ref::token_name(filter);
                }
        }
}

TEST(CApi, PerVertexLatitudesActAsTheirLargestSetOnTheScene) {
    // A primitive takes the largest of its vertices' latitudes: the same bounds, pixel for
    // pixel, as that largest set with gt_ref_scene_*_latitude; and they do widen the bounds
    // (without them some pixel's range is narrower), so the fields are read at all.
    gt_expect per_vertex = make_expect(48), scene_level = make_expect(48), none = make_expect(48);
    gt_c_api_latitude_scene(&per_vertex, 1);
    gt_c_api_latitude_scene(&scene_level, 0);
    gt_c_api_latitude_scene(&none, -1);
    ASSERT_EQ(per_vertex.error, "");
    ASSERT_EQ(scene_level.error, "");
    int narrower_without = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x) {
            ASSERT_EQ(per_vertex.impl.is_set(x, y), scene_level.impl.is_set(x, y));
            if (!per_vertex.impl.is_set(x, y)) continue;
            glm::u8vec4 lo, hi, slo, shi, nlo, nhi;
            per_vertex.impl.byte_bounds(x, y, lo, hi);
            scene_level.impl.byte_bounds(x, y, slo, shi);
            none.impl.byte_bounds(x, y, nlo, nhi);
            for (int c = 0; c < 4; ++c) {
                ASSERT_EQ(lo[c], slo[c]) << x << ", " << y << " channel " << c;
                ASSERT_EQ(hi[c], shi[c]) << x << ", " << y << " channel " << c;
                narrower_without += nlo[c] > lo[c] || nhi[c] < hi[c];
            }
        }
    EXPECT_GT(narrower_without, 0);
}

TEST(CApi, BadInputIsReportedWithTheReason) {
    gt_expect e = make_expect(16);
    gt_c_api_quad_scene(&e, 0x1234, GL_LINEAR);
    EXPECT_NE(e.error.find("wrap mode 0x1234 is not known"), std::string::npos) << e.error;
    gt_expect f = make_expect(16);
    const unsigned char texel[3] = {1, 2, 3};
    gt_ref_texture *bad = gt_ref_texture_image(GL_TEXTURE_2D, GL_RGB, 0, 1, 1, texel);
    EXPECT_EQ(bad, nullptr);
    gt_ref_sampler smp = gt_ref_sampler_defaults();
    smp.min_filter = GL_NEAREST;
    gt_expect_texture_2d(&f, 0, 0, bad, &smp, 0.5, 0.5, 0.1, 0, 0, 0.1);
    EXPECT_EQ(f.error, "reference: texture could not be made: texture: size 0x1x1 is not positive");

    // A base level the texture does not have is an error, not a read past its levels.
    gt_expect g = make_expect(16);
    gt_ref_texture *one = gt_ref_texture_image(GL_TEXTURE_2D, GL_RGB, 1, 1, 1, texel);
    smp.base_level = 3;
    gt_expect_texture_2d(&g, 0, 0, one, &smp, 0.5, 0.5, 0.1, 0, 0, 0.1);
    EXPECT_EQ(g.error, "texture incomplete: no image at base level 3");
    gt_ref_texture_free(one);

    // A negative or non-finite per-vertex latitude is refused by name.
    gt_expect h = make_expect(16);
    double identity[16];
    gt_ref_matrix_identity(identity);
    const float clear[4] = {0, 0, 0, 1};
    gt_ref_scene *scene = gt_ref_scene_begin(&h, clear, identity, identity);
    gt_ref_vertex v[3] = {gt_ref_vertex_at(-1, -1, 0, 1), gt_ref_vertex_at(1, -1, 0, 1),
                          gt_ref_vertex_at(0, 1, 0, 1)};
    v[1].position_error = -1;
    gt_ref_scene_triangle(scene, v);
    gt_ref_scene_end(scene);
    EXPECT_EQ(h.error, "reference: a position latitude must be finite, >= 0");
}

// texture2DLod in a vertex shader: at LOD 0 GL magnifies, so the mag filter decides; a quarter
// texel off a centre GL_LINEAR blends 3/4 and 1/4, GL_NEAREST reads the texel; the interval
// holds the ideal and stays within the two texels. A higher LOD reads the next level.
TEST(CApi, ExplicitLodLookupFollowsTheMagFilterAtLodZero) {
    gt_expect e = make_expect(16);
    const unsigned char lum[4] = {0, 200, 40, 120}; // 2 x 2, rows bottom-up
    gt_ref_texture *tex = gt_ref_texture_glu_mipmaps(GL_TEXTURE_2D, GL_LUMINANCE, 2, 2, 1, lum);
    gt_ref_sampler smp = gt_ref_sampler_defaults(); // GL_NEAREST_MIPMAP_LINEAR
    smp.wrap_s = smp.wrap_t = GL_CLAMP_TO_EDGE;
    double v[4], lo[4], hi[4];
    const double s = 0.375, t = 0.25; // texel (0, 0) centre + a quarter texel in s
    smp.mag_filter = GL_LINEAR;
    gt_ref_texture_lookup_lod(&e, tex, &smp, s, t, 0.0, v, lo, hi);
    ASSERT_EQ(e.error, "");
    EXPECT_NEAR(v[0], (0.75 * 0 + 0.25 * 200) / 255.0, 1e-12);
    EXPECT_LE(lo[0], v[0]);
    EXPECT_GE(hi[0], v[0]);
    EXPECT_GE(lo[0], 0.0);
    EXPECT_LE(hi[0], 200 / 255.0);
    smp.mag_filter = GL_NEAREST;
    gt_ref_texture_lookup_lod(&e, tex, &smp, s, t, 0.0, v, lo, hi);
    EXPECT_NEAR(v[0], 0.0, 1e-12);
    EXPECT_LT(hi[0], 25 / 255.0);
    // LOD 1: the 1x1 level, the four texels' mean (GLU's box filter).
    gt_ref_texture_lookup_lod(&e, tex, &smp, s, t, 1.0, v, lo, hi);
    EXPECT_NEAR(v[0], 90 / 255.0, 1.0 / 255);
    EXPECT_EQ(e.error, "");
    gt_ref_texture_free(tex);
}

// gt_ref_scene_position_latitude: a white triangle whose right edge runs down the middle of a
// 16 x 16 image (window x = 8, pixel centres 0.5 either side). Snapping alone (0.088 pixel)
// leaves both neighbours certain; an object error e under an identity projection moves a vertex
// by e * 8 pixels per axis, so e = 0.06 (0.48 pixel along x and y: 0.68 in all) makes both
// columns either colour. The vertex shader's move widens coverage as snapping does.
TEST(CApi, PositionLatitudeWidensCoverageByItsWindowDistance) {
    const float clear[4] = {0, 0, 0, 1};
    double identity[16];
    gt_ref_matrix_identity(identity);
    gt_ref_vertex v[3] = {};
    const double corners[3][2] = {{-1, -1}, {0, -1}, {0, 3}};
    for (int k = 0; k < 3; ++k) {
        v[k].position[0] = corners[k][0], v[k].position[1] = corners[k][1], v[k].position[3] = 1;
        for (int c = 0; c < 4; ++c)
            v[k].color[c] = 1;
    }
    for (double error : {0.0, 0.06}) {
        gt_expect e = make_expect(16);
        gt_ref_scene *scene = gt_ref_scene_begin(&e, clear, identity, identity);
        gt_ref_scene_position_latitude(scene, error);
        gt_ref_scene_triangle(scene, v);
        gt_ref_scene_end(scene);
        ASSERT_EQ(e.error, "");
        glm::u8vec4 lo, hi;
        e.impl.byte_bounds(7, 2, lo, hi); // inside, 0.5 from the edge
        EXPECT_EQ(hi.r, 255);
        EXPECT_EQ(lo.r, error == 0.0 ? 255 : 0) << "error " << error;
        e.impl.byte_bounds(8, 2, lo, hi); // outside, 0.5 from the edge
        EXPECT_EQ(lo.r, 0);
        EXPECT_EQ(hi.r, error == 0.0 ? 0 : 255) << "error " << error;
        e.impl.byte_bounds(10, 2, lo, hi); // 2.5 outside: certain either way
        EXPECT_EQ(hi.r, 0);
    }
    gt_expect bad = make_expect(16);
    gt_ref_scene *scene = gt_ref_scene_begin(&bad, clear, identity, identity);
    gt_ref_scene_position_latitude(scene, -1.0);
    gt_ref_scene_end(scene);
    EXPECT_NE(bad.error.find("position latitude"), std::string::npos) << bad.error;
}

// ---- gt_ref_texture_set_level: a chain uploaded level by level (slide "Mipmaps") ----------

namespace {
// level k of a chain: every texel the same colour, (40 k + 10, 200 - 30 k, 17 k), so the level a
// sample read is the colour it returns.
std::vector<unsigned char> solid_level(int k, int width, int height) {
    std::vector<unsigned char> rgb;
    for (int n = 0; n < width * height; ++n)
        rgb.insert(rgb.end(),
                   {static_cast<unsigned char>(40 * k + 10),
                    static_cast<unsigned char>(200 - 30 * k), static_cast<unsigned char>(17 * k)});
    return rgb;
}
glm::dvec3 solid_color(int k) {
    return {40.0 * k + 10, 200.0 - 30 * k, 17.0 * k};
}

// An 8x4 texture with levels 0..3 (8x4, 4x2, 2x1, 1x1) set one call a level; level `skip`
// left out, level `wrong` given as wrong_w x wrong_h.
gt_ref_texture *chain_8x4(int skip = -1, int wrong = -1, int wrong_w = 0, int wrong_h = 0) {
    gt_ref_texture *tex =
        gt_ref_texture_image(GL_TEXTURE_2D, GL_RGB, 8, 4, 1, solid_level(0, 8, 4).data());
    for (int k = 1, w = 4, h = 2; k <= 3; ++k, w = std::max(w / 2, 1), h = std::max(h / 2, 1)) {
        if (k == skip) continue;
        const int lw = k == wrong ? wrong_w : w, lh = k == wrong ? wrong_h : h;
        gt_ref_texture_set_level(tex, k, lw, lh, solid_level(k, lw, lh).data());
    }
    return tex;
}

// The ideal at one pixel sampled at lambda (rho = 2^lambda along x; the base is 8 wide).
glm::dvec4 sample_at_lambda(gt_ref_texture *tex, gt_ref_sampler smp, double lambda,
                            std::string *error = nullptr) {
    gt_expect e = make_expect(1);
    gt_expect_texture_2d(&e, 0, 0, tex, &smp, 0.3, 0.6, std::exp2(lambda) / 8, 0, 0, 0);
    if (error) *error = e.error;
    return e.error.empty() ? e.impl.ideal(0, 0) : glm::dvec4(-1);
}
} // namespace

TEST(CApiSetLevel, EachLevelIsReadWhereLambdaChoosesIt) {
    gt_ref_texture *tex = chain_8x4();
    gt_ref_sampler smp = gt_ref_sampler_defaults();
    smp.min_filter = GL_NEAREST_MIPMAP_NEAREST;
    // d = ceil(lambda + 1/2) - 1 (GL 2.1 eq. 3.19): lambda 0.25 -> 0, 1.25 -> 1, 1.75 -> 2;
    // beyond q = 3 the last level.
    const std::pair<double, int> cases[] = {{0.25, 0}, {1.25, 1}, {1.75, 2}, {2.9, 3}, {6.0, 3}};
    for (auto [lambda, level] : cases) {
        std::string error;
        const glm::dvec4 c = sample_at_lambda(tex, smp, lambda, &error);
        ASSERT_EQ(error, "") << lambda;
        EXPECT_EQ(glm::dvec3(c), solid_color(level)) << "lambda " << lambda;
    }
    // Trilinear between levels 1 and 2 at lambda 1.25: 3/4 of level 1, 1/4 of level 2.
    smp.min_filter = GL_LINEAR_MIPMAP_LINEAR;
    const glm::dvec4 c = sample_at_lambda(tex, smp, 1.25);
    const glm::dvec3 want = 0.75 * solid_color(1) + 0.25 * solid_color(2);
    for (int ch = 0; ch < 3; ++ch)
        EXPECT_NEAR(c[ch], want[ch], 1e-9) << ch;
    gt_ref_texture_free(tex);
}

TEST(CApiSetLevel, ANonPowerOfTwoChainHalvesRoundingDown) {
    // 5x3, 2x1, 1x1 (GL 2.0: floor, at least 1) is complete; 3x2 at level 1 (rounded up) is not.
    gt_ref_texture *tex =
        gt_ref_texture_image(GL_TEXTURE_2D, GL_RGB, 5, 3, 1, solid_level(0, 5, 3).data());
    gt_ref_texture_set_level(tex, 1, 2, 1, solid_level(1, 2, 1).data());
    gt_ref_texture_set_level(tex, 2, 1, 1, solid_level(2, 1, 1).data());
    gt_ref_sampler smp = gt_ref_sampler_defaults();
    smp.min_filter = GL_NEAREST_MIPMAP_NEAREST;
    std::string error;
    EXPECT_EQ(glm::dvec3(sample_at_lambda(tex, smp, 9.0, &error)), solid_color(2)) << error;
    gt_ref_texture_set_level(tex, 1, 3, 2, solid_level(1, 3, 2).data()); // replaces level 1
    sample_at_lambda(tex, smp, 0.9, &error);
    EXPECT_EQ(error, "texture incomplete: level 1 is 3x2, mipmapping needs 2x1");
    gt_ref_texture_free(tex);
}

TEST(CApiSetLevel, AnIncompleteChainIsRefusedNamingTheLevel) {
    gt_ref_sampler smp = gt_ref_sampler_defaults();
    smp.min_filter = GL_LINEAR_MIPMAP_LINEAR;
    std::string error;
    gt_ref_texture *gap = chain_8x4(/*skip=*/2);
    sample_at_lambda(gap, smp, 0.5, &error);
    EXPECT_EQ(error, "texture incomplete: min filter GL_LINEAR_MIPMAP_LINEAR needs level 2 "
                     "(2x1), which has no image");
    gt_ref_texture *wrong = chain_8x4(-1, /*wrong=*/1, 4, 4);
    sample_at_lambda(wrong, smp, 0.5, &error);
    EXPECT_EQ(error, "texture incomplete: level 1 is 4x4, mipmapping needs 4x2");
    gt_ref_texture *short_chain =
        gt_ref_texture_image(GL_TEXTURE_2D, GL_RGB, 8, 4, 1, solid_level(0, 8, 4).data());
    gt_ref_texture_set_level(short_chain, 1, 4, 2, solid_level(1, 4, 2).data());
    sample_at_lambda(short_chain, smp, 0.5, &error);
    EXPECT_EQ(error, "texture incomplete: min filter GL_LINEAR_MIPMAP_LINEAR needs level 2 "
                     "(2x1), the texture has 2 levels");

    // Only the levels the sampler can read count (GL 2.1 section 3.8.10: base .. q): a
    // non-mipmapped min filter reads the base level alone, GL_TEXTURE_MAX_LEVEL 1 stops at 1,
    // and from base level 2 the wrong level 1 lies below the chain.
    smp.min_filter = GL_LINEAR;
    EXPECT_EQ(glm::dvec3(sample_at_lambda(gap, smp, 2.0, &error)), solid_color(0)) << error;
    smp.min_filter = GL_NEAREST_MIPMAP_NEAREST;
    smp.max_level = 1;
    EXPECT_EQ(glm::dvec3(sample_at_lambda(gap, smp, 5.0, &error)), solid_color(1)) << error;
    smp.max_level = 1000;
    smp.base_level = 2;
    EXPECT_EQ(glm::dvec3(sample_at_lambda(wrong, smp, 0.0, &error)), solid_color(2)) << error;
    EXPECT_EQ(glm::dvec3(sample_at_lambda(wrong, smp, 3.0, &error)), solid_color(3)) << error;
    // A base level left without an image.
    smp.base_level = 2;
    sample_at_lambda(gap, smp, 0.0, &error);
    EXPECT_EQ(error, "texture incomplete: no image at base level 2");
    gt_ref_texture_free(gap);
    gt_ref_texture_free(wrong);
    gt_ref_texture_free(short_chain);
}

TEST(CApiSetLevel, ABadCallMakesTheTextureReportItAtItsNextUse) {
    const unsigned char texel[6] = {1, 2, 3, 4, 5, 6};
    gt_ref_sampler smp = gt_ref_sampler_defaults();
    smp.min_filter = GL_NEAREST;
    auto first_use = [&](gt_ref_texture *tex) {
        std::string error;
        sample_at_lambda(tex, smp, 0.0, &error);
        gt_ref_texture_free(tex);
        return error;
    };
    auto rgb_1x1 = [&] { return gt_ref_texture_image(GL_TEXTURE_2D, GL_RGB, 1, 1, 1, texel); };
    const std::string prefix = "reference: texture could not be made: gt_ref_texture_set_level";

    gt_ref_texture *tex = rgb_1x1();
    gt_ref_texture_set_level(tex, 15, 1, 1, texel);
    gt_ref_texture_set_level(tex, 1, 1, 1, texel); // a good call after a bad one: still bad
    EXPECT_EQ(first_use(tex), prefix + "(level 15, 1x1): set_level: level 15 is outside 0..14 "
                                       "(log2 of GL_MAX_TEXTURE_SIZE 16384)");
    tex = rgb_1x1();
    gt_ref_texture_set_level(tex, -1, 1, 1, texel);
    EXPECT_NE(first_use(tex).find("level -1 is outside 0..14"), std::string::npos);
    tex = rgb_1x1();
    gt_ref_texture_set_level(tex, 1, 0, 1, texel);
    EXPECT_EQ(first_use(tex), prefix + "(level 1, 0x1): texture: size 0x1x1 is not positive");
    tex = rgb_1x1();
    gt_ref_texture_set_level(tex, 1, 1, 1, nullptr);
    EXPECT_EQ(first_use(tex), prefix + "(level 1, 1x1): no texels");
    tex = gt_ref_texture_image(GL_TEXTURE_1D, GL_RGB, 2, 1, 1, texel);
    gt_ref_texture_set_level(tex, 1, 1, 2, texel);
    EXPECT_EQ(first_use(tex), prefix + "(level 1, 1x2): set_level: a GL_TEXTURE_1D level is one "
                                       "texel high, not 2");
    tex = gt_ref_texture_image(GL_TEXTURE_3D, GL_RGB, 1, 1, 1, texel);
    gt_ref_texture_set_level(tex, 1, 1, 1, texel);
    EXPECT_EQ(first_use(tex), prefix + "(level 1, 1x1): set_level: the texture is "
                                       "GL_TEXTURE_3D, not GL_TEXTURE_1D or GL_TEXTURE_2D");
    // A texture that could not be made keeps its own reason.
    gt_ref_texture *none = gt_ref_texture_image(GL_TEXTURE_2D, GL_RGB, 0, 1, 1, texel);
    gt_ref_texture_set_level(none, 1, 1, 1, texel);
    EXPECT_EQ(first_use(none),
              "reference: texture could not be made: texture: size 0x1x1 is not positive");
}
