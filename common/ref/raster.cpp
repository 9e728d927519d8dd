// Triangle and polygon rasterization (GL 2.1 section 3.5.1, GL 4.6 compatibility section
// 14.6.1): point sampling, eq. 3.8 at pixel centres, exact derivatives, snapping latitude.
//
// Why kSnapDistance decides "edge": snapping moves each vertex at most r = kSnapDistance, so the
// snapped triangle T' lies within r of the exact one T, and T lies within r of T'. A pixel centre
// farther than r outside T is then outside T'. One farther than r inside T (from every edge) is
// inside T': otherwise a line through it would have every snapped vertex strictly on one side,
// every exact vertex more than -r beyond it, and so all of T, contradicting the disc of radius
// > r around the centre inside T. Only centres within r of an edge segment can change. Nothing
// here needs the move to be snapping: r is the triangle's vertex latitude, kSnapDistance plus
// any error GL's own float computation of the position has (a vertex shader's displacement).
//
// Why the value slack is what it is: an affine map M takes T onto T' (v_k -> v_k + e_k,
// |e_k| <= r), and a conforming value at p is the exact value at q = M^-1(p), since eq. 3.8
// depends only on the barycentric coordinates and the unsnapped w_k. From p = q + sum
// lambda_k(q) e_k, |q - p| <= r sum |lambda_k(q)| <= r (S + H |q - p|) with S = sum
// |lambda_k(p)| and H = sum |grad lambda_k| = sum 1/altitude_k, so |q - p| <= rho =
// r S / (1 - r H). With f = N/D (N = sum lambda_k a_k/w_k, D = sum lambda_k/w_k, both affine)
// and N(p) = f(p) D(p): f(q) - f(p) = (grad N - f grad D).(q - p) / D(q), hence
// |f(q) - f(p)| <= |grad N - f grad D| rho / (D(p) - |grad D| rho).
#include "raster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace gt::ref {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

double cross(glm::dvec2 u, glm::dvec2 v) {
    return u.x * v.y - u.y * v.x;
}

bool lexicographically_less(glm::dvec2 a, glm::dvec2 b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
}

// The edge function of the directed line a -> b at p (positive on its left). Evaluated from the
// lexicographically smaller endpoint so that e(a, b, p) == -e(b, a, p) bit for bit: the two
// triangles beside a shared edge then see exactly opposite values, and the tie-break gives
// each pixel centre to exactly one of them.
double edge_function(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
    if (lexicographically_less(b, a)) return -cross(a - b, p - b);
    return cross(b - a, p - a);
}

double segment_distance(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
    const glm::dvec2 d = b - a;
    const double length2 = glm::dot(d, d);
    const double t = length2 > 0.0 ? std::clamp(glm::dot(p - a, d) / length2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + t * d));
}

glm::dvec2 pixel_centre(int x, int y) {
    return {x + 0.5, y + 0.5};
}

void check_vertex(const RasterVertex &v, int index) {
    const glm::dvec4 &c = v.clip;
    if (!(c.w > 0.0))
        throw std::invalid_argument("rasterize: vertex " + std::to_string(index) +
                                    " has w <= 0; this reference does not clip at the near plane");
    if (!(std::abs(c.z) <= c.w))
        throw std::invalid_argument("rasterize: vertex " + std::to_string(index) +
                                    " lies outside -w <= z <= w; this reference does not clip");
}

// The pixels whose centres lie within margin of the window-space box [lo, hi], inside the
// viewport.
struct PixelBox {
    int x0, y0, x1, y1; // inclusive
};

PixelBox pixel_box(glm::dvec2 lo, glm::dvec2 hi, double margin, const Viewport &vp) {
    // Centre c = i + 0.5 within [lo - margin, hi + margin], clamped to the viewport in double
    // first: a vertex with a tiny w lies far beyond any int.
    auto clamp_x = [&](double v) { return std::clamp(v, vp.x - 1.0, vp.x + vp.width + 1.0); };
    auto clamp_y = [&](double v) { return std::clamp(v, vp.y - 1.0, vp.y + vp.height + 1.0); };
    PixelBox box;
    box.x0 = std::max(vp.x, static_cast<int>(clamp_x(std::ceil(lo.x - margin - 0.5))));
    box.y0 = std::max(vp.y, static_cast<int>(clamp_y(std::ceil(lo.y - margin - 0.5))));
    box.x1 =
        std::min(vp.x + vp.width - 1, static_cast<int>(clamp_x(std::floor(hi.x + margin - 0.5))));
    box.y1 =
        std::min(vp.y + vp.height - 1, static_cast<int>(clamp_y(std::floor(hi.y + margin - 0.5))));
    return box;
}

PixelBox bounding_pixels(const glm::dvec2 *points, int count, double margin, const Viewport &vp) {
    glm::dvec2 lo = points[0], hi = points[0];
    for (int i = 1; i < count; ++i) {
        lo = glm::min(lo, points[i]);
        hi = glm::max(hi, points[i]);
    }
    return pixel_box(lo, hi, margin, vp);
}

// Snapping term of the slack for one attribute (see the top of this file).
double snap_slack(glm::dvec2 grad_n, glm::dvec2 grad_d, double f, double d, double rho) {
    const double denominator = d - glm::length(grad_d) * rho;
    if (!(denominator > 0.0)) return kInfinity;
    return glm::length(grad_n - f * grad_d) * rho / denominator;
}

// Float term: kFloatInterpolationUlps roundings of the largest plane-equation term, with the
// plane's a0 at the window origin, for N and for D, carried through f = N / D.
double float_slack(glm::dvec2 p, double n, glm::dvec2 grad_n, double d, glm::dvec2 grad_d,
                   double f) {
    const double n_terms =
        std::abs(n - glm::dot(grad_n, p)) + std::abs(grad_n.x * p.x) + std::abs(grad_n.y * p.y);
    const double d_terms =
        std::abs(d - glm::dot(grad_d, p)) + std::abs(grad_d.x * p.x) + std::abs(grad_d.y * p.y);
    return kFloatInterpolationUlps * kFloatUnitRoundoff * (n_terms + std::abs(f) * d_terms) / d;
}

} // namespace

glm::dvec2 window_position(const glm::dvec4 &clip, const Viewport &vp) {
    const glm::dvec2 ndc(clip.x / clip.w, clip.y / clip.w);
    return {vp.x + (ndc.x + 1.0) * (vp.width / 2.0), vp.y + (ndc.y + 1.0) * (vp.height / 2.0)};
}

RasterTriangle::RasterTriangle(const RasterVertex v[3], int attribute_count,
                               const Viewport &viewport, Interpolation interpolation,
                               double vertex_latitude)
    : latitude_(vertex_latitude), count_(attribute_count) {
    if (!(vertex_latitude >= kSnapDistance))
        throw std::invalid_argument("rasterize: a vertex latitude below the snapping's");
    if (attribute_count < 0 || attribute_count > kMaxAttributes)
        throw std::invalid_argument("rasterize: attribute_count must be 0.." +
                                    std::to_string(kMaxAttributes));
    for (int k = 0; k < 3; ++k) {
        check_vertex(v[k], k);
        window_[k] = window_position(v[k].clip, viewport);
        inverse_w_[k] = interpolation == Interpolation::perspective ? 1.0 / v[k].clip.w : 1.0;
        weighted_[k] = Attributes{};
        for (int j = 0; j < count_; ++j)
            weighted_[k][j] = v[k].attr[j] * inverse_w_[k];
    }
    for (int k = 0; k < 3; ++k) {
        orientation_[k] = edge_function(k, window_[k]);
        if (!(std::isfinite(orientation_[k]) && orientation_[k] != 0.0) ||
            (orientation_[k] > 0.0) != (orientation_[0] > 0.0)) {
            degenerate_ = true;
            return;
        }
    }
    for (int k = 0; k < 3; ++k) {
        const glm::dvec2 d = window_[(k + 2) % 3] - window_[(k + 1) % 3];
        gradient_[k] = glm::dvec2(-d.y, d.x) / orientation_[k];
        inverse_altitudes_ += glm::length(gradient_[k]);
    }
    fragile_ = latitude_ * inverse_altitudes_ >= 1.0;
}

double RasterTriangle::edge_function(int k, glm::dvec2 p) const {
    return gt::ref::edge_function(window_[(k + 1) % 3], window_[(k + 2) % 3], p);
}

// Ties go to left edges (inward normal pointing to +x) and to horizontal bottom edges (inward
// normal +y, window y up). The triangle on the other side has the opposite normal.
bool RasterTriangle::owns_tie(int k) const {
    const glm::dvec2 d = window_[(k + 2) % 3] - window_[(k + 1) % 3];
    const double sign = orientation_[k] > 0.0 ? 1.0 : -1.0;
    const glm::dvec2 inward(-d.y * sign, d.x * sign);
    return inward.x > 0.0 || (inward.x == 0.0 && inward.y > 0.0);
}

bool RasterTriangle::covers(glm::dvec2 p) const {
    if (degenerate_) return false;
    for (int k = 0; k < 3; ++k) {
        const double e = edge_function(k, p);
        const double inward = orientation_[k] > 0.0 ? e : -e;
        if (inward < 0.0 || (inward == 0.0 && !owns_tie(k))) return false;
    }
    return true;
}

double RasterTriangle::edge_distance(int k, glm::dvec2 p) const {
    return segment_distance(window_[(k + 1) % 3], window_[(k + 2) % 3], p);
}

double RasterTriangle::barycentric(int k, glm::dvec2 p) const {
    return edge_function(k, p) / orientation_[k];
}

Attributes RasterTriangle::interpolate(glm::dvec2 p) const {
    Attributes value{};
    if (degenerate_) return value;
    double n[kMaxAttributes] = {}, d = 0.0;
    for (int k = 0; k < 3; ++k) {
        const double lambda = barycentric(k, p);
        d += lambda * inverse_w_[k];
        for (int j = 0; j < count_; ++j)
            n[j] += lambda * weighted_[k][j];
    }
    for (int j = 0; j < count_; ++j)
        value[j] = n[j] / d;
    return value;
}

Fragment RasterTriangle::fragment(int x, int y) const {
    return make_fragment<true>(x, y);
}

Fragment RasterTriangle::fragment_values(int x, int y) const {
    return make_fragment<false>(x, y);
}

template <bool with_bounds> Fragment RasterTriangle::make_fragment(int x, int y) const {
    Fragment frag;
    frag.x = x;
    frag.y = y;
    const glm::dvec2 p = pixel_centre(x, y);
    frag.inside = covers(p);
    if (degenerate_) return frag;

    double lambda[3], abs_sum = 0.0, d = 0.0;
    glm::dvec2 grad_d(0.0);
    for (int k = 0; k < 3; ++k) {
        lambda[k] = barycentric(k, p);
        abs_sum += std::abs(lambda[k]);
        d += lambda[k] * inverse_w_[k];
        grad_d += gradient_[k] * inverse_w_[k];
    }
    const double rho =
        fragile_ ? kInfinity : latitude_ * abs_sum / (1.0 - latitude_ * inverse_altitudes_);
    for (int j = 0; j < count_; ++j) {
        double n = 0.0;
        glm::dvec2 grad_n(0.0);
        for (int k = 0; k < 3; ++k) {
            n += lambda[k] * weighted_[k][j];
            grad_n += gradient_[k] * weighted_[k][j];
        }
        const double f = n / d;
        // Quotient rule: d(N/D) = (dN - f dD) / D.
        const glm::dvec2 grad_f = (grad_n - f * grad_d) / d;
        frag.value[j] = f;
        frag.ddx[j] = grad_f.x;
        frag.ddy[j] = grad_f.y;
        if (!with_bounds) continue;
        frag.slack[j] = (d > 0.0 && !fragile_) ? snap_slack(grad_n, grad_d, f, d, rho) +
                                                     float_slack(p, n, grad_n, d, grad_d, f)
                                               : kInfinity;
    }
    if (!with_bounds) return frag;
    const int qx = x & ~1, qy = y & ~1;
    for (int corner = 0; corner < 4; ++corner)
        frag.quad[corner] = interpolate(pixel_centre(qx + (corner & 1), qy + (corner >> 1)));
    return frag;
}

void rasterize_triangle(const RasterVertex v[3], int attribute_count, const Viewport &viewport,
                        Interpolation interpolation, const FragmentSink &emit,
                        double vertex_latitude, FragmentDetail detail) {
    const RasterVertex outline[3] = {v[0], v[1], v[2]};
    rasterize_polygon(outline, 3, attribute_count, viewport, interpolation, emit, vertex_latitude,
                      detail);
}

namespace {

// Rasterizes the triangles (given as vertex indices into the outline) of a convex polygon.
void rasterize_triangles(const RasterVertex *v, int vertex_count,
                         const std::vector<std::array<int, 3>> &triangles, int attribute_count,
                         const Viewport &viewport, Interpolation interpolation,
                         const FragmentSink &emit, double latitude, FragmentDetail detail) {
    std::vector<glm::dvec2> outline(static_cast<size_t>(vertex_count));
    for (int i = 0; i < vertex_count; ++i) {
        check_vertex(v[i], i);
        outline[i] = window_position(v[i].clip, viewport);
    }
    auto outline_distance = [&](glm::dvec2 p) {
        double best = kInfinity;
        for (int i = 0; i < vertex_count; ++i)
            best = std::min(best, segment_distance(outline[i], outline[(i + 1) % vertex_count], p));
        return best;
    };
    auto is_outline_edge = [&](int a, int b) {
        return (a + 1) % vertex_count == b || (b + 1) % vertex_count == a;
    };
    for (size_t t = 0; t < triangles.size(); ++t) {
        const std::array<int, 3> &idx = triangles[t];
        const RasterVertex corners[3] = {v[idx[0]], v[idx[1]], v[idx[2]]};
        const RasterTriangle tri(corners, attribute_count, viewport, interpolation, latitude);
        if (tri.degenerate()) continue;
        bool inner[3];
        for (int k = 0; k < 3; ++k)
            inner[k] = !is_outline_edge(idx[(k + 1) % 3], idx[(k + 2) % 3]);
        const glm::dvec2 points[3] = {tri.window(0), tri.window(1), tri.window(2)};
        const PixelBox box = bounding_pixels(points, 3, latitude, viewport);
        for (int y = box.y0; y <= box.y1; ++y) {
            for (int x = box.x0; x <= box.x1; ++x) {
                const glm::dvec2 p = pixel_centre(x, y);
                double own = kInfinity, seam = kInfinity;
                for (int k = 0; k < 3; ++k) {
                    const double dist = tri.edge_distance(k, p);
                    own = std::min(own, dist);
                    if (inner[k]) seam = std::min(seam, dist);
                }
                const bool inside = tri.covers(p);
                if (!inside && own > latitude) continue;
                Fragment frag;
                if (detail == FragmentDetail::full) {
                    frag = tri.fragment(x, y);
                } else {
                    frag.x = x;
                    frag.y = y;
                    frag.inside = inside; // tri.fragment's own covers(p)
                }
                frag.edge = outline_distance(p) <= latitude;
                frag.seam = seam <= latitude;
                frag.triangle = static_cast<int>(t);
                emit(frag);
            }
        }
    }
}

} // namespace

void rasterize_polygon(const RasterVertex *v, int vertex_count, int attribute_count,
                       const Viewport &viewport, Interpolation interpolation,
                       const FragmentSink &emit, double vertex_latitude, FragmentDetail detail) {
    if (vertex_count < 3) return;
    std::vector<std::array<int, 3>> fan;
    for (int i = 1; i + 1 < vertex_count; ++i)
        fan.push_back({0, i, i + 1});
    rasterize_triangles(v, vertex_count, fan, attribute_count, viewport, interpolation, emit,
                        vertex_latitude, detail);
}

void rasterize_quad(const RasterVertex v[4], QuadDiagonal diagonal, int attribute_count,
                    const Viewport &viewport, Interpolation interpolation, const FragmentSink &emit,
                    double vertex_latitude, FragmentDetail detail) {
    const std::vector<std::array<int, 3>> split =
        diagonal == QuadDiagonal::v0_v2 ? std::vector<std::array<int, 3>>{{0, 1, 2}, {0, 2, 3}}
                                        : std::vector<std::array<int, 3>>{{0, 1, 3}, {1, 2, 3}};
    rasterize_triangles(v, 4, split, attribute_count, viewport, interpolation, emit,
                        vertex_latitude, detail);
}

} // namespace gt::ref
