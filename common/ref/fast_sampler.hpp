// The ideal value of a 2D texture lookup, fast: the math of sample_lod (filter.cpp) specialized
// once per texture and sampler (levels resolved, border converted, four wrapped indices per
// bilinear lookup instead of eight), for the per-pixel ideal image that every verification
// computes.
//
// Where it departs from sample_lod, and why that is sound:
// - Texel selection, the bilinear weights and lambda are computed in double exactly as
//   sample_lod computes them; only the LINEAR filter's lerps (and the lerp between two LINEAR
//   levels) run in float, four channels per SIMD register. A lerp x + a (y - x) of values in
//   [0, 255] adds at most 4 roundings of half an ulp of 255, 2^-17 each (a's conversion,
//   y - x, the product, the sum) and carries its inputs' errors convexly; a border color's
//   conversion to float adds one more. Trilinear nests three lerps (row, column, level):
//   1 + 3 * 4 = 13 roundings, 9.9e-5, plus sample_lod's own double rounding (~1e-13), below
//   kFastIdealError = 2^-13. NEAREST copies are exact.
// - Every LINEAR result's bounds carry kLinearArithmetic (0.5) or kMipLerpArithmetic (0.5) of
//   latitude, far beyond 2^-13, so a byte within 0.5 of this ideal is still inside the bounds:
//   the verifier's fast path stays sound.
// ref_stress_tests checks sample against sample_lod (to kFastIdealError) and sample_n's
// kernels against sample (bit for bit).
#pragma once

#include "cpu.hpp"
#include "filter.hpp"

#include <vector>

namespace gt::ref {

// How far the fast ideal may lie from sample_lod's, in 8-bit units (derived above).
constexpr double kFastIdealError = 1.0 / 8192;

// Four float channels in one SIMD register (GCC/Clang vector extension: SSE on x86-64, NEON
// on ARM): a bilinear lookup is three lerps of four channels, one register operation each.
using Float4 = float __attribute__((vector_size(16)));

class FastTexture2D {
  public:
    // tex must outlive this (it is read, not copied).
    FastTexture2D(const Texture &tex, const Sampler &smp);
    FastTexture2D(Texture &&, const Sampler &) = delete;
    // At (s, t) and level of detail lambda.
    Color sample(double s, double t, double lambda) const;
    // sample() at n points, bit for bit: out[k] = sample(s[k], t[k], lambda[k]). Groups of
    // kernel_width() points whose lambdas pick the same levels take one kernel that computes
    // their texel indices and weights together (LINEAR filters, GL_REPEAT on power-of-two
    // levels or GL_CLAMP_TO_EDGE); the rest go one at a time.
    void sample_n(const double *s, const double *t, const double *lambda, int n, Color *out) const;
    // False when every lambda gives the same result (one filter on one level): no log2 then.
    bool needs_lambda() const { return needs_lambda_; }
    // Whether sample's result is a continuous function of lambda, moving by at most 255 e for
    // a change e of lambda: a lerp between two levels (a LINEAR mip filter) whose filter on
    // each level is also the magnification filter. Then the magnification switch is at 0
    // (magnification_switch), where the lerp's weight is 0; the levels' lerp weight is
    // base + lambda - d, continuous across each level d (weight 1 on d, 0 on d + 1 beyond it,
    // the same level), and constant past the last level and both LOD clamps. The slope is the
    // difference of two levels' values, at most 255. Not so with a NEAREST mip filter (a jump
    // at each level's edge) or a magnification filter that differs from the levels'.
    bool continuous_in_lambda() const {
        return between_levels_ && level_filter_ == smp_.mag_filter;
    }
    // Whether sample_n's kernel applies to this texture and sampler, and how many points it
    // takes at once: 8 where the CPU has AVX2, else 4. Tests set 4 to check the portable one.
    bool kernel_applies() const { return kernel_applies_; }
    int kernel_width() const { return kernel_width_; }
    void set_kernel_width(int points) { kernel_width_ = points == 8 ? kernel_width_max() : 4; }

  private:
    struct FastLevel {
        const Texel *texels;
        int width, height;
        bool repeat_mask; // GL_REPEAT on both axes and power-of-two sizes: wrap by a mask
    };
    // What is read at lambda: level a with filter, blended with level b by w (b == a: one
    // level, w == 0). choose_levels' choices (filter.cpp).
    struct LevelPick {
        int filter;
        int a, b;
        double w;
    };
    LevelPick pick(double lambda) const;
    Color sample_inline(double s, double t, double lambda) const;
    Color level_nearest(int level, double s, double t) const;
    Float4 level_linear(int level, double s, double t) const;
    Color level_sample(int level, int filter, double s, double t) const;
    // Four points on one level: their LINEAR results. False (nothing written) when a
    // coordinate is out of floor_to_int's range, so the caller takes the path that reports it.
    bool level_linear4(int level, const double *s, const double *t, Float4 out[4]) const;
    // Four (or, where the CPU has AVX2, eight) points whose levels lv[0] gives: their results,
    // or false as level_linear4.
    bool sample4(const double *s, const double *t, const LevelPick *lv, Color *out) const;
#if GT_REF_AVX2_KERNELS
    struct Linear8;   // eight points' channels, one AVX register each
    struct Gathered8; // eight points' texel words on one level, and their fractions
    bool sample8(const double *s, const double *t, const LevelPick *lv, Color *out) const;
    // Levels a and b (b == a: one), blended by w per point.
    bool sample8(const double *s, const double *t, int a, int b, const float *w, Color *out) const;
    // Eight lambdas that pick the same two levels (a, a + 1): a and the weights; else false.
    bool pick8(const double *lambda, int &a, float *w) const;
    // Eight points on one level: gather8 reads their texels, filter8 lerps them.
    bool gather8(int level, const double *s, const double *t, Gathered8 &out) const;
    void filter8(const Gathered8 &g, Linear8 &out) const;
    void store8(const Linear8 &v, Color *out) const;
    // Two groups of 8 between two levels each (a[0], a[0] + 1 and a[1], a[1] + 1), all four
    // levels' gathers issued first.
    bool trilinear16(const double *s, const double *t, const int *a, const float *w,
                     Color *out) const;
#endif

    const Texture &tex_;
    std::vector<FastLevel> levels_;
    Float4 border4_;
    Sampler smp_;
    double switch_;
    int base_, last_;
    bool mipmapped_, between_levels_, needs_lambda_, any_border_;
    bool kernel_applies_;
    int kernel_width_;
    int level_filter_;
    static int kernel_width_max(); // 8 with AVX2, else 4
};

} // namespace gt::ref
