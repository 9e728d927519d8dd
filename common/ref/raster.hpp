// Polygon rasterization as the reference sees it: which pixels a triangle covers (GL's point
// sampling rule, GL 2.1 section 3.5.1 / GL 4.6 compatibility section 14.6.1) and the attributes
// at each pixel centre, perspective-correct (GL 2.1 eq. 3.8) or affine (noperspective, the demo
// that shows the difference), with exact derivatives and the latitude a conforming
// implementation has: sub-pixel vertex snapping and float interpolation.
//
// Limits, on purpose: every vertex must have w > 0 and -w <= z <= w (the triangle lies inside
// the near and far planes), because this reference does no clipping; a violation throws
// std::invalid_argument. Clipping against the x and y planes needs no new vertices here: pixels
// outside the viewport are skipped, which is what clipping leaves (GL 2.1 section 2.12).
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <functional>

namespace gt::ref {

constexpr int kMaxAttributes = 16;
using Attributes = std::array<double, kMaxAttributes>;

struct RasterVertex {
    glm::dvec4 clip{0.0, 0.0, 0.0, 1.0}; // clip coordinates (after projection)
    Attributes attr{};                   // in the caller's units (colors: 0..255)
};

// glViewport(x, y, width, height): window coordinates, y up, pixel (i, j) has centre
// (i + 0.5, j + 0.5).
struct Viewport {
    int x = 0, y = 0, width = 0, height = 0;
};

enum class Interpolation { perspective, affine };

// Snapping latitude. GL lets the implementation snap window coordinates to a sub-pixel grid
// (GL_SUBPIXEL_BITS); Mesa reports 8 bits on llvmpipe and 4 on softpipe (glGetIntegerv), and we
// take the coarser, 2^-4 pixel. llvmpipe rounds to nearest (subpixel_snap = util_iround(256 * x),
// moving a coordinate at most 2^-9); softpipe scans in float and moves nothing. The spec does not
// say round or truncate, so we allow a whole grid step per axis, 2^-4, which also absorbs the
// float32 vertex transform (under 2^-10 pixel for |window coordinates| < 4096). A vertex thus
// moves at most kSnapDistance = sqrt(2) * 2^-4 ~ 0.088 pixel.
constexpr int kSubpixelBits = 4;
constexpr double kSnapPerAxis = 1.0 / (1 << kSubpixelBits);
constexpr double kSnapDistance = 1.4142135623730951 * kSnapPerAxis;

// Float interpolation latitude, as a count of float32 roundings (2^-24 relative each) of the
// largest term of the plane equation a0 + dadx * x + dady * y with a0 at the window origin (how
// softpipe's sp_setup.c and llvmpipe's setup define it): about 6 roundings in setup (the
// gradients from vertex differences, a0), 4 in the evaluation, 2 in the perspective divide;
// we allow 16. The estimate assumes the triangle is no sliver (the gradient setup is then
// well conditioned).
constexpr double kFloatInterpolationUlps = 16.0;
constexpr double kFloatUnitRoundoff = 1.0 / (1 << 24);

// One pixel of a primitive. A primitive emits every pixel that it covers or that lies within
// kSnapDistance of one of its edges.
struct Fragment {
    int x = 0, y = 0;
    // The exact point-sampling rule at the pixel centre: inside, or on an edge that owns it (a
    // left edge, or a bottom edge if horizontal; the two triangles beside a shared edge disagree,
    // so exactly one produces the fragment, as GL 2.1 section 3.5.1 requires).
    bool inside = false;
    // The centre lies within kSnapDistance of the primitive's outline: snapping may move it
    // across, so either coverage conforms.
    bool edge = false;
    // Only for polygons: the centre lies within kSnapDistance of an inner edge (a quad's
    // diagonal). The neighbouring triangle emits the pixel too, exactly one of them with
    // inside = true; a conforming value is either triangle's (their attributes differ where the
    // quad is not affine in them).
    bool seam = false;
    int triangle = 0; // which triangle of the polygon emitted this fragment
    // At the pixel centre: the attribute, its exact derivatives d/dx and d/dy in window
    // coordinates (quotient rule on a/w and 1/w, which are affine in x and y), and how far a
    // conforming implementation's value may be from it (snapping, then float interpolation).
    Attributes value{}, ddx{}, ddy{}, slack{};
    // The same plane equations at the four centres of the pixel's 2x2 quad (x & ~1, y & ~1),
    // (+1, 0), (0, +1), (+1, +1), also where they lie outside the primitive: implementations
    // take finite differences across a quad for LOD (llvmpipe does: docs/reference.md).
    std::array<Attributes, 4> quad{};
};

using FragmentSink = std::function<void(const Fragment &)>;

// Window coordinates of a clip-space position: (x/w + 1) * width/2 + x0, likewise y
// (GL 2.1 section 2.11.1).
glm::dvec2 window_position(const glm::dvec4 &clip, const Viewport &viewport);

// A triangle set up for rasterization: barycentric gradients and the plane equations of a/w and
// 1/w (1 for affine), in window coordinates.
class RasterTriangle {
  public:
    // Throws std::invalid_argument for w <= 0, |z| > w or attribute_count outside
    // 0..kMaxAttributes.
    // vertex_latitude: how far (window pixels) each vertex may lie from where v puts it, snapping
    // included: kSnapDistance, plus the error of a position GL computed per vertex in float (a
    // vertex shader's displacement, gt_ref_scene_position_latitude). The argument at the top
    // of raster.cpp holds for any such displacement of at most that distance.
    RasterTriangle(const RasterVertex v[3], int attribute_count, const Viewport &viewport,
                   Interpolation interpolation, double vertex_latitude = kSnapDistance);

    // Zero area in window coordinates (or not finite): covers no pixel.
    bool degenerate() const { return degenerate_; }
    // Snapping by kSnapDistance could flip the triangle (sum of 1/altitudes * kSnapDistance >= 1):
    // every pixel's coverage and value are then uncertain.
    bool fragile() const { return fragile_; }
    const glm::dvec2 &window(int i) const { return window_[i]; }

    // The point-sampling rule at a window position, with the tie-break described at Fragment.
    bool covers(glm::dvec2 p) const;
    // Distance from p to the segment of edge k (the edge opposite vertex k).
    double edge_distance(int k, glm::dvec2 p) const;
    // Barycentric coordinate of vertex k at p (window coordinates, GL 2.1 section 3.5.1).
    double barycentric(int k, glm::dvec2 p) const;
    // The attribute values at any window position (eq. 3.8, or the affine combination).
    Attributes interpolate(glm::dvec2 p) const;
    // Everything Fragment holds for pixel (x, y) except edge and seam, whether or not covered.
    Fragment fragment(int x, int y) const;
    // What the ideal reads of it: inside, value, ddx and ddy, computed as fragment() computes
    // them (the same bits); slack and quad stay zero. The slack's snap and float terms and the
    // quad's four interpolations were most of the scene ideal's time.
    Fragment fragment_values(int x, int y) const;

  private:
    glm::dvec2 window_[3];
    double inverse_w_[3];    // 1/w_k, or 1 for affine
    Attributes weighted_[3]; // attr_k / w_k, or attr_k for affine
    double orientation_[3];  // e(edge k, vertex k): twice the signed area seen from edge k
    glm::dvec2 gradient_[3]; // gradient of barycentric k in window coordinates
    double inverse_altitudes_ = 0.0;
    double latitude_ = kSnapDistance;
    int count_ = 0;
    bool degenerate_ = false;
    bool fragile_ = false;

    double edge_function(int k, glm::dvec2 p) const;
    template <bool with_bounds> Fragment make_fragment(int x, int y) const;
    bool owns_tie(int k) const;
};

// What an emitted Fragment holds: everything, or only its coverage (x, y, inside, edge, seam,
// triangle; the attributes zero), for a caller that computes the values later where it needs
// them (the scene, which keeps the triangle).
enum class FragmentDetail { full, coverage };

// Rasterizes one triangle: calls emit for each pixel inside the viewport that the triangle
// covers or that lies within vertex_latitude (kSnapDistance unless GL computed the positions
// with an error of their own) of its edges, rows bottom-up.
void rasterize_triangle(const RasterVertex v[3], int attribute_count, const Viewport &viewport,
                        Interpolation interpolation, const FragmentSink &emit,
                        double vertex_latitude = kSnapDistance,
                        FragmentDetail detail = FragmentDetail::full);

// A convex polygon (GL_POLYGON) as the triangle fan (0, i, i+1), what both Mesa drivers draw
// (measured, tests/gl_raster_test.cpp). GL 2.1 section 3.5.1 only requires that each fragment's
// value be a convex combination of the vertices' values for polygons of more than three vertices,
// so another conforming decomposition may differ off the outline where the attributes are not
// affine.
void rasterize_polygon(const RasterVertex *v, int vertex_count, int attribute_count,
                       const Viewport &viewport, Interpolation interpolation,
                       const FragmentSink &emit, double vertex_latitude = kSnapDistance,
                       FragmentDetail detail = FragmentDetail::full);

// Which diagonal splits a quadrilateral (GL_QUADS). Measured on Mesa 22.3.6
// (tests/gl_raster_test.cpp): llvmpipe splits along v0-v2, drawing (0, 1, 2) and (0, 2, 3)
// itself (lp_setup_vbuf.c); softpipe along v1-v3, (0, 1, 3) and (1, 2, 3), through the draw
// module (draw_decompose_tmp.h, last-vertex convention). Both conform. The splits agree where
// the attributes are affine over a planar quad and interpolated perspective-correctly (a
// textured square seen in perspective); with affine interpolation, or attributes not affine
// over the quad, they differ, and a driver-independent check must accept either.
enum class QuadDiagonal { v0_v2, v1_v3 };

void rasterize_quad(const RasterVertex v[4], QuadDiagonal diagonal, int attribute_count,
                    const Viewport &viewport, Interpolation interpolation, const FragmentSink &emit,
                    double vertex_latitude = kSnapDistance,
                    FragmentDetail detail = FragmentDetail::full);

} // namespace gt::ref
