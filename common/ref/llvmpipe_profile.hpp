// A precision profile of llvmpipe (Mesa 22.3.6, LLVM 15, x86 with AVX2): the bytes llvmpipe
// writes for a 2D RGBA8 (RGB, LUMINANCE, LUMINANCE_ALPHA) texture under GL_REPLACE, predicted
// from its arithmetic as read in gallivm (lp_bld_sample.c, lp_bld_sample_aos.c,
// lp_bld_sample_soa.c, lp_bld_arit.c) and llvmpipe's setup and interpolation (lp_state_setup.c,
// lp_bld_interp.c). An implementation profile (docs/reference.md): it measures how exact the reference's
// understanding is (bench/profile_exactness.cpp); it never replaces the bounds of GL 2.1
// section 3.8.8-3.8.9 (filter.hpp), which are what the tests check.
#pragma once

#include "llvmpipe_arithmetic.hpp"
#include "projective.hpp"
#include "sampling.hpp"
#include "texture.hpp"

#include <glm/glm.hpp>

namespace gt::ref::llvmpipe {

// ---- Fixed-point bilinear filtering: fixed_coordinate and lerp8 (llvmpipe_arithmetic.hpp) ----

// ---- Level of detail (lp_bld_sample.c lp_build_lod_selector, lp_bld_arit.c) ----------------

// lp_build_fast_log2: exponent + mantissa - 1 in float, exact at powers of two, a chord of log2
// between them (1.5 gives 0.5, 2.25 gives 1.125).
float fast_log2(float x);

// rho squared of one 2x2 quad in base-level texels: with ds/dx = s(TR) - s(TL) and
// ds/dy = s(BL) - s(TL) (likewise t), max((w ds/dx)^2 + (h dt/dx)^2, (w ds/dy)^2 + (h dt/dy)^2),
// every step rounded to float. st holds the quad's top-left, top-right and bottom-left pixels
// (gallium's top row is GL's lower row in a framebuffer object).
float quad_rho_squared(const glm::vec2 st[3], glm::vec2 base_size);

// What one quad reads: minified (lambda > 0) or not, the level(s) and the weight of level1.
struct QuadLod {
    bool minified = false;
    int level0 = 0, level1 = 0;
    float weight = 0; // of level1 under a LINEAR mip filter, else 0
};
// GL state as Mesa hands it to llvmpipe (bias quantized to 1/256, MIN_LOD clamped at 0),
// lambda = 0.5 fast_log2(rho^2) + bias clamped, levels relative to BASE_LEVEL and clamped to
// [base, q]. With no bias and no LOD clamps a NEAREST or no mip filter takes the level from the
// exponent of rho^2 alone, (e + 1) >> 1: the nearest level switches at rho = sqrt(2) 2^k.
QuadLod quad_lod(const Texture &tex, const Sampler &smp, float rho_squared);

// ---- Texture coordinates (lp_state_setup.c, lp_bld_interp.c) -----------------------------

// Each attribute a Plane (llvmpipe_arithmetic.hpp).
struct TexcoordPlanes {
    Plane s, t, q;
    // (s, t) = (S, T) * (1 / Q), the reciprocal and the products rounded to float (TXP).
    glm::vec2 st(int x, int y) const;
};

// The planes of a projective map rounded to float, as if set up exactly.
TexcoordPlanes planes_from_map(const ProjectiveMap &map);
// The planes llvmpipe's setup computes in float from one triangle's window positions and
// (S, T, R, Q) texcoords (w = 1), anchored at vertex 0.
TexcoordPlanes planes_from_triangle(const glm::vec2 position[3], const glm::vec4 texcoord[3]);

// A rectangle [x0, x0 + width) x [y0, y0 + height) drawn as one GL_QUADS with texcoords
// glTexCoord4d(S, T, 0, Q) = map.homogeneous at its corners, counterclockwise from (x0, y0),
// as the differential test draws its tiles. llvmpipe splits it along the diagonal v0-v2
// (raster.hpp) into triangles (0, 1, 2), which owns the pixels on the diagonal, and (0, 2, 3),
// and its setup takes them as (1, 0, 2) and (2, 0, 3) (measured: bit-exact interpolated
// texcoords read back through a float framebuffer).
struct QuadPrimitive {
    ProjectiveMap map;
    int x0 = 0, y0 = 0, width = 16, height = 16;
};
// The planes of the triangle that shades pixel (x, y).
TexcoordPlanes planes_at(const QuadPrimitive &quad, int x, int y);

// ---- The predicted byte ---------------------------------------------------------------------

// The model with one of its parts put back to the spec's ideal, to measure which channels that
// part decides (bench_profile); none is the profile itself.
enum class Ablation {
    none,
    ideal_planes,      // texcoord planes from the map itself (planes_from_map), not the setup's
    divide_once,       // s = S / Q rounded once, not S * (1 / Q)
    exact_derivatives, // rho from d(s, t)/d(x, y) at the pixel, not the quad's differences
    other_quad_pixels, // the differences along the quad's other row and column (to BR)
    exact_log2,        // lambda = 0.5 log2(rho^2), not fast_log2
    unquantized_bias,  // the LOD bias as given, not rounded to 1/256
    float_filter,      // the float (SoA) filter for every wrap mode, not 8.8 fixed point
    float_mip_weight,  // the 8.8 path blends levels with the float weight, not 8 bits of it
    soa_true_nearest,  // the float path's NEAREST pixels beside LINEAR ones filtered as NEAREST
};

// What llvmpipe writes at pixel (x, y) for a 2D texture under GL_REPLACE, 0..255 per channel.
// REPEAT and CLAMP_TO_EDGE on both axes take the 8-bit AoS path above; MIRRORED_REPEAT or
// CLAMP_TO_BORDER on either axis take the float SoA path (weights u - 1/2 - floor, float lerps,
// texels b / 255, the result rounded to nearest of 255 v). GL_CLAMP is not modelled.
Color sample(const Texture &tex, const Sampler &smp, const TexcoordPlanes &planes, int x, int y,
             Ablation ablation = Ablation::none);
Color sample(const Texture &tex, const Sampler &smp, const ProjectiveMap &map, int x, int y);
Color sample(const Texture &tex, const Sampler &smp, const QuadPrimitive &quad, int x, int y,
             Ablation ablation = Ablation::none);

} // namespace gt::ref::llvmpipe
