// The randomized differential test of the reference against Mesa (the driver GALLIUM_DRIVER
// names): thousands of cases, each a random texture with a random mip chain, random sampler
// state (wrap, min and mag filter, border color, LOD bias, MIN/MAX_LOD, BASE/MAX_LEVEL) and
// random projective texture coordinates, drawn as a 16x16 tile. Every GL pixel must lie
// inside the reference's bounds. Then each case's state is changed by one token in the
// reference only, and the GL render must fall outside those bounds: the bounds are tight
// enough to tell the states apart.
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
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <string>

namespace {

using gt::ref::Color;
using gt::ref::Sampler;

constexpr int kTile = 16, kTilesPerSide = 32, kSize = kTile * kTilesPerSide;
constexpr int kFrames = 2; // 2 x 1024 cases per driver

const int kWraps[] = {GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE,
                      GL_CLAMP_TO_BORDER};
// llvmpipe (Mesa 22.3.6) departs from GL_CLAMP's definition: where the coordinate is clamped
// and lambda is just above 0 with min NEAREST / mag LINEAR (and similar mixed pairs), it
// returns the border color instead of the edge texel (found by this test; softpipe agrees
// with the spec). GL_CLAMP is tested on softpipe here and left out on llvmpipe.
const int kWrapsLlvmpipe[] = {GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER};
bool on_llvmpipe = false;
using gt::random_tiles::kMagFilters;
using gt::random_tiles::kMinFilters;
using gt::random_tiles::pick;
const auto &kFormats = gt::random_tiles::kReplaceFormats;

struct Case {
    int format = GL_RGBA;
    std::shared_ptr<gt::ref::Texture> texture;
    Sampler sampler;
    gt::ref::ProjectiveMap map;
    int x0 = 0, y0 = 0;
    std::string mutation; // which token the wrong state changes, "min_filter", ...
    Sampler wrong;
};

// Values that are k / 255, so GL's float state and the reference's agree exactly.
double unorm8(std::mt19937 &rng) {
    return static_cast<double>(rng() % 256);
}

int random_wrap(std::mt19937 &rng) {
    return on_llvmpipe ? pick(rng, kWrapsLlvmpipe) : pick(rng, kWraps);
}

int random_size(std::mt19937 &rng) {
    return rng() % 2 ? 1 << (rng() % 7) : 1 + static_cast<int>(rng() % 64); // POT or any
}

void random_texture(std::mt19937 &rng, Case &c) {
    c.format = pick(rng, kFormats);
    const int w = random_size(rng), h = random_size(rng);
    c.texture = gt::random_tiles::random_mip_texture(rng, c.format, w, h);
}

void random_sampler(std::mt19937 &rng, Case &c) {
    Sampler &s = c.sampler;
    s.wrap_s = random_wrap(rng);
    s.wrap_t = random_wrap(rng);
    s.min_filter = pick(rng, kMinFilters);
    s.mag_filter = pick(rng, kMagFilters);
    s.border = Color(unorm8(rng), unorm8(rng), unorm8(rng), unorm8(rng));
    gt::random_tiles::set_lod_state(rng, gt::random_tiles::random_lod_parts(rng),
                                    c.texture->level_count(), s);
}

void random_map(std::mt19937 &rng, Case &c) {
    const gt::ref::Level &base = c.texture->level(c.sampler.base_level);
    c.map = gt::random_tiles::projective_map(rng, base.width, base.height, c.x0, c.y0, kTile);
}

void mutate(std::mt19937 &rng, Case &c) {
    c.wrong = c.sampler;
    for (;;) {
        switch (rng() % 4) {
        case 0:
            c.mutation = "min_filter";
            c.wrong.min_filter = pick(rng, kMinFilters);
            break;
        case 1:
            c.mutation = "mag_filter";
            c.wrong.mag_filter = pick(rng, kMagFilters);
            break;
        case 2:
            c.mutation = "wrap_s";
            c.wrong.wrap_s = random_wrap(rng);
            break;
        default:
            c.mutation = "wrap_t";
            c.wrong.wrap_t = random_wrap(rng);
            break;
        }
        if (!(c.wrong == c.sampler)) break;
    }
    try {
        gt::ref::check_complete(*c.texture, c.wrong);
    } catch (const std::invalid_argument &) {
        // Cannot happen: every case has a full chain down to 1x1.
        ADD_FAILURE() << "mutated state incomplete";
    }
}

std::vector<Case> random_cases(std::mt19937 &rng) {
    std::vector<Case> cases(kTilesPerSide * kTilesPerSide);
    for (size_t k = 0; k < cases.size(); ++k) {
        Case &c = cases[k];
        c.x0 = static_cast<int>(k % kTilesPerSide) * kTile;
        c.y0 = static_cast<int>(k / kTilesPerSide) * kTile;
        random_texture(rng, c);
        random_sampler(rng, c);
        random_map(rng, c);
        mutate(rng, c);
    }
    return cases;
}

gt::Image render(const std::vector<Case> &cases, gt::HeadlessContext &ctx) {
    std::vector<gt::GlTile> tiles;
    for (const Case &c : cases)
        tiles.push_back({c.texture.get(), &c.sampler, &c.map, c.x0, c.y0, kTile, kTile});
    gt::Image image = gt::gl_render_tiles(tiles, kSize, kSize, ctx);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    return image;
}

gt::ref::Expectation expectation(const std::vector<Case> &cases, bool wrong) {
    gt::ref::Expectation e(kSize, kSize);
    for (const Case &c : cases)
        gt::ref::expect_projective(e, c.texture, wrong ? c.wrong : c.sampler, c.map, c.x0, c.y0,
                                   kTile, kTile);
    return e;
}

// Pixels of tile c that the mask marks outside the bounds (red).
int outside_in_tile(const gt::Image &mask, const Case &c) {
    int n = 0;
    for (int y = c.y0; y < c.y0 + kTile; ++y)
        for (int x = c.x0; x < c.x0 + kTile; ++x)
            n += mask.pixel(x, y)[0] == 255 && mask.pixel(x, y)[1] == 0;
    return n;
}

// Whether the bounds alone tell the states apart: at some pixel and channel the intervals of
// the right and the wrong state do not overlap, so no render can pass both.
bool bounds_separate(const gt::ref::Expectation &right, const gt::ref::Expectation &wrong,
                     const Case &c) {
    for (int y = c.y0; y < c.y0 + kTile; ++y)
        for (int x = c.x0; x < c.x0 + kTile; ++x) {
            glm::u8vec4 lo, hi, wlo, whi;
            right.byte_bounds(x, y, lo, hi);
            wrong.byte_bounds(x, y, wlo, whi);
            for (int ch = 0; ch < 4; ++ch)
                if (whi[ch] < lo[ch] || wlo[ch] > hi[ch]) return true;
        }
    return false;
}

// The first pixel of the tile outside its bounds: where, what GL wrote, what was allowed.
std::string first_outside(const gt::ref::Expectation &e, const gt::Image &image,
                          const gt::Image &mask, const Case &c) {
    for (int y = c.y0; y < c.y0 + kTile; ++y)
        for (int x = c.x0; x < c.x0 + kTile; ++x) {
            if (!(mask.pixel(x, y)[0] == 255 && mask.pixel(x, y)[1] == 0)) continue;
            glm::u8vec4 lo, hi;
            e.byte_bounds(x, y, lo, hi);
            const glm::dvec3 st = c.map.at(x + 0.5, y + 0.5);
            const std::uint8_t *p = image.pixel(x, y);
            const Color &ideal = e.ideal(x, y);
            char text[400];
            std::snprintf(text, sizeof text,
                          "pixel (%d, %d) at s, t = (%.6f, %.6f): GL (%d %d %d %d), allowed "
                          "[%d..%d %d..%d %d..%d %d..%d], ideal (%.1f %.1f %.1f %.1f)",
                          x, y, st.x, st.y, p[0], p[1], p[2], p[3], lo[0], hi[0], lo[1], hi[1],
                          lo[2], hi[2], lo[3], hi[3], ideal[0], ideal[1], ideal[2], ideal[3]);
            return text;
        }
    return "";
}

// GT_DIFFERENTIAL_DUMP=1 prints every pixel of a failing tile: for finding why.
const bool dump_failures = std::getenv("GT_DIFFERENTIAL_DUMP") != nullptr;

void dump_tile(const gt::ref::Expectation &e, const gt::Image &image, const Case &c) {
    for (int y = c.y0; y < c.y0 + kTile; ++y)
        for (int x = c.x0; x < c.x0 + kTile; ++x) {
            glm::u8vec4 lo, hi;
            e.byte_bounds(x, y, lo, hi);
            const glm::dvec3 st = c.map.at(x + 0.5, y + 0.5);
            gt::ref::TexelDerivatives d[5];
            const gt::ref::Level &base = c.texture->level(c.sampler.base_level);
            gt::ref::derivative_candidates(c.map, x, y, 2, {base.width, base.height, 1}, d);
            const double lambda = gt::ref::lambda_from_rho(gt::ref::rho_exact(d[0]), c.sampler);
            const std::uint8_t *p = image.pixel(x, y);
            std::printf("(%d,%d) s,t %.4f %.4f lambda %.3f GL %d ideal %.1f [%d..%d]%s\n", x, y,
                        st.x, st.y, lambda, p[0], e.ideal(x, y)[0], lo[0], hi[0],
                        p[0] < lo[0] || p[0] > hi[0] ? " OUT" : "");
        }
}

std::string describe(const Case &c) {
    const Sampler &s = c.sampler;
    char text[512];
    std::snprintf(text, sizeof text,
                  "tile at (%d, %d): %s %dx%d (%d levels), wrap %s/%s, min %s, mag %s, bias %.3f, "
                  "lod [%.3f, %.3f], levels [%d, %d]",
                  c.x0, c.y0, gt::ref::token_name(c.format).c_str(), c.texture->level(0).width,
                  c.texture->level(0).height, c.texture->level_count(),
                  gt::ref::token_name(s.wrap_s).c_str(), gt::ref::token_name(s.wrap_t).c_str(),
                  gt::ref::token_name(s.min_filter).c_str(),
                  gt::ref::token_name(s.mag_filter).c_str(), s.lod_bias, s.min_lod, s.max_lod,
                  s.base_level, s.max_level);
    return text;
}

TEST(Differential, GlRendersLieInsideTheBoundsAndWrongStatesOutside) {
    auto ctx = gt::make_egl_context(false);
    ctx->resize(kSize, kSize);
    on_llvmpipe = gt::gl_renderer().find("llvmpipe") != std::string::npos;
    std::mt19937 rng(20261212);
    struct Tally {
        int cases = 0, separate = 0, detected = 0;
    };
    std::map<std::string, Tally> by_mutation;
    std::map<std::string, double> worst_by_filter;
    long outside = 0, cases_total = 0;
    for (int frame = 0; frame < kFrames; ++frame) {
        const std::vector<Case> cases = random_cases(rng);
        const gt::Image image = render(cases, *ctx);
        const gt::ref::Expectation right = expectation(cases, false);
        gt::Image mask;
        const gt::Verdict v = gt::verify(right, image, &mask);
        outside += v.outside;
        for (const Case &c : cases) {
            ++cases_total;
            const int n = outside_in_tile(mask, c);
            if (n && dump_failures) dump_tile(right, image, c);
            if (n)
                ADD_FAILURE() << n << " pixels outside the bounds, " << describe(c) << "; "
                              << first_outside(right, image, mask, c);
            double worst = 0;
            for (int y = c.y0; y < c.y0 + kTile; ++y)
                for (int x = c.x0; x < c.x0 + kTile; ++x)
                    for (int ch = 0; ch < 4; ++ch)
                        worst = std::max(worst,
                                         std::abs(image.pixel(x, y)[ch] - right.ideal(x, y)[ch]));
            double &w = worst_by_filter[gt::ref::token_name(c.sampler.min_filter)];
            w = std::max(w, worst);
        }
        if (v.outside) ADD_FAILURE() << "frame " << frame << ": " << v.reason();
        const gt::ref::Expectation wrong = expectation(cases, true);
        gt::Image wrong_mask;
        gt::verify(wrong, image, &wrong_mask);
        for (const Case &c : cases) {
            Tally &t = by_mutation[c.mutation];
            ++t.cases;
            t.separate += bounds_separate(right, wrong, c);
            t.detected += outside_in_tile(wrong_mask, c) > 0;
        }
    }
    std::printf("%ld cases, %ld pixels outside the bounds\n", cases_total, outside);
    for (const auto &[filter, worst] : worst_by_filter)
        std::printf("  worst |GL - ideal| with min %s: %.2f/255\n", filter.c_str(), worst);
    for (const auto &[mutation, t] : by_mutation) {
        std::printf("  one token changed in %s: %d cases, GL's render outside the changed "
                    "state's bounds in %d (%.1f%%); the two states' bounds disjoint in %d\n",
                    mutation.c_str(), t.cases, t.detected, 100.0 * t.detected / t.cases,
                    t.separate);
        // Every kind of change is caught somewhere. Where the two states' bounds are disjoint
        // the render, inside the right state's, is necessarily outside the wrong one's: that
        // count measures how tight the bounds are, it is printed, not asserted (no derived
        // rate exists to hold it to).
        EXPECT_GT(t.detected, 0) << mutation;
    }
    EXPECT_EQ(outside, 0);
}

// ---- Adversarial coordinates -----------------------------------------------------------------
// Where implementations break: pixel centres exactly on texel centres and texel edges, lambda
// exactly 0 (the mag/min switch), 0.5 (NEAREST_MIPMAP_*'s level boundary) and integers (LINEAR
// mipmaps' boundaries), in every wrap copy (negative, mirrored, far right), on POT and NPOT
// sizes, with q = 1, a constant q != 1 and a q varying along the tile, for 1D, 2D and 3D
// textures (cube maps: AdversarialCubeDirections below). The coordinates are exact in
// the reference's double arithmetic; GL's float planes land within its latitude of them, which
// is the point: a NEAREST lookup on an edge may read either texel, and nothing else.

struct AdversarialCase {
    std::shared_ptr<gt::ref::Texture> texture;
    Sampler sampler;
    gt::ref::ProjectiveMap map;
    int x0 = 0, y0 = 0;
    std::string what;
};

// A texture of target (1D, 2D or 3D) with independent random RGBA texels on every level down to
// 1 (floor halving).
std::shared_ptr<gt::ref::Texture> random_texture_of(std::mt19937 &rng, int target, int w, int h,
                                                    int d) {
    auto tex = std::make_shared<gt::ref::Texture>();
    tex->target = target;
    tex->base_format = GL_RGBA;
    tex->faces.resize(1);
    for (;;) {
        std::vector<std::uint8_t> data(static_cast<size_t>(w) * h * d * 4);
        for (auto &b : data)
            b = static_cast<std::uint8_t>(rng() & 255);
        tex->faces[0].push_back(gt::ref::make_level(w, h, d, GL_RGBA, data.data()));
        if (w == 1 && h == 1 && d == 1) break;
        w = std::max(1, w / 2), h = std::max(1, h / 2), d = std::max(1, d / 2);
    }
    return tex;
}

// Texel-space steps per pixel and what they give exactly: kind 0 half a texel (lambda = -1,
// pixel centres alternately on texel centres and edges), 1 one texel (lambda = 0), 2 two
// (lambda = 1), 3 the diagonal (1, 1) / (-1, 1) (rho = sqrt 2: lambda = 0.5, 2D and 3D only).
enum Kind { half_texel, one_texel, two_texels, diagonal, kinds };
const char *const kKindNames[kinds] = {"lambda -1", "lambda 0", "lambda 1", "lambda 0.5"};

// q: 0 none (q = 1), 1 constant 2, 2 constant 1/2, 3 varying along y (adversarial_map).
const char *const kQNames[4] = {"q = 1", "q = 2", "q = 1/2", "q varying along y"};

gt::ref::ProjectiveMap adversarial_map(std::mt19937 &rng, Kind kind, int q_kind, glm::ivec3 size,
                                       int dims, int x0, int y0) {
    const double step[3] = {0.5, 1, 2};
    // Start in a negative copy (2 periods left of 0) at a texel centre or an edge, so the tile
    // crosses 0 and the mirrored copies.
    glm::dvec3 start;
    for (int a = 0; a < 3; ++a)
        start[a] = -2.0 * size[a] + (rng() % 2 ? 0.5 : 0.0) + static_cast<int>(rng() % 3);
    // u(x, y) in texels at pixel centre (x + 0.5, y + 0.5), then divided by the size.
    glm::dvec3 ux(0.0), uy(0.0);
    if (kind == diagonal) {
        ux = {1, 1, 0};
        uy = {-1, 1, 1};
    } else {
        ux = {step[kind], 0, step[kind]};
        uy = {0, step[kind], 0};
    }
    gt::ref::ProjectiveMap m;
    glm::dvec3 *planes[3] = {&m.s, &m.t, &m.r};
    for (int a = 0; a < dims; ++a) {
        const double c = start[a] - ux[a] * (x0 + 0.5) - uy[a] * (y0 + 0.5);
        *planes[a] = glm::dvec3(ux[a], uy[a], c) / static_cast<double>(size[a]);
    }
    if (dims < 2) m.t = {0, 0, 0.5};
    double q_const = 1;
    if (q_kind == 1) q_const = 2;
    if (q_kind == 2) q_const = 0.5;
    if (q_kind == 3) {
        // Q = (y - y0 + 1) / 8 at the pixel centres and S, T, R the affine planes / 8: s = u /
        // (y - y0 + 1), exact on the rows where that is a power of two, projective between.
        for (glm::dvec3 *p : {&m.s, &m.t, &m.r})
            *p *= 0.125;
        m.q = {0, 1.0 / 8, (0.5 - y0) / 8};
        return m;
    }
    for (glm::dvec3 *p : {&m.s, &m.t, &m.r})
        *p *= q_const;
    m.q = {0, 0, q_const};
    return m;
}

std::vector<AdversarialCase> adversarial_cases(std::mt19937 &rng) {
    const int targets[3] = {GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D};
    std::vector<AdversarialCase> cases(kTilesPerSide * kTilesPerSide);
    for (size_t k = 0; k < cases.size(); ++k) {
        AdversarialCase &c = cases[k];
        c.x0 = static_cast<int>(k % kTilesPerSide) * kTile;
        c.y0 = static_cast<int>(k / kTilesPerSide) * kTile;
        // Every combination of target, kind and q comes round: 3 x 4 x 4 = 48 in turn.
        const int target = targets[k % 3];
        const int dims = target == GL_TEXTURE_1D ? 1 : target == GL_TEXTURE_3D ? 3 : 2;
        Kind kind = static_cast<Kind>((k / 3) % kinds);
        if (kind == diagonal && dims == 1) kind = one_texel;
        const int q_kind = static_cast<int>((k / 12) % 4);
        // POT or NPOT, per axis; 3D stays small.
        auto side = [&](int max_pot) {
            return rng() % 2 ? 1 << (1 + rng() % max_pot) : 3 + static_cast<int>(rng() % 11);
        };
        const int w = side(dims == 3 ? 3 : 5);
        const int h = dims >= 2 ? side(dims == 3 ? 3 : 5) : 1;
        const int d = dims == 3 ? side(2) : 1;
        c.texture = random_texture_of(rng, target, w, h, d);
        Sampler &s = c.sampler;
        s.wrap_s = random_wrap(rng);
        s.wrap_t = random_wrap(rng);
        s.wrap_r = random_wrap(rng);
        s.min_filter = pick(rng, kMinFilters);
        s.mag_filter = pick(rng, kMagFilters);
        s.border = Color(unorm8(rng), unorm8(rng), unorm8(rng), unorm8(rng));
        // A bias of a multiple of 1/2 keeps lambda on a boundary.
        const double biases[4] = {0, 0, 0.5, -0.5};
        s.lod_bias = pick(rng, biases);
        c.map = adversarial_map(rng, kind, q_kind, {w, h, d}, dims, c.x0, c.y0);
        c.what = gt::ref::token_name(target) + " " + std::to_string(w) + "x" + std::to_string(h) +
                 "x" + std::to_string(d) + ", " + kKindNames[kind] + ", " + kQNames[q_kind];
    }
    return cases;
}

// glTexImage1D/2D/3D of every level of tex.
void upload(const gt::ref::Texture &tex) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int l = 0; l < tex.level_count(); ++l) {
        const gt::ref::Level &level = tex.level(l);
        const gt::ref::ClientImage image = gt::ref::client_image_of(level, tex.base_format);
        const void *p = image.bytes.data();
        if (tex.target == GL_TEXTURE_1D)
            glTexImage1D(GL_TEXTURE_1D, l, GL_RGBA, level.width, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
        else if (tex.target == GL_TEXTURE_3D)
            glTexImage3D(GL_TEXTURE_3D, l, GL_RGBA, level.width, level.height, level.depth, 0,
                         GL_RGBA, GL_UNSIGNED_BYTE, p);
        else
            glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, level.width, level.height, 0, GL_RGBA,
                         GL_UNSIGNED_BYTE, p);
    }
}

gt::Image render_adversarial(const std::vector<AdversarialCase> &cases, gt::HeadlessContext &ctx) {
    gt::gl_window_coordinates(kSize, kSize);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    std::vector<GLuint> names(cases.size());
    glGenTextures(static_cast<GLsizei>(names.size()), names.data());
    for (size_t k = 0; k < cases.size(); ++k) {
        const AdversarialCase &c = cases[k];
        const GLenum target = static_cast<GLenum>(c.texture->target);
        glBindTexture(target, names[k]);
        upload(*c.texture);
        gt::gl_apply_sampler(target, c.sampler);
        glEnable(target);
        gt::gl_draw_projective_quad(c.map, c.x0, c.y0, kTile, kTile);
        glDisable(target);
    }
    gt::Image image = ctx.read_pixels();
    glDeleteTextures(static_cast<GLsizei>(names.size()), names.data());
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    return image;
}

// Mesa 22.3.6 softpipe's wrap_linear_mirror_repeat (sp_tex_sample.c), in a mirrored copy
// (floor(s) odd), takes u = (1 - frac(s)) size + 1/2, texels floor(u) and floor(u) - 1, and
// the second's weight frac(1 - u). Where the mirrored coordinate is exactly a texel centre n +
// 1/2, u = n + 1 and that weight is frac(-n) = 0 where it should be 1: it returns texel n + 1
// instead of n (docs/mesa_defects.md). Whether pixel (x, y) of c may meet that: some axis under
// GL_MIRRORED_REPEAT in a mirrored copy within 1e-3 texel of a texel centre on some level (the
// coordinates of NPOT sizes are not floats: a superset of where softpipe's floats land).
bool softpipe_mirror_centre(const AdversarialCase &c, int x, int y) {
    const glm::dvec3 str = c.map.at(x + 0.5, y + 0.5);
    const int wraps[3] = {c.sampler.wrap_s, c.sampler.wrap_t, c.sampler.wrap_r};
    for (int a = 0; a < c.texture->dimensions(); ++a) {
        if (wraps[a] != GL_MIRRORED_REPEAT || !(static_cast<long>(std::floor(str[a])) & 1))
            continue;
        for (int l = 0; l < c.texture->level_count(); ++l) {
            const gt::ref::Level &level = c.texture->level(l);
            const int size = a == 0 ? level.width : a == 1 ? level.height : level.depth;
            const double m = (1 - (str[a] - std::floor(str[a]))) * size - 0.5;
            if (std::abs(m - std::round(m)) < 1e-3) return true;
        }
    }
    return false;
}

TEST(Differential, AdversarialCoordinatesLieInsideTheBounds) {
    auto ctx = gt::make_egl_context(false);
    ctx->resize(kSize, kSize);
    on_llvmpipe = gt::gl_renderer().find("llvmpipe") != std::string::npos;
    std::mt19937 rng(20260601);
    const std::vector<AdversarialCase> cases = adversarial_cases(rng);
    const gt::Image image = render_adversarial(cases, *ctx);
    gt::ref::Expectation e(kSize, kSize);
    for (const AdversarialCase &c : cases)
        gt::ref::expect_projective(e, c.texture, c.sampler, c.map, c.x0, c.y0, kTile, kTile);
    gt::Image mask;
    const gt::Verdict v = gt::verify(e, image, &mask);
    long defect = 0, unexplained = 0;
    for (const AdversarialCase &c : cases) {
        int n = 0;
        for (int y = c.y0; y < c.y0 + kTile; ++y)
            for (int x = c.x0; x < c.x0 + kTile; ++x) {
                if (!(mask.pixel(x, y)[0] == 255 && mask.pixel(x, y)[1] == 0)) continue;
                if (!on_llvmpipe && softpipe_mirror_centre(c, x, y))
                    ++defect; // the known softpipe defect, caught
                else
                    ++n;
            }
        unexplained += n;
        if (n)
            ADD_FAILURE() << n << " pixels outside the bounds: " << c.what << ", wrap "
                          << gt::ref::token_name(c.sampler.wrap_s) << "/"
                          << gt::ref::token_name(c.sampler.wrap_t) << "/"
                          << gt::ref::token_name(c.sampler.wrap_r) << ", min "
                          << gt::ref::token_name(c.sampler.min_filter) << ", mag "
                          << gt::ref::token_name(c.sampler.mag_filter) << ", bias "
                          << c.sampler.lod_bias << ", tile (" << c.x0 << ", " << c.y0 << ")";
    }
    std::printf("%zu adversarial cases: %ld pixels outside the bounds, %ld of them softpipe's "
                "GL_MIRRORED_REPEAT texel-centre defect\n",
                cases.size(), v.outside, defect);
    EXPECT_EQ(unexplained, 0);
    // The verifier still catches the defect (it is there to be caught: a fixed softpipe makes
    // this fail, and the exemption can go).
    if (on_llvmpipe) {
        EXPECT_EQ(v.outside, 0);
    } else {
        EXPECT_GT(defect, 0);
    }
}

// The defect's minimal reproduction: a 4x1 texture 10 20 30 40, GL_LINEAR, GL_MIRRORED_REPEAT,
// s = 1.375: the mirrored coordinate is (1 - 0.375) * 4 = 2.5, texel 2's centre, so GL must
// return 30. softpipe returns 40 (texel 3), and the verifier rejects it; llvmpipe returns 30.
TEST(Differential, SoftpipeMirroredRepeatLinearAtATexelCentre) {
    auto ctx = gt::make_egl_context(false);
    ctx->resize(kTile, kTile);
    on_llvmpipe = gt::gl_renderer().find("llvmpipe") != std::string::npos;
    const std::uint8_t texels[4 * 4] = {10, 10, 10, 255, 20, 20, 20, 255,
                                        30, 30, 30, 255, 40, 40, 40, 255};
    auto tex = std::make_shared<gt::ref::Texture>(gt::ref::make_texture(
        GL_TEXTURE_2D, GL_RGBA, gt::ref::make_level(4, 1, 1, GL_RGBA, texels)));
    Sampler s;
    s.wrap_s = s.wrap_t = GL_MIRRORED_REPEAT;
    s.min_filter = s.mag_filter = GL_LINEAR;
    gt::ref::ProjectiveMap map;
    map.s = {0, 0, 1.375};
    map.t = {0, 0, 0.5};
    const gt::GlTile tile{tex.get(), &s, &map, 0, 0, kTile, kTile};
    const gt::Image image = gt::gl_render_tiles({tile}, kTile, kTile, *ctx);
    gt::ref::Expectation e(kTile, kTile);
    gt::ref::expect_projective(e, tex, s, map, 0, 0, kTile, kTile);
    const gt::Verdict v = gt::verify(e, image);
    EXPECT_EQ(e.ideal(3, 3)[0], 30.0);
    if (on_llvmpipe) {
        EXPECT_EQ(image.pixel(3, 3)[0], 30);
        EXPECT_TRUE(v.pass()) << v.reason();
    } else {
        EXPECT_EQ(image.pixel(3, 3)[0], 40) << "softpipe's defect fixed? docs/mesa_defects.md";
        EXPECT_EQ(v.outside, kTile * kTile) << v.reason();
    }
}

// ---- Adversarial cube map directions ---------------------------------------------------------
// Quads whose directions r, affine across each 16x16 tile (w = 1), put pixel centres exactly on
// a face's texel centres and edges (face coordinates (sc / |ma| + 1) / 2 with |ma| = 1 and sc,
// tc dyadic on POT faces) with lambda exactly -1, 0 and 1, on every face, and tiles that run
// across a face edge (|sc| = |ma| on a line: a tie) and through a cube corner. Drawn through
// the reference's Scene (cube maps are looked up by direction). softpipe's cube LOD depends on
// the direction's length (docs/reference.md): there only GL_NEAREST or GL_LINEAR for both
// filters (no LOD at all), but GL_REPEAT too, which only softpipe honours on cube maps.

struct CubeCase {
    std::shared_ptr<gt::ref::Texture> texture;
    gt::ref::SceneState state;
    glm::dvec3 r[4]; // at the tile's corners (x0, y0), (x0 + 16, y0), (+16, +16), (x0, +16)
    int x0 = 0, y0 = 0;
    std::string what;
};

std::shared_ptr<gt::ref::Texture> random_cube(std::mt19937 &rng, int size) {
    auto tex = std::make_shared<gt::ref::Texture>();
    tex->target = GL_TEXTURE_CUBE_MAP;
    tex->base_format = GL_RGBA;
    tex->faces.resize(6);
    for (int f = 0; f < 6; ++f)
        for (int n = size;; n /= 2) {
            std::vector<std::uint8_t> data(static_cast<size_t>(n) * n * 4);
            for (auto &b : data)
                b = static_cast<std::uint8_t>(rng() & 255);
            tex->faces[f].push_back(gt::ref::make_level(n, n, 1, GL_RGBA, data.data()));
            if (n == 1) break;
        }
    return tex;
}

std::vector<CubeCase> cube_cases(std::mt19937 &rng, bool mipmaps) {
    constexpr int kPerSide = 16;
    std::vector<CubeCase> cases(kPerSide * kPerSide);
    // llvmpipe clamps cube map faces to their edges whatever the wrap modes (docs/
    // mesa_defects.md, LlvmpipeIgnoresCubeMapWrapModes): REPEAT on softpipe only.
    const int wraps[2] = {GL_CLAMP_TO_EDGE, mipmaps ? GL_CLAMP_TO_EDGE : GL_REPEAT};
    const int flat_filters[2] = {GL_NEAREST, GL_LINEAR};
    for (size_t k = 0; k < cases.size(); ++k) {
        CubeCase &c = cases[k];
        c.x0 = static_cast<int>(k % kPerSide) * kTile;
        c.y0 = static_cast<int>(k / kPerSide) * kTile;
        const int n = 1 << (2 + rng() % 3); // faces 4, 8 or 16
        c.texture = random_cube(rng, n);
        gt::ref::SceneUnit &u = c.state.units[0];
        u.enabled = true;
        u.texture = c.texture;
        u.env.mode = GL_REPLACE;
        u.sampler.wrap_s = u.sampler.wrap_t = u.sampler.wrap_r = pick(rng, wraps);
        u.sampler.min_filter = mipmaps ? pick(rng, kMinFilters) : pick(rng, flat_filters);
        u.sampler.mag_filter = mipmaps ? pick(rng, kMagFilters) : u.sampler.min_filter;
        // Face f's major axis a = f / 2 with sign; sc and tc along the other two axes, in face
        // texels: step texels per pixel (lambda = log2 step), starting on a centre or an edge.
        const int face = static_cast<int>(k % 6), axis = face / 2;
        const double sign = face % 2 ? -1 : 1;
        const int kind = static_cast<int>((k / 6) % 4);
        const double steps[4] = {0.5, 1, 2, 1};
        const double step = steps[kind];
        // kind 3: a tile twice as wide in face coordinates as the face, centred on an edge:
        // sc from -2 to 2 crosses |sc| = |ma| = 1 (and, with tc, a corner).
        const double start = kind == 3 ? -16.0 * 2 / n + (rng() % 2 ? 0.5 : 0) * 2 / n
                                       : (rng() % 2 ? 0.5 : 0.0) + static_cast<int>(rng() % 2);
        auto face_coord = [&](double x, double y, int which) {
            // Texels from the tile's corner, then sc or tc in [-1, 1] (= 2 u / n - 1).
            const double texels = kind == 3 ? (which ? y : x) * 4.0 / kTile * n / 2 / 2
                                            : start + step * (which ? y : x) - 0.5 * step;
            const double u0 = kind == 3 ? start * n / 2 + texels : texels;
            return 2 * u0 / n - (kind == 3 ? 0 : 1);
        };
        for (int v = 0; v < 4; ++v) {
            const double x = (v == 1 || v == 2) ? kTile : 0, y = v >= 2 ? kTile : 0;
            glm::dvec3 r(0.0);
            r[axis] = sign;
            r[(axis + 1) % 3] = face_coord(x, y, 0);
            r[(axis + 2) % 3] = face_coord(x, y, 1);
            c.r[v] = r;
        }
        const char *kinds[4] = {"lambda -1", "lambda 0", "lambda 1", "across a face edge"};
        c.what = "cube " + std::to_string(n) + ", face " + std::to_string(face) + ", " +
                 kinds[kind] + ", min " + gt::ref::token_name(u.sampler.min_filter) + ", mag " +
                 gt::ref::token_name(u.sampler.mag_filter) + ", wrap " +
                 gt::ref::token_name(u.sampler.wrap_s);
    }
    return cases;
}

// A reference gap these cases found (docs/reference.md, "Found by the adversarial cases"):
// implementations share the LOD across a 2x2 quad, and for a cube map the quad's LOD depends on
// which pixel it is computed at, since the face mapping's Jacobian depends on r (and the face):
// llvmpipe takes the quad's first pixel's. The Scene evaluates the Jacobian at each pixel's own
// r only. Whether GL's value at (x, y) lies inside the bounds once the LOD may come from any
// pixel of the quad, each on its own face(s): then the pixel is that gap, not a new failure.
bool inside_quad_shared_cube_lod(const CubeCase &c, const gt::Image &image, int x, int y) {
    auto r_at = [&](double px, double py) { // affine over the tile
        const double fx = (px - c.x0) / kTile, fy = (py - c.y0) / kTile;
        return c.r[0] + fx * (c.r[1] - c.r[0]) + fy * (c.r[3] - c.r[0]);
    };
    const glm::dvec3 dx = (c.r[1] - c.r[0]) / double(kTile), dy = (c.r[3] - c.r[0]) / double(kTile);
    const Sampler &smp = c.state.units[0].sampler;
    const int n = c.texture->level(smp.base_level).width;
    std::vector<gt::ref::TexelDerivatives> d;
    for (int q = 0; q < 4; ++q) {
        const glm::dvec3 rq = r_at((x & ~1) + q % 2 + 0.5, (y & ~1) + q / 2 + 0.5);
        for (int f : gt::ref::cube_face_candidates(rq)) {
            const gt::ref::CubeFaceDerivatives j = gt::ref::cube_face_derivatives(f, rq, dx, dy);
            d.push_back(gt::ref::texel_derivatives({j.d_dx, 0}, {j.d_dy, 0}, 2, {n, n, 1}));
        }
    }
    const gt::ref::LodRange lod = gt::ref::lambda_range(d.data(), static_cast<int>(d.size()), smp);
    const glm::dvec3 r = r_at(x + 0.5, y + 0.5);
    for (int f : gt::ref::cube_face_candidates(r)) {
        const gt::ref::CubeFaceCoord fc = gt::ref::cube_face_coord(f, r);
        const gt::ref::ColorRange range = gt::ref::sample_lod_range(
            *c.texture, smp, f, {fc.s, fc.t, 0}, lod.lo, lod.hi, glm::dvec3(1e-6));
        bool in = true;
        for (int ch = 0; ch < 4; ++ch)
            in = in && image.pixel(x, y)[ch] >= range.lo[ch] - 1e-9 &&
                 image.pixel(x, y)[ch] <= range.hi[ch] + 1e-9;
        if (in) return true;
    }
    return false;
}

TEST(Differential, AdversarialCubeDirectionsLieInsideTheBounds) {
    constexpr int kCubeFrame = 16 * kTile;
    auto ctx = gt::make_egl_context(false);
    ctx->resize(kCubeFrame, kCubeFrame);
    on_llvmpipe = gt::gl_renderer().find("llvmpipe") != std::string::npos;
    std::mt19937 rng(20260602);
    const std::vector<CubeCase> cases = cube_cases(rng, /*mipmaps=*/on_llvmpipe);
    // GL: each tile a GL_QUADS with its own cube map, directions as glTexCoord3d.
    gt::gl_window_coordinates(kCubeFrame, kCubeFrame);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_CUBE_MAP);
    std::vector<GLuint> names(cases.size());
    glGenTextures(static_cast<GLsizei>(names.size()), names.data());
    auto scene = std::make_shared<gt::ref::Scene>(gt::ref::Viewport{0, 0, kCubeFrame, kCubeFrame},
                                                  Color(0.0));
    for (size_t k = 0; k < cases.size(); ++k) {
        const CubeCase &c = cases[k];
        glBindTexture(GL_TEXTURE_CUBE_MAP, names[k]);
        for (int f = 0; f < 6; ++f)
            for (int l = 0; l < c.texture->level_count(); ++l) {
                const gt::ref::Level &level = c.texture->level(l, f);
                const gt::ref::ClientImage image = gt::ref::client_image_of(level, GL_RGBA);
                glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
                glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + static_cast<GLenum>(f), l, GL_RGBA,
                             level.width, level.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                             image.bytes.data());
            }
        gt::gl_apply_sampler(GL_TEXTURE_CUBE_MAP, c.state.units[0].sampler);
        const int xs[4] = {c.x0, c.x0 + kTile, c.x0 + kTile, c.x0};
        const int ys[4] = {c.y0, c.y0, c.y0 + kTile, c.y0 + kTile};
        glBegin(GL_QUADS);
        gt::ref::RasterVertex v[4];
        for (int i = 0; i < 4; ++i) {
            glTexCoord3d(c.r[i].x, c.r[i].y, c.r[i].z);
            glVertex2i(xs[i], ys[i]);
            v[i].clip = {2.0 * xs[i] / kCubeFrame - 1, 2.0 * ys[i] / kCubeFrame - 1, 0, 1};
            for (int a = 0; a < 4; ++a)
                v[i].attr[gt::ref::kColorAttribute + a] = 255;
            for (int a = 0; a < 3; ++a)
                v[i].attr[gt::ref::texcoord_attribute(0) + a] = c.r[i][a];
            v[i].attr[gt::ref::texcoord_attribute(0) + 3] = 1;
        }
        glEnd();
        scene->add_quad(v, c.state);
    }
    glDisable(GL_TEXTURE_CUBE_MAP);
    const gt::Image image = ctx->read_pixels();
    glDeleteTextures(static_cast<GLsizei>(names.size()), names.data());
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    gt::ref::Expectation e(kCubeFrame, kCubeFrame);
    e.set_model(0, 0, kCubeFrame, kCubeFrame, scene);
    gt::Image mask;
    const gt::Verdict v = gt::verify(e, image, &mask);
    long unexplained = 0, shared_lod = 0;
    for (const CubeCase &c : cases) {
        int n = 0;
        for (int y = c.y0; y < c.y0 + kTile; ++y)
            for (int x = c.x0; x < c.x0 + kTile; ++x) {
                if (!(mask.pixel(x, y)[0] == 255 && mask.pixel(x, y)[1] == 0)) continue;
                if (inside_quad_shared_cube_lod(c, image, x, y))
                    ++shared_lod;
                else
                    ++n;
            }
        unexplained += n;
        if (n)
            ADD_FAILURE() << n << " pixels outside the bounds: " << c.what << ", tile (" << c.x0
                          << ", " << c.y0 << ")";
        if (n && dump_failures) {
            // r is bilinear in the corners' values (affine: the tile is a parallelogram).
            auto r_at = [&](double px, double py) {
                const double fx = (px - c.x0) / kTile, fy = (py - c.y0) / kTile;
                return (1 - fx) * (1 - fy) * c.r[0] + fx * (1 - fy) * c.r[1] + fx * fy * c.r[2] +
                       (1 - fx) * fy * c.r[3];
            };
            for (int y = c.y0; y < c.y0 + kTile; ++y)
                for (int x = c.x0; x < c.x0 + kTile; ++x) {
                    const bool out = mask.pixel(x, y)[0] == 255 && mask.pixel(x, y)[1] == 0;
                    glm::u8vec4 lo, hi;
                    e.byte_bounds(x, y, lo, hi);
                    const glm::dvec3 r = r_at(x + 0.5, y + 0.5);
                    std::printf("(%d,%d)%s r (%.4f %.4f %.4f) face %d GL %d ideal %.1f [%d..%d]\n",
                                x - c.x0, y - c.y0, out ? " OUT" : "", r.x, r.y, r.z,
                                gt::ref::select_cube_face(r).face, image.pixel(x, y)[0],
                                e.ideal(x, y)[0], lo[0], hi[0]);
                }
        }
    }
    std::printf("%zu adversarial cube cases: %ld pixels outside the bounds, %ld of them inside "
                "once the quad's LOD may come from any of its pixels\n",
                cases.size(), v.outside, shared_lod);
    EXPECT_EQ(unexplained, 0);
    // The gap is there to be closed (in the Scene's cube lookup): then this fails and the
    // classification can go.
    if (on_llvmpipe) {
        EXPECT_GT(shared_lod, 0) << "the Scene accepts a quad-shared cube LOD now?";
    }
}

// llvmpipe clamps a cube map's faces to their edges whatever GL_TEXTURE_WRAP_S/T say, where
// GL 2.1 (section 3.8.6: the face's s, t are then looked up "using the rules given in sections
// 3.8.7 through 3.8.9", seamless filtering being a later extension) applies them. Reproduction:
// a 4x4 cube map whose face +X has column 3 at 200 and the rest 0, GL_REPEAT, GL_LINEAR, the
// direction (1, 0, -15/16): face (s, t) = (31/32, 1/2), u = 3.875, so LINEAR blends texel 3
// (weight 5/8) with texel 4 = texel 0 under REPEAT: 125. llvmpipe writes 200, what
// GL_CLAMP_TO_EDGE gives; softpipe 125. The verifier rejects llvmpipe's render (kept as an
// expected failure) and accepts it against GL_CLAMP_TO_EDGE.
TEST(Differential, LlvmpipeIgnoresCubeMapWrapModes) {
    auto ctx = gt::make_egl_context(false);
    ctx->resize(kTile, kTile);
    on_llvmpipe = gt::gl_renderer().find("llvmpipe") != std::string::npos;
    auto tex = std::make_shared<gt::ref::Texture>();
    tex->target = GL_TEXTURE_CUBE_MAP;
    tex->base_format = GL_RGBA;
    tex->faces.resize(6);
    for (int f = 0; f < 6; ++f) {
        std::vector<std::uint8_t> data(4 * 4 * 4, 0);
        for (int j = 0; j < 4; ++j)
            for (int c = 0; c < 4; ++c)
                data[(j * 4 + 3) * 4 + c] = f == 0 ? 200 : 0;
        for (int j = 0; j < 16; ++j)
            data[j * 4 + 3] = 255; // opaque
        tex->faces[f].push_back(gt::ref::make_level(4, 4, 1, GL_RGBA, data.data()));
    }
    gt::ref::SceneState state;
    gt::ref::SceneUnit &u = state.units[0];
    u.enabled = true;
    u.texture = tex;
    u.env.mode = GL_REPLACE;
    u.sampler.wrap_s = u.sampler.wrap_t = u.sampler.wrap_r = GL_REPEAT;
    u.sampler.min_filter = u.sampler.mag_filter = GL_LINEAR;
    const glm::dvec3 r(1, 0, -15.0 / 16);
    gt::gl_window_coordinates(kTile, kTile);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_CUBE_MAP, name);
    for (int f = 0; f < 6; ++f) {
        const gt::ref::ClientImage image = gt::ref::client_image_of(tex->level(0, f), GL_RGBA);
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + static_cast<GLenum>(f), 0, GL_RGBA, 4, 4, 0,
                     GL_RGBA, GL_UNSIGNED_BYTE, image.bytes.data());
    }
    gt::gl_apply_sampler(GL_TEXTURE_CUBE_MAP, u.sampler);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glTexCoord3d(r.x, r.y, r.z);
    glRecti(0, 0, kTile, kTile);
    glDisable(GL_TEXTURE_CUBE_MAP);
    const gt::Image image = ctx->read_pixels();
    glDeleteTextures(1, &name);
    auto verdict = [&](int wrap) {
        gt::ref::SceneState s = state;
        s.units[0].sampler.wrap_s = s.units[0].sampler.wrap_t = s.units[0].sampler.wrap_r = wrap;
        auto scene =
            std::make_shared<gt::ref::Scene>(gt::ref::Viewport{0, 0, kTile, kTile}, Color(0.0));
        gt::ref::RasterVertex v[4];
        const int xs[4] = {0, kTile, kTile, 0}, ys[4] = {0, 0, kTile, kTile};
        for (int i = 0; i < 4; ++i) {
            v[i].clip = {2.0 * xs[i] / kTile - 1, 2.0 * ys[i] / kTile - 1, 0, 1};
            for (int a = 0; a < 4; ++a)
                v[i].attr[gt::ref::kColorAttribute + a] = 255;
            for (int a = 0; a < 3; ++a)
                v[i].attr[gt::ref::texcoord_attribute(0) + a] = r[a];
            v[i].attr[gt::ref::texcoord_attribute(0) + 3] = 1;
        }
        scene->add_quad(v, s);
        gt::ref::Expectation e(kTile, kTile);
        e.set_model(0, 0, kTile, kTile, scene);
        return gt::verify(e, image);
    };
    const gt::Verdict repeat = verdict(GL_REPEAT), clamp = verdict(GL_CLAMP_TO_EDGE);
    if (on_llvmpipe) {
        EXPECT_EQ(image.pixel(8, 8)[0], 200) << "llvmpipe honours cube map wrap modes now? "
                                                "docs/mesa_defects.md";
        EXPECT_EQ(repeat.outside, kTile * kTile);
        EXPECT_TRUE(clamp.pass()) << clamp.reason();
    } else {
        EXPECT_EQ(image.pixel(8, 8)[0], 125);
        EXPECT_TRUE(repeat.pass()) << repeat.reason();
        EXPECT_EQ(clamp.outside, kTile * kTile);
    }
}

} // namespace
