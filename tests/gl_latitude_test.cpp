// Every latitude constant of the reference pinned from both sides, on the driver GALLIUM_DRIVER
// names (docs/reference.md, "How tight the bounds are"):
//  (a) a Mesa render that needs the constant: it lies inside the bounds, and where the driver
//      is the one that needs it, the test also asserts that it lies beyond what half the
//      constant would allow (computed from the constant's value at the time of writing);
//  (b) a GL state perturbed just beyond the constant (a texture-matrix-like shift of the
//      coordinates, a LOD bias, a MIN_LOD, a texel or colour one step off, a vertex moved), on
//      a scene built so that only that latitude decides: the render must fall outside the
//      declared state's bounds, while an unperturbed control tile of the same frame passes.
// Each perturbation lies between once and twice its latitude (sized from literal values, not
// from precision.hpp), so doubling any one constant makes its (b) test fail, and halving it
// its (a) test where a render can show it; tests/latitude_sweep.sh checks both by patching
// each constant in a scratch copy.
#include "backend.hpp"
#include "gl_state.hpp"
#include "ref/filter.hpp"
#include "ref/gl_tokens.hpp"
#include "ref/llvmpipe_profile.hpp"
#include "ref/projective.hpp"
#include "ref/scene.hpp"
#include "verify.hpp"

#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace {

using gt::ref::Color;
using gt::ref::Level;
using gt::ref::ProjectiveMap;
using gt::ref::Sampler;
using gt::ref::Texel;
using gt::ref::Texture;

// The constants' values when these scenes were sized (precision.hpp, raster.hpp, texenv.hpp,
// anisotropic.hpp), literal on purpose: a patched constant moves the bounds, not the scenes.
constexpr double kNominalLod = 0.0861 / 2 + 1.0 / 512; // kLodPrecision
constexpr double kNominalMipWeight = 1.0 / 256;        // kMipWeightPrecision

constexpr int kTile = 16, kTilesPerRow = 4, kFrame = kTile * kTilesPerRow;

// ---- textures and maps ------------------------------------------------------------------------

Level level_of(int w, int h, const std::function<int(int, int)> &value) {
    Level l;
    l.width = w;
    l.height = h;
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const auto v = static_cast<std::uint8_t>(value(i, j));
            l.texels.push_back(Texel(v, v, v, 255));
        }
    return l;
}

std::shared_ptr<Texture> texture_of(std::vector<Level> levels) {
    auto t = std::make_shared<Texture>();
    t->target = GL_TEXTURE_2D;
    t->base_format = GL_RGBA;
    t->faces.push_back(std::move(levels));
    return t;
}

// A full chain from 64x64 whose level l is the constant value(l): the filter's position does
// not matter, only which levels are read and how they are weighed.
std::shared_ptr<Texture> constant_levels(const std::function<int(int)> &value) {
    std::vector<Level> levels;
    for (int l = 0, s = 64; s >= 1; ++l, s /= 2)
        levels.push_back(level_of(s, s, [&](int, int) { return value(l); }));
    return texture_of(std::move(levels));
}

// (s, t) constant over the tile: every pixel reads the same place, lambda = -inf unless the
// LOD clamps fix it.
ProjectiveMap constant_map(double s, double t) {
    ProjectiveMap m;
    m.s = {0, 0, s};
    m.t = {0, 0, t};
    return m;
}

// s = s0 + ds_dx (x - x0) across the tile, t constant: only u varies, so every rho the spec
// allows is the one value ds_dx * width and lambda is exactly log2 of it (lod.hpp).
ProjectiveMap s_ramp(double s0, double ds_dx, double t, int x0) {
    ProjectiveMap m;
    m.s = {ds_dx, 0, s0 - ds_dx * x0};
    m.t = {0, 0, t};
    return m;
}

// ---- one frame of tiles -----------------------------------------------------------------------

struct Tile {
    std::shared_ptr<Texture> texture;
    Sampler sampler;
    std::function<ProjectiveMap(int x0, int y0)> map; // of the tile's window origin
};

int tile_x0(size_t k) {
    return static_cast<int>(k % kTilesPerRow) * kTile;
}
int tile_y0(size_t k) {
    return static_cast<int>(k / kTilesPerRow) * kTile;
}

struct TileResult {
    long outside = 0;
    double worst = 0; // max |GL - ideal| over the tile's channels
    int value = 0;    // GL's red channel at the tile's centre pixel
    double ideal = 0; // the ideal red there
    int lo = 0, hi = 0;
};

class Latitude : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        ctx_ = gt::make_egl_context(false);
        ctx_->resize(kFrame, kFrame);
        llvmpipe_ = gt::gl_renderer().find("llvmpipe") != std::string::npos;
        std::printf("%s\n", gt::gl_renderer().c_str());
    }
    static void TearDownTestSuite() { ctx_.reset(); }

    // Draws `drawn` in GL and verifies each tile against `declared` (same count).
    static std::vector<TileResult> run(const std::vector<Tile> &declared,
                                       const std::vector<Tile> &drawn) {
        EXPECT_EQ(declared.size(), drawn.size());
        std::vector<ProjectiveMap> maps;
        std::vector<gt::GlTile> tiles;
        maps.reserve(drawn.size());
        for (size_t k = 0; k < drawn.size(); ++k)
            maps.push_back(drawn[k].map(tile_x0(k), tile_y0(k)));
        for (size_t k = 0; k < drawn.size(); ++k)
            tiles.push_back({drawn[k].texture.get(), &drawn[k].sampler, &maps[k], tile_x0(k),
                             tile_y0(k), kTile, kTile});
        const gt::Image image = gt::gl_render_tiles(tiles, kFrame, kFrame, *ctx_);
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        gt::ref::Expectation e(kFrame, kFrame);
        for (int y = 0; y < kFrame; ++y)
            for (int x = 0; x < kFrame; ++x)
                e.set_color(x, y, Color(0.0), "clear colour");
        for (size_t k = 0; k < declared.size(); ++k)
            gt::ref::expect_projective(e, declared[k].texture, declared[k].sampler,
                                       declared[k].map(tile_x0(k), tile_y0(k)), tile_x0(k),
                                       tile_y0(k), kTile, kTile);
        return results(e, image, declared.size(), kTile);
    }

    static std::vector<TileResult> results(const gt::ref::Expectation &e, const gt::Image &image,
                                           size_t count, int tile) {
        std::vector<TileResult> r(count);
        const int per_row = kFrame / tile;
        for (size_t k = 0; k < count; ++k) {
            const int x0 = static_cast<int>(k % per_row) * tile;
            const int y0 = static_cast<int>(k / per_row) * tile;
            for (int y = y0; y < y0 + tile; ++y)
                for (int x = x0; x < x0 + tile; ++x) {
                    glm::u8vec4 lo, hi;
                    e.byte_bounds(x, y, lo, hi);
                    bool out = false;
                    for (int c = 0; c < 4; ++c) {
                        const int v = image.pixel(x, y)[c];
                        out = out || v < lo[c] || v > hi[c];
                        r[k].worst = std::max(r[k].worst, std::abs(v - e.ideal(x, y)[c]));
                    }
                    r[k].outside += out;
                }
            const int cx = x0 + tile / 2, cy = y0 + tile / 2;
            glm::u8vec4 lo, hi;
            e.byte_bounds(cx, cy, lo, hi);
            r[k].value = image.pixel(cx, cy)[0];
            r[k].ideal = e.ideal(cx, cy)[0];
            r[k].lo = lo[0];
            r[k].hi = hi[0];
        }
        return r;
    }

    static void print(const char *what, const std::vector<TileResult> &r) {
        for (size_t k = 0; k < r.size(); ++k)
            std::printf("  %s tile %zu: GL %d, ideal %.4f, allowed [%d, %d], worst |GL - ideal| "
                        "%.4f, %ld pixels outside\n",
                        what, k, r[k].value, r[k].ideal, r[k].lo, r[k].hi, r[k].worst,
                        r[k].outside);
    }

    static std::unique_ptr<gt::HeadlessContext> ctx_;
    static bool llvmpipe_;
};
std::unique_ptr<gt::HeadlessContext> Latitude::ctx_;
bool Latitude::llvmpipe_ = false;

constexpr long kTilePixels = kTile * kTile;

// ---- kLodPrecision ------------------------------------------------------------------------------

// Levels alternate black and white, so the result is 255 times lambda's distance from the
// even level below: a lambda error shows 255-fold.
int alternating(int level) {
    return level % 2 ? 255 : 0;
}

Sampler nearest_mipmap_linear() {
    Sampler s;
    s.min_filter = GL_NEAREST_MIPMAP_LINEAR;
    s.mag_filter = GL_NEAREST;
    return s;
}

// (a) llvmpipe's lambda = 0.5 fast_log2(rho^2) errs most (0.0861 / 2 = 0.0431) where rho^2's
// mantissa is 1/ln 2 (precision.hpp); rho^2 = 2^e / ln 2 puts every pixel there, at lambda =
// e/2 + 0.2644: 11 of the 12.5 bytes kLodPrecision grants at this contrast.
TEST_F(Latitude, LlvmpipesLog2NeedsTheLodPrecision) {
    const auto tex = constant_levels(alternating);
    std::vector<Tile> tiles;
    for (int e : {1, 3, 5}) {
        const double ds_dx = std::sqrt(std::ldexp(1.0, e) / std::log(2.0)) / 64;
        tiles.push_back({tex, nearest_mipmap_linear(),
                         [ds_dx](int x0, int) { return s_ramp(0.125, ds_dx, 0.5, x0); }});
    }
    const auto r = run(tiles, tiles);
    print("log2", r);
    for (const TileResult &t : r) {
        EXPECT_EQ(t.outside, 0);
        // Half of kLodPrecision would allow 255 * (kLodPrecision / 2 + kMipWeightPrecision) +
        // the mip lerp's and the framebuffer's 0.5 each; llvmpipe needs more.
        if (llvmpipe_) {
            EXPECT_GT(t.worst, 255 * (kNominalLod / 2 + kNominalMipWeight) + 1.0);
        }
    }
}

// (b) rho = 2 exactly (fast_log2 and log2f are exact at powers of two): lambda = 1. A LOD bias
// of +-0.07 (1.55 times kLodPrecision; Mesa rounds it to 18/256) moves GL's lambda beyond
// kLodPrecision + kMipWeightPrecision and 255 * 0.0703 = 17.9 bytes past the ideal, outside the
// 12.5 + 1 the bounds allow, inside the 24.9 that twice kLodPrecision would.
TEST_F(Latitude, LodBiasBeyondTheLodPrecisionIsRejected) {
    const auto tex = constant_levels(alternating);
    auto ramp = [](int x0, int) { return s_ramp(0.125, 2.0 / 64, 0.5, x0); };
    const Tile declared{tex, nearest_mipmap_linear(), ramp};
    std::vector<Tile> drawn(3, declared);
    drawn[0].sampler.lod_bias = 0.07f;
    drawn[1].sampler.lod_bias = -0.07f;
    const auto r = run(std::vector<Tile>(3, declared), drawn);
    print("bias", r);
    EXPECT_EQ(r[0].outside, kTilePixels);
    EXPECT_EQ(r[1].outside, kTilePixels);
    EXPECT_EQ(r[2].outside, 0); // the control
}

// ---- kMipWeightPrecision ---------------------------------------------------------------------

// MIN_LOD = MAX_LOD fixes lambda without a log2 (both drivers take it as given), so only the
// weight between levels 0 (black) and 1 (white) varies.
Sampler fixed_lod(Sampler s, double lambda) {
    s.min_lod = s.max_lod = static_cast<float>(lambda);
    return s;
}

// (b) lambda 0.5 declared: 127.5, [126, 129] allowed (255 / 256 for the weight, 0.5 for the mip
// lerp, 0.5 for the framebuffer). Drawn at 0.5 +- 3/256: both drivers write 130 and 125, outside,
// and inside the [125, 130] of twice kMipWeightPrecision.
TEST_F(Latitude, MinLodBeyondTheMipWeightPrecisionIsRejected) {
    const auto tex = constant_levels(alternating);
    auto map = [](int, int) { return constant_map(0.3, 0.3); };
    const Tile declared{tex, fixed_lod(nearest_mipmap_linear(), 0.5), map};
    std::vector<Tile> drawn(3, declared);
    drawn[0].sampler = fixed_lod(declared.sampler, 0.5 + 3.0 / 256);
    drawn[1].sampler = fixed_lod(declared.sampler, 0.5 - 3.0 / 256);
    const auto r = run(std::vector<Tile>(3, declared), drawn);
    print("min lod", r);
    EXPECT_EQ(r[0].outside, kTilePixels);
    EXPECT_EQ(r[1].outside, kTilePixels);
    EXPECT_EQ(r[2].outside, 0);
}

// ---- the arithmetic latitudes: kLinearArithmetic, kMipLerpArithmetic, kMipWeightPrecision,
// kFramebufferRounding --------------------------------------------------------------------------

// Level 0: 200 201 / 201 202 (bilinear 200 + fu + fv), level 1: 74. At (s, t) = (0.5, 0.5) the
// LINEAR weights are exactly 1/2: llvmpipe's 8.8 lerps (a + ((w (b - a) 128 + 16384) >> 15))
// round each odd half up, rows 200.5 -> 201 and 201.5 -> 202, the column 201.5 -> 202: 202
// where the ideal is 201, every half-unit of kLinearArithmetic + kFramebufferRounding used.
std::shared_ptr<Texture> rounding_texture() {
    const int values[4] = {200, 201, 201, 202};
    return texture_of({level_of(2, 2, [&](int i, int j) { return values[j * 2 + i]; }),
                       level_of(1, 1, [](int, int) { return 74; })});
}

// (a) Tile 0: LINEAR alone, 202 against 201 (bound 1.008). Tile 1: LINEAR_MIPMAP_LINEAR at
// lambda = 1.99/256, which llvmpipe truncates to the weight 1/256 (0.99/256 short), and its
// level lerp 202 + (1 * (74 - 202)) / 256 rounds -0.5 up to 0: 202 where the ideal is
// 201 (1 - tau) + 74 tau = 200.0128, 1.987 off, within 0.03 of the bound 2.016 that kLinear,
// kMipLerp, kMipWeight and the framebuffer add up to: halving any one of them leaves it out.
TEST_F(Latitude, LlvmpipesRoundingsNeedEveryArithmeticLatitude) {
    const auto tex = rounding_texture();
    auto map = [](int, int) { return constant_map(0.5, 0.5); };
    Sampler linear;
    linear.min_filter = linear.mag_filter = GL_LINEAR;
    Sampler trilinear = linear;
    trilinear.min_filter = GL_LINEAR_MIPMAP_LINEAR;
    trilinear = fixed_lod(trilinear, 1.99 / 256);
    const std::vector<Tile> tiles = {{tex, linear, map}, {tex, trilinear, map}};
    const auto r = run(tiles, tiles);
    print("roundings", r);
    EXPECT_EQ(r[0].outside, 0);
    EXPECT_EQ(r[1].outside, 0);
    if (llvmpipe_) {
        EXPECT_EQ(r[0].value, 202);
        EXPECT_EQ(r[1].value, 202);
        EXPECT_NEAR(r[1].ideal, 200.0128, 1e-3);
        // The llvmpipe profile predicts both bytes (llvmpipe_profile.hpp).
        for (size_t k = 0; k < tiles.size(); ++k)
            EXPECT_EQ(gt::ref::llvmpipe::sample(*tex, tiles[k].sampler, map(0, 0), 8, 8)[0], 202.0);
    }
}

// (b) kLinearArithmetic: texels 100 | 101 at the LINEAR weight 0.625: ideal 100.625, bound
// [99.62, 101.63] (1/256 for the sub-texel position, 0.5, 0.5). The texture drawn one step up
// (101 | 102) gives 101.625, written 102 by both drivers: outside, and inside the 102.13 of
// twice kLinearArithmetic (or twice kFramebufferRounding).
TEST_F(Latitude, TexelsOneStepOffUnderLinearAreRejected) {
    auto two = [](int a) {
        return texture_of({level_of(2, 2, [a](int i, int) { return a + i; })});
    };
    Sampler linear;
    linear.min_filter = linear.mag_filter = GL_LINEAR;
    auto map = [](int, int) { return constant_map(0.5625, 0.25); };
    const Tile declared{two(100), linear, map};
    const std::vector<Tile> drawn = {{two(101), linear, map}, declared};
    const auto r = run(std::vector<Tile>(2, declared), drawn);
    print("linear", r);
    EXPECT_EQ(r[0].outside, kTilePixels);
    EXPECT_EQ(r[1].outside, 0);
}

// (b) kMipLerpArithmetic: levels 100 and 101 under NEAREST_MIPMAP_LINEAR at lambda 0.625 (160
// / 256, exact in both drivers): 100.625 allowed to [99.62, 101.63]; the levels drawn one step
// up give 101.625, written 102.
TEST_F(Latitude, LevelsOneStepOffBetweenMipLevelsAreRejected) {
    auto levels = [](int a) { return constant_levels([a](int l) { return l == 1 ? a + 1 : a; }); };
    auto map = [](int, int) { return constant_map(0.3, 0.3); };
    const Sampler s = fixed_lod(nearest_mipmap_linear(), 0.625);
    const Tile declared{levels(100), s, map};
    const std::vector<Tile> drawn = {{levels(101), s, map}, declared};
    const auto r = run(std::vector<Tile>(2, declared), drawn);
    print("mip lerp", r);
    EXPECT_EQ(r[0].outside, kTilePixels);
    EXPECT_EQ(r[1].outside, 0);
}

// ---- kSubTexel
// -------------------------------------------------------------------------------------

// (b) NEAREST on columns alternating 0 and 255 (4 texels), every pixel 1.25/256 texel beside
// the edge between texels k - 1 and k: only texel k is allowed (kSubTexel = 1/256, the
// coordinate error is 2^-17 texel here). Drawn shifted by 1.5/256 across the edge (s and the
// shift dyadic, so both drivers compute u exactly), GL reads texel k - 1: outside, and inside
// twice kSubTexel. Both directions.
TEST_F(Latitude, ShiftsBeyondTheSubTexelLatitudeAreRejected) {
    const auto tex = texture_of({level_of(4, 4, [](int i, int) { return i % 2 ? 255 : 0; })});
    Sampler nearest;
    nearest.min_filter = nearest.mag_filter = GL_NEAREST;
    auto at = [](double u) { return [u](int, int) { return constant_map(u / 4, 0.5); }; };
    const double d = 1.25 / 256, shift = 1.5 / 256;
    const std::vector<Tile> declared = {
        {tex, nearest, at(2 + d)}, {tex, nearest, at(1 - d)}, {tex, nearest, at(2 + d)}};
    const std::vector<Tile> drawn = {
        {tex, nearest, at(2 + d - shift)}, {tex, nearest, at(1 - d + shift)}, declared[2]};
    const auto r = run(declared, drawn);
    print("sub-texel", r);
    EXPECT_EQ(r[0].outside, kTilePixels);
    EXPECT_EQ(r[1].outside, kTilePixels);
    EXPECT_EQ(r[2].outside, 0);
}

// ---- kPlaneEvaluation, kDivision --------------------------------------------------------------

// Far from the origin the interpolated coordinate's error dominates: at s just below 4096 on a
// 64-texel texture, ProjectiveMap::coordinate_error is (2 kPlaneEvaluation + kDivision) |s| =
// 17 * 2^-23 * 4095 s-units = 34 ulps of s (2^-12, 1/64 texel), plus kSubTexel (1/4 ulp):
// 34.24 ulps either way. A pixel 35 ulps right of the edge between texel 63 (255) and 0 (0)
// may read texels 0 and 1 (both 0), not 63. s is a float there and the planes are constant, so both
// drivers read exactly the s drawn (a0 = s, no rounding; q = 1).
constexpr double kFarEdge = 4095.0; // u = 64 * 4095: texel 0 to its right, 63 to its left
constexpr double kFarUlp = 1.0 / 4096;
// Texel 63 (mod 4: 3) white, 0 to 2 black: the interval around u = 35/64 reaches texel 1 on the
// right but must not reach texel 63 on the left.
std::shared_ptr<Texture> far_texture() {
    return texture_of({level_of(64, 1, [](int i, int) { return i % 4 == 3 ? 255 : 0; })});
}

std::vector<TileResult>
far_shift(const std::function<std::vector<TileResult>(const std::vector<Tile> &,
                                                      const std::vector<Tile> &)> &run,
          double shift_ulps) {
    const auto tex = far_texture();
    Sampler nearest;
    nearest.min_filter = nearest.mag_filter = GL_NEAREST;
    auto at = [](double s) { return [s](int, int) { return constant_map(s, 0.5); }; };
    const double s = kFarEdge + 35 * kFarUlp;
    const Tile declared{tex, nearest, at(s)};
    const std::vector<Tile> drawn = {{tex, nearest, at(s - shift_ulps * kFarUlp)}, declared};
    return run(std::vector<Tile>(2, declared), drawn);
}

// (b) kDivision: drawn 36 ulps left (1 ulp past the edge): outside 34.24, inside the 36.25 of
// twice kDivision. kDivision is 1/17 of the coordinate error, so only such a fine step shows it.
TEST_F(Latitude, ShiftsBeyondTheDivisionLatitudeAreRejected) {
    const auto r = far_shift(run, 36);
    print("division", r);
    EXPECT_EQ(r[0].outside, kTilePixels);
    EXPECT_EQ(r[1].outside, 0);
}

// (b) kPlaneEvaluation: drawn 60 ulps left: outside 34.24, inside the 66.2 of twice
// kPlaneEvaluation.
TEST_F(Latitude, ShiftsBeyondThePlaneEvaluationLatitudeAreRejected) {
    const auto r = far_shift(run, 60);
    print("plane evaluation", r);
    EXPECT_EQ(r[0].outside, kTilePixels);
    EXPECT_EQ(r[1].outside, 0);
}

// ---- scenes: raster.hpp's snapping and float interpolation, texenv.hpp's latitude
// ----------------

struct SceneQuad {
    glm::dvec2 lo, hi;               // window coordinates
    glm::dvec4 color{255.0};         // 8-bit units, every corner
    glm::dvec4 texcoord{0, 0, 0, 1}; // every corner: constant
};

struct SceneSetup {
    std::vector<SceneQuad> quads;
    gt::ref::SceneState state;
};

// A scene of axis-aligned quads in window coordinates over the frame, cleared to transparent
// black: the reference's Scene and GL's immediate mode, each quad a GL_QUADS with constant
// attributes.
class LatitudeScene : public Latitude {
  protected:
    static gt::Image draw(const SceneSetup &s) {
        gt::gl_window_coordinates(kFrame, kFrame);
        glDisable(GL_DITHER);
        glShadeModel(GL_SMOOTH);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        GLuint name = 0;
        const gt::ref::SceneUnit &u = s.state.units[0];
        if (u.enabled) {
            glGenTextures(1, &name);
            glBindTexture(GL_TEXTURE_2D, name);
            gt::gl_upload_levels(GL_TEXTURE_2D, *u.texture);
            gt::gl_apply_sampler(GL_TEXTURE_2D, u.sampler);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, u.env.mode);
            glEnable(GL_TEXTURE_2D);
        }
        for (const SceneQuad &q : s.quads) {
            const double xs[4] = {q.lo.x, q.hi.x, q.hi.x, q.lo.x};
            const double ys[4] = {q.lo.y, q.lo.y, q.hi.y, q.hi.y};
            glBegin(GL_QUADS);
            for (int v = 0; v < 4; ++v) {
                glColor4f(static_cast<float>(q.color.r / 255), static_cast<float>(q.color.g / 255),
                          static_cast<float>(q.color.b / 255), static_cast<float>(q.color.a / 255));
                glTexCoord4d(q.texcoord.x, q.texcoord.y, q.texcoord.z, q.texcoord.w);
                glVertex2d(xs[v], ys[v]);
            }
            glEnd();
        }
        glDisable(GL_TEXTURE_2D);
        if (name) glDeleteTextures(1, &name);
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        return ctx_->read_pixels();
    }

    static gt::ref::Expectation expect(const SceneSetup &s) {
        const gt::ref::Viewport vp{0, 0, kFrame, kFrame};
        auto scene = std::make_shared<gt::ref::Scene>(vp, Color(0.0));
        for (const SceneQuad &q : s.quads) {
            const double xs[4] = {q.lo.x, q.hi.x, q.hi.x, q.lo.x};
            const double ys[4] = {q.lo.y, q.lo.y, q.hi.y, q.hi.y};
            gt::ref::RasterVertex v[4];
            for (int k = 0; k < 4; ++k) {
                v[k].clip = {2 * xs[k] / kFrame - 1, 2 * ys[k] / kFrame - 1, 0, 1};
                for (int a = 0; a < 4; ++a) {
                    // glColor4f's floats, in 8-bit units.
                    v[k].attr[gt::ref::kColorAttribute + a] =
                        255.0 * static_cast<double>(static_cast<float>(q.color[a] / 255));
                    v[k].attr[gt::ref::texcoord_attribute(0) + a] = q.texcoord[a];
                }
            }
            scene->add_quad(v, s.state);
        }
        gt::ref::Expectation e(kFrame, kFrame);
        e.set_model(0, 0, kFrame, kFrame, scene);
        return e;
    }

    // Draws `drawn`, verifies against `declared`; results per 16x16 tile.
    static std::vector<TileResult> run_scene(const SceneSetup &declared, const SceneSetup &drawn,
                                             int tiles) {
        const gt::Image image = draw(drawn);
        return results(expect(declared), image, static_cast<size_t>(tiles), kTile);
    }
};

// A quad exactly over tile k of the 4 x 4 grid.
SceneQuad tile_quad(int k) {
    SceneQuad q;
    q.lo = {tile_x0(static_cast<size_t>(k)), tile_y0(static_cast<size_t>(k))};
    q.hi = q.lo + glm::dvec2(kTile);
    return q;
}

// (b) kSnapPerAxis (raster.hpp's coverage slack, sqrt(2) * 2^-4 = 0.088 pixel): quads over tiles
// 0 and 1 declared with their right and top edges 0.1 pixel short of the pixel centres at
// x = 15.5 and y = 15.5 of the tile (so those pixels stay clear), drawn 0.05 beyond the centres
// (0.15 pixel out: GL covers them). Outside; inside twice the slack (0.177). Tile 2 the control.
TEST_F(LatitudeScene, VerticesBeyondTheSnappingLatitudeAreRejected) {
    SceneSetup declared;
    for (int k = 0; k < 3; ++k)
        declared.quads.push_back(tile_quad(k));
    declared.quads[0].hi.x -= 0.6; // right edge at 15.4 in the tile
    declared.quads[1].hi.y -= 0.6; // top edge at 15.4
    declared.quads[2].hi -= glm::dvec2(0.6);
    SceneSetup drawn = declared;
    drawn.quads[0].hi.x += 0.15;
    drawn.quads[1].hi.y += 0.15;
    const auto r = run_scene(declared, drawn, 3);
    print("snapping", r);
    EXPECT_EQ(r[0].outside, kTile); // the right column of the tile
    EXPECT_EQ(r[1].outside, kTile); // its top row
    EXPECT_EQ(r[2].outside, 0);
}

// (b) kFloatInterpolationUlps (raster.hpp): a scene's texcoord far from the origin, constant over
// a quad, is N / D perspective-correct, each plane with 16 float32 roundings of its terms (|s|
// and 1), then divided by q (16 + 16 more, and kDivision): 66 u |s| = 66 ulps of s at s just
// below 4096, plus kSubTexel: 66.2 ulps, a texel and 2 ulps. A pixel at 67 ulps (in texel 1)
// may read texels 0 to 2, not 63. Drawn 99 ulps left (texel 63): outside, inside the 130.2 of
// twice the roundings.
TEST_F(LatitudeScene, TexcoordsBeyondTheFloatInterpolationLatitudeAreRejected) {
    SceneSetup declared;
    gt::ref::SceneUnit &u = declared.state.units[0];
    u.enabled = true;
    u.texture = far_texture();
    u.sampler.min_filter = u.sampler.mag_filter = GL_NEAREST;
    u.env.mode = GL_REPLACE;
    for (int k = 0; k < 2; ++k) {
        declared.quads.push_back(tile_quad(k));
        declared.quads[k].texcoord = {kFarEdge + 67 * kFarUlp, 0.5, 0, 1};
    }
    SceneSetup drawn = declared;
    drawn.quads[0].texcoord.x -= 99 * kFarUlp;
    const auto r = run_scene(declared, drawn, 2);
    print("float interpolation", r);
    EXPECT_EQ(r[0].outside, kTilePixels);
    EXPECT_EQ(r[1].outside, 0);
}

// ---- texenv.hpp: kTexEnvFloatArithmetic, kTexEnvProductRounding --------------------------------

// A 2x1 texture under the unit's environment, read with NEAREST at its texel centres: texel 0
// by quad 0 (the perturbed one), texel 1 by quad 1 (the control).
SceneSetup texenv_scene(int mode, int texel0, int texel1, double color0, double color1) {
    SceneSetup s;
    gt::ref::SceneUnit &u = s.state.units[0];
    u.enabled = true;
    const int values[2] = {texel0, texel1};
    u.texture = texture_of({level_of(2, 1, [&](int i, int) { return values[i]; })});
    u.sampler.min_filter = u.sampler.mag_filter = GL_NEAREST;
    u.env.mode = mode;
    for (int k = 0; k < 2; ++k) {
        s.quads.push_back(tile_quad(k));
        const double c =
            255.0 * static_cast<double>(static_cast<float>((k ? color1 : color0) / 255));
        s.quads[k].color = {c, c, c, 255};
        s.quads[k].texcoord = {k ? 0.75 : 0.25, 0.5, 0, 1};
    }
    return s;
}

// (b) kTexEnvFloatArithmetic (1/1024): GL_ADD of texel 50 and a glColor of 100.5 + 1.6/1024
// in 8-bit units: 150.5 + 1.6/1024, where the bound's low end is that minus 0.5, the
// environment's 1/1024 and the colour's own 0.11/1024 (raster.hpp's 16 roundings of 100.5, the
// float colour's half ulps): 150 + 0.49/1024, so only 151. The colour drawn 2.1/1024 lower (a
// few float steps) sums to 150.5 - 0.5/1024, which both drivers write as 150: outside, inside
// twice kTexEnvFloatArithmetic.
TEST_F(LatitudeScene, ColoursBeyondTheTexEnvFloatLatitudeAreRejected) {
    const double declared = 100.5 + 1.6 / 1024, drawn = 100.5 - 0.5 / 1024;
    const auto r = run_scene(texenv_scene(GL_ADD, 50, 50, declared, declared),
                             texenv_scene(GL_ADD, 50, 50, drawn, declared), 2);
    print("texenv float", r);
    EXPECT_EQ(r[0].outside, kTilePixels);
    EXPECT_EQ(r[1].outside, 0);
}

// (b) kTexEnvProductRounding (128/255): GL_MODULATE of texel 24 by glColor 0.99 (252.45): 23.76,
// allowed up to 23.76 + 128/255 + 1/1024 + 0.5 = 24.76. The texel drawn one step up gives 24.75,
// which both drivers write as 25 (llvmpipe's 8-bit product (25 * 252 + 24 + 128) >> 8 too):
// outside, inside the 25.27 of twice the product rounding.
TEST_F(LatitudeScene, TexelsBeyondTheTexEnvProductLatitudeAreRejected) {
    const double c = 0.99 * 255;
    const auto r = run_scene(texenv_scene(GL_MODULATE, 24, 100, c, c),
                             texenv_scene(GL_MODULATE, 25, 100, c, c), 2);
    print("texenv product", r);
    EXPECT_EQ(r[0].outside, kTilePixels);
    EXPECT_EQ(r[1].outside, 0);
}

// ---- float_color_latitude, kFramebufferRounding: clear colours ---------------------------------

constexpr int kBlock = 8, kBlocks = (kFrame / kBlock) * (kFrame / kBlock);

// Half a float32 ulp of v, the latitude as written (precision.hpp), in 8-bit units.
double nominal_float_color_latitude(double v) {
    int e = 0;
    std::frexp(std::abs(v), &e);
    return std::ldexp(1.0, e - 25);
}
// The byte both drivers write for a float colour x (measured: gl_float_color_tests).
int gl_byte(float x) {
    return static_cast<int>(std::lrint(x * 255.0f));
}

struct Clear {
    float declared, drawn; // grey x, alpha 1
};

class LatitudeClear : public Latitude {
  protected:
    // Block k of 8x8 pixels cleared (glScissor, glClear) to clears[k].drawn, verified against
    // the clear colour clears[k].declared.
    static std::vector<TileResult> run_clears(const std::vector<Clear> &clears) {
        glEnable(GL_SCISSOR_TEST);
        for (size_t k = 0; k < clears.size(); ++k) {
            glScissor(static_cast<int>(k % 8) * kBlock, static_cast<int>(k / 8) * kBlock, kBlock,
                      kBlock);
            const float x = clears[k].drawn;
            glClearColor(x, x, x, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT);
        }
        glDisable(GL_SCISSOR_TEST);
        const gt::Image image = ctx_->read_pixels();
        gt::ref::Expectation e(kFrame, kFrame);
        for (int y = 0; y < kFrame; ++y)
            for (int x = 0; x < kFrame; ++x) {
                const size_t k = static_cast<size_t>(y / kBlock * 8 + x / kBlock);
                const double v = k < clears.size() ? 255.0 * clears[k].declared : 0.0;
                e.set_color(x, y, Color(v, v, v, 255), "clear colour");
            }
        return results(e, image, clears.size(), kBlock);
    }
};

// Float colours near the ties (k + 1/2) / 255, k in [128, 254] (v = 255 x in [128, 256),
// latitude 2^-17): the floats within two ulps of each tie, with v - (k + 1/2) and the byte GL
// writes.
struct NearTie {
    float x;
    double offset; // v - (k + 1/2), 8-bit units
    int byte;      // gl_byte(x)
    int k;
};
std::vector<NearTie> near_ties() {
    std::vector<NearTie> r;
    for (int k = 128; k <= 254; ++k) {
        float x = static_cast<float>((k + 0.5) / 255);
        x = std::nextafter(std::nextafter(x, 0.0f), 0.0f);
        for (int n = 0; n < 5; ++n, x = std::nextafter(x, 1.0f))
            r.push_back({x, 255.0 * static_cast<double>(x) - (k + 0.5), gl_byte(x), k});
    }
    return r;
}

// (a) float_color_latitude: where fl32(255 x) rounds onto the tie, both drivers round it to
// the even byte, the other side of the exact value: such colours lie within the latitude of the
// tie and need it. The test takes those that need more than half of it.
TEST_F(LatitudeClear, ColoursAtTiesNeedTheFloatColourLatitude) {
    std::vector<Clear> clears;
    for (const NearTie &n : near_ties()) {
        const int exact = n.offset > 0 ? n.k + 1 : n.k;
        const double used = std::abs(n.offset) / nominal_float_color_latitude(255.0 * n.x);
        if (n.byte != exact && used > 0.5 && clears.size() < 16) clears.push_back({n.x, n.x});
    }
    ASSERT_GE(clears.size(), 8u);
    const auto r = run_clears(clears);
    for (size_t k = 0; k < r.size(); ++k) {
        EXPECT_EQ(r[k].outside, 0) << k;
        EXPECT_EQ(r[k].value, gl_byte(clears[k].declared)) << k; // the measured rounding
    }
    std::printf("  %zu colours within (0.5, 1] of the latitude of a tie, written to the other "
                "side\n",
                clears.size());
}

// (b) float_color_latitude: a colour 1.1 to 1.9 latitudes above a tie may only be k + 1; its
// float neighbour below lies within the latitude under the tie and is written k. Outside,
// inside twice the latitude.
TEST_F(LatitudeClear, ColoursBeyondTheFloatColourLatitudeAreRejected) {
    std::vector<Clear> clears;
    for (const NearTie &n : near_ties()) {
        const double in_latitudes = n.offset / nominal_float_color_latitude(255.0 * n.x);
        const float below = std::nextafter(n.x, 0.0f);
        if (n.k % 2 == 0 && in_latitudes > 1.1 && in_latitudes < 1.9 && gl_byte(below) == n.k &&
            clears.size() < 8)
            clears.push_back({n.x, below});
    }
    ASSERT_GE(clears.size(), 4u);
    const size_t perturbed = clears.size();
    clears.push_back({0.5f, 0.5f}); // controls
    clears.push_back({0.3f, 0.3f});
    const auto r = run_clears(clears);
    for (size_t k = 0; k < r.size(); ++k)
        EXPECT_EQ(r[k].outside, k < perturbed ? kBlock * kBlock : 0) << k;
}

// (a) kFramebufferRounding: (k + 0.49) / 255 is written k, 0.49 off: half the rounding (0.25)
// would not allow it. (b) k / 255 drawn as (k + 1) / 255, a colour one step off: outside, inside
// twice the rounding.
TEST_F(LatitudeClear, FramebufferRoundingIsNeededAndOneStepOffIsRejected) {
    std::vector<Clear> clears;
    for (int k : {10, 100, 200})
        clears.push_back(
            {static_cast<float>((k + 0.49) / 255), static_cast<float>((k + 0.49) / 255)});
    const size_t needs = clears.size();
    for (int k : {10, 100, 200})
        clears.push_back({static_cast<float>(k / 255.0), static_cast<float>((k + 1) / 255.0)});
    const auto r = run_clears(clears);
    for (size_t k = 0; k < r.size(); ++k) {
        if (k < needs) {
            EXPECT_EQ(r[k].outside, 0) << k;
            EXPECT_GT(r[k].worst, 0.45) << k;
        } else {
            EXPECT_EQ(r[k].outside, kBlock * kBlock) << k;
        }
    }
}

// ---- anisotropic.hpp: the footprint's radius ---------------------------------------------------

// 16 texels per pixel along x, 2 along y, N = 16: N' = 8, lambda' = log2(16 / 8) = 1, so level 1
// is read with a footprint of 8 x 1 of its texels. Level 1 holds one white row, 16 (its center
// at v = 16.5); every other texel of every level is black. Pixel row y of the tile sits at
// v = y + 8.75 on level 1, 0.25 to 2.75 texels from the stripe. The criterion's hull reaches
// kappa * 1 + kappa * kReconstructionRadius + 1/256 = 2.005 texels across the footprint's
// minor axis: rows within that may show the stripe, the others must stay black.
std::shared_ptr<Texture> stripe_texture() {
    std::vector<Level> levels;
    for (int l = 0, s = 64; s >= 1; ++l, s /= 2)
        levels.push_back(level_of(s, s, [l](int, int j) { return l == 1 && j == 16 ? 255 : 0; }));
    return texture_of(std::move(levels));
}

Tile stripe_tile(double v_offset) {
    Sampler s;
    s.min_filter = GL_LINEAR_MIPMAP_LINEAR;
    s.mag_filter = GL_LINEAR;
    s.max_anisotropy = 16;
    return {stripe_texture(), s, [v_offset](int x0, int y0) {
                ProjectiveMap m;
                m.s = {0.25, 0, -0.25 * x0};
                // v on level 1 (32 texels) = y + 0.5 - y0 + 8.25 + v_offset.
                m.t = {0, 1.0 / 32, (8.25 + v_offset - y0) / 32};
                return m;
            }};
}

// (a) The stripe shows 1.25 texels away (row 9: both drivers' EWA, whose footprint is the pixel's
// blurred by a unit filter, M = J J^T + I, reads it at r^2 = 1.25^2 / 2 < 1): 23 where half
// the radius (1.004) would allow black only. (b) Drawn one texel off (the footprint misplaced),
// GL shows it 2.25 texels away (row 10): outside, inside the 4.006 of twice kappa or the 3.004
// of twice the reconstruction radius.
TEST_F(Latitude, AnisotropicFootprintNeedsItsRadiusAndAMisplacedOneIsRejected) {
    const Tile declared = stripe_tile(0);
    const auto r = run(std::vector<Tile>(2, declared), {stripe_tile(-1), declared});
    print("anisotropic", r);
    EXPECT_EQ(r[0].outside, kTile); // row 10
    EXPECT_EQ(r[1].outside, 0);
    // Row 9 of the control tile, 1.25 texels from the stripe, within the radius and not half of
    // it: the drawn value must exceed what black allows (the trilinear path's 1.5).
    const gt::Image image = ctx_->read_pixels();
    int row9 = 255;
    for (int x = 0; x < kTile; ++x)
        row9 = std::min<int>(row9, image.pixel(tile_x0(1) + x, 9)[0]);
    std::printf("  row 9, 1.25 texels from the stripe: GL >= %d\n", row9);
    EXPECT_GE(row9, 2);
}

} // namespace
