// The reference rasterizer (GL 2.1 section 3.5.1): perspective-correct vs affine values worked
// out by hand, derivatives vs finite differences, covered-pixel counts of rectangles, the
// shared-edge rule over random triangle pairs, the snapping slack, and rejected input.
#include "ref/raster.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

using namespace gt::ref;

namespace {

// A vertex at window position (x, y) of viewport vp with clip w: clip = (ndc * w, z = 0, w).
RasterVertex at_window(double x, double y, double w, const Viewport &vp,
                       std::initializer_list<double> attr = {}) {
    RasterVertex v;
    const double nx = (x - vp.x) / (vp.width / 2.0) - 1.0;
    const double ny = (y - vp.y) / (vp.height / 2.0) - 1.0;
    v.clip = glm::dvec4(nx * w, ny * w, 0.0, w);
    int j = 0;
    for (double a : attr)
        v.attr[j++] = a;
    return v;
}

using PixelKey = std::pair<int, int>;

std::vector<Fragment> collect_triangle(const RasterVertex v[3], int count, const Viewport &vp,
                                       Interpolation interp) {
    std::vector<Fragment> out;
    rasterize_triangle(v, count, vp, interp, [&](const Fragment &f) { out.push_back(f); });
    return out;
}

const Fragment *find(const std::vector<Fragment> &frags, int x, int y) {
    for (const Fragment &f : frags)
        if (f.x == x && f.y == y) return &f;
    return nullptr;
}

// The triangle of the hand computations: viewport 32x32, A = (0.5, 0.5) with w = 1,
// B = (16.5, 0.5) with w = 4, C = (0.5, 16.5) with w = 1; attribute 0 at A and C, 1 at B.
// In clip coordinates (ndc = window / 16 - 1): A = (-0.96875, -0.96875, 0, 1),
// B = (0.125, -3.875, 0, 4), C = (-0.96875, 0.03125, 0, 1), all exact in binary.
// The barycentric coordinate of B is lambda = (x - 0.5) / 16 (edge AC is the line x = 0.5).
// A and C share w and value, so eq. 3.8 reduces to
//   f = (lambda / 4) / ((1 - lambda) + lambda / 4) = lambda / (4 - 3 lambda),
//   df/dx = 4 / (4 - 3 lambda)^2 / 16,  d2f/dx2 = 24 / (4 - 3 lambda)^3 / 256,
// and affine interpolation gives f = lambda, df/dx = 1/16.
const Viewport kHandViewport{0, 0, 32, 32};
void hand_triangle(RasterVertex v[3], bool w4_at_b = true) {
    v[0] = at_window(0.5, 0.5, 1.0, kHandViewport, {0.0});
    v[1] = at_window(16.5, 0.5, w4_at_b ? 4.0 : 1.0, kHandViewport, {w4_at_b ? 1.0 : 0.0});
    v[2] = at_window(0.5, 16.5, w4_at_b ? 1.0 : 4.0, kHandViewport, {w4_at_b ? 0.0 : 1.0});
}

} // namespace

TEST(Raster, WindowPositionFollowsTheViewportTransform) {
    // (x/w + 1) * width/2 + x0: clip (2, -1, 0, 4), viewport (10, 20, 64, 32):
    // x = (0.5 + 1) * 32 + 10 = 58, y = (-0.25 + 1) * 16 + 20 = 32.
    const glm::dvec2 p = window_position({2.0, -1.0, 0.0, 4.0}, {10, 20, 64, 32});
    EXPECT_DOUBLE_EQ(p.x, 58.0);
    EXPECT_DOUBLE_EQ(p.y, 32.0);
}

TEST(Raster, ScreenSpaceMidpointIsPerspectiveCorrectNotAffine) {
    RasterVertex v[3];
    hand_triangle(v);
    // Pixel (8, 1) has centre (8.5, 1.5): lambda_B = 8 / 16 = 1/2, halfway in screen space
    // between edge AC (w = 1) and B (w = 4). Perspective: f = 0.5 / (4 - 1.5) = 0.2, i.e. only a
    // fifth of the way in eye space; df/dx = 4 / 2.5^2 / 16 = 0.64 / 16 = 0.04; df/dy = 0.
    // Affine: f = 0.5, df/dx = 0.0625.
    const auto persp = collect_triangle(v, 1, kHandViewport, Interpolation::perspective);
    const auto affine = collect_triangle(v, 1, kHandViewport, Interpolation::affine);
    const Fragment *p = find(persp, 8, 1), *a = find(affine, 8, 1);
    ASSERT_NE(p, nullptr);
    ASSERT_NE(a, nullptr);
    EXPECT_TRUE(p->inside);
    EXPECT_FALSE(p->edge);
    EXPECT_NEAR(p->value[0], 0.2, 1e-15);
    EXPECT_NEAR(p->ddx[0], 0.04, 1e-15);
    EXPECT_NEAR(p->ddy[0], 0.0, 1e-15);
    EXPECT_NEAR(a->value[0], 0.5, 1e-15);
    EXPECT_NEAR(a->ddx[0], 0.0625, 1e-15);
    EXPECT_NEAR(a->ddy[0], 0.0, 1e-15);
    // At lambda_B = 3/4 (pixel (12, 1), centre 12.5): perspective 0.75 / 1.75 = 3/7.
    EXPECT_NEAR(find(persp, 12, 1)->value[0], 3.0 / 7.0, 1e-15);
    EXPECT_NEAR(find(affine, 12, 1)->value[0], 0.75, 1e-15);
}

TEST(Raster, ConstantAttributesStayConstantUnderPerspective) {
    RasterVertex v[3];
    hand_triangle(v);
    for (RasterVertex &vertex : v)
        vertex.attr[1] = 42.0;
    // (sum lambda_k 42 / w_k) / (sum lambda_k / w_k) = 42 everywhere, with zero derivatives.
    for (const Fragment &f : collect_triangle(v, 2, kHandViewport, Interpolation::perspective)) {
        EXPECT_NEAR(f.value[1], 42.0, 1e-12);
        EXPECT_NEAR(f.ddx[1], 0.0, 1e-12);
        EXPECT_NEAR(f.ddy[1], 0.0, 1e-12);
    }
}

TEST(Raster, DerivativesMatchFiniteDifferences) {
    // Forward difference error <= h/2 * max |f''| over the step. Here max |d2f/dx2| over the
    // triangle (lambda in [0, 1]) is 24 / 1^3 / 256 = 0.09375, so with h = 2^-10 the error is at
    // most 4.6e-5; the evaluation's rounding (a few ulps of f <= 1, divided by h) adds < 1e-12.
    const double h = 1.0 / 1024.0;
    const double tolerance = h / 2.0 * 0.09375 + 1e-12;
    for (bool along_x : {true, false}) {
        RasterVertex v[3];
        hand_triangle(v, along_x); // w = 4 at B (f varies with x) or at C (f varies with y)
        const RasterTriangle tri(v, 1, kHandViewport, Interpolation::perspective);
        int checked = 0;
        for (const Fragment &f :
             collect_triangle(v, 1, kHandViewport, Interpolation::perspective)) {
            if (!f.inside) continue;
            const glm::dvec2 p(f.x + 0.5, f.y + 0.5);
            const double dx = (tri.interpolate(p + glm::dvec2(h, 0))[0] - f.value[0]) / h;
            const double dy = (tri.interpolate(p + glm::dvec2(0, h))[0] - f.value[0]) / h;
            EXPECT_NEAR(f.ddx[0], dx, tolerance) << f.x << "," << f.y;
            EXPECT_NEAR(f.ddy[0], dy, tolerance) << f.x << "," << f.y;
            // The attribute varies along one axis only.
            EXPECT_EQ(along_x ? f.ddy[0] : f.ddx[0], 0.0);
            ++checked;
        }
        EXPECT_GT(checked, 100);
    }
}

TEST(Raster, QuadValuesGiveTheOnePixelDifferencesGlTakes) {
    // quad[1] - quad[0] is a forward difference with h = 1 from the quad's first pixel: it is
    // within 1/2 * 0.09375 = 0.046875 of ddx there (the bound above), and for affine
    // interpolation it is exactly 1/16 (f is linear in x).
    RasterVertex v[3];
    hand_triangle(v);
    for (const Fragment &f : collect_triangle(v, 1, kHandViewport, Interpolation::perspective)) {
        if ((f.x & 1) || (f.y & 1) || !f.inside) continue;
        EXPECT_NEAR(f.quad[0][0], f.value[0], 1e-15);
        EXPECT_NEAR(f.quad[1][0] - f.quad[0][0], f.ddx[0], 0.5 * 0.09375);
        EXPECT_NEAR(f.quad[2][0] - f.quad[0][0], 0.0, 1e-15); // no change along y
    }
    for (const Fragment &f : collect_triangle(v, 1, kHandViewport, Interpolation::affine)) {
        const glm::dvec2 q((f.x & ~1) + 0.5, (f.y & ~1) + 0.5);
        // quad[] holds the plane at the quad's centres even outside the triangle:
        // f = lambda_B = (x - 0.5) / 16.
        EXPECT_NEAR(f.quad[0][0], (q.x - 0.5) / 16.0, 1e-14);
        EXPECT_NEAR(f.quad[3][0], (q.x + 1.0 - 0.5) / 16.0, 1e-14);
    }
}

namespace {

struct Coverage {
    int inside = 0;         // fragments with inside = true
    int edge_pixels = 0;    // distinct pixels with edge = true
    int certain_inside = 0; // inside and not edge
    std::map<PixelKey, int> inside_per_pixel;
};

Coverage rectangle_coverage(double x0, double y0, double x1, double y1, const double w[4],
                            QuadDiagonal diagonal) {
    const Viewport vp{0, 0, 16, 16};
    const RasterVertex quad[4] = {at_window(x0, y0, w[0], vp), at_window(x1, y0, w[1], vp),
                                  at_window(x1, y1, w[2], vp), at_window(x0, y1, w[3], vp)};
    Coverage c;
    std::map<PixelKey, bool> edge;
    rasterize_quad(quad, diagonal, 0, vp, Interpolation::perspective, [&](const Fragment &f) {
        if (f.inside) {
            ++c.inside;
            ++c.inside_per_pixel[{f.x, f.y}];
            if (!f.edge) ++c.certain_inside;
        }
        if (f.edge) edge[{f.x, f.y}] = true;
    });
    c.edge_pixels = static_cast<int>(edge.size());
    return c;
}

} // namespace

TEST(Raster, AxisAlignedRectanglesCoverTheCountedPixels) {
    const double flat[4] = {1, 1, 1, 1}, tilted[4] = {1, 2, 3, 4};
    for (const double *w : {flat, tilted}) { // coverage depends on window x, y only
        for (QuadDiagonal d : {QuadDiagonal::v0_v2, QuadDiagonal::v1_v3}) {
            // (2, 3)-(10, 7): centres x + 0.5 in (2, 10) -> x = 2..9, y + 0.5 in (3, 7) ->
            // y = 3..6: 8 * 4 = 32 pixels, each 0.5 from the nearest edge (> 0.088): no edge.
            Coverage c = rectangle_coverage(2, 3, 10, 7, w, d);
            EXPECT_EQ(c.inside, 32);
            EXPECT_EQ(c.certain_inside, 32);
            EXPECT_EQ(c.edge_pixels, 0);
            for (const auto &entry : c.inside_per_pixel)
                EXPECT_EQ(entry.second, 1); // the diagonal's pixels come from one triangle
            // (1.25, 1.75)-(5.8, 4.1): x + 0.5 in {1.5..5.5} -> 5 columns, y + 0.5 in
            // {2.5, 3.5} -> 2 rows: 10 pixels, nearest edge 0.25 away: no edge.
            c = rectangle_coverage(1.25, 1.75, 5.8, 4.1, w, d);
            EXPECT_EQ(c.inside, 10);
            EXPECT_EQ(c.edge_pixels, 0);
            // (2.5, 3.5)-(6.5, 5.5): centres on the outline are edge pixels, 2 * (4 + 2) = 12 of
            // them; strictly inside x = 3..5, y = 4: 3 pixels. The tie rule gives the left
            // (x = 2.5) and bottom (y = 3.5) edges their pixels: x = 2..5, y = 3..4 -> 8.
            c = rectangle_coverage(2.5, 3.5, 6.5, 5.5, w, d);
            EXPECT_EQ(c.inside, 8);
            EXPECT_EQ(c.certain_inside, 3);
            EXPECT_EQ(c.edge_pixels, 12);
        }
    }
}

TEST(Raster, PixelsOutsideTheViewportAreSkipped) {
    // A square from window (-10, -10) to (30, 30) in viewport (4, 2, 8, 6): exactly the 48
    // viewport pixels x = 4..11, y = 2..7, none near the outline. The fan's diagonal, the line
    // y = x, crosses the centres of (4, 4)..(7, 7): those 4 seam pixels come from both
    // triangles, inside in one.
    const Viewport vp{4, 2, 8, 6};
    const RasterVertex square[4] = {at_window(-10, -10, 1, vp), at_window(30, -10, 1, vp),
                                    at_window(30, 30, 1, vp), at_window(-10, 30, 1, vp)};
    int inside = 0, seam = 0;
    rasterize_polygon(square, 4, 0, vp, Interpolation::perspective, [&](const Fragment &f) {
        EXPECT_FALSE(f.edge);
        EXPECT_GE(f.x, 4);
        EXPECT_LE(f.x, 11);
        EXPECT_GE(f.y, 2);
        EXPECT_LE(f.y, 7);
        inside += f.inside;
        seam += f.seam;
        EXPECT_TRUE(f.inside || f.seam);
    });
    EXPECT_EQ(inside, 48);
    EXPECT_EQ(seam, 8);
}

TEST(Raster, QuadDiagonalDecidesTheValueOffTheOutline) {
    // Square (2.5, 3.5)-(6.5, 5.5), w = 1, attribute 1 at v2 only. Both diagonals cross pixel
    // (4, 4)'s centre (4.5, 4.5), their midpoints. Split along v0-v2 the centre is halfway
    // between v0 (0) and v2 (1): 0.5 from either triangle. Split along v1-v3 it is halfway
    // between v1 and v3, both 0: 0. The pixel is a seam pixel, emitted by both triangles,
    // inside in exactly one.
    const Viewport vp{0, 0, 16, 16};
    const RasterVertex quad[4] = {at_window(2.5, 3.5, 1, vp, {0}), at_window(6.5, 3.5, 1, vp, {0}),
                                  at_window(6.5, 5.5, 1, vp, {1}), at_window(2.5, 5.5, 1, vp, {0})};
    for (QuadDiagonal d : {QuadDiagonal::v0_v2, QuadDiagonal::v1_v3}) {
        int emitted = 0, inside = 0;
        rasterize_quad(quad, d, 1, vp, Interpolation::perspective, [&](const Fragment &f) {
            if (f.x != 4 || f.y != 4) return;
            ++emitted;
            inside += f.inside;
            EXPECT_TRUE(f.seam);
            EXPECT_FALSE(f.edge);
            EXPECT_NEAR(f.value[0], d == QuadDiagonal::v0_v2 ? 0.5 : 0.0, 1e-15);
        });
        EXPECT_EQ(emitted, 2);
        EXPECT_EQ(inside, 1);
    }
    // GL_POLYGON's fan (0,1,2), (0,2,3) is the v0-v2 split.
    std::map<PixelKey, double> fan, split;
    rasterize_polygon(quad, 4, 1, vp, Interpolation::perspective, [&](const Fragment &f) {
        if (f.inside) fan[{f.x, f.y}] = f.value[0];
    });
    rasterize_quad(quad, QuadDiagonal::v0_v2, 1, vp, Interpolation::perspective,
                   [&](const Fragment &f) {
                       if (f.inside) split[{f.x, f.y}] = f.value[0];
                   });
    EXPECT_EQ(fan, split);
}

namespace {

// Exact classification for the shared-edge test: vertices on a 1/4 grid and centres on a 1/2
// grid make every cross product a multiple of 1/8 below 2^10, exact in double.
double exact_cross(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}
// +1 strictly inside, 0 on the boundary, -1 outside (a, b, c not collinear).
int classify(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, glm::dvec2 p) {
    const double s = exact_cross(a, b, c) > 0 ? 1.0 : -1.0;
    const double e[3] = {s * exact_cross(a, b, p), s * exact_cross(b, c, p),
                         s * exact_cross(c, a, p)};
    if (e[0] < 0 || e[1] < 0 || e[2] < 0) return -1;
    return (e[0] > 0 && e[1] > 0 && e[2] > 0) ? 1 : 0;
}
bool on_open_segment(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
    if (exact_cross(a, b, p) != 0) return false;
    const double t = glm::dot(p - a, b - a);
    return t > 0 && t < glm::dot(b - a, b - a);
}

} // namespace

TEST(Raster, TrianglesSharingAnEdgeProduceEachFragmentOnce) {
    // GL 2.1 section 3.5.1: a centre on a common edge is produced by exactly one of the two
    // polygons. Over random pairs (a, b, c), (b, a, d) with c and d on opposite sides of ab,
    // on a coarse grid so that many centres land exactly on edges: a centre in the open union
    // (inside either, or on the open shared segment) is produced exactly once, one outside the
    // closed union never, one on the outer boundary at most once.
    std::mt19937 rng(20240611);
    std::uniform_int_distribution<int> quarter(0, 64); // 0..16 in steps of 1/4
    const Viewport vp{0, 0, 16, 16};
    auto point = [&] { return glm::dvec2(quarter(rng) / 4.0, quarter(rng) / 4.0); };
    int pairs = 0, ties = 0;
    while (pairs < 1000) {
        const glm::dvec2 a = point(), b = point(), c = point(), d = point();
        const double sc = exact_cross(a, b, c), sd = exact_cross(a, b, d);
        if (sc == 0 || sd == 0 || (sc > 0) == (sd > 0)) continue;
        ++pairs;
        const RasterVertex t1[3] = {at_window(a.x, a.y, 1, vp), at_window(b.x, b.y, 1, vp),
                                    at_window(c.x, c.y, 1, vp)};
        const RasterVertex t2[3] = {at_window(b.x, b.y, 2, vp), at_window(a.x, a.y, 3, vp),
                                    at_window(d.x, d.y, 1, vp)};
        std::map<PixelKey, int> produced;
        for (const RasterVertex *t : {t1, t2})
            rasterize_triangle(t, 0, vp, Interpolation::perspective, [&](const Fragment &f) {
                if (f.inside) ++produced[{f.x, f.y}];
            });
        for (int y = 0; y < 16; ++y) {
            for (int x = 0; x < 16; ++x) {
                const glm::dvec2 p(x + 0.5, y + 0.5);
                const int k1 = classify(a, b, c, p), k2 = classify(a, b, d, p);
                const auto it = produced.find({x, y});
                const int n = it == produced.end() ? 0 : it->second;
                if (k1 > 0 || k2 > 0 || on_open_segment(a, b, p)) {
                    EXPECT_EQ(n, 1) << "open union, pixel " << x << "," << y;
                    ties += on_open_segment(a, b, p);
                } else if (k1 < 0 && k2 < 0) {
                    EXPECT_EQ(n, 0) << "outside, pixel " << x << "," << y;
                } else {
                    EXPECT_LE(n, 1) << "outer boundary, pixel " << x << "," << y;
                }
            }
        }
    }
    EXPECT_GT(ties, 50); // the rule was exercised on centres exactly on shared edges
}

TEST(Raster, SlackFollowsItsDerivationOnTheHandTriangle) {
    // Pixel (8, 1) of the hand triangle: lambda = (0.4375, 0.5, 0.0625), S = sum |lambda| = 1.
    // 1/altitudes: A faces the hypotenuse (length 16 sqrt 2, twice the area 256): 1/(8 sqrt 2);
    // B and C face legs of 16: 1/16 each. H = 1/8 + 1/(8 sqrt 2).
    // rho = r S / (1 - r H) with r = kSnapDistance.
    const double r = kSnapDistance;
    const double H = 0.125 + 1.0 / (8.0 * std::sqrt(2.0));
    const double rho = r / (1.0 - r * H);
    // Perspective: N = lambda_B / 4, grad N = (1/64, 0); D = 1 - 3 lambda_B / 4 = 0.625,
    // grad D = (-3/64, 0); f = 0.2: |grad N - f grad D| = (1 + 0.6) / 64 = 0.025.
    // Float: the plane terms with a0 at the origin, N: |N(0,0)| + |8.5/64| = 0.5/64 + 8.5/64 =
    // 0.140625; D: |1 + 1.5/64| + |3 * 8.5/64| = 1.421875.
    const double u = kFloatInterpolationUlps * kFloatUnitRoundoff;
    const double persp =
        0.025 * rho / (0.625 - 3.0 / 64.0 * rho) + u * (0.140625 + 0.2 * 1.421875) / 0.625;
    // Affine: D = 1 with no gradient, |grad f| = 1/16; N terms 0.5/16 + 8.5/16 = 0.5625, D 1.
    const double affine = rho / 16.0 + u * (0.5625 + 0.5 * 1.0);
    RasterVertex v[3];
    hand_triangle(v);
    EXPECT_NEAR(
        find(collect_triangle(v, 1, kHandViewport, Interpolation::perspective), 8, 1)->slack[0],
        persp, 1e-15);
    EXPECT_NEAR(find(collect_triangle(v, 1, kHandViewport, Interpolation::affine), 8, 1)->slack[0],
                affine, 1e-15);
}

TEST(Raster, SnappedVerticesStayWithinSlackAndChangeOnlyEdgeCoverage) {
    // Move each vertex of a perspective triangle by up to kSnapPerAxis per axis (corners of the
    // allowed square, the worst case) and rasterize again: every pixel's new value lies within
    // the original's slack, and only edge pixels change coverage.
    const Viewport vp{0, 0, 48, 40};
    const glm::dvec2 win[3] = {{3.3, 2.7}, {44.1, 9.9}, {12.6, 37.2}};
    const double w[3] = {1.0, 5.0, 2.5};
    const double attr[3][2] = {{0.0, 255.0}, {255.0, 30.0}, {100.0, 200.0}};
    auto triangle = [&](const glm::dvec2 offset[3]) {
        std::map<PixelKey, Fragment> out;
        RasterVertex v[3];
        for (int k = 0; k < 3; ++k)
            v[k] = at_window(win[k].x + offset[k].x, win[k].y + offset[k].y, w[k], vp,
                             {attr[k][0], attr[k][1]});
        rasterize_triangle(v, 2, vp, Interpolation::perspective, [&](const Fragment &f) {
            out[{f.x, f.y}] = f;
        });
        return out;
    };
    const glm::dvec2 none[3] = {};
    const auto exact = triangle(none);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> sign(0, 1);
    int changed_coverage = 0;
    for (int trial = 0; trial < 100; ++trial) {
        glm::dvec2 offset[3];
        for (glm::dvec2 &o : offset)
            o = kSnapPerAxis * glm::dvec2(sign(rng) ? 1 : -1, sign(rng) ? 1 : -1);
        const auto snapped = triangle(offset);
        for (const auto &entry : exact) {
            const auto it = snapped.find(entry.first);
            if (entry.second.inside && !entry.second.edge) {
                EXPECT_TRUE(it != snapped.end() && it->second.inside) << "a certain pixel lost";
            }
        }
        for (const auto &entry : snapped) {
            const Fragment &moved = entry.second;
            const auto it = exact.find(entry.first);
            if (it == exact.end()) {
                EXPECT_FALSE(moved.inside) << "a pixel far outside became covered";
                continue;
            }
            const Fragment &ref = it->second;
            if (moved.inside != ref.inside) {
                EXPECT_TRUE(ref.edge) << moved.x << "," << moved.y;
                ++changed_coverage;
            }
            for (int j = 0; j < 2; ++j)
                EXPECT_LE(std::abs(moved.value[j] - ref.value[j]), ref.slack[j])
                    << moved.x << "," << moved.y << " attribute " << j;
        }
    }
    EXPECT_GT(changed_coverage, 0); // the perturbation was large enough to matter
}

TEST(Raster, RejectsVerticesItCannotRasterizeWithoutClipping) {
    const Viewport vp{0, 0, 8, 8};
    RasterVertex v[3] = {at_window(1, 1, 1, vp), at_window(6, 1, 1, vp), at_window(1, 6, 1, vp)};
    auto run = [&] { rasterize_triangle(v, 0, vp, Interpolation::perspective, [](auto &) {}); };
    EXPECT_NO_THROW(run());
    v[1].clip.w = 0.0; // w = 0: the vertex is at infinity
    EXPECT_THROW(run(), std::invalid_argument);
    v[1] = at_window(6, 1, -1, vp); // behind the eye
    EXPECT_THROW(run(), std::invalid_argument);
    v[1] = at_window(6, 1, 1, vp);
    v[1].clip.z = 1.5; // beyond the far plane (z > w)
    EXPECT_THROW(run(), std::invalid_argument);
    v[1].clip.z = 0.0;
    EXPECT_THROW(
        rasterize_triangle(v, kMaxAttributes + 1, vp, Interpolation::affine, [](auto &) {}),
        std::invalid_argument);
}

TEST(Raster, DegenerateTrianglesCoverNothing) {
    const Viewport vp{0, 0, 8, 8};
    const RasterVertex line[3] = {at_window(0.5, 0.5, 1, vp), at_window(4.5, 4.5, 2, vp),
                                  at_window(7.5, 7.5, 1, vp)};
    int inside = 0;
    rasterize_triangle(line, 0, vp, Interpolation::perspective,
                       [&](const Fragment &f) { inside += f.inside; });
    EXPECT_EQ(inside, 0);
}

// A vertex latitude beyond snapping (a position a vertex shader computed in float) widens the
// band of uncertain coverage to that distance and the value slack with it; below snapping's
// it is refused.
TEST(Raster, VertexLatitudeWidensTheEdgeBandAndTheSlack) {
    const Viewport vp{0, 0, 16, 16};
    // A right triangle whose left edge is x = 4.35: the centres at x = 4.5 lie 0.15 inside it.
    const RasterVertex v[3] = {at_window(4.35, 1, 1, vp, {0}), at_window(14, 1, 1, vp, {100}),
                               at_window(4.35, 14, 1, vp, {0})};
    auto edge_at = [&](double latitude, int x, int y, Fragment *out) {
        bool found = false;
        rasterize_triangle(
            v, 1, vp, Interpolation::affine,
            [&](const Fragment &f) {
                if (f.x == x && f.y == y) *out = f, found = true;
            },
            latitude);
        return found;
    };
    Fragment snapped, widened;
    ASSERT_TRUE(edge_at(kSnapDistance, 4, 5, &snapped));
    EXPECT_TRUE(snapped.inside);
    EXPECT_FALSE(snapped.edge); // 0.15 > kSnapDistance ~ 0.088
    ASSERT_TRUE(edge_at(0.2, 4, 5, &widened));
    EXPECT_TRUE(widened.edge); // 0.15 <= 0.2
    EXPECT_GT(widened.slack[0], snapped.slack[0]);
    // The centre at x = 3.5 lies 0.85 outside: emitted only once the latitude reaches it.
    Fragment outside;
    EXPECT_FALSE(edge_at(0.5, 3, 5, &outside));
    EXPECT_TRUE(edge_at(0.9, 3, 5, &outside));
    EXPECT_FALSE(outside.inside);
    EXPECT_THROW(RasterTriangle(v, 1, vp, Interpolation::affine, kSnapDistance / 2),
                 std::invalid_argument);
}
