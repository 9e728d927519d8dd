// Numerical stress against Mesa (the driver GALLIUM_DRIVER names), each sweep one test: texture
// coordinates far from the origin (2^k, k = 0..24, REPEAT and MIRRORED_REPEAT: where float32
// GL loses the fraction, and whether the reference's coordinate error models it), extreme
// minification and magnification on an 8192-wide texture, grazing angles toward 90 degrees,
// LOD bias to +-16 and beyond, 1x1 textures, NPOT images through GLU, cube map directions on
// edges and corners and the zero vector. Every pixel must lie inside the bounds, and the
// reference's ideal and bounds must be finite everywhere. Each sweep's rows (pixels, outside,
// worst |GL - ideal|, mean width of the allowed interval) go to the Markdown file
// GT_STRESS_REPORT names; tests/stress_report.sh runs both drivers into docs/stress_report.md.
#include "backend.hpp"
#include "gl_state.hpp"
#include "random_tiles.hpp"
#include "ref/cube_map.hpp"
#include "ref/filter.hpp"
#include "ref/gl_tokens.hpp"
#include "ref/mipmap.hpp"
#include "ref/projective.hpp"
#include "ref/scene.hpp"
#include "verify.hpp"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using gt::ref::Color;
using gt::ref::ColorRange;
using gt::ref::ProjectiveMap;
using gt::ref::Sampler;

constexpr int kTile = 16;

// ---- the report -----------------------------------------------------------------------------

struct Row {
    std::string what;
    long pixels = 0, outside = 0, non_finite = 0;
    double worst = 0, width = 0; // max |GL - ideal|; mean (hi - lo + 1) bytes over R, G, B
};
struct Sweep {
    std::string name, note;
    std::vector<Row> rows;
};
std::vector<Sweep> &sweeps() {
    static std::vector<Sweep> s;
    return s;
}
std::string renderer; // while a context is current: gl_renderer() and gl_version()

class ReportEnvironment : public ::testing::Environment {
  public:
    void TearDown() override {
        const char *path = std::getenv("GT_STRESS_REPORT");
        if (!path || sweeps().empty()) return;
        std::ofstream out(path);
        out << "## " << renderer << "\n\n";
        for (const Sweep &s : sweeps()) {
            out << "### " << s.name << "\n\n" << s.note << "\n\n";
            out << "| case | pixels | outside | non-finite | worst \\|GL - ideal\\| | mean "
                   "allowed bytes |\n|---|---|---|---|---|---|\n";
            for (const Row &r : s.rows) {
                char line[512];
                std::snprintf(line, sizeof line, "| %s | %ld | %ld | %ld | %.2f | %.2f |\n",
                              r.what.c_str(), r.pixels, r.outside, r.non_finite, r.worst, r.width);
                out << line;
            }
            out << "\n";
        }
    }
};
const auto *const kReport = ::testing::AddGlobalTestEnvironment(new ReportEnvironment);

// Verifies `region` of image against the model over it; the model is asked directly too, for
// non-finite ideals or bounds (the Expectation would turn them into bytes).
Row check(const std::string &what, const gt::ref::PixelModel &model, const gt::Image &image, int x0,
          int y0, int w, int h) {
    Row r;
    r.what = what;
    for (int y = y0; y < y0 + h; ++y)
        for (int x = x0; x < x0 + w; ++x) {
            ++r.pixels;
            const Color ideal = model.ideal(x, y);
            const ColorRange b = model.bounds(x, y);
            bool finite = true, out = false;
            for (int c = 0; c < 4; ++c) {
                finite = finite && std::isfinite(ideal[c]) && std::isfinite(b.lo[c]) &&
                         std::isfinite(b.hi[c]);
                const int v = image.pixel(x, y)[c];
                const double lo = std::ceil(b.lo[c]), hi = std::floor(b.hi[c]);
                out = out || v < lo || v > hi;
                if (std::isfinite(ideal[c])) r.worst = std::max(r.worst, std::abs(v - ideal[c]));
                if (c < 3) r.width += std::min(hi, 255.0) - std::max(lo, 0.0) + 1;
            }
            r.non_finite += !finite;
            r.outside += out;
        }
    r.width /= 3.0 * std::max(1L, r.pixels);
    return r;
}

void expect_clean(const Row &r) {
    EXPECT_EQ(r.outside, 0) << r.what;
    EXPECT_EQ(r.non_finite, 0) << r.what;
}

class Stress : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        ctx_ = gt::make_egl_context(false);
        llvmpipe_ = gt::gl_renderer().find("llvmpipe") != std::string::npos;
        renderer = gt::gl_renderer() + ", " + gt::gl_version();
    }
    static void TearDownTestSuite() { ctx_.reset(); }

    struct Tile {
        std::string what;
        std::shared_ptr<gt::ref::Texture> texture;
        Sampler sampler;
        ProjectiveMap map; // in window coordinates of the tile's place
    };

    // Tiles of kTile x kTile in rows of `per_row`: rendered, verified, one report row each.
    static std::vector<Row> run(std::vector<Tile> &tiles, int per_row) {
        const int rows = (static_cast<int>(tiles.size()) + per_row - 1) / per_row;
        const int w = per_row * kTile, h = rows * kTile;
        ctx_->resize(w, h);
        std::vector<gt::GlTile> gl;
        for (size_t k = 0; k < tiles.size(); ++k)
            gl.push_back({tiles[k].texture.get(), &tiles[k].sampler, &tiles[k].map,
                          static_cast<int>(k % per_row) * kTile,
                          static_cast<int>(k / per_row) * kTile, kTile, kTile});
        const gt::Image image = gt::gl_render_tiles(gl, w, h, *ctx_);
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        std::vector<Row> out;
        for (size_t k = 0; k < tiles.size(); ++k) {
            const gt::ref::ProjectiveTexture model(tiles[k].texture, tiles[k].sampler,
                                                   tiles[k].map);
            out.push_back(check(tiles[k].what, model, image, gl[k].x0, gl[k].y0, kTile, kTile));
        }
        return out;
    }

    // s = s0 + ds_dx (x - x0), t = t0 + dt_dy (y - y0) at pixel centres of the tile at (x0, y0).
    static ProjectiveMap ramp(double s0, double ds_dx, double t0, double dt_dy, int x0, int y0) {
        ProjectiveMap m;
        m.s = {ds_dx, 0, s0 - ds_dx * (x0 + 0.5)};
        m.t = {0, dt_dy, t0 - dt_dy * (y0 + 0.5)};
        return m;
    }
    static int x0_of(size_t k, int per_row) { return static_cast<int>(k % per_row) * kTile; }
    static int y0_of(size_t k, int per_row) { return static_cast<int>(k / per_row) * kTile; }

    static void record(const std::string &name, const std::string &note, std::vector<Row> rows) {
        for (const Row &r : rows)
            expect_clean(r);
        sweeps().push_back({name, note, std::move(rows)});
    }

    static std::unique_ptr<gt::HeadlessContext> ctx_;
    static bool llvmpipe_;
};
std::unique_ptr<gt::HeadlessContext> Stress::ctx_;
bool Stress::llvmpipe_ = false;

std::shared_ptr<gt::ref::Texture> random_rgba(std::mt19937 &rng, int w, int h) {
    return gt::random_tiles::random_mip_texture(rng, GL_RGBA, w, h);
}

const char *short_name(int token) {
    switch (token) {
    case GL_REPEAT:
        return "REPEAT";
    case GL_MIRRORED_REPEAT:
        return "MIRRORED_REPEAT";
    case GL_NEAREST:
        return "NEAREST";
    case GL_LINEAR:
        return "LINEAR";
    case GL_NEAREST_MIPMAP_NEAREST:
        return "NEAREST_MIPMAP_NEAREST";
    case GL_LINEAR_MIPMAP_LINEAR:
        return "LINEAR_MIPMAP_LINEAR";
    default:
        return "?";
    }
}

// ---- the sweeps -------------------------------------------------------------------------------

// s and t offset by 2^k, two pixels per texel of a 16x16 texture (u moves 1/2 texel a pixel).
// float32 holds s to 2^(k - 23): from k = 20 the fraction is coarser than a texel (1/16), and
// at k = 24 s is an even integer. The reference's coordinate error (precision.hpp,
// kPlaneEvaluation) grows with |s| the same way, so the bounds widen to the texels the lost
// fraction could name: the mean allowed interval shows where.
TEST_F(Stress, FarFromTheOrigin) {
    std::mt19937 rng(31);
    const auto tex = random_rgba(rng, 16, 16);
    std::vector<Tile> tiles;
    const int per_row = 10;
    for (int k = 0; k <= 24; ++k)
        for (int wrap : {GL_REPEAT, GL_MIRRORED_REPEAT})
            for (int filter : {GL_NEAREST, GL_LINEAR}) {
                Tile t;
                const size_t i = tiles.size();
                t.texture = tex;
                t.sampler.wrap_s = t.sampler.wrap_t = wrap;
                t.sampler.min_filter = t.sampler.mag_filter = filter;
                const double off = std::ldexp(1.0, k);
                t.map = ramp(off + 0.3, 1.0 / 32, off + 0.55, 1.0 / 32, x0_of(i, per_row),
                             y0_of(i, per_row));
                t.what =
                    "2^" + std::to_string(k) + " " + short_name(wrap) + " " + short_name(filter);
                tiles.push_back(t);
            }
    record("Texture coordinates far from the origin",
           "s and t = 2^k + a fraction, 2 pixels per texel of a 16x16 texture. float32 keeps "
           "2^(k-23): from k = 20 less than a texel; the bounds widen with the reference's "
           "coordinate error (kPlaneEvaluation |s|), so GL stays inside.",
           run(tiles, per_row));
}

// One texel to 4096 pixels up to 8192 texels to a pixel, on an 8192 x 2 texture with its 14
// levels, under the two extreme mipmap filters.
TEST_F(Stress, ExtremeMinificationAndMagnification) {
    std::mt19937 rng(32);
    const auto tex = random_rgba(rng, 8192, 2);
    std::vector<Tile> tiles;
    const int per_row = 8;
    for (int m = -12; m <= 13; ++m)
        for (int filter : {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR}) {
            Tile t;
            const size_t i = tiles.size();
            t.texture = tex;
            t.sampler.min_filter = filter;
            t.sampler.mag_filter = filter == GL_NEAREST_MIPMAP_NEAREST ? GL_NEAREST : GL_LINEAR;
            const double texels_per_pixel = std::ldexp(1.0, m);
            t.map =
                ramp(0.37, texels_per_pixel / 8192, 0.4, 0.0, x0_of(i, per_row), y0_of(i, per_row));
            t.what = "2^" + std::to_string(m) + " texels a pixel, " + short_name(filter);
            tiles.push_back(t);
        }
    record("Extreme minification and magnification",
           "An 8192x2 texture (14 levels), s moving 2^m texels a pixel, m = -12..13 (lambda "
           "clamped at the last level from m = 13).",
           run(tiles, per_row));
}

// A textured floor seen at angle theta from its normal: along the view the footprint grows
// as 1 / cos(theta), and q varies across the tile as perspective makes it. Isotropic and
// N = 16 anisotropic (softpipe filters anisotropically only with a LINEAR mip filter).
TEST_F(Stress, GrazingAngles) {
    std::mt19937 rng(33);
    const auto tex = random_rgba(rng, 64, 64);
    std::vector<Tile> tiles;
    const int per_row = 8;
    const double angles[] = {0, 30, 60, 75, 80, 85, 88, 89, 89.5, 89.9};
    for (double angle : angles)
        for (double n : {1.0, 16.0}) {
            Tile t;
            const size_t i = tiles.size();
            const int x0 = x0_of(i, per_row), y0 = y0_of(i, per_row);
            t.texture = tex;
            t.sampler.min_filter = GL_LINEAR_MIPMAP_LINEAR;
            t.sampler.max_anisotropy = n;
            const double stretch = 1 / std::cos(angle * 3.14159265358979323846 / 180);
            // Q from 0.8 to 1.2 along y, 1 at the tile's centre (xc, yc), where s = 0.2 moves
            // 0.5 texels a pixel along x and t = 0.3 stretch texels along y (dt/dy = T_y - t g).
            const double g = 0.4 / kTile, xc = x0 + kTile / 2.0, yc = y0 + kTile / 2.0;
            const double ty = stretch / 64 + 0.3 * g;
            ProjectiveMap m;
            m.q = {0, g, 1 - g * yc};
            m.s = {0.5 / 64, 0, 0.2 - 0.5 / 64 * xc};
            m.t = {0, ty, 0.3 - ty * yc};
            t.map = m;
            char what[96];
            std::snprintf(what, sizeof what, "%g degrees, %.1f texels a pixel, N = %g", angle,
                          stretch, n);
            t.what = what;
            tiles.push_back(t);
        }
    record("Grazing angles",
           "A 64x64 texture, LINEAR_MIPMAP_LINEAR, 1/cos(theta) texels a pixel along y with q "
           "from 0.8 to 1.2 across the tile; isotropic and N = 16.",
           run(tiles, per_row));
}

// GL_TEXTURE_LOD_BIAS from -100 to 100: clamped to GL_MAX_TEXTURE_LOD_BIAS = 16, and the
// result to the levels there are.
TEST_F(Stress, LodBias) {
    std::mt19937 rng(34);
    const auto tex = random_rgba(rng, 64, 64);
    std::vector<Tile> tiles;
    const int per_row = 8;
    for (double bias : {-100.0, -17.0, -16.0, -8.0, -1.0, 0.0, 1.0, 8.0, 16.0, 17.0, 100.0})
        for (int filter : {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR}) {
            Tile t;
            const size_t i = tiles.size();
            t.texture = tex;
            t.sampler.min_filter = filter;
            t.sampler.lod_bias = bias;
            t.map = ramp(0.1, 1.7 / 64, 0.2, 1.3 / 64, x0_of(i, per_row), y0_of(i, per_row));
            char what[64];
            std::snprintf(what, sizeof what, "bias %g, %s", bias, short_name(filter));
            t.what = what;
            tiles.push_back(t);
        }
    record("LOD bias", "A 64x64 texture at about 1.7 texels a pixel, biased from -100 to 100.",
           run(tiles, per_row));
}

// A 1x1 texture under every wrap mode and filter pair, magnified and minified.
TEST_F(Stress, OneByOneTextures) {
    std::mt19937 rng(35);
    const auto tex = random_rgba(rng, 1, 1);
    std::vector<Tile> tiles;
    const int per_row = 8;
    const int wraps[] = {GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER};
    for (int wrap : wraps)
        for (int min : gt::random_tiles::kMinFilters)
            for (double scale : {0.125, 8.0}) {
                Tile t;
                const size_t i = tiles.size();
                t.texture = tex;
                t.sampler.wrap_s = t.sampler.wrap_t = wrap;
                t.sampler.min_filter = min;
                t.sampler.mag_filter = scale < 1 ? GL_LINEAR : GL_NEAREST;
                t.sampler.border = Color(200, 30, 90, 255);
                t.map = ramp(-0.3, scale, 0.6, scale, x0_of(i, per_row), y0_of(i, per_row));
                t.what = gt::ref::token_name(wrap) + " " + gt::ref::token_name(min) +
                         (scale < 1 ? " magnified" : " minified");
                tiles.push_back(t);
            }
    record("1x1 textures",
           "Every wrap mode and min filter, 8 pixels a texel and 8 texels a "
           "pixel (border colour (200, 30, 90, 255)).",
           run(tiles, per_row));
}

// NPOT images through gluBuild2DMipmaps (resampled to GLU's power of two, then halved), read
// minified: GL's chain and the reference's glu_build_mipmaps must agree.
TEST_F(Stress, NpotThroughGlu) {
    std::mt19937 rng(36);
    const int sizes[][2] = {{5, 3}, {100, 37}, {257, 1}, {1, 129}, {63, 65}, {640, 480}};
    const int per_row = 6;
    std::vector<Tile> tiles;
    std::vector<std::vector<std::uint8_t>> images;
    for (const auto &wh : sizes)
        for (int filter : {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR}) {
            const int w = wh[0], h = wh[1];
            std::vector<std::uint8_t> data(static_cast<size_t>(w) * h * 4);
            for (auto &b : data)
                b = static_cast<std::uint8_t>(rng() & 255);
            Tile t;
            const size_t i = tiles.size();
            t.texture = std::make_shared<gt::ref::Texture>(
                gt::ref::glu_build_mipmaps(GL_TEXTURE_2D, GL_RGBA, w, h, 1, data.data()));
            t.sampler.min_filter = filter;
            const gt::ref::Level &base = t.texture->level(0);
            t.map = ramp(0.11, 3.0 / base.width, 0.23, 2.0 / base.height, x0_of(i, per_row),
                         y0_of(i, per_row));
            t.what = std::to_string(w) + "x" + std::to_string(h) +
                     " (GLU: " + std::to_string(base.width) + "x" + std::to_string(base.height) +
                     "), " + short_name(filter);
            tiles.push_back(t);
            images.push_back(std::move(data));
        }
    // GL builds the chain itself: the tiles' textures are uploaded by gluBuild2DMipmaps, not
    // from the reference's levels, so draw them here.
    const int w = per_row * kTile,
              h = static_cast<int>((tiles.size() + per_row - 1) / per_row) * kTile;
    ctx_->resize(w, h);
    gt::gl_window_coordinates(w, h);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    std::vector<GLuint> names(tiles.size());
    glGenTextures(static_cast<GLsizei>(names.size()), names.data());
    for (size_t k = 0; k < tiles.size(); ++k) {
        glBindTexture(GL_TEXTURE_2D, names[k]);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        const int sw = sizes[k / 2][0], sh = sizes[k / 2][1];
        gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, sw, sh, GL_RGBA, GL_UNSIGNED_BYTE,
                          images[k].data());
        gt::gl_apply_sampler(GL_TEXTURE_2D, tiles[k].sampler);
        gt::gl_draw_projective_quad(tiles[k].map, x0_of(k, per_row), y0_of(k, per_row), kTile,
                                    kTile);
    }
    const gt::Image image = ctx_->read_pixels();
    glDeleteTextures(static_cast<GLsizei>(names.size()), names.data());
    glDisable(GL_TEXTURE_2D);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    std::vector<Row> rows;
    for (size_t k = 0; k < tiles.size(); ++k) {
        const gt::ref::ProjectiveTexture model(tiles[k].texture, tiles[k].sampler, tiles[k].map);
        rows.push_back(
            check(tiles[k].what, model, image, x0_of(k, per_row), y0_of(k, per_row), kTile, kTile));
    }
    record("NPOT images through GLU",
           "gluBuild2DMipmaps of random NPOT images (GLU resamples to its nearest power of two), "
           "read at 2-3 texels a pixel of the base.",
           std::move(rows));
}

// Cube map directions on face edges, on cube corners and the zero vector, constant over a
// quad (so no LOD: rho = 0) with GL_NEAREST and GL_LINEAR: every tied face is accepted, and
// r = 0, for which GL defines nothing, must accept anything but keep finite bounds.
TEST_F(Stress, CubeEdgesCornersAndTheZeroVector) {
    std::mt19937 rng(37);
    auto tex = std::make_shared<gt::ref::Texture>();
    tex->target = GL_TEXTURE_CUBE_MAP;
    tex->base_format = GL_RGBA;
    tex->faces.resize(6);
    std::vector<std::vector<std::uint8_t>> client(6);
    for (int f = 0; f < 6; ++f) {
        client[f].resize(8 * 8 * 4);
        for (auto &b : client[f])
            b = static_cast<std::uint8_t>(rng() & 255);
        tex->faces[f].push_back(gt::ref::make_level(8, 8, 1, GL_RGBA, client[f].data()));
    }
    struct Direction {
        const char *what;
        glm::dvec3 r;
    };
    const Direction directions[] = {
        {"edge +X/+Y", {1, 1, 0.3}},
        {"edge -X/+Z", {-1, 0.2, 1}},
        {"edge +Y/-Z", {0.4, 1, -1}},
        {"corner (1, 1, 1)", {1, 1, 1}},
        {"corner (-1, 1, -1)", {-1, 1, -1}},
        {"corner (-1, -1, -1)", {-1, -1, -1}},
        {"near corner (1, 1, 1 - 2^-20)", {1, 1, 1 - std::ldexp(1.0, -20)}},
        {"zero vector", {0, 0, 0}},
        {"tiny (2^-60, 0, 0)", {std::ldexp(1.0, -60), 0, 0}},
        {"huge (2^60, 1, 1)", {std::ldexp(1.0, 60), 1, 1}},
    };
    const int per_row = 5;
    std::vector<Row> rows;
    for (int filter : {GL_NEAREST, GL_LINEAR}) {
        const int count = static_cast<int>(std::size(directions));
        const int w = per_row * kTile, h = (count + per_row - 1) / per_row * kTile;
        ctx_->resize(w, h);
        gt::gl_window_coordinates(w, h);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        GLuint name = 0;
        glGenTextures(1, &name);
        glBindTexture(GL_TEXTURE_CUBE_MAP, name);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        for (int f = 0; f < 6; ++f)
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + static_cast<GLenum>(f), 0, GL_RGBA, 8, 8,
                         0, GL_RGBA, GL_UNSIGNED_BYTE, client[f].data());
        gt::ref::SceneState state;
        gt::ref::SceneUnit &u = state.units[0];
        u.enabled = true;
        u.texture = tex;
        u.env.mode = GL_REPLACE;
        u.sampler.wrap_s = u.sampler.wrap_t = u.sampler.wrap_r = GL_CLAMP_TO_EDGE;
        u.sampler.min_filter = u.sampler.mag_filter = filter;
        gt::gl_apply_sampler(GL_TEXTURE_CUBE_MAP, u.sampler);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        glEnable(GL_TEXTURE_CUBE_MAP);
        auto scene = std::make_shared<gt::ref::Scene>(gt::ref::Viewport{0, 0, w, h}, Color(0.0));
        for (int k = 0; k < count; ++k) {
            const int x0 = x0_of(k, per_row), y0 = y0_of(k, per_row);
            const glm::dvec3 r = directions[k].r;
            glTexCoord3d(r.x, r.y, r.z);
            glRecti(x0, y0, x0 + kTile, y0 + kTile);
            gt::ref::RasterVertex v[4];
            const int xs[4] = {x0, x0 + kTile, x0 + kTile, x0},
                      ys[4] = {y0, y0, y0 + kTile, y0 + kTile};
            for (int i = 0; i < 4; ++i) {
                v[i].clip = {2.0 * xs[i] / w - 1, 2.0 * ys[i] / h - 1, 0, 1};
                for (int a = 0; a < 4; ++a)
                    v[i].attr[gt::ref::kColorAttribute + a] = 255;
                for (int a = 0; a < 3; ++a)
                    v[i].attr[gt::ref::texcoord_attribute(0) + a] = r[a];
                v[i].attr[gt::ref::texcoord_attribute(0) + 3] = 1;
            }
            scene->add_quad(v, state);
        }
        glDisable(GL_TEXTURE_CUBE_MAP);
        const gt::Image image = ctx_->read_pixels();
        glDeleteTextures(1, &name);
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        for (int k = 0; k < count; ++k)
            // Inside the quad only: its edges border the clear colour.
            rows.push_back(check(std::string(directions[k].what) + ", " + short_name(filter),
                                 *scene, image, x0_of(k, per_row) + 1, y0_of(k, per_row) + 1,
                                 kTile - 2, kTile - 2));
    }
    record("Cube map directions on edges, corners and the zero vector",
           "An 8x8 cube map, GL_CLAMP_TO_EDGE, one direction per quad (no LOD). Ties accept "
           "every tied face; r = 0 (undefined in GL) accepts any texel with finite bounds.",
           std::move(rows));
}

} // namespace
