// Anisotropic filtering on Mesa (the driver GALLIUM_DRIVER names) against the reference's
// criterion (common/ref/anisotropic.hpp; EXT_texture_filter_anisotropic, GL 4.6 compatibility
// 8.14.1). One frame per GL_TEXTURE_MAX_ANISOTROPY_EXT value N in {1, 2, 4, 16}; only that
// token changes between frames. Each frame holds
//  - 13 grazing tiles: vertical stripes on a plane seen at a grazing angle (0.6-1 texel per
//    pixel across the stripes, 18-24 along them, in perspective), both orientations (Px > Py
//    and Py > Px), every min filter;
//  - 3 probe tiles, each built to show one departure of Mesa from the criterion;
//  - 128 random tiles: smooth random square textures with box mipmaps, wrap/filter/bias/LOD
//    state from a pool of 10 (llvmpipe compiles a shader per sampler state), random
//    projective footprints up to 16:1.
// Every pixel must lie inside its bounds, except where a departure listed below applies; each
// departure is asserted to exist instead. The N = 1 render of a grazing tile must fall outside
// the N = 16 bounds, and the N = 16 render outside the N = 1 bounds, wherever the two bounds
// exclude each other (and there must be such pixels): the criterion tells the token apart.
// The error against the EWA ideal is printed.
#include "backend.hpp"
#include "gl_state.hpp"
#include "random_tiles.hpp"
#include "ref/anisotropic.hpp"
#include "ref/filter.hpp"
#include "ref/gl_tokens.hpp"
#include "ref/projective.hpp"

#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using gt::ref::Color;
using gt::ref::ColorRange;
using gt::ref::Sampler;

constexpr int kWidth = 256, kHeight = 192;
constexpr int kGrazingTile = 32, kGrazingBand = 64; // two rows of eight 32x32 tiles at the bottom
constexpr int kRandomTile = 16;                     // eight rows of sixteen above them
const double kDegrees[] = {1, 2, 4, 16};
constexpr double kPi = 3.14159265358979323846;

bool on_llvmpipe = false;

struct Tile {
    std::string what;
    bool grazing = false;
    int x0 = 0, y0 = 0, size = 0;
    int format = GL_RGBA;
    std::shared_ptr<gt::ref::Texture> texture;
    Sampler sampler; // max_anisotropy set per frame
    gt::ref::ProjectiveMap map;
};

bool mipmapped(int min_filter) {
    return min_filter != GL_NEAREST && min_filter != GL_LINEAR;
}
bool linear_mip(int min_filter) {
    return min_filter == GL_NEAREST_MIPMAP_LINEAR || min_filter == GL_LINEAR_MIPMAP_LINEAR;
}

// Where Mesa 22.3.6 departs from the criterion (found by this test, explained by its source):
// such renders are not held to their bounds; instead each departure is asserted to exist, so
// a fixed driver fails here and the exemption can go.
enum class Deviation {
    none,
    // softpipe picks its EWA (mip_filter_linear_aniso) only for PIPE_TEX_MIPFILTER_LINEAR and
    // filters isotropically otherwise: its N > 1 render is its N = 1 render (asserted).
    softpipe_isotropic,
    // Both drivers' EWA fetch texel u at coordinate u / width, its left edge (softpipe's
    // img_filter_2d_ewa: s_buffer = u / width, +0.5 only in later Mesa; llvmpipe's
    // lp_build_sample_aniso the same): GL_MIRRORED_REPEAT's mirrored copies then read the
    // neighboring texel.
    mirror,
    // llvmpipe computes lambda when min != mag filter and, under anisotropy, fetches from
    // level trunc(lambda) even for a non-mipmapped min filter (lp_build_sample_common).
    llvmpipe_levels,
    // Both drivers' EWA place the footprint at s * width0 / 2^level (softpipe: tex_u =
    // s * width0 * scaling; llvmpipe the same) but fetch from the level's own size: once a
    // side of a non-square texture has shrunk to 1 that differs, and the footprint lands
    // elsewhere (on the 8x1 level of 64x4 at t * 0.5 texels instead of t * 1).
    flat_level,
    // llvmpipe's lp_build_pmin clamps Pmin^2 to Pmax^2 / N^2 only "if Pmin^2 > Pmin^2 N^2",
    // never: lambda is log2(Pmin) for every N > 1, as if N were unbounded. Its N = 2 and 4
    // renders are its N = 16 render (asserted), which is checked.
    llvmpipe_uncapped,
};
constexpr int kDeviations = 6;
const char *const kDeviationNames[kDeviations] = {
    "none",
    "softpipe isotropic without a LINEAR mip filter",
    "EWA off by a texel in GL_MIRRORED_REPEAT's mirrored copies",
    "llvmpipe reads mip levels for GL_LINEAR/GL_NEAREST",
    "EWA misplaced on levels of a non-square texture with a side of 1",
    "llvmpipe ignores the degree's value"};

// square: every level of the texture is square.
Deviation deviation(const Sampler &s, bool square, double n) {
    if (n <= 1) return Deviation::none;
    const bool ewa = on_llvmpipe || linear_mip(s.min_filter);
    if (!ewa) return mipmapped(s.min_filter) ? Deviation::softpipe_isotropic : Deviation::none;
    if (s.wrap_s == GL_MIRRORED_REPEAT || s.wrap_t == GL_MIRRORED_REPEAT) return Deviation::mirror;
    if (on_llvmpipe && !mipmapped(s.min_filter) && s.min_filter != s.mag_filter)
        return Deviation::llvmpipe_levels;
    if (!square && mipmapped(s.min_filter)) return Deviation::flat_level;
    return on_llvmpipe && n < 16 ? Deviation::llvmpipe_uncapped : Deviation::none;
}
Deviation deviation(const Tile &t, double n) {
    const gt::ref::Level &base = t.texture->level(0);
    return deviation(t.sampler, base.width == base.height, n);
}

// The texture from its level 0 in client bytes: each level below averages the 2x2 (2x1, 1x2)
// block above it, rounded ((sum + n / 2) / n), down to 1x1.
void set_texture(Tile &t, int w, int h, std::vector<std::uint8_t> level0) {
    const int n = gt::ref::format_components(t.format);
    t.texture = std::make_shared<gt::ref::Texture>();
    t.texture->target = GL_TEXTURE_2D;
    t.texture->base_format = t.format;
    t.texture->faces.resize(1);
    std::vector<std::uint8_t> data = std::move(level0);
    for (;;) {
        t.texture->faces[0].push_back(gt::ref::make_level(w, h, 1, t.format, data.data()));
        if (w == 1 && h == 1) break;
        const int w2 = std::max(1, w / 2), h2 = std::max(1, h / 2);
        const int bx = w > 1 ? 2 : 1, by = h > 1 ? 2 : 1;
        std::vector<std::uint8_t> down(static_cast<size_t>(w2) * h2 * n);
        for (int j = 0; j < h2; ++j)
            for (int i = 0; i < w2; ++i)
                for (int c = 0; c < n; ++c) {
                    int sum = bx * by / 2;
                    for (int b = 0; b < by; ++b)
                        for (int a = 0; a < bx; ++a)
                            sum +=
                                data[((static_cast<size_t>(by * j + b)) * w + bx * i + a) * n + c];
                    down[(static_cast<size_t>(j) * w2 + i) * n + c] =
                        static_cast<std::uint8_t>(sum / (bx * by));
                }
        data = std::move(down);
        w = w2;
        h = h2;
    }
}

// ---- grazing tiles ----------------------------------------------------------------------

// 64x64 RGBA: R white on columns [0, 8), black on [8, 16), ... (detail across the minor axis),
// G = 255 - R, B bands 16 texels high along the major axis.
std::vector<std::uint8_t> stripes() {
    std::vector<std::uint8_t> d;
    for (int j = 0; j < 64; ++j)
        for (int i = 0; i < 64; ++i) {
            const std::uint8_t r = (i / 8) % 2 ? 0 : 255;
            d.insert(d.end(), {r, static_cast<std::uint8_t>(255 - r),
                               static_cast<std::uint8_t>((j / 16) % 2 ? 192 : 64), 255});
        }
    return d;
}

// A plane receding from the viewer: minor texels per pixel across the stripes, major along
// them, both divided by q = 1 + g * (distance from the center along the receding axis), the
// perspective of a tilted plane (s = S / q with S, q affine). transposed: the plane recedes
// along x (Px is the major axis), else along y (Py is).
gt::ref::ProjectiveMap grazing_map(const Tile &t, double minor, double major, bool transposed,
                                   double s_center, double t_center) {
    const double g = 0.008;
    const double cx = t.x0 + t.size / 2.0, cy = t.y0 + t.size / 2.0;
    gt::ref::ProjectiveMap m;
    // q = 1 + g (r - c), r = y (or x); S = (minor / 64) (a - c_a) + s_center q, a = x (or y);
    // T = (major / 64) (r - c) + t_center q.
    const glm::dvec3 q = transposed ? glm::dvec3(g, 0, 1 - g * cx) : glm::dvec3(0, g, 1 - g * cy);
    const glm::dvec3 across = transposed ? glm::dvec3(0, 1, -cy) : glm::dvec3(1, 0, -cx);
    const glm::dvec3 along = transposed ? glm::dvec3(1, 0, -cx) : glm::dvec3(0, 1, -cy);
    m.q = q;
    m.s = across * (minor / 64) + q * s_center;
    m.t = along * (major / 64) + q * t_center;
    return m;
}

// Min and mag filter of the 13 grazing tiles (the mag filter matters to llvmpipe, below).
const int kGrazingFilters[13][2] = {{GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR},
                                    {GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR},
                                    {GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR},
                                    {GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST},
                                    {GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR},
                                    {GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR},
                                    {GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST},
                                    {GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR},
                                    {GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR},
                                    {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR},
                                    {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR},
                                    {GL_LINEAR, GL_LINEAR},
                                    {GL_NEAREST, GL_NEAREST}};

void place_in_grazing_band(Tile &t, int k) {
    t.grazing = true;
    t.size = kGrazingTile;
    t.x0 = (k % 8) * kGrazingTile;
    t.y0 = (k / 8) * kGrazingTile;
}

// An affine map: s = s0 + ds_dx (x - x0), t = t0 + dt_dy (y - y0).
gt::ref::ProjectiveMap affine_map(const Tile &t, double s0, double ds_dx, double t0, double dt_dy) {
    gt::ref::ProjectiveMap m;
    m.s = {ds_dx, 0, s0 - ds_dx * t.x0};
    m.t = {0, dt_dy, t0 - dt_dy * t.y0};
    return m;
}

// Probe of llvmpipe's level choice with a non-mipmapped min filter: level l is gray
// 10 (l + 1), min GL_LINEAR, mag GL_NEAREST, 5 x 10 texels per pixel (lambda' = 2.32). GL reads
// the base level alone (GL 4.6 8.14.2: LINEAR and NEAREST use level_base): 10.
Tile levels_probe(int k) {
    Tile t;
    place_in_grazing_band(t, k);
    t.what = "probe: GL_LINEAR/GL_NEAREST, gray 10 (level + 1), 5 x 10 texels per pixel";
    t.format = GL_LUMINANCE;
    set_texture(t, 64, 64, std::vector<std::uint8_t>(64 * 64, 10));
    for (size_t l = 1; l < t.texture->faces[0].size(); ++l) {
        for (auto &texel : t.texture->faces[0][l].texels)
            texel = gt::ref::Texel(10 * (l + 1), 10 * (l + 1), 10 * (l + 1), 255);
    }
    t.sampler.min_filter = GL_LINEAR;
    t.sampler.mag_filter = GL_NEAREST;
    t.map = affine_map(t, 0.1, 5.0 / 64, 0.2, 10.0 / 64);
    return t;
}

// Probe of the EWA's texel positions under GL_MIRRORED_REPEAT: 8x8, R = 255 on column 4
// only, magnified 4x (0.25 texel per pixel) over s in [-1, 0], the mirrored copy, where
// index i reads texel -1 - i (GL 4.6 table 8.20). Around i = -3 (texel 2) the footprint plus
// the filter radius holds texels 1..3: R = 0.
Tile mirror_probe(int k) {
    Tile t;
    place_in_grazing_band(t, k);
    t.what = "probe: GL_MIRRORED_REPEAT magnified 4x over s in [-1, 0], one bright column";
    t.format = GL_RGBA;
    std::vector<std::uint8_t> d;
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i) {
            const std::uint8_t r = i == 4 ? 255 : 0;
            d.insert(d.end(), {r, static_cast<std::uint8_t>(255 - r), 0, 255});
        }
    set_texture(t, 8, 8, d);
    t.sampler.min_filter = GL_LINEAR_MIPMAP_LINEAR;
    t.sampler.mag_filter = GL_LINEAR;
    t.sampler.wrap_s = GL_MIRRORED_REPEAT;
    t.map = affine_map(t, -1, 1.0 / kGrazingTile, 0.25, 0.25 / kGrazingTile);
    return t;
}

// Probe of the EWA's footprint position on a level with a side of 1: 64x4, one color
// (200, 40, 40) on every level, border (0, 0, 255), GL_CLAMP_TO_BORDER along t; 12 texels per
// pixel along x, (10, 0.5) along y: Pmin = 10.01, lambda' = 3.32, levels 3 (8x1) and 4 (4x1).
// t runs from 2 to 6: at least 1.5 texels beyond the single row, whose center lies outside
// the footprint plus the filter radius: the border alone.
Tile flat_level_probe(int k) {
    Tile t;
    place_in_grazing_band(t, k);
    t.what = "probe: 64x4 texture, levels 8x1 and 4x1, t in [2, 6] beyond a border";
    t.format = GL_RGBA;
    std::vector<std::uint8_t> d;
    for (int texel = 0; texel < 64 * 4; ++texel)
        d.insert(d.end(), {200, 40, 40, 255});
    set_texture(t, 64, 4, d);
    t.sampler.min_filter = GL_LINEAR_MIPMAP_LINEAR;
    t.sampler.mag_filter = GL_LINEAR;
    t.sampler.wrap_t = GL_CLAMP_TO_BORDER;
    t.sampler.border = Color(0, 0, 255, 255);
    t.map = affine_map(t, 0.3, 12.0 / 64, 2, 0.5 / 4);
    t.map.s.y = 10.0 / 64; // du/dy = 10 texels
    t.map.s.z -= t.map.s.y * t.y0;
    return t;
}

std::vector<Tile> grazing_tiles() {
    // (minor, major) texels per pixel at the tile centers: ratios 20 to 30, isotropic lambda
    // log2(major) = 4.2 to 4.6 (levels 4-5: the stripes are gray there), lambda' under N = 16
    // log2(max(minor, major / 16)) = 0.1 to 0.6 (levels 0-1: the stripes are resolved).
    const double footprints[4][2] = {{0.6, 18}, {0.8, 21}, {1.0, 24}, {0.7, 20}};
    std::vector<Tile> tiles;
    for (int k = 0; k < 13; ++k) {
        Tile t;
        place_in_grazing_band(t, k);
        t.format = GL_RGBA;
        set_texture(t, 64, 64, stripes());
        t.sampler.min_filter = kGrazingFilters[k][0];
        t.sampler.mag_filter = kGrazingFilters[k][1];
        const bool transposed = k % 2;
        const double *f = footprints[k % 4];
        t.map = grazing_map(t, f[0], f[1], transposed, 0.37 * k, 0.5);
        char text[160];
        std::snprintf(text, sizeof text, "grazing %s/%s, %s major, %.1f x %.0f texels per pixel",
                      gt::ref::token_name(t.sampler.min_filter).c_str(),
                      gt::ref::token_name(t.sampler.mag_filter).c_str(), transposed ? "Px" : "Py",
                      f[0], f[1]);
        t.what = text;
        tiles.push_back(std::move(t));
    }
    tiles.push_back(levels_probe(13));
    tiles.push_back(mirror_probe(14));
    tiles.push_back(flat_level_probe(15));
    return tiles;
}

// ---- random tiles -----------------------------------------------------------------------

using gt::random_tiles::pick;
using gt::random_tiles::uniform;

// Smooth and periodic: per channel 127.5 + 127.5 sin(2 pi (a i / w + b j / h) + phase) with
// small integer frequencies, so the hull over a footprint says something (noise would fill
// [0, 255] everywhere).
std::vector<std::uint8_t> smooth_texels(std::mt19937 &rng, int w, int h, int n) {
    double fa[4], fb[4], phase[4];
    for (int c = 0; c < n; ++c) {
        fa[c] = static_cast<int>(rng() % 7) - 3;
        fb[c] = static_cast<int>(rng() % 7) - 3;
        phase[c] = uniform(rng, 0, 2 * kPi);
    }
    std::vector<std::uint8_t> d;
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i)
            for (int c = 0; c < n; ++c) {
                const double v =
                    127.5 + 127.5 * std::sin(2 * kPi * (fa[c] * i / w + fb[c] * j / h) + phase[c]);
                d.push_back(static_cast<std::uint8_t>(std::lround(v)));
            }
    return d;
}

const int kWraps[] = {GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER};
const int kMinAll[] = {GL_NEAREST,
                       GL_LINEAR,
                       GL_NEAREST_MIPMAP_NEAREST,
                       GL_LINEAR_MIPMAP_NEAREST,
                       GL_NEAREST_MIPMAP_LINEAR,
                       GL_LINEAR_MIPMAP_LINEAR};
const int kMags[] = {GL_NEAREST, GL_LINEAR};
const int kFormats[] = {GL_RGBA, GL_RGB, GL_LUMINANCE};

// Random states avoid the driver's departures (each has its probe or grazing tile), so every
// random tile is held to its bounds at every N.
std::vector<Sampler> sampler_pool(std::mt19937 &rng) {
    std::vector<Sampler> pool(10);
    for (Sampler &s : pool) {
        do {
            s.wrap_s = pick(rng, kWraps);
            s.wrap_t = pick(rng, kWraps);
            s.min_filter = pick(rng, kMinAll);
            s.mag_filter = pick(rng, kMags);
        } while (deviation(s, true, 16) != Deviation::none);
        s.border = Color(rng() % 256, rng() % 256, rng() % 256, rng() % 256);
        // Floats, as GL keeps them (glTexParameterf), so both sides use the same values.
        if (rng() % 3 == 0) s.lod_bias = static_cast<float>(uniform(rng, -1, 1));
        if (rng() % 4 == 0) {
            s.min_lod = static_cast<float>(uniform(rng, 0, 2));
            s.max_lod = static_cast<float>(s.min_lod + uniform(rng, 0.5, 4));
        }
    }
    return pool;
}

// A random footprint J = R(a) diag(major, major / ratio) R(b) in texels, around a random
// center, in perspective: q's gradient up to 0.03 per pixel (q in [0.66, 1.34] on the tile).
gt::ref::ProjectiveMap random_map(std::mt19937 &rng, const Tile &t) {
    const gt::ref::Level &base = t.texture->level(0);
    // Ratios up to 16: N = 16 then never caps, which llvmpipe would not do (the grazing
    // tiles, 20:1 to 30:1, show it within the bounds' latitude there).
    const double major = std::exp2(uniform(rng, -1, 4.5)), ratio = std::exp2(uniform(rng, 0, 4));
    const double a = uniform(rng, 0, 2 * kPi), b = uniform(rng, 0, 2 * kPi);
    const glm::dmat2 ra(std::cos(a), std::sin(a), -std::sin(a), std::cos(a));
    const glm::dmat2 rb(std::cos(b), std::sin(b), -std::sin(b), std::cos(b));
    const glm::dmat2 j = ra * glm::dmat2(major, 0, 0, major / ratio) * rb;
    const double cx = t.x0 + t.size / 2.0, cy = t.y0 + t.size / 2.0;
    const double s0 = uniform(rng, -2, 2), t0 = uniform(rng, -2, 2);
    const double g = uniform(rng, 0, 0.03), ga = uniform(rng, 0, 2 * kPi);
    gt::ref::ProjectiveMap m;
    m.q = {g * std::cos(ga), g * std::sin(ga), 0};
    m.q.z = 1 - m.q.x * cx - m.q.y * cy;
    // S and T affine with the footprint's derivatives at the center (s = S / q there, q = 1,
    // plus the quotient rule's s dq term, which only perturbs them).
    const double sx = j[0][0] / base.width, sy = j[1][0] / base.width;
    const double tx = j[0][1] / base.height, ty = j[1][1] / base.height;
    m.s = {sx, sy, s0 - sx * cx - sy * cy};
    m.t = {tx, ty, t0 - tx * cx - ty * cy};
    return m;
}

std::vector<Tile> random_tiles(std::mt19937 &rng) {
    const std::vector<Sampler> pool = sampler_pool(rng);
    std::vector<Tile> tiles;
    for (int k = 0; k < (kWidth / kRandomTile) * ((kHeight - kGrazingBand) / kRandomTile); ++k) {
        Tile t;
        t.size = kRandomTile;
        t.x0 = (k % (kWidth / kRandomTile)) * kRandomTile;
        t.y0 = kGrazingBand + (k / (kWidth / kRandomTile)) * kRandomTile;
        t.format = pick(rng, kFormats);
        // Square powers of two, 8 to 128 (non-square ones meet the flat_level departure).
        const int w = 8 << (rng() % 5), h = w;
        set_texture(t, w, h, smooth_texels(rng, w, h, gt::ref::format_components(t.format)));
        t.sampler = pool[rng() % pool.size()];
        t.map = random_map(rng, t);
        t.what = "random " + gt::ref::token_name(t.format) + " " + std::to_string(w) + "x" +
                 std::to_string(h) + " min " + gt::ref::token_name(t.sampler.min_filter) + " mag " +
                 gt::ref::token_name(t.sampler.mag_filter) + " wrap " +
                 gt::ref::token_name(t.sampler.wrap_s) + "/" +
                 gt::ref::token_name(t.sampler.wrap_t) + " bias " +
                 std::to_string(t.sampler.lod_bias) + " lod " + std::to_string(t.sampler.min_lod) +
                 ".." + std::to_string(t.sampler.max_lod);
        tiles.push_back(std::move(t));
    }
    return tiles;
}

// ---- GL ---------------------------------------------------------------------------------

class GlTiles {
  public:
    explicit GlTiles(std::vector<Tile> tiles) : tiles_(std::move(tiles)), names_(tiles_.size()) {
        glGenTextures(static_cast<GLsizei>(names_.size()), names_.data());
        for (size_t k = 0; k < tiles_.size(); ++k) {
            const Tile &t = tiles_[k];
            glBindTexture(GL_TEXTURE_2D, names_[k]);
            gt::gl_upload_levels(GL_TEXTURE_2D, *t.texture);
            gt::gl_apply_sampler(GL_TEXTURE_2D, t.sampler);
        }
    }
    ~GlTiles() { glDeleteTextures(static_cast<GLsizei>(names_.size()), names_.data()); }
    GlTiles(const GlTiles &) = delete;
    GlTiles &operator=(const GlTiles &) = delete;

    const std::vector<Tile> &tiles() const { return tiles_; }

    // Every tile with GL_TEXTURE_MAX_ANISOTROPY_EXT = n (the one state that changes).
    gt::Image render(gt::HeadlessContext &ctx, double n) const {
        gt::gl_window_coordinates(kWidth, kHeight);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        glEnable(GL_TEXTURE_2D);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        for (size_t k = 0; k < tiles_.size(); ++k) {
            const Tile &t = tiles_[k];
            glBindTexture(GL_TEXTURE_2D, names_[k]);
            glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, static_cast<float>(n));
            gt::gl_draw_projective_quad(t.map, t.x0, t.y0, t.size, t.size);
        }
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        return ctx.read_pixels();
    }

  private:
    std::vector<Tile> tiles_;
    std::vector<GLuint> names_;
};

// ---- reference --------------------------------------------------------------------------

struct PixelBounds {
    glm::u8vec4 lo, hi;
};

// Byte bounds of every pixel of tile t with max anisotropy n, and the ideal.
struct TileExpectation {
    std::vector<PixelBounds> bounds;
    std::vector<Color> ideal;
};

TileExpectation expect_tile(const Tile &t, double n) {
    Sampler smp = t.sampler;
    smp.max_anisotropy = n;
    const gt::ref::Level &base = t.texture->level(0);
    TileExpectation e;
    gt::ref::TexelDerivatives d[5];
    for (int y = t.y0; y < t.y0 + t.size; ++y)
        for (int x = t.x0; x < t.x0 + t.size; ++x) {
            const int count =
                gt::ref::derivative_candidates(t.map, x, y, 2, {base.width, base.height, 1}, d);
            const glm::dvec3 str = t.map.at(x + 0.5, y + 0.5);
            const ColorRange r = gt::ref::sample_anisotropic_range(
                *t.texture, smp, str, d, count, t.map.coordinate_error(x + 0.5, y + 0.5));
            PixelBounds b;
            for (int c = 0; c < 4; ++c) {
                b.lo[c] = static_cast<std::uint8_t>(std::clamp(std::ceil(r.lo[c]), 0.0, 255.0));
                b.hi[c] = static_cast<std::uint8_t>(std::clamp(std::floor(r.hi[c]), 0.0, 255.0));
            }
            e.bounds.push_back(b);
            e.ideal.push_back(gt::ref::sample_anisotropic(*t.texture, smp, str, d[0]));
        }
    return e;
}

bool outside(const PixelBounds &b, const std::uint8_t *p) {
    for (int c = 0; c < 4; ++c)
        if (p[c] < b.lo[c] || p[c] > b.hi[c]) return true;
    return false;
}
bool disjoint(const PixelBounds &a, const PixelBounds &b) {
    for (int c = 0; c < 4; ++c)
        if (a.hi[c] < b.lo[c] || b.hi[c] < a.lo[c]) return true;
    return false;
}

// GT_ANISOTROPIC_DUMP=1 prints the first pixel outside of each failing tile in detail.
const bool dump_failures = std::getenv("GT_ANISOTROPIC_DUMP") != nullptr;
double dump_degree = 1;

void dump_pixel(const Tile &t, int x, int y, const PixelBounds &b, const std::uint8_t *p) {
    Sampler smp = t.sampler;
    smp.max_anisotropy = dump_degree;
    const gt::ref::Level &base = t.texture->level(0);
    gt::ref::TexelDerivatives d[5];
    const int n = gt::ref::derivative_candidates(t.map, x, y, 2, {base.width, base.height, 1}, d);
    const gt::ref::LodRange l = gt::ref::anisotropic_lambda_range(d, n, smp);
    const gt::ref::LevelSpan span = gt::ref::anisotropic_levels(*t.texture, smp, l);
    const glm::dvec3 str = t.map.at(x + 0.5, y + 0.5);
    std::printf("%s N %g pixel (%d,%d) st (%.5f %.5f) GL %d %d %d %d bounds R %d..%d\n",
                t.what.c_str(), dump_degree, x, y, str.x, str.y, p[0], p[1], p[2], p[3], b.lo[0],
                b.hi[0]);
    for (int k = 0; k < n; ++k)
        std::printf("  cand %d dx (%.4f %.4f) dy (%.4f %.4f) lambda' %.4f\n", k, d[k].dx.x,
                    d[k].dx.y, d[k].dy.x, d[k].dy.y, gt::ref::anisotropic_lambda(d[k], smp));
    std::printf("  lambda range %.4f..%.4f levels %d..%d (q %d)\n", l.lo, l.hi, span.first,
                span.last, gt::ref::last_mip_level(*t.texture, smp));
    for (int lv = 0; lv < t.texture->level_count(); ++lv) {
        const gt::ref::Level &level = t.texture->level(lv);
        glm::dmat2 j[5];
        for (int k = 0; k < n; ++k)
            j[k] = gt::ref::level_jacobian(d[k], base, level);
        Sampler bs = smp;
        bs.border = gt::ref::border_as_texel(t.format, smp.border);
        const ColorRange h = gt::ref::footprint_hull(
            level, bs, {str.x * level.width, str.y * level.height}, j, n, {1.0045, 1.0045});
        std::printf("  level %d (%dx%d) hull R %.0f..%.0f G %.0f..%.0f B %.0f..%.0f A %.0f..%.0f\n",
                    lv, level.width, level.height, h.lo.r, h.hi.r, h.lo.g, h.hi.g, h.lo.b, h.hi.b,
                    h.lo.a, h.hi.a);
    }
}

struct TileResult {
    int outside = 0;
    std::string first; // the first pixel outside, described
};

TileResult check_tile(const Tile &t, const TileExpectation &e, const gt::Image &image) {
    TileResult r;
    size_t k = 0;
    for (int y = t.y0; y < t.y0 + t.size; ++y)
        for (int x = t.x0; x < t.x0 + t.size; ++x, ++k) {
            const std::uint8_t *p = image.pixel(x, y);
            if (!outside(e.bounds[k], p)) continue;
            if (r.outside++ == 0) {
                const PixelBounds &b = e.bounds[k];
                const glm::dvec3 st = t.map.at(x + 0.5, y + 0.5);
                char text[400];
                std::snprintf(text, sizeof text,
                              "pixel (%d, %d) at s, t = (%.5f, %.5f): GL (%d %d %d %d), allowed "
                              "[%d..%d %d..%d %d..%d %d..%d], ideal (%.1f %.1f %.1f %.1f)",
                              x, y, st.x, st.y, p[0], p[1], p[2], p[3], b.lo[0], b.hi[0], b.lo[1],
                              b.hi[1], b.lo[2], b.hi[2], b.lo[3], b.hi[3], e.ideal[k][0],
                              e.ideal[k][1], e.ideal[k][2], e.ideal[k][3]);
                r.first = text;
                if (dump_failures) dump_pixel(t, x, y, b, p);
            }
        }
    return r;
}

// |GL - ideal| over channels: sum, sum of squares, max, count.
struct ErrorStats {
    double sum = 0, sum_sq = 0, max = 0;
    long count = 0;
    void add(const Tile &t, const TileExpectation &e, const gt::Image &image) {
        size_t k = 0;
        for (int y = t.y0; y < t.y0 + t.size; ++y)
            for (int x = t.x0; x < t.x0 + t.size; ++x, ++k)
                for (int c = 0; c < 4; ++c) {
                    const double err = std::abs(image.pixel(x, y)[c] - e.ideal[k][c]);
                    sum += err;
                    sum_sq += err * err;
                    max = std::max(max, err);
                    ++count;
                }
    }
    std::string text() const {
        if (!count) return "-";
        char t[80];
        std::snprintf(t, sizeof t, "mean %.2f max %.0f PSNR %.1f dB", sum / count, max, psnr());
        return t;
    }
    double psnr() const {
        const double mse = sum_sq / std::max<long>(count, 1);
        return mse > 0 ? 10 * std::log10(255.0 * 255.0 / mse)
                       : std::numeric_limits<double>::infinity();
    }
};

bool is_probe(const Tile &t) {
    return t.what.rfind("probe", 0) == 0;
}

bool tile_equal(const Tile &t, const gt::Image &a, const gt::Image &b) {
    for (int y = t.y0; y < t.y0 + t.size; ++y)
        if (std::memcmp(a.pixel(t.x0, y), b.pixel(t.x0, y), 4 * static_cast<size_t>(t.size)))
            return false;
    return true;
}

TEST(Anisotropic, MesaInsideTheBoundsForEveryDegreeAndTheDegreeIsTold) {
    auto ctx = gt::make_egl_context(false);
    ctx->resize(kWidth, kHeight);
    on_llvmpipe = gt::gl_renderer().find("llvmpipe") != std::string::npos;
    const char *extensions = reinterpret_cast<const char *>(glGetString(GL_EXTENSIONS));
    ASSERT_NE(extensions, nullptr);
    ASSERT_NE(std::strstr(extensions, "GL_EXT_texture_filter_anisotropic"), nullptr);
    GLfloat max_degree = 0;
    glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT, &max_degree);
    ASSERT_GE(max_degree, 16.0f);

    // GT_ANISOTROPIC_SEED=n draws other random tiles (for exploring; the test uses its own).
    // Of seeds 1-40, 5 and 20 fail at N = 1 on softpipe, one pixel each: its isotropic
    // GL_LINEAR under GL_MIRRORED_REPEAT (wrap_linear_mirror_repeat) takes the weight
    // frac(1 - u) = 0 instead of 1 when a mirrored coordinate rounds to a texel center, and
    // returns the neighboring texel. Not an anisotropic matter; left to the isotropic tests.
    const char *seed = std::getenv("GT_ANISOTROPIC_SEED");
    std::mt19937 rng(seed ? static_cast<unsigned>(std::strtoul(seed, nullptr, 10)) : 20260417u);
    std::vector<Tile> tiles = grazing_tiles();
    for (Tile &t : random_tiles(rng))
        tiles.push_back(std::move(t));
    const GlTiles scene(std::move(tiles));
    const size_t n_tiles = scene.tiles().size();

    std::vector<gt::Image> renders;
    std::vector<std::vector<TileExpectation>> expected; // [degree][tile]
    std::vector<std::vector<int>> outside_count;        // [degree][tile]
    int exempt[kDeviations] = {0}, exempt_outside[kDeviations] = {0};
    // GT_ANISOTROPIC_SAVE=dir writes each frame as dir/N<n>.png (to compare the drivers).
    const char *save_dir = std::getenv("GT_ANISOTROPIC_SAVE");
    for (double n : kDegrees) {
        renders.push_back(scene.render(*ctx, n));
        if (save_dir)
            gt::write_png(std::string(save_dir) + "/N" + std::to_string(static_cast<int>(n)) +
                              ".png",
                          renders.back());
        dump_degree = n;
        std::vector<TileExpectation> per_tile;
        std::vector<int> outside_per_tile;
        // [grazing?][held to the bounds?]: the error of what the criterion checks, and of
        // everything (the exempt departures too), against the EWA ideal.
        ErrorStats error[2][2];
        long outside_total = 0, pixels_checked = 0;
        for (const Tile &t : scene.tiles()) {
            per_tile.push_back(expect_tile(t, n));
            const TileResult r = check_tile(t, per_tile.back(), renders.back());
            outside_per_tile.push_back(r.outside);
            const Deviation dev = deviation(t, n);
            if (!is_probe(t))
                error[t.grazing][dev == Deviation::none].add(t, per_tile.back(), renders.back());
            if (dev != Deviation::none) {
                ++exempt[static_cast<int>(dev)];
                exempt_outside[static_cast<int>(dev)] += r.outside;
                continue;
            }
            outside_total += r.outside;
            pixels_checked += t.size * t.size;
            if (r.outside)
                ADD_FAILURE() << "N = " << n << ", " << t.what << ": " << r.outside
                              << " pixels outside the bounds; " << r.first;
        }
        expected.push_back(std::move(per_tile));
        outside_count.push_back(std::move(outside_per_tile));
        std::printf("N = %2g: %ld of %ld pixels checked outside; |GL - EWA ideal| checked: "
                    "grazing %s, random %s; exempt: grazing %s, random %s\n",
                    n, outside_total, pixels_checked, error[1][1].text().c_str(),
                    error[0][1].text().c_str(), error[1][0].text().c_str(),
                    error[0][0].text().c_str());
    }
    for (int d = 1; d < kDeviations; ++d)
        if (exempt[d])
            std::printf("exempt (%s): %d tile renders, %d pixels outside their bounds\n",
                        kDeviationNames[d], exempt[d], exempt_outside[d]);

    // The departures, asserted.
    const size_t one = 0, sixteen = 3;
    if (on_llvmpipe) {
        for (size_t f : {size_t{1}, size_t{2}})
            EXPECT_TRUE(renders[f].rgba == renders[sixteen].rgba)
                << "llvmpipe's N = " << kDegrees[f] << " render differs from its N = 16 one";
    }
    for (size_t k = 0; k < n_tiles; ++k) {
        const Tile &t = scene.tiles()[k];
        if (!on_llvmpipe && !linear_mip(t.sampler.min_filter)) {
            for (size_t f = 1; f < renders.size(); ++f)
                EXPECT_TRUE(tile_equal(t, renders[one], renders[f]))
                    << "softpipe, N = " << kDegrees[f] << ": " << t.what;
        }
        const Deviation dev = deviation(t, 16);
        if (is_probe(t)) {
            if (dev == Deviation::none) continue; // held to its bounds above
            EXPECT_GT(outside_count[sixteen][k], 0) << kDeviationNames[static_cast<int>(dev)];
            if (dev == Deviation::llvmpipe_levels) {
                // lambda = log2(Pmin) = log2 5 = 2.32 (fast_log2: 2.28), trunc 2: level 2,
                // gray 30, where GL_LINEAR reads level 0, gray 10.
                for (int y = t.y0; y < t.y0 + t.size; ++y)
                    for (int x = t.x0; x < t.x0 + t.size; ++x)
                        ASSERT_EQ(renders[sixteen].pixel(x, y)[0], 30) << x << ", " << y;
            }
            std::printf("  %s: N = 16 outside its bounds at %d of %d pixels (%s)\n", t.what.c_str(),
                        outside_count[sixteen][k], t.size * t.size,
                        kDeviationNames[static_cast<int>(dev)]);
        }
    }

    // One token, both ways: N = 1 against the N = 16 bounds and N = 16 against the N = 1 ones.
    int random_told = 0, random_tiles_count = 0;
    for (size_t k = 0; k < n_tiles; ++k) {
        const Tile &t = scene.tiles()[k];
        if (is_probe(t)) continue;
        const TileExpectation &e1 = expected[one][k], &e16 = expected[sixteen][k];
        int separate = 0;
        for (size_t p = 0; p < e1.bounds.size(); ++p)
            separate += disjoint(e1.bounds[p], e16.bounds[p]);
        const int iso_out = check_tile(t, e16, renders[one]).outside;
        const int aniso_out = check_tile(t, e1, renders[sixteen]).outside;
        if (!t.grazing) {
            ++random_tiles_count;
            random_told += iso_out > 0 && aniso_out > 0;
            continue;
        }
        if (deviation(t, 16) != Deviation::none) {
            std::printf("  %s: N = 16 render outside its bounds at %d of %d pixels (%s)\n",
                        t.what.c_str(), outside_count[sixteen][k], t.size * t.size,
                        kDeviationNames[static_cast<int>(deviation(t, 16))]);
            continue;
        }
        std::printf("  %s: bounds disjoint at %d of %d pixels; N = 1 render outside the N = 16 "
                    "bounds at %d, N = 16 render outside the N = 1 bounds at %d\n",
                    t.what.c_str(), separate, t.size * t.size, iso_out, aniso_out);
        if (mipmapped(t.sampler.min_filter)) {
            // The stripes are gray on the isotropic levels and resolved on lambda''s.
            EXPECT_GT(separate, 0) << t.what;
        } else if (on_llvmpipe) {
            // One level: both read the base level, N only widens the footprint (llvmpipe's
            // EWA): the bounds need not separate, but the renders differ.
            EXPECT_FALSE(tile_equal(t, renders[one], renders[sixteen])) << t.what;
        }
        // Inside its own bounds (checked above), a render must be outside the other's
        // wherever the two exclude each other.
        EXPECT_GE(iso_out, separate) << t.what;
        EXPECT_GE(aniso_out, separate) << t.what;
    }
    std::printf("random tiles: N = 1 and N = 16 renders each outside the other's bounds in %d "
                "of %d\n",
                random_told, random_tiles_count);
}

} // namespace
