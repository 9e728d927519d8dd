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
#include "ref/filter.hpp"
#include "ref/gl_tokens.hpp"
#include "ref/projective.hpp"
#include "verify.hpp"

#include <GL/gl.h>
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

} // namespace
