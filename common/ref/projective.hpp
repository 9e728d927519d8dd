// Texture coordinates that are projective functions of the window position: s = S/Q, t = T/Q,
// r = R/Q with S, T, R, Q affine in (x, y). A planar polygon under a perspective projection
// gives exactly this (GL 2.1 eq. 3.8 with w affine in the plane), and so do texcoords
// (s q, t q, r q, q) on an orthographic quad (GL divides by q per fragment, section 3.8.8).
// It has exact derivatives everywhere, so the reference's LOD needs no rasterizer.
#pragma once

#include "expectation.hpp"
#include "fast_sampler.hpp"

namespace gt::ref {

// Each plane holds (a, b, c) of a * x + b * y + c, x and y in window pixels.
struct ProjectiveMap {
    glm::dvec3 s{0.0}, t{0.0}, r{0.0}, q{0, 0, 1};

    glm::dvec4 homogeneous(double x, double y) const; // (S, T, R, Q)
    glm::dvec3 at(double x, double y) const;          // (S, T, R) / Q
    // d(s, t, r)/dx and /dy at (x, y), by the quotient rule.
    void derivatives(double x, double y, glm::dvec3 &dx, glm::dvec3 &dy) const;
    // How far an implementation's (s, t, r) at (x, y) may be from at(x, y): float32 planes
    // set up and evaluated from the window origin, then divided (precision.hpp).
    glm::dvec3 coordinate_error(double x, double y) const;
    // The same, given h = homogeneous(x, y) and v = h / h.w (at(x, y)) already computed.
    glm::dvec3 coordinate_error_at(double x, double y, const glm::dvec4 &h,
                                   const glm::dvec3 &v) const;
};

// The derivative candidates at pixel (px, py), in base-level texels: the exact ones at its
// center, then the four finite differences an implementation may take across the pixel's 2x2
// quad (x: bottom or top row; y: left or right column). Returns the count, 5.
int derivative_candidates(const ProjectiveMap &map, int px, int py, int dims, glm::ivec3 base_size,
                          TexelDerivatives out[5]);

// How far ProjectiveTexture's ideal of a 2D texture may lie from sample_lod at the exact
// lambda, in 8-bit units: the fast sampler's error, and where its result is continuous in
// lambda (lambda then comes from log2 in float), 255 kFastLambdaError more (fast_sampler.hpp).
constexpr double kProjectiveIdealError = kFastIdealError + 255 * kFastLambdaError;

// A texture seen through a projective map, GL_REPLACE: the ideal from the exact derivatives,
// the bounds from every derivative candidate, the LOD latitude and the coordinate error.
class ProjectiveTexture : public PixelModel {
  public:
    ProjectiveTexture(std::shared_ptr<const Texture> tex, const Sampler &smp,
                      const ProjectiveMap &map);
    Color ideal(int x, int y) const override;
    void ideal_row(int y, int x0, int x1, Color *out) const override;
    ColorRange bounds(int x, int y) const override;
    std::string describe(int x, int y) const override;

  private:
    ColorRange bounds_2d(int x, int y) const; // bounds() of a 2D texture without anisotropy

    std::shared_ptr<const Texture> tex_;
    Sampler smp_;
    Sampler bordered_; // smp_ through with_texel_border, for the anisotropic ideal
    ProjectiveMap map_;
    FastTexture2D fast_;
    glm::ivec3 base_size_;
    int dims_;
    bool anisotropic_;
};

// Pixels [x0, x0 + w) x [y0, y0 + h) show tex through map (GL_REPLACE).
void expect_projective(Expectation &expect, const std::shared_ptr<const Texture> &tex,
                       const Sampler &smp, const ProjectiveMap &map, int x0, int y0, int w, int h);

} // namespace gt::ref
