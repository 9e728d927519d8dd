// Filtering a whole texture at a level of detail: the magnification/minification switch,
// mipmap completeness, the level(s) each min filter reads, NEAREST_MIPMAP_*, LINEAR_MIPMAP_*
// (trilinear; "quadlinear" on 3D textures), BASE/MAX_LEVEL (GL 2.1 sections 3.8.8-3.8.10),
// and the interval of results over a range of lambda.
#pragma once

#include "sampling.hpp"

namespace gt::ref {

// The border color as texels of the texture's base format read it (GL 2.1 section 3.8.8: it
// is converted like a texel, table 3.15, then expanded, table 3.20): LUMINANCE keeps R as
// L = R = G = B and alpha 1, ALPHA keeps A only, INTENSITY takes R everywhere, RGB drops A
// to 1.
Color border_as_texel(int base_format, const Color &border);

// What a min filter does: reads mipmaps at all; LINEAR or NEAREST within a level (the first
// word of its name); blends two levels (the last word).
bool is_mipmapped(int min_filter);
int level_filter(int min_filter);
bool linear_between_levels(int min_filter);

// smp with its border color converted for tex (border_as_texel).
Sampler with_texel_border(const Texture &tex, Sampler smp);

// q: the last level a mipmapped min filter may read, min(p, max_level) with
// p = floor(log2(largest dimension of level_base)) + level_base.
int last_mip_level(const Texture &tex, const Sampler &smp);

// Throws std::invalid_argument naming what is missing when the min filter needs mipmaps that
// the texture lacks (GL would disable the unit: an incomplete texture), and for filter tokens
// GL does not know or MIN_LOD > MAX_LOD (lambda undefined).
void check_complete(const Texture &tex, const Sampler &smp);

// What is read at lambda: filter on level_a, and if weight_b > 0 also on level_b, blended as
// (1 - weight_b) * a + weight_b * b.
struct LevelChoice {
    int filter;
    int level_a, level_b;
    double weight_b;
};
LevelChoice choose_levels(const Texture &tex, const Sampler &smp, double lambda);

// The spec's value at (s, t, r) of face (0 unless a cube map) at level of detail lambda. A NaN
// coordinate or lambda (a cube map's r = 0, a sphere map's singular reflection: GL leaves the
// result unspecified) may give any texel of the levels the filters read or the border: the
// range below is their hull, the value its middle.
Color sample_lod(const Texture &tex, const Sampler &smp, int face, glm::dvec3 str, double lambda);

// Every value a conforming implementation may produce for any lambda in [lambda_lo, lambda_hi]
// and coordinates within coord_error (s, t, r units) plus kSubTexel of str, widened by its
// arithmetic and framebuffer rounding.
ColorRange sample_lod_range(const Texture &tex, const Sampler &smp, int face, glm::dvec3 str,
                            double lambda_lo, double lambda_hi,
                            glm::dvec3 coord_error = glm::dvec3(0.0));

// sample_lod_range for a 2D texture, given the sampler with_texel_border(tex, smp) instead of
// smp (for a caller that prepares it once: ProjectiveTexture): the same bits as
// sample_lod_range(tex, smp, ...) (with_texel_border is idempotent).
ColorRange sample_lod_range_2d_bordered(const Texture &tex, const Sampler &bordered, int face,
                                        glm::dvec3 str, double lambda_lo, double lambda_hi,
                                        glm::dvec3 coord_error);

// The same without the framebuffer's final rounding, for callers that combine the result
// further (texture environment) before it becomes a byte.
ColorRange sample_lod_range_unrounded(const Texture &tex, const Sampler &smp, int face,
                                      glm::dvec3 str, double lambda_lo, double lambda_hi,
                                      glm::dvec3 coord_error = glm::dvec3(0.0));

// The same by the generic path, level by level through filter_level_range, for every
// dimension: the oracle that ref_sampling_tests compares the fused 2D path (which
// sample_lod_range and sample_lod_range_unrounded take for 2D textures where the CPU has
// AVX2) with, bit for bit.
ColorRange sample_lod_range_unrounded_generic(const Texture &tex, const Sampler &smp, int face,
                                              glm::dvec3 str, double lambda_lo, double lambda_hi,
                                              glm::dvec3 coord_error = glm::dvec3(0.0));

} // namespace gt::ref
