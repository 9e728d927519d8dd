// Anisotropic texture filtering (EXT_texture_filter_anisotropic, GL 4.6 compatibility section
// 8.14.1 "anisotropic filtering"; the slide "Anisotropic texture filtering: approximate quad
// with several smaller mipmap samples"). The spec does not define the filtered value: with
// TEXTURE_MAX_ANISOTROPY = N it lets an implementation take up to N' = min(ceil(Pmax / Pmin), N)
// samples along the major axis of the pixel's footprint, at lambda' = log2(Pmax / N'), where
// Px = |d(u, v)/dx| and Py = |d(u, v)/dy| in texels, Pmax/Pmin their max/min (it may round N'
// to a sampling rate it supports). N = 1 is isotropic filtering as before.
//
// Ideal (sample_anisotropic): Heckbert's elliptical weighted average ("Fundamentals of Texture
// Mapping and Image Warping", 1989, the higher-quality variant), on the level(s) the sampler's
// min filter picks at the spec's lambda'. EWA because it is the footprint filter both Mesa
// drivers implement (softpipe img_filter_2d_ewa, llvmpipe lp_build_sample_aniso), so the
// measured error says how exactly they do it; the spec's N-sample box is only a recommendation.
// On level l with J = d(u, v)/d(x, y) in that level's texels: M = J J^T + I (the unit-radius
// pixel footprint J * disc, blurred by a unit reconstruction filter), texel centers c with
// r^2 = (c - p)^T M^-1 (c - p) <= 1 weigh exp(-2 r^2), normalized. N <= 1: sample_lod.
//
// Acceptance criterion (sample_anisotropic_range), beyond the spec since the spec allows any
// degree of anisotropy up to N, including none: "an anisotropic filter honoring N". Per pixel
// and channel, the hull of every texel (and border color) on the levels lambda' allows, whose
// center lies within Chebyshev distance R of the footprint ellipse kappa * J * disc, for any
// of the pixel's derivative candidates (exact and 2x2-quad differences, projective.hpp):
//  - lambda' from rho' in [max(Pmax / N, Pmax Pmin / (Pmax + Pmin)), max(Pmin, Pmax / floor N)]
//    (the low end bounds the spec's Pmax / min(ceil(Pmax / Pmin), N) from below; the high end
//    is the unrounded ratio, which Mesa uses, with N truncated as Mesa's state tracker does),
//    Px and Py each anywhere in [max(|du|, |dv|), |du| + |dv|] (the spec's rho latitude), then
//    kLodPrecision, bias and clamps, kMipWeightPrecision (lod.hpp);
//  - levels floor(lambda_lo) .. ceil(lambda_hi) of a mipmapped min filter (whatever the mip
//    filter: the spec says nothing about levels under anisotropy), the base level otherwise;
//  - R = kappa * kReconstructionRadius (bilinear reads centers within Chebyshev distance 1,
//    Heckbert's unit filter adds 1 in quadrature, <= 1 in sum) + kSubTexel + 4 * coordinate
//    error (center off by e, each derivative difference by 2e, times |w| <= 1 in 2 dims);
//    kappa = sqrt(1024 / 1023): Mesa's 1024-entry weight table keeps r^2 < 1024 / 1023;
//  - widened by kLinearArithmetic + kMipLerpArithmetic + kFramebufferRounding (the trilinear
//    path's roundings, precision.hpp).
// It accepts every filter that averages, with non-negative weights, texels (or bilinear or
// trilinear samples) over the footprint of radius one pixel on those levels: the spec's N'
// samples at offsets within half a pixel, EWA, a box, Mesa's one-level EWA. It rejects a
// footprint or level chosen from rho_max (isotropic filtering, N = 1, where lambda is ~log2 N'
// higher) wherever that blurs detail along the minor axis, a level finer than N allows (more
// anisotropy than N), a footprint wider than one pixel or misplaced, and values off the hull
// by more than the arithmetic. It says nothing about the weights. Not covered: an N' rounded
// up beyond ceil(Pmax / Pmin) to a "supported rate" (lambda' lower than the low end above).
// With N <= 1 it is the isotropic bound (sample_lod_range over lambda_range); with 1 < N < 2
// it is the union of both (N may round to 1). Mesa 22.3.6 departs from it in five ways, each
// shown by tests/gl_anisotropic_test.cpp.
#pragma once

#include "lod.hpp"
#include "sampling.hpp"

#include <glm/glm.hpp>

namespace gt::ref {

// The footprint of a pixel in base-level texels (2D: u, v of the derivatives).
struct Footprint {
    double px = 0, py = 0;       // the spec's Px = |(du/dx, dv/dx)|, Py = |(du/dy, dv/dy)|
    double p_max = 0, p_min = 0; // max and min of them
    double major = 0, minor = 0; // semi-axes of the ellipse J * unit disc: J's singular values
};
Footprint footprint(const TexelDerivatives &d);

// The spec's N' = min(ceil(Pmax / Pmin), N), at least 1 (N' = N when Pmin = 0).
double anisotropic_samples(const Footprint &f, double max_anisotropy);
// lambda' = log2(Pmax / N') with bias and clamps (lod.hpp's lambda_from_rho); for N <= 1 it
// is log2(Pmax) = log2(rho_exact), the isotropic lambda.
double anisotropic_lambda(const TexelDerivatives &d, const Sampler &smp);
// Its argument rho' = Pmax / N' (anisotropic_lambda is lambda_from_rho of it).
double anisotropic_rho(const TexelDerivatives &d, const Sampler &smp);
// Whether the ideal (sample_anisotropic) is a continuous function of lambda' for this sampler,
// moving by at most 255 e for a change e of lambda' (anisotropic.cpp says why): no mipmaps,
// or a LINEAR mip filter whose magnification switch is 0. Then sample_anisotropic_bordered_n
// takes lambda' with log2 in float (lambda_from_rho_squared_fast_n, within kFastLambdaError).
bool anisotropic_continuous_in_lambda(const Sampler &smp);
// How far sample_anisotropic_bordered_n's colours may lie from sample_anisotropic's (8-bit
// units): 0 where the ideal is not continuous in lambda' (the same bits); else lambda' within
// kFastLambdaError moves the blend (1 - w) a + w b of two levels' values (each <= 255) by at
// most 255 kFastLambdaError, plus both sides' roundings of the blend and of its weight
// (x = base + lambda' and x - d1, x <= 2^11: 6 * 255 * 2^-53 + 2 * 255 * 2^-42 < 1e-9).
constexpr double kAnisotropicRowError = 255 * kFastLambdaError + 1e-9;

// J = d(u, v)/d(x, y) on level `level` (columns: d/dx, d/dy), from the base-level derivatives
// and the sizes of both levels.
glm::dmat2 level_jacobian(const TexelDerivatives &d, const Level &base, const Level &level);

// Heckbert's EWA on one level around texel-space position p (texel (i, j) has its center at
// (i + 1/2, j + 1/2)); J in that level's texels. smp.border must already be a texel
// (border_as_texel). ewa_level_exact is the definition: the texels of the ellipse's bounding
// box (p +- (sqrt(m00), sqrt(m11)), M below) whose r^2 <= 1, one at a time with std::exp.
// ewa_level is the ideal: where the CPU has AVX2 and FMA, four texels at a time with a
// polynomial exp, two lookups interleaved by sample_anisotropic_bordered_n (anisotropic.cpp),
// else ewa_level_exact.
// Why the fast one is sound (both arguments hold):
// - It is a convex combination of the same texels. Its box (rows and columns) and r^2's
//   numerator q take the same operations in the same order (none fused), and its test
//   fl(q - det) > det 2^-53 is exactly ewa_level_exact's fl(q / det) > 1 (anisotropic.cpp),
//   so it reads exactly the texels that ewa_level_exact reads. Its weights are
//   e^(-2 r^2) (1 + a), |a| <= kEwaExpError + 4 u (the polynomial, and r^2 by the reciprocal
//   of det: 2 u), all positive, normalized. Those texels have computed r^2 <= 1 + 2^-53, exact
//   r^2 <= 1 + 40 u min(m00, m11) <= kappa^2 (10 roundings of terms at most 4 min(m00, m11)
//   det on the box; any box under 10^11 texels), so they lie inside the footprint hull of the
//   criterion (M = J J^T + I lies within distance 1 of J * disc, R >= kappa), so its value
//   lies in the hull, and a byte within 0.5 of it lies in the bounds, which add
//   kLinearArithmetic + kMipLerpArithmetic + kFramebufferRounding beyond the hull
//   (docs/reference.md derives each step).
// - It is within kEwaIdealError of ewa_level_exact. With n texels, each sum (of weights, and
//   of weighted texels, all terms >= 0; fused or not) is within b = kEwaExpError + 4 u +
//   (n + 3) u (u = 2^-53: the product, at most n additions, and the partial sums' 3) of its
//   exact value relative to the exact weights, so the quotient is within
//   (2 b / (1 - b) + u) * 255 of the exactly weighted average. ewa_level_exact is within the
//   same with glibc's exp (< 1 ulp) for kEwaExpError. For n <= 2^20 texels on a level:
//   255 * (2 * (2^-26 + 2^-33) / (1 - 2^-25) + 2^-53) + 255 * (2 * (2^-52 + 2^-33) + 2^-53)
//   < 7.73e-6 < 2^-16 (1.53e-5). The error grows by 255 * 2^-31 per 2^20 texels and stays far
//   below the 0.5 of latitude at any n that fits in memory. ref_stress_tests checks both.
Color ewa_level(const Level &level, const Sampler &smp, glm::dvec2 p, const glm::dmat2 &J);
Color ewa_level_exact(const Level &level, const Sampler &smp, glm::dvec2 p, const glm::dmat2 &J);
// The kernel's cutoff: texel skipped where fl(q - det) > det 2^-53, for r^2 = q / det with
// det >= 1; equal to ewa_level_exact's fl(q / det) > 1 (anisotropic.cpp says why).
inline bool ewa_outside(double q, double det) {
    return q - det > det * 0x1p-53;
}
// The kernel's exp, relative to e^x on [-2, 0] (derived in anisotropic.cpp), and its distance
// from ewa_level_exact in 8-bit units for up to 2^20 texels on a level (derived above).
constexpr double kEwaExpError = 1.0 / (1LL << 26);
constexpr double kEwaIdealError = 1.0 / (1 << 16);
// The kernel's exp on four values in [-2, 0] (for ref_stress_tests); false where the CPU has no
// AVX2 and FMA (out untouched).
bool ewa_exp4(const double *x, double *out);

// The ideal: N <= 1 sample_lod at lambda_from_rho(rho_exact); otherwise EWA on the levels
// choose_levels picks at lambda' (blended by its weight), the base level when magnified.
// d: exact derivatives in base-level texels. 2D textures only.
Color sample_anisotropic(const Texture &tex, const Sampler &smp, glm::dvec3 str,
                         const TexelDerivatives &d);
// The same with smp already through with_texel_border and max_anisotropy > 1: for callers that
// look up many pixels with one sampler (the border's conversion is per sampler).
Color sample_anisotropic_bordered(const Texture &tex, const Sampler &smp, glm::dvec3 str,
                                  const TexelDerivatives &d);
// The same for n lookups (out[k] from (s, t) = str[k], d[k]): a row of pixels, whose
// independent EWA lookups the kernel takes two at a time. Bit for bit where the ideal is not
// continuous in lambda' (anisotropic_continuous_in_lambda); where it is, lambda' by the float
// log2 (eight at a time), within kAnisotropicRowError of sample_anisotropic. Its lambda' lies
// within kFastLambdaError of the exact one, far inside the LOD latitude that
// sample_anisotropic_range takes (kLodPrecision), so its levels and value lie in the bounds
// as sample_anisotropic's do (docs/reference.md).
void sample_anisotropic_bordered_n(const Texture &tex, const Sampler &smp, const glm::dvec2 *str,
                                   const TexelDerivatives *d, int n, Color *out);

// The range of lambda' (bias and clamps applied) over the candidates, as described above.
LodRange anisotropic_lambda_range(const TexelDerivatives *candidates, int count,
                                  const Sampler &smp);

// The levels an anisotropic filter may read over lambda range r: [first, last].
struct LevelSpan {
    int first, last;
};
LevelSpan anisotropic_levels(const Texture &tex, const Sampler &smp, LodRange r);

// The hull of the texels of `level` whose centers lie within Chebyshev distance radius (per
// axis, texels) of an ellipse p + kappa * J_k * unit disc, k < count, or of the border color
// that such an index wraps to. Unrounded.
ColorRange footprint_hull(const Level &level, const Sampler &smp, glm::dvec2 p,
                          const glm::dmat2 *jacobians, int count, glm::dvec2 radius);

// The criterion: every value an anisotropic filter honoring smp.max_anisotropy may produce,
// framebuffer rounding included. coord_error in s, t units (ProjectiveMap::coordinate_error).
ColorRange sample_anisotropic_range(const Texture &tex, const Sampler &smp, glm::dvec3 str,
                                    const TexelDerivatives *candidates, int count,
                                    glm::dvec3 coord_error = glm::dvec3(0.0));

// kappa above: Mesa's weight table accepts r^2 < 1024 / 1023.
extern const double kEwaCutoffScale;
// The reconstruction filter's reach R / kappa above, in texels: bilinear reads centres within
// Chebyshev distance 1; Heckbert's unit filter adds 1 in quadrature, at most 1 in sum.
constexpr double kReconstructionRadius = 1.0;
// At most this many derivative candidates (projective.hpp gives 5).
constexpr int kMaxCandidates = 8;

} // namespace gt::ref
