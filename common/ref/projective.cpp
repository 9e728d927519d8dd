#include "projective.hpp"

#include "anisotropic.hpp"
#include "cpu.hpp"
#include "filter.hpp"
#include "gl_tokens.hpp"
#include "precision.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

namespace gt::ref {

namespace {
double eval(const glm::dvec3 &plane, double x, double y) {
    return plane.x * x + plane.y * y + plane.z;
}

// How many pixels of a row the 2D ideal takes at once (into arrays on the stack).
constexpr int kRowChunk = 64;

// The 2D ideal's (s, t) at pixels c0 .. c0 + n - 1 of the row at py, and where lod says,
// rho^2 (GL's rho = max(|dx|, |dy|) in texels, squared): map.at and map.derivatives inlined.
// Compiled twice, for baseline x86-64 and for AVX2 (no FMA: the same roundings, so the same
// bits; the AVX2 clone takes four pixels per instruction where baseline takes two).
__attribute__((always_inline)) inline void row_coordinates_body(const ProjectiveMap &map,
                                                                glm::ivec3 size, double py, int c0,
                                                                int n, bool lod, double *s,
                                                                double *t, double *rho2) {
    const double w = size.x, h = size.y;
    alignas(64) double inv_q[kRowChunk]; // aligned: see ideal_row's arrays
    for (int k = 0; k < n; ++k) {
        const double fx = c0 + k + 0.5;
        const double S = map.s.x * fx + map.s.y * py + map.s.z;
        const double T = map.t.x * fx + map.t.y * py + map.t.z;
        inv_q[k] = 1 / (map.q.x * fx + map.q.y * py + map.q.z);
        s[k] = S * inv_q[k];
        t[k] = T * inv_q[k];
    }
    if (!lod) return;
    for (int k = 0; k < n; ++k) {
        const double ux = (map.s.x - s[k] * map.q.x) * inv_q[k] * w;
        const double uy = (map.s.y - s[k] * map.q.y) * inv_q[k] * w;
        const double vx = (map.t.x - t[k] * map.q.x) * inv_q[k] * h;
        const double vy = (map.t.y - t[k] * map.q.y) * inv_q[k] * h;
        rho2[k] = std::max(ux * ux + vx * vx, uy * uy + vy * vy);
    }
}

void row_coordinates(const ProjectiveMap &map, glm::ivec3 size, double py, int c0, int n, bool lod,
                     double *s, double *t, double *rho2) {
    row_coordinates_body(map, size, py, c0, n, lod, s, t, rho2);
}

#if GT_REF_AVX2_KERNELS
__attribute__((target("avx2"))) void row_coordinates_avx2(const ProjectiveMap &map, glm::ivec3 size,
                                                          double py, int c0, int n, bool lod,
                                                          double *s, double *t, double *rho2) {
    row_coordinates_body(map, size, py, c0, n, lod, s, t, rho2);
}
#else
void row_coordinates_avx2(const ProjectiveMap &map, glm::ivec3 size, double py, int c0, int n,
                          bool lod, double *s, double *t, double *rho2) {
    row_coordinates_body(map, size, py, c0, n, lod, s, t, rho2);
}
#endif
} // namespace

glm::dvec4 ProjectiveMap::homogeneous(double x, double y) const {
    return {eval(s, x, y), eval(t, x, y), eval(r, x, y), eval(q, x, y)};
}

glm::dvec3 ProjectiveMap::at(double x, double y) const {
    const glm::dvec4 h = homogeneous(x, y);
    return glm::dvec3(h) / h.w;
}

void ProjectiveMap::derivatives(double x, double y, glm::dvec3 &dx, glm::dvec3 &dy) const {
    // d(N/Q) = (dN - (N/Q) dQ) / Q.
    const glm::dvec4 h = homogeneous(x, y);
    const glm::dvec3 v = glm::dvec3(h) / h.w;
    dx = (glm::dvec3(s.x, t.x, r.x) - v * q.x) / h.w;
    dy = (glm::dvec3(s.y, t.y, r.y) - v * q.y) / h.w;
}

glm::dvec3 ProjectiveMap::coordinate_error(double x, double y) const {
    const glm::dvec4 h = homogeneous(x, y);
    return coordinate_error_at(x, y, h, glm::dvec3(h) / h.w);
}

glm::dvec3 ProjectiveMap::coordinate_error_at(double x, double y, const glm::dvec4 &h,
                                              const glm::dvec3 &v) const {
    auto magnitude = [&](const glm::dvec3 &p) {
        return std::abs(p.x * x) + std::abs(p.y * y) + std::abs(p.z);
    };
    const glm::dvec3 dn(kPlaneEvaluation * magnitude(s), kPlaneEvaluation * magnitude(t),
                        kPlaneEvaluation * magnitude(r));
    return quotient_error(v, dn, kPlaneEvaluation * magnitude(q), h.w);
}

int derivative_candidates(const ProjectiveMap &map, int px, int py, int dims, glm::ivec3 base_size,
                          TexelDerivatives out[5]) {
    glm::dvec3 dx, dy;
    map.derivatives(px + 0.5, py + 0.5, dx, dy);
    const double x0 = (px & ~1) + 0.5, y0 = (py & ~1) + 0.5;
    const glm::dvec3 quad[4] = {map.at(x0, y0), map.at(x0 + 1, y0), map.at(x0, y0 + 1),
                                map.at(x0 + 1, y0 + 1)};
    return quad_derivative_candidates(dx, dy, quad, dims, base_size, out);
}

ProjectiveTexture::ProjectiveTexture(std::shared_ptr<const Texture> tex, const Sampler &smp,
                                     const ProjectiveMap &map)
    : tex_((check_complete(*tex, smp), std::move(tex))), smp_(smp), map_(map), fast_(*tex_, smp_) {
    const Level &base = tex_->level(smp_.base_level);
    base_size_ = {base.width, base.height, base.depth};
    dims_ = tex_->dimensions();
    anisotropic_ = smp_.max_anisotropy > 1;
    bordered_ = with_texel_border(*tex_, smp_);
    if (tex_->target == GL_TEXTURE_CUBE_MAP)
        throw std::invalid_argument("reference: a cube map is looked up by direction: "
                                    "describe it with a scene, not a projective map");
    if (anisotropic_ && dims_ != 2)
        throw std::invalid_argument("reference: anisotropic filtering is modelled for 2D "
                                    "textures only");
}

Color ProjectiveTexture::ideal(int x, int y) const {
    Color c;
    ideal_row(y, x, x + 1, &c);
    return c;
}

void ProjectiveTexture::ideal_row(int y, int x0, int x1, Color *out) const {
    const double py = y + 0.5;
    if (anisotropic_) { // EWA on the levels of lambda' (anisotropic.hpp), a chunk at a time
        // map_.at and map_.derivatives with the same expressions (so the same bits), sharing
        // the homogeneous value and the quotient, s and t only (2D): this runs for every pixel
        // of every render.
        constexpr int kChunk = 64;
        alignas(64) glm::dvec2 st[kChunk]; // aligned: see the arrays below
        alignas(64) TexelDerivatives d[kChunk];
        const double w = base_size_.x, h = base_size_.y;
        for (int c0 = x0; c0 < x1; c0 += kChunk) {
            const int n = std::min(kChunk, x1 - c0);
            for (int k = 0; k < n; ++k) {
                const double fx = c0 + k + 0.5;
                const double hs = eval(map_.s, fx, py), ht = eval(map_.t, fx, py);
                const double hq = eval(map_.q, fx, py);
                const double s = hs / hq, t = ht / hq;
                st[k] = {s, t};
                d[k].dx = {(map_.s.x - s * map_.q.x) / hq * w, (map_.t.x - t * map_.q.x) / hq * h,
                           0.0};
                d[k].dy = {(map_.s.y - s * map_.q.y) / hq * w, (map_.t.y - t * map_.q.y) / hq * h,
                           0.0};
            }
            sample_anisotropic_bordered_n(*tex_, bordered_, st, d, n, out + (c0 - x0));
        }
        return;
    }
    if (dims_ != 2) {
        for (int x = x0; x < x1; ++x) {
            glm::dvec3 dx, dy;
            map_.derivatives(x + 0.5, py, dx, dy);
            const double lambda =
                lambda_from_rho(rho_exact(texel_derivatives(dx, dy, dims_, base_size_)), smp_);
            out[x - x0] = sample_lod(*tex_, smp_, 0, map_.at(x + 0.5, py), lambda);
        }
        return;
    }
    // map_.at and map_.derivatives along the row, inlined, in chunks the fast sampler takes at
    // once: this runs for every pixel of every render. The planes are evaluated afresh per
    // pixel (no running sums: exact).
    const bool lod = fast_.needs_lambda();
    // Aligned to a cache line: the kernels read and write them 32 bytes at a time, and at the
    // stack's 16-byte alignment every other access would straddle two lines.
    alignas(64) double s[kRowChunk], t[kRowChunk], lambda[kRowChunk];
    for (int c0 = x0; c0 < x1; c0 += kRowChunk) {
        const int n = std::min(kRowChunk, x1 - c0);
        if (cpu_has_avx2())
            row_coordinates_avx2(map_, base_size_, py, c0, n, lod, s, t, lambda);
        else
            row_coordinates(map_, base_size_, py, c0, n, lod, s, t, lambda);
        if (!lod)
            std::fill(lambda, lambda + n, 0.0);
        else if (fast_.continuous_in_lambda()) // log2 in float: kProjectiveIdealError
            lambda_from_rho_squared_fast_n(lambda, n, smp_, lambda);
        else
            lambda_from_rho_squared_n(lambda, n, smp_, lambda);
        fast_.sample_n(s, t, lambda, n, out + (c0 - x0));
    }
}

ColorRange ProjectiveTexture::bounds_2d(int x, int y) const {
    // The steps of bounds() below with the same expressions, for the s and t axes only: a 2D
    // texture's lookup reads neither r nor its error (the filters take dims axes, and
    // derivative candidates leave the third at 0), so leaving out R / Q, its derivatives and
    // its error (8 of the 24 divisions) changes no bit. ref_lod_tests checks it against the
    // composed public steps.
    const double px = x + 0.5, py = y + 0.5;
    const double S = eval(map_.s, px, py), T = eval(map_.t, px, py), Q = eval(map_.q, px, py);
    const double vs = S / Q, vt = T / Q;
    const double x0 = (x & ~1) + 0.5, y0 = (y & ~1) + 0.5;
    double qs[4], qt[4]; // map_.at at the quad's centres (x0, y0), (x0 + 1, y0), (x0, y0 + 1), ...
    for (int k = 0; k < 4; ++k) {
        const double cx = x0 + (k & 1), cy = y0 + (k >> 1);
        const double cq = eval(map_.q, cx, cy);
        qs[k] = eval(map_.s, cx, cy) / cq;
        qt[k] = eval(map_.t, cx, cy) / cq;
    }
    // quad_derivative_candidates: the exact derivatives (the quotient rule, as
    // ProjectiveMap::derivatives), then rows (x) and columns (y) of the quad, in texels.
    const double w = base_size_.x, h = base_size_.y;
    TexelDerivatives d[5];
    d[0].dx.x = (map_.s.x - vs * map_.q.x) / Q * w;
    d[0].dx.y = (map_.t.x - vt * map_.q.x) / Q * h;
    d[0].dy.x = (map_.s.y - vs * map_.q.y) / Q * w;
    d[0].dy.y = (map_.t.y - vt * map_.q.y) / Q * h;
    const double row_s[2] = {qs[1] - qs[0], qs[3] - qs[2]},
                 row_t[2] = {qt[1] - qt[0], qt[3] - qt[2]};
    const double col_s[2] = {qs[2] - qs[0], qs[3] - qs[1]},
                 col_t[2] = {qt[2] - qt[0], qt[3] - qt[1]};
    for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c) {
            TexelDerivatives &e = d[1 + 2 * r + c];
            e.dx.x = row_s[r] * w;
            e.dx.y = row_t[r] * h;
            e.dy.x = col_s[c] * w;
            e.dy.y = col_t[c] * h;
        }
    // coordinate_error_at and quotient_error, s and t.
    auto magnitude = [&](const glm::dvec3 &p) {
        return std::abs(p.x * px) + std::abs(p.y * py) + std::abs(p.z);
    };
    const double dq = kPlaneEvaluation * magnitude(map_.q);
    const double es = (kPlaneEvaluation * magnitude(map_.s) + std::abs(vs) * dq) / std::abs(Q) +
                      std::abs(vs) * kDivision;
    const double et = (kPlaneEvaluation * magnitude(map_.t) + std::abs(vt) * dq) / std::abs(Q) +
                      std::abs(vt) * kDivision;
    const LodRange lod = lambda_range(d, 5, smp_);
    return sample_lod_range_2d_bordered(*tex_, bordered_, 0, {vs, vt, 0.0}, lod.lo, lod.hi,
                                        {es, et, 0.0});
}

ColorRange ProjectiveTexture::bounds(int x, int y) const {
    if (!anisotropic_ && dims_ == 2) return bounds_2d(x, y);
    // map_.at, map_.derivatives and map_.coordinate_error at the pixel's centre share the
    // homogeneous value h and the quotient v = h / h.w: computed once here with the same
    // expressions as those three (so the same bits), where each would compute them again.
    const double px = x + 0.5, py = y + 0.5;
    const glm::dvec4 h = map_.homogeneous(px, py);
    const glm::dvec3 v = glm::dvec3(h) / h.w;
    const glm::dvec3 dx = (glm::dvec3(map_.s.x, map_.t.x, map_.r.x) - v * map_.q.x) / h.w;
    const glm::dvec3 dy = (glm::dvec3(map_.s.y, map_.t.y, map_.r.y) - v * map_.q.y) / h.w;
    const double x0 = (x & ~1) + 0.5, y0 = (y & ~1) + 0.5;
    const glm::dvec3 quad[4] = {map_.at(x0, y0), map_.at(x0 + 1, y0), map_.at(x0, y0 + 1),
                                map_.at(x0 + 1, y0 + 1)};
    TexelDerivatives d[5];
    const int n = quad_derivative_candidates(dx, dy, quad, dims_, base_size_, d);
    const glm::dvec3 error = map_.coordinate_error_at(px, py, h, v);
    if (anisotropic_) return sample_anisotropic_range(*tex_, smp_, v, d, n, error);
    const LodRange lod = lambda_range(d, n, smp_);
    return sample_lod_range(*tex_, smp_, 0, v, lod.lo, lod.hi, error);
}

std::string ProjectiveTexture::describe(int x, int y) const {
    const glm::dvec3 str = map_.at(x + 0.5, y + 0.5);
    char at[96];
    std::snprintf(at, sizeof at, " at (%.6g, %.6g, %.6g)", str.x, str.y, str.z);
    return "texture (" + describe_texture(*tex_, smp_) + ") through a projective map" + at +
           ", GL_REPLACE";
}

void expect_projective(Expectation &expect, const std::shared_ptr<const Texture> &tex,
                       const Sampler &smp, const ProjectiveMap &map, int x0, int y0, int w, int h) {
    expect.set_model(x0, y0, w, h, std::make_shared<ProjectiveTexture>(tex, smp, map));
}

} // namespace gt::ref
